\ family: core.visit_in_flight
\ equations: (2.13)
\ mission: visit-cuts
\ components: visit_in_flight
\ rows: 3
core.visit_in_flight[UAV-1,W1,1]: -1 core.b[UAV-1,1] +1 core.d[UAV-1,W1,1] <= 0
core.visit_in_flight[UAV-1,W1,2]: -1 core.b[UAV-1,2] +1 core.d[UAV-1,W1,2] <= 0
core.visit_in_flight[UAV-1,W1,3]: -1 core.b[UAV-1,3] +1 core.d[UAV-1,W1,3] <= 0
