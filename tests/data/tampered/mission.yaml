# yaml-language-server: $schema=../../../schemas/mission.schema.json
#
# The base of the tampered-solution corpus (tests/test_tampered.py): one Heron TP flies round a
# restricted box to two sites, through a tailwind zone, and sees its own base in the air (a
# waypoint at the start: never visited on the ground); solved once by `make_corpus.py`, whose
# plan (valid.json) every tampered file edits in one way.
name: tampered-base
description: Base mission of the corpus of tampered solutions (see make_corpus.py).
time: {steps: 12, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [200, 150, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 75, 0]}
waypoints:
  - {id: home, position: [20, 75, 0], window: [0, 0.3], score: 1}
  - {id: east, position: [95, 75, 0], window: [0.3, 0.6]}
  - {id: north, position: [80, 115, 0], window: [0.5, 0.9]}
airspaces:
  zones:
    - {id: R1, box: {min: [50, 55, 0], max: [70, 95, 14]}}
wind:
  zones:
    - {id: jet, box: {min: [0, 0, 0], max: [200, 70, 14]}, wind: {speed: 60, from_deg: 270}}
