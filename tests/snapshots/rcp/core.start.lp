\ family: core.start
\ equations: (2.1)
\ mission: rcp
\ components: start
\ rows: 6
core.start[UAV-1,0]: +1 core.x[UAV-1,0] == 4
core.start[UAV-1,1]: +1 core.y[UAV-1,0] == 10
core.start[UAV-1,2]: +1 core.z[UAV-1,0] == 10
core.start[UAV-2,0]: +1 core.x[UAV-2,0] == 16
core.start[UAV-2,1]: +1 core.y[UAV-2,0] == 10
core.start[UAV-2,2]: +1 core.z[UAV-2,0] == 10
