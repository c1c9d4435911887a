# yaml-language-server: $schema=../schemas/mission.schema.json
#
# Two different UAV types share eight waypoints around a restricted area.
#
# A Heron TP (paper's UAV-1: fast, 10 km sensor radius, climbs to 13.7 km) and an RQ-5A Hunter
# (UAV-2: slower, 3 km sensor radius, ceiling 4.6 km) start from two airfields 120 km apart.
# Between them lies a restricted military area: a prism over a convex quadrilateral from the
# ground to the top of the mission box, which neither UAV may enter, not even between two
# samples (`inter_sample: true`, the default). The model decides who visits which waypoint,
# when, and along which trajectory; not every waypoint fits into the 1.4 h horizon.
#
# Solves to optimality (gap 1e-4) in about 35 s with HiGHS on 2 cores.
name: two-types-airspace
description: Heron TP and RQ-5A Hunter share eight waypoints around a restricted area.

time: {steps: 14, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [250, 200, 14]}

uavs:
  - {id: HERON, type: heron-tp, start: [40, 40, 0]}
  - {id: HUNTER, type: rq-5a-hunter, start: [160, 40, 0]}

waypoints:
  - {id: WP-1, position: [70, 40, 0], window: [0.1, 0.6]}
  - {id: WP-2, position: [120, 95, 0], window: [0.3, 1.0]}
  - {id: WP-3, position: [60, 120, 0], window: [0.5, 1.2]}
  - {id: WP-4, position: [35, 85, 0], window: [0.7, 1.3]}
  - {id: WP-5, position: [180, 80, 0], window: [0.1, 0.7]}
  - {id: WP-6, position: [150, 120, 0], window: [0.3, 0.9]}
  - {id: WP-7, position: [200, 130, 0], window: [0.5, 1.2]}
  - {id: WP-8, position: [105, 150, 0], window: [0.4, 1.1]}

airspaces:
  inter_sample: true            # segments between fine points stay outside too
  zones:
    - id: range-R12
      prism:
        footprint: [[80, 55], [125, 50], [135, 85], [90, 100]]   # convex, km
        floor: 0
        ceiling: 14 km

solver:
  time_limit: 120 s
