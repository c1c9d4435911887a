\ family: core.visit_conflicts
\ equations: (2.13)-(2.14) valid inequality
\ mission: visit-cuts
\ components: visit_conflicts
\ rows: 3
core.visit_conflicts[0]: +1 core.d[UAV-1,W1,2] +1 core.d[UAV-1,W1,3] +1 core.d[UAV-1,W3,3] <= 1
core.visit_conflicts[1]: +1 core.d[UAV-1,W2,2] +1 core.d[UAV-1,W2,3] +1 core.d[UAV-1,W3,3] <= 1
core.visit_conflicts[2]: +1 core.d[UAV-1,W2,3] +1 core.d[UAV-1,W2,4] +1 core.d[UAV-1,W3,3] <= 1
