\ family: core.motion_horizontal
\ equations: (2.5)
\ mission: visit-cuts
\ components: motion_horizontal
\ rows: 12
core.motion_horizontal[UAV-1,0,0]: -0.005 core.ax[UAV-1,0] -1 core.x[UAV-1,0] +1 core.x[UAV-1,1] == 0
core.motion_horizontal[UAV-1,0,1]: -0.005 core.ay[UAV-1,0] -1 core.y[UAV-1,0] +1 core.y[UAV-1,1] == 0
core.motion_horizontal[UAV-1,1,0]: -0.005 core.ax[UAV-1,1] -0.1 core.vx[UAV-1,1] -1 core.x[UAV-1,1] +1 core.x[UAV-1,2] == 0
core.motion_horizontal[UAV-1,1,1]: -0.005 core.ay[UAV-1,1] -0.1 core.vy[UAV-1,1] -1 core.y[UAV-1,1] +1 core.y[UAV-1,2] == 0
core.motion_horizontal[UAV-1,2,0]: -0.005 core.ax[UAV-1,2] -0.1 core.vx[UAV-1,2] -1 core.x[UAV-1,2] +1 core.x[UAV-1,3] == 0
core.motion_horizontal[UAV-1,2,1]: -0.005 core.ay[UAV-1,2] -0.1 core.vy[UAV-1,2] -1 core.y[UAV-1,2] +1 core.y[UAV-1,3] == 0
core.motion_horizontal[UAV-1,3,0]: -0.005 core.ax[UAV-1,3] -0.1 core.vx[UAV-1,3] -1 core.x[UAV-1,3] +1 core.x[UAV-1,4] == 0
core.motion_horizontal[UAV-1,3,1]: -0.005 core.ay[UAV-1,3] -0.1 core.vy[UAV-1,3] -1 core.y[UAV-1,3] +1 core.y[UAV-1,4] == 0
core.motion_horizontal[UAV-1,4,0]: -0.005 core.ax[UAV-1,4] -0.1 core.vx[UAV-1,4] -1 core.x[UAV-1,4] +1 core.x[UAV-1,5] == 0
core.motion_horizontal[UAV-1,4,1]: -0.005 core.ay[UAV-1,4] -0.1 core.vy[UAV-1,4] -1 core.y[UAV-1,4] +1 core.y[UAV-1,5] == 0
core.motion_horizontal[UAV-1,5,0]: -0.005 core.ax[UAV-1,5] -0.1 core.vx[UAV-1,5] -1 core.x[UAV-1,5] +1 core.x[UAV-1,6] == 0
core.motion_horizontal[UAV-1,5,1]: -0.005 core.ay[UAV-1,5] -0.1 core.vy[UAV-1,5] -1 core.y[UAV-1,5] +1 core.y[UAV-1,6] == 0
