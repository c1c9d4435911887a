# yaml-language-server: $schema=../schemas/mission.schema.json
#
# Quickstart: one Heron TP surveys three sites north-east of its airfield and lands again.
#
# A single UAV of the paper's type UAV-1 (built-in type `heron-tp`, Tables 6-7) takes off from
# its airfield at (20, 20) km, must photograph three sites inside their time windows and land
# back home within 1.2 h. The score of every site is 1; the subordinate objective terms of (3)
# prefer short flights, a full tank, high altitude and low speed.
#
# Solves to proven optimality (gap 1e-4) in about 6 s with HiGHS on 2 cores:
#     uavdsl solve missions/quickstart.yaml
name: quickstart
description: One Heron TP visits three survey sites within their time windows.

time:
  steps: 12          # T coarse steps (binary decisions: airborne, band, visit)
  dt: 6 min          # coarse step length (= 0.1 h)
  fine_steps: 2      # n_f: continuous dynamics on 3 fine steps per coarse step

area:                # the mission box in km; z caps the altitude
  min: [0, 0, 0]
  max: [200, 200, 14]

uavs:
  - id: UAV-1
    type: heron-tp           # paper's Tables 6-7; any field can be overridden
    start: [20, 20, 0]       # on the ground at the airfield
    # end and ground_station default to the start

waypoints:                    # positions in km; windows in hours
  - {id: harbour,    position: [60, 30, 0], window: [0.2, 0.6]}
  - {id: bridge,     position: [80, 70, 0], window: [0.3, 0.9]}
  - {id: lighthouse, position: [30, 80, 0], window: [0.5, 1.1]}

# operating_range is on by default with the paper's constant 185 km (2.3).
solver:
  time_limit: 60 s
  gap: 1.0e-4
