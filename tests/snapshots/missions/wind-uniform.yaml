# Formulation snapshot: the paper's uniform wind (2.5), given per coarse step (blended by μ on
# the fine steps). One Heron TP, T = 3, n_f = 1. Regenerate with `make snapshots`.
name: wind-uniform
time: {steps: 3, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [60, 60, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [10, 10, 0]}
waypoints:
  - {id: W1, position: [40, 20, 0]}
wind:
  uniform: [[20, 0], [20, 0], [10, 10], {speed: 30, from_deg: 270}]
