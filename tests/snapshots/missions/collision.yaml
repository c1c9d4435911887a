# Formulation snapshot: safety box between two UAVs while both are airborne (2.17)-(2.18).
# A Heron TP and an RQ-5A Hunter from neighbouring airfields, T = 3, n_f = 1 (validate warns
# that they can pass each other between fine points: irrelevant to the rows).
# Regenerate with `make snapshots`.
name: collision
time: {steps: 3, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [60, 60, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [10, 10, 0]}
  - {id: UAV-2, type: rq-5a-hunter, start: [10, 30, 0]}
waypoints:
  - {id: W1, position: [40, 20, 0]}
collision: {}
