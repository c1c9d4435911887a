\ family: core.visit_airborne
\ equations: (2.13) valid inequality
\ mission: visit-cuts
\ components: visit_airborne
\ rows: 4
core.visit_airborne[UAV-1,W3,1]: -1 core.b[UAV-1,1] +1 core.d[UAV-1,W3,3] <= 0
core.visit_airborne[UAV-1,W3,2]: -1 core.b[UAV-1,2] +1 core.d[UAV-1,W3,3] <= 0
core.visit_airborne[UAV-1,W3,3]: -1 core.b[UAV-1,3] +1 core.d[UAV-1,W3,3] <= 0
core.visit_airborne[UAV-1,W3,4]: -1 core.b[UAV-1,4] +1 core.d[UAV-1,W3,3] <= 0
