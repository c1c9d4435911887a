# yaml-language-server: $schema=../schemas/mission.schema.json
#
# Reduced Sect. 4.2.1 analogue: the wind-zones mission cut down to solve to optimality.
#
# Same fleet and the same three (trimmed) Table 9 zones as wind-zones.yaml, but 1.2 h
# (T = 12, n_f = 1) and four waypoints. The tailwinds change the plan: with the zones both UAVs
# land with less fuel burned than in calm air (tests/test_paper_missions.py compares both).
# WP-2 lies too far for a round trip in 1.2 h in calm air (validate warns) and stays unvisited.
#
# Solves to optimality (gap 1e-4) in about 20 s with HiGHS on 2 cores.
name: wind-zones-small
description: Reduced wind-zone mission (T = 12, n_f = 1, four waypoints, Table 9 zones).

time: {steps: 12, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [300, 300, 14]}

uavs:
  - {id: UAV-1, type: heron-tp, start: [40, 40, 0]}
  - {id: UAV-2, type: rq-5a-hunter, start: [260, 40, 0]}

waypoints:
  - {id: WP-1, position: [110, 60, 0], window: [0.2, 0.7]}
  - {id: WP-2, position: [160, 150, 0], window: [0.4, 1.0]}
  - {id: WP-3, position: [230, 110, 0], window: [0.2, 0.8]}
  - {id: WP-4, position: [70, 130, 0], window: [0.6, 1.1]}

wind:
  zones:
    - id: jetstream
      box: {min: [0, 0, 7], max: [300, 300, 20]}
      wind: {speed: 300 km/h, from_deg: 270}
    - id: storm-east
      box: {min: [150, 0, 0], max: [300, 300, 7]}
      wind: {speed: 100 km/h, from_deg: 225}
    - id: storm-west
      box: {min: [0, 0, 0], max: [150, 300, 7]}
      wind: {speed: 100 km/h, from_deg: 0}
