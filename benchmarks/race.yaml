# yaml-language-server: $schema=../schemas/bench.schema.json
# Does the second core earn its keep? Four of the medium instances with one HiGHS search
# against a race of two differently seeded ones (solver.race: 2), 60 s each. A race takes both
# cores, so run one at a time (about 8 min):
#     uavdsl bench benchmarks/race.yaml -o out/bench-race --workers 1 --doc docs/performance.md
name: race
description: Four 8-waypoint Sect. 4.1.1 instances, one search against a race of two.
time_limit: 60 s
gap: 1.0e-4
threads: 1
missions:
  - family: {seeds: [1, 2, 3, 4], fine_steps: [1], steps: [20], waypoints: 8, airspaces: 1}
settings:
  - {name: single}
  - {name: race-2, race: 2}
