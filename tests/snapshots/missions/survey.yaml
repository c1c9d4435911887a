# Formulation snapshot (tests/test_snapshots.py): survey visits. A waypoint with an altitude
# band (core.visit_altitude: the visit counts only between 1.5 and 2.5 km above the site) and
# one with a minimum dwell (core.visit_dwell: three consecutive fine points inside the ball).
# One Heron TP, T = 4 coarse steps, n_f = 2. Regenerate the snapshots with `make snapshots`.
name: survey
time: {steps: 4, dt: 0.1, fine_steps: 2}
area: {min: [0, 0, 0], max: [80, 60, 6]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 30, 0]}
waypoints:
  - {id: BRIDGE, position: [35, 30, 0.2], window: [0.1, 0.3], visit_altitude: [1.5 km, 2.5 km]}
  - {id: DAM, position: [40, 40, 0.3], window: [0.1, 0.4], dwell: 4 min}
