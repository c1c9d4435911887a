# yaml-language-server: $schema=../schemas/mission.schema.json
#
# Sect. 4.2.1 analogue: two UAVs, ten waypoints and the three wind zones of Table 9.
#
# The paper's instance data is not published, so this is a comparable instance built for
# uavdsl: a Heron TP and an RQ-5A Hunter, 2.5 h (T = 25 coarse steps of 0.1 h, n_f = 4 fine
# steps each), ten waypoints with time windows in a 300 km square, and Table 9's zones:
#   jetstream   z 7-20 km everywhere, 300 km/h from the west (blowing east);
#   storm-east  x 150-300 km, z 0-7 km, 100 km/h from the south-west (blowing north-east);
#   storm-west  x 0-150 km,   z 0-7 km, 100 km/h from the north (blowing south).
# Table 9's boxes overlap (zone 1 spans z 7-20, zones 2 and 3 reach z 8; zones 2 and 3 share
# x 149-150). uavdsl rejects overlapping zones, so they are trimmed: zones 2 and 3 end at
# z = 7 km and zone 2 starts at x = 150 km. The directions are ours (Table 9 gives none).
#
# Full size: Gurobi took 2270 s on 32 threads in the paper. With HiGHS the test only
# validates, builds and runs a short time-limited solve (the route-plan start gives a plan
# with visits within seconds) whose incumbent must pass `uavdsl verify`. See
# wind-zones-small.yaml for the version that solves to optimality.
name: wind-zones
description: Heron TP and RQ-5A Hunter, ten waypoints, the three wind zones of Table 9 (trimmed).

time: {steps: 25, dt: 0.1, fine_steps: 4}
area: {min: [0, 0, 0], max: [300, 300, 14]}

uavs:
  - {id: UAV-1, type: heron-tp, start: [40, 40, 0]}
  - {id: UAV-2, type: rq-5a-hunter, start: [250, 60, 0]}

waypoints:
  - {id: WP-1, position: [90, 60, 0], window: [0.2, 1.0]}
  - {id: WP-2, position: [130, 120, 0], window: [0.5, 1.5]}
  - {id: WP-3, position: [70, 170, 0], window: [0.8, 2.0]}
  - {id: WP-4, position: [150, 210, 0], window: [1.0, 2.2]}
  - {id: WP-5, position: [220, 120, 0], window: [0.3, 1.2]}
  - {id: WP-6, position: [260, 180, 0], window: [0.6, 1.8]}
  - {id: WP-7, position: [200, 240, 0], window: [1.0, 2.2]}
  - {id: WP-8, position: [110, 250, 0], window: [1.2, 2.4]}
  - {id: WP-9, position: [190, 70, 0], window: [0.2, 1.0]}
  - {id: WP-10, position: [50, 110, 0], window: [1.8, 2.5]}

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

solver:
  time_limit: 10 min
