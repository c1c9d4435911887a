# yaml-language-server: $schema=../schemas/mission.schema.json
#
# A geographic mission: one Heron TP from Emmen air base (Lucerne, Switzerland) photographs four
# sites in central Switzerland in one morning sortie, around a temporary restricted area over
# Mount Pilatus. Every position is WGS84 latitude/longitude with altitudes above mean sea level
# (AMSL) unless they say `AGL` or `above origin`; uavdsl converts them once, at load time, into
# its local km frame about `origin` (x east, y north, z above the origin's altitude;
# docs/geography.md) and back for every export:
#     uavdsl solve missions/emmen-survey.yaml -o out/emmen --export qgc --export geojson
#
# Coordinates are those of the real places (rounded to 1e-3 degrees, about 100 m); the sortie,
# windows and restricted area are made up. Solves to proven optimality in about 30 s on 2 cores.
name: emmen-survey
description: One Heron TP from Emmen surveys four sites around a restricted area over Pilatus.

origin: {lat: 47.092, lon: 8.305, alt: 426 m}   # Emmen air base, runway elevation
start_time: 2027-06-14T06:00:00Z                 # t = 0 of the plan, for time-tagged exports

time:
  steps: 16          # 16 coarse steps of 6 min: a 1.6 h sortie
  dt: 6 min
  fine_steps: 1

area:                # a latitude/longitude box, from the runway up above the Heron's ceiling
  south: 46.70
  west: 7.85
  north: 47.40
  east: 8.85
  ceiling: 14 km AGL # above the ground, which the model has flat at the runway's altitude

uavs:
  - id: HERON-1
    type: heron-tp
    start: {lat: 47.092, lon: 8.305}      # on the runway (alt defaults to the origin's)

# The model's ground is flat at the origin's altitude (z = 0): a site lower than the runway, like
# Zug's lake shore at 413 m, is written without `alt` (it lies on that ground).
waypoints:
  - {id: zug-harbour,     position: {lat: 47.166, lon: 8.516}, window: [0.2, 0.7]}
  - {id: engelberg,       position: {lat: 46.821, lon: 8.401, alt: 1000 m}, window: [0.5, 1.2]}
  - {id: fluelen-pier,    position: {lat: 46.902, lon: 8.624, alt: 435 m}, window: [0.3, 1.0]}
  - {id: sursee-station,  position: {lat: 47.171, lon: 8.111, alt: 505 m}, window: [0.9, 1.5]}

airspaces:
  zones:
    - id: pilatus-tra           # temporary restricted area, ground to 3926 m AMSL
      prism:
        footprint:
          - {lat: 46.93, lon: 8.18}
          - {lat: 46.93, lon: 8.33}
          - {lat: 47.03, lon: 8.33}
          - {lat: 47.03, lon: 8.18}
        floor: 0 m AGL          # from the ground
        ceiling: 3926 m AMSL    # 3.5 km above the runway

solver:
  time_limit: 60 s
  gap: 1.0e-4
