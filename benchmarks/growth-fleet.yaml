# yaml-language-server: $schema=../schemas/bench.schema.json
# How the cost grows with the fleet and the horizon (target 2 of issue 9), a session-size sample:
# two Sect. 4.1.1 instances at n_f = 1 with 1, 2 and 4 Heron TPs at the hub and T = 40 and 80
# coarse steps, two minutes per run (the gap at equal time is the measure where nothing proves).
# About 12 min on 2 cores.
#     uavdsl bench benchmarks/growth-fleet.yaml -o out/bench-growth-fleet --doc docs/performance.md
name: growth-fleet
description: Two Sect. 4.1.1 instances at n_f 1 with 1/2/4 UAVs and T 40/80, 120 s per run.
time_limit: 120 s
gap: 1.0e-4
threads: 1
missions:
  - family: {seeds: [1, 2], fine_steps: [1], uavs: [1, 2, 4], steps: [40, 80]}
settings:
  - {name: strong}
