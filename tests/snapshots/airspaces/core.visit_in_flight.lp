\ family: core.visit_in_flight
\ equations: (2.13)
\ mission: airspaces
\ components: visit_in_flight
\ rows: 2
core.visit_in_flight[UAV-1,W1,1]: -1 core.b[UAV-1,1] +1 core.d[UAV-1,W1,1] <= 0
core.visit_in_flight[UAV-1,W1,2]: -1 core.b[UAV-1,2] +1 core.d[UAV-1,W1,2] <= 0
