# Small mission of tests/test_cli_solve.py and tests/test_export.py: one Heron TP, two reachable
# waypoints, 8 coarse steps. Solves to proven optimality in about 1-2 s on 2 cores.
# The solver section differs from the defaults (gap, seed, time limit) so the tests can tell that
# it is read and that command-line flags win over it.
name: cli-small
time: {steps: 8, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [200, 200, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}
waypoints:
  - {id: harbour, position: [60, 30, 0], window: [0.2, 0.5]}
  - {id: bridge, position: [50, 70, 0], window: [0.3, 0.7]}
solver:
  time_limit: 1 min
  gap: 5.0e-5
  seed: 3
