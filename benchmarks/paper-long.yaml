# yaml-language-server: $schema=../schemas/bench.schema.json
# The paper formulation given ten times the limit (600 s) on the four medium instances the strong
# formulation proved within 60 s (seeds 1, 2, 5, 6 of benchmarks/medium.yaml): the ratio of the
# times to proof (target 4 of issue 9). About 20 min on 2 cores:
#     uavdsl bench benchmarks/paper-long.yaml -o out/bench-paper-long --doc docs/performance.md
name: paper-long
description: The paper formulation at 600 s on four medium instances.
time_limit: 10 min
gap: 1.0e-4
threads: 1
missions:
  - family: {seeds: [1, 2, 5, 6], fine_steps: [1], steps: [20], waypoints: 8, airspaces: 1}
settings:
  - {name: paper-600s, formulation: paper}
