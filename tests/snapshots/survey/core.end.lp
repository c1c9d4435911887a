\ family: core.end
\ equations: (2.2)
\ mission: survey
\ components: end
\ rows: 3
core.end[UAV-1,0]: +1 core.x[UAV-1,12] == 20
core.end[UAV-1,1]: +1 core.y[UAV-1,12] == 30
core.end[UAV-1,2]: +1 core.z[UAV-1,12] == 0
