# yaml-language-server: $schema=../schemas/bench.schema.json
# Issue 17's target 4: four UAVs at the hub, T = 40, n_f = 1, extended model — four identical
# Heron TPs, and a mixed fleet of two Heron TPs and two RQ-5A Hunters — two minutes per run
# (the bound within 5 % of the best plan); with the ordering rows for identical UAVs, and without
# the score bound (the engine before issue 17). About 13 min on 2 cores:
#     uavdsl bench benchmarks/fleet4.yaml -o out/bench-fleet4 --doc docs/performance.md
name: fleet4
description: Four UAVs (identical, mixed), T 40, n_f 1, extended model, 120 s per run.
time_limit: 120 s
gap: 1.0e-4
threads: 1
missions:
  - family: {seeds: [1, 2], fine_steps: [1], uavs: [4]}
  - family: {seeds: [1, 2], fine_steps: [1], uavs: [4], types: [heron-tp, rq-5a-hunter]}
settings:
  - {name: default}
  - {name: symmetry, symmetry: true}
  - {name: no-score-bound, score_bound: false}
