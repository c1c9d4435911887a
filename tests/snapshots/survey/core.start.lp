\ family: core.start
\ equations: (2.1)
\ mission: survey
\ components: start
\ rows: 3
core.start[UAV-1,0]: +1 core.x[UAV-1,0] == 20
core.start[UAV-1,1]: +1 core.y[UAV-1,0] == 30
core.start[UAV-1,2]: +1 core.z[UAV-1,0] == 0
