\ family: core.end
\ equations: (2.2)
\ mission: rcp
\ components: end
\ rows: 6
core.end[UAV-1,0]: +1 core.x[UAV-1,3] == 16
core.end[UAV-1,1]: +1 core.y[UAV-1,3] == 10
core.end[UAV-1,2]: +1 core.z[UAV-1,3] == 10
core.end[UAV-2,0]: +1 core.x[UAV-2,3] == 4
core.end[UAV-2,1]: +1 core.y[UAV-2,3] == 10
core.end[UAV-2,2]: +1 core.z[UAV-2,3] == 10
