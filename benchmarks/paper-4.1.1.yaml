# yaml-language-server: $schema=../schemas/bench.schema.json
# The paper's Sect. 4.1.1 experiment (Fig. 6): 41 instances, n_f = 0..9, one Heron TP, 15
# windowed waypoints, 40 steps, two airspaces; the strong formulation against the paper's, one
# hour per run as in the paper. 820 runs: about 2 weeks on 2 cores, so spread it:
#     uavdsl bench benchmarks/paper-4.1.1.yaml -o out/bench-paper --dask tcp://scheduler:8786
# and continue an interrupted sweep with --resume.
name: paper-4.1.1
description: Sect. 4.1.1 family, 41 seeds × n_f 0..9, strong and paper formulation.
time_limit: 1 h
gap: 1.0e-4
threads: 1
missions:
  - family:
      seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23,
              24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41]
      fine_steps: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
settings:
  - {name: strong}
  - {name: paper, formulation: paper}
