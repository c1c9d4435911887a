\ family: core.motion_horizontal
\ equations: (2.5)
\ mission: rcp
\ components: motion_horizontal
\ rows: 12
core.motion_horizontal[UAV-1,0,0]: -0.0002 core.ax[UAV-1,0] -0.02 core.vx[UAV-1,0] -1 core.x[UAV-1,0] +1 core.x[UAV-1,1] == 0
core.motion_horizontal[UAV-1,0,1]: -0.0002 core.ay[UAV-1,0] -0.02 core.vy[UAV-1,0] -1 core.y[UAV-1,0] +1 core.y[UAV-1,1] == 0
core.motion_horizontal[UAV-1,1,0]: -0.0002 core.ax[UAV-1,1] -0.02 core.vx[UAV-1,1] -1 core.x[UAV-1,1] +1 core.x[UAV-1,2] == 0
core.motion_horizontal[UAV-1,1,1]: -0.0002 core.ay[UAV-1,1] -0.02 core.vy[UAV-1,1] -1 core.y[UAV-1,1] +1 core.y[UAV-1,2] == 0
core.motion_horizontal[UAV-1,2,0]: -0.0002 core.ax[UAV-1,2] -0.02 core.vx[UAV-1,2] -1 core.x[UAV-1,2] +1 core.x[UAV-1,3] == 0
core.motion_horizontal[UAV-1,2,1]: -0.0002 core.ay[UAV-1,2] -0.02 core.vy[UAV-1,2] -1 core.y[UAV-1,2] +1 core.y[UAV-1,3] == 0
core.motion_horizontal[UAV-2,0,0]: -0.0002 core.ax[UAV-2,0] -0.02 core.vx[UAV-2,0] -1 core.x[UAV-2,0] +1 core.x[UAV-2,1] == 0
core.motion_horizontal[UAV-2,0,1]: -0.0002 core.ay[UAV-2,0] -0.02 core.vy[UAV-2,0] -1 core.y[UAV-2,0] +1 core.y[UAV-2,1] == 0
core.motion_horizontal[UAV-2,1,0]: -0.0002 core.ax[UAV-2,1] -0.02 core.vx[UAV-2,1] -1 core.x[UAV-2,1] +1 core.x[UAV-2,2] == 0
core.motion_horizontal[UAV-2,1,1]: -0.0002 core.ay[UAV-2,1] -0.02 core.vy[UAV-2,1] -1 core.y[UAV-2,1] +1 core.y[UAV-2,2] == 0
core.motion_horizontal[UAV-2,2,0]: -0.0002 core.ax[UAV-2,2] -0.02 core.vx[UAV-2,2] -1 core.x[UAV-2,2] +1 core.x[UAV-2,3] == 0
core.motion_horizontal[UAV-2,2,1]: -0.0002 core.ay[UAV-2,2] -0.02 core.vy[UAV-2,2] -1 core.y[UAV-2,2] +1 core.y[UAV-2,3] == 0
