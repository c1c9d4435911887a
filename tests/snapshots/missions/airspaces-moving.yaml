# Formulation snapshot: time-varying restricted airspaces (11): a box that exists only in
# [0.1, 0.2) h and a prism that moves west at 60 km/h; samples only (inter_sample: false, the
# paper's (2.15')). One Heron TP, T = 3, n_f = 1. Regenerate with `make snapshots`.
name: airspaces-moving
time: {steps: 3, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [60, 60, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [10, 10, 0]}
waypoints:
  - {id: W1, position: [40, 20, 0]}
airspaces:
  inter_sample: false
  zones:
    - id: closed-early
      box: {min: [18, 0, 0], max: [24, 14, 14]}
      active: [0.1, 0.2]
    - id: drifting
      prism: {footprint: [[34, 26], [44, 26], [39, 34]], floor: 0, ceiling: 12}
      velocity: [-60, 0, 0]
