# Formulation snapshot (tests/test_snapshots.py): the valid inequality (2.13)-(2.14)
# visit_conflicts (cliques of visits no flight can join). One Heron TP, three waypoints: W1 and W2 within each other's
# sensor range (visitable at one step), W3 far enough that the flight needs two coarse steps.
# T = 6 coarse steps, n_f = 0. Regenerate the snapshots with `make snapshots`.
name: visit-cuts
time: {steps: 6, dt: 0.1, fine_steps: 0}
area: {min: [0, 0, 0], max: [120, 80, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [40, 40, 0]}
waypoints:
  - {id: W1, position: [50, 40, 0], window: [0.1, 0.3]}
  - {id: W2, position: [55, 48, 0], window: [0.2, 0.4]}
  - {id: W3, position: [100, 40, 0], window: [0.2, 0.4]}
