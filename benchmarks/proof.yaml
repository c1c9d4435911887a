# yaml-language-server: $schema=../schemas/bench.schema.json
# Issue 17's targets 1, 2 and 5 on a session-size sample: the four Sect. 4.1.1 instances at
# n_f = 1 in the paper's extended model (the family the paper's 87 s refers to) and in the basic
# model beside it, today's defaults at 120 s and at 30 s (the anytime target). About 22 min on
# 2 cores:
#     uavdsl bench benchmarks/proof.yaml -o out/bench-proof --doc docs/performance.md
name: proof
description: Four Sect. 4.1.1 instances at n_f 1, extended and basic model, 120 s and 30 s.
time_limit: 120 s
gap: 1.0e-4
threads: 1
missions:
  - family: {seeds: [1, 2, 3, 4], fine_steps: [1], models: [extended, basic]}
settings:
  - {name: default}
  - {name: anytime-30s, time_limit: 30 s}
