\ family: core.visit_airborne
\ equations: (2.13) valid inequality
\ mission: mass-nominal
\ components: visit_airborne
\ rows: 3
core.visit_airborne[UAV-1,W1,0]: +1 core.d[UAV-1,W1,1] <= 0
core.visit_airborne[UAV-1,W1,1]: -1 core.b[UAV-1,1] +1 core.d[UAV-1,W1,1] +1 core.d[UAV-1,W1,2] <= 0
core.visit_airborne[UAV-1,W1,2]: -1 core.b[UAV-1,2] +1 core.d[UAV-1,W1,2] <= 0
