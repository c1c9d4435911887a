# yaml-language-server: $schema=../schemas/bench.schema.json
# Smaller Sect. 4.1.1 instances that both formulations can finish: 8 waypoints, 20 steps of
# 0.1 h, one airspace, n_f = 1; the strong formulation (lexicographic and direct solve) against
# the paper's at 60 s (target 4 of issue 9: the ratio of the median times to proof in one run).
# About 10 min on 2 cores:
#     uavdsl bench benchmarks/medium.yaml -o out/bench-medium --doc docs/performance.md
name: medium
description: Six 8-waypoint Sect. 4.1.1 instances, strong (two methods) vs paper at 60 s.
time_limit: 60 s
gap: 1.0e-4
threads: 1
missions:
  - family: {seeds: [1, 2, 3, 4, 5, 6], fine_steps: [1], steps: [20], waypoints: 8, airspaces: 1}
settings:
  - {name: strong}
  - {name: strong-direct, method: direct}
  - {name: paper, formulation: paper}
