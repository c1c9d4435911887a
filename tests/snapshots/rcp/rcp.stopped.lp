\ family: rcp.stopped
\ equations: (Sect. 3) stopped
\ mission: rcp
\ components: stopped_climb, stopped_descent
\ rows: 12
rcp.stopped_climb[UAV-1,0]: +1 core.climb[UAV-1,0] <= 28.8
rcp.stopped_climb[UAV-1,1]: -28.8 core.b[UAV-1,1] +1 core.climb[UAV-1,1] <= 0
rcp.stopped_climb[UAV-1,2]: -28.8 core.b[UAV-1,2] +1 core.climb[UAV-1,2] <= 0
rcp.stopped_climb[UAV-2,0]: +1 core.climb[UAV-2,0] <= 28.8
rcp.stopped_climb[UAV-2,1]: -28.8 core.b[UAV-2,1] +1 core.climb[UAV-2,1] <= 0
rcp.stopped_climb[UAV-2,2]: -28.8 core.b[UAV-2,2] +1 core.climb[UAV-2,2] <= 0
rcp.stopped_descent[UAV-1,0]: +1 core.descent[UAV-1,0] <= 86.4
rcp.stopped_descent[UAV-1,1]: -86.4 core.b[UAV-1,1] +1 core.descent[UAV-1,1] <= 0
rcp.stopped_descent[UAV-1,2]: -86.4 core.b[UAV-1,2] +1 core.descent[UAV-1,2] <= 0
rcp.stopped_descent[UAV-2,0]: +1 core.descent[UAV-2,0] <= 86.4
rcp.stopped_descent[UAV-2,1]: -86.4 core.b[UAV-2,1] +1 core.descent[UAV-2,1] <= 0
rcp.stopped_descent[UAV-2,2]: -86.4 core.b[UAV-2,2] +1 core.descent[UAV-2,2] <= 0
