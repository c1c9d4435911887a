\ family: core.visit_once
\ equations: (2.14)
\ mission: mass-nominal
\ components: visit_once
\ rows: 1
core.visit_once[W1]: +1 core.d[UAV-1,W1,1] +1 core.d[UAV-1,W1,2] <= 1
