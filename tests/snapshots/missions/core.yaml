# Formulation snapshot (tests/test_snapshots.py): the core model (2) and objective (3), and
# operating_range mode constant (2.3) with a range small enough to cut the reach boxes.
# One Heron TP from the ground, one waypoint 30 km east, T = 3 coarse steps, n_f = 1.
# Regenerate the snapshots with `make snapshots`.
name: core
time: {steps: 3, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [60, 60, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [10, 10, 0]}
waypoints:
  - {id: W1, position: [40, 20, 0]}
operating_range: {range: 25}
