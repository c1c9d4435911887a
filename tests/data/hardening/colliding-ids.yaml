# Legal ids whose Pyomo LP/MPS labels collide: UAV A with waypoint B_C and UAV A_B with
# waypoint C both give core_d(A_B_C_k); W-1 and W_1 both give W_1. (tests/test_input_hardening.py)
name: colliding-ids
time: {steps: 5, dt: 0.1, fine_steps: 0}
area: {min: [0, 0, 0], max: [120, 120, 14]}
uavs:
  - {id: A, type: heron-tp, start: [20, 20, 0]}
  - {id: A_B, type: heron-tp, start: [20, 40, 0]}
waypoints:
  - {id: B_C, position: [45, 25, 0], window: [0.1, 0.5]}
  - {id: C, position: [40, 55, 0], window: [0.1, 0.5]}
  - {id: W-1, position: [55, 40, 0], window: [0.2, 0.4]}
  - {id: W_1, position: [30, 60, 0], window: [0.2, 0.4]}
solver: {gap: 1.0e-6}
