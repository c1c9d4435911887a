# yaml-language-server: $schema=../schemas/bench.schema.json
# One search on one core, HiGHS's parallel tree search on two (HiGHS >= 1.15, `parallel: on`,
# two threads), and a race of two seeded searches, on the four Sect. 4.1.1 instances at n_f = 1
# (extended model), 120 s each. Run one at a time (each setting takes both cores but `single`):
#     uavdsl bench benchmarks/threads.yaml -o out/bench-threads --workers 1 --doc docs/performance.md
name: threads
description: single vs parallel tree (2 threads) vs race of two, n_f 1, extended model, 120 s.
time_limit: 120 s
gap: 1.0e-4
threads: 1
missions:
  - family: {seeds: [1, 2, 3, 4], fine_steps: [1]}
settings:
  - {name: single}
  - {name: parallel-2, threads: 2, options: {parallel: "on"}}
  - {name: race-2, race: 2}
