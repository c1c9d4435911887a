\ family: core.velocity_update
\ equations: (2.6)
\ mission: visit-cuts
\ components: velocity_update
\ rows: 12
core.velocity_update[UAV-1,0,0]: -0.1 core.ax[UAV-1,0] +1 core.vx[UAV-1,1] == 0
core.velocity_update[UAV-1,0,1]: -0.1 core.ay[UAV-1,0] +1 core.vy[UAV-1,1] == 0
core.velocity_update[UAV-1,1,0]: -0.1 core.ax[UAV-1,1] -1 core.vx[UAV-1,1] +1 core.vx[UAV-1,2] == 0
core.velocity_update[UAV-1,1,1]: -0.1 core.ay[UAV-1,1] -1 core.vy[UAV-1,1] +1 core.vy[UAV-1,2] == 0
core.velocity_update[UAV-1,2,0]: -0.1 core.ax[UAV-1,2] -1 core.vx[UAV-1,2] +1 core.vx[UAV-1,3] == 0
core.velocity_update[UAV-1,2,1]: -0.1 core.ay[UAV-1,2] -1 core.vy[UAV-1,2] +1 core.vy[UAV-1,3] == 0
core.velocity_update[UAV-1,3,0]: -0.1 core.ax[UAV-1,3] -1 core.vx[UAV-1,3] +1 core.vx[UAV-1,4] == 0
core.velocity_update[UAV-1,3,1]: -0.1 core.ay[UAV-1,3] -1 core.vy[UAV-1,3] +1 core.vy[UAV-1,4] == 0
core.velocity_update[UAV-1,4,0]: -0.1 core.ax[UAV-1,4] -1 core.vx[UAV-1,4] +1 core.vx[UAV-1,5] == 0
core.velocity_update[UAV-1,4,1]: -0.1 core.ay[UAV-1,4] -1 core.vy[UAV-1,4] +1 core.vy[UAV-1,5] == 0
core.velocity_update[UAV-1,5,0]: -0.1 core.ax[UAV-1,5] -1 core.vx[UAV-1,5] == 0
core.velocity_update[UAV-1,5,1]: -0.1 core.ay[UAV-1,5] -1 core.vy[UAV-1,5] == 0
