\ family: rcp.initial_heading
\ equations: (14)
\ mission: rcp
\ components: initial_heading
\ rows: 4
rcp.initial_heading[UAV-1,0]: +1 core.vx[UAV-1,0] -6 rcp.gamma[UAV-1] == 0
rcp.initial_heading[UAV-1,1]: +1 core.vy[UAV-1,0] == 0
rcp.initial_heading[UAV-2,0]: +1 core.vx[UAV-2,0] +6 rcp.gamma[UAV-2] == 0
rcp.initial_heading[UAV-2,1]: +1 core.vy[UAV-2,0] == 0
