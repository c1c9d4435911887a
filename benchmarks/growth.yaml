# yaml-language-server: $schema=../schemas/bench.schema.json
# How the cost grows (target 2 of issue 9): the Sect. 4.1.1 family with n_f = 1, 3, 5, fleets of
# 1, 2 and 4 Heron TPs at the hub and horizons T = 40 and 80, ten minutes per run as the target
# asks. 3 × 3 × 2 × 4 seeds = 72 runs, about 6 hours on 2 cores; spread it with --dask:
#     uavdsl bench benchmarks/growth.yaml -o out/bench-growth --dask tcp://scheduler:8786
name: growth
description: Sect. 4.1.1 family, n_f 1/3/5 × 1/2/4 UAVs × T 40/80, 600 s per run.
time_limit: 10 min
gap: 1.0e-4
threads: 1
missions:
  - family: {seeds: [1, 2, 3, 4], fine_steps: [1, 3, 5], uavs: [1, 2, 4], steps: [40, 80]}
settings:
  - {name: strong}
