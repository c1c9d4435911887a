# yaml-language-server: $schema=../schemas/bench.schema.json
# Smoke benchmark: two small instances of the Sect. 4.1.1 family (4 waypoints, 12 steps of
# 0.1 h, one airspace, n_f = 1) with the strong and the paper formulation, 30 s per run.
# Each run proves its optimum in 1-4 s on one core, so the 30 s limit holds on a loaded machine.
# The test suite runs it end to end, on a local process pool and on a dask LocalCluster:
#     uavdsl bench benchmarks/smoke.yaml -o out/bench-smoke
name: smoke
description: Two small Sect. 4.1.1 instances, strong against paper formulation.
time_limit: 30 s
gap: 1.0e-4
threads: 1
missions:
  - family: {seeds: [1, 2], fine_steps: [1], steps: [12], waypoints: 4, airspaces: 1}
settings:
  - {name: strong}
  - {name: paper, formulation: paper}
