# yaml-language-server: $schema=../schemas/bench.schema.json
# The table of docs/performance.md: four Sect. 4.1.1 instances at n_f = 1 and 3, the strong
# formulation against the paper's at 120 s, the strong one at 30 s (the anytime target), and
# the lexicographic solve method at 120 s. About 26 min on 2 cores:
#     uavdsl bench benchmarks/quick.yaml -o out/bench-quick --doc docs/performance.md
name: quick
description: Four Sect. 4.1.1 instances, n_f 1 and 3; strong vs paper at 120 s, strong at 30 s.
time_limit: 120 s
gap: 1.0e-4
threads: 1
missions:
  - family: {seeds: [1, 2, 3, 4], fine_steps: [1, 3]}
settings:
  - {name: strong}
  - {name: paper, formulation: paper}
  - {name: anytime-30s, time_limit: 30 s}
  - {name: lexicographic, method: lexicographic}
