# Formulation snapshot: a static restricted airspace (2.15')-(2.16') between the airfield and
# the waypoint, with the flown arcs held outside (inter_sample, default) and a 0.5 km margin.
# One Heron TP, T = 3, n_f = 1. Regenerate with `make snapshots`.
name: airspaces
time: {steps: 3, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [60, 60, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [10, 10, 0]}
waypoints:
  - {id: W1, position: [40, 20, 0]}
airspaces:
  margin: 0.5
  zones:
    - id: Q1
      box: {min: [22, 5, 0], max: [28, 18, 14]}
