# yaml-language-server: $schema=../schemas/bench.schema.json
# A sample of target 2 of issue 9 that fits a session: two Sect. 4.1.1 instances at n_f = 3 and
# n_f = 5, ten minutes per run as the target asks. About 20 min on 2 cores. The full sweep over
# 41 instances is benchmarks/paper-4.1.1.yaml, the full n_f × fleet × T grid benchmarks/growth.yaml.
#     uavdsl bench benchmarks/growth-nf.yaml -o out/bench-growth-nf --doc docs/performance.md
name: growth-nf
description: Two Sect. 4.1.1 instances at n_f 3 and 5, 600 s per run.
time_limit: 10 min
gap: 1.0e-4
threads: 1
missions:
  - family: {seeds: [1, 2], fine_steps: [3, 5]}
settings:
  - {name: strong}
