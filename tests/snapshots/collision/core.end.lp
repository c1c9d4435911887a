\ family: core.end
\ equations: (2.2)
\ mission: collision
\ components: end
\ rows: 6
core.end[UAV-1,0]: +1 core.x[UAV-1,6] == 10
core.end[UAV-1,1]: +1 core.y[UAV-1,6] == 10
core.end[UAV-1,2]: +1 core.z[UAV-1,6] == 0
core.end[UAV-2,0]: +1 core.x[UAV-2,6] == 10
core.end[UAV-2,1]: +1 core.y[UAV-2,6] == 30
core.end[UAV-2,2]: +1 core.z[UAV-2,6] == 0
