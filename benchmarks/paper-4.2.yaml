# yaml-language-server: $schema=../schemas/bench.schema.json
# Target 3 of issue 9: the full-size Sect. 4.2 analogues in missions/ against the paper's Gurobi
# times (wind 181 s without / 2270 s with wind, mass 1105 s / 4184 s, range 3908 s). Here with
# 8 minutes per run (about 16 min on 2 cores); raise time_limit to the paper's times to compare
# time to proof:
#     uavdsl bench benchmarks/paper-4.2.yaml -o out/bench-4.2 --doc docs/performance.md
name: paper-4.2
description: The full-size Sect. 4.2 missions, strong formulation, 8 minutes each.
time_limit: 8 min
gap: 1.0e-4
threads: 1
missions:
  - file: ../missions/wind-zones.yaml
  - file: ../missions/mass-dynamics.yaml
  - file: ../missions/mass-absent.yaml
  - file: ../missions/altitude-range.yaml
settings:
  - {name: strong}
