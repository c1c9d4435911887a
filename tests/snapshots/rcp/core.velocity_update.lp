\ family: core.velocity_update
\ equations: (2.6)
\ mission: rcp
\ components: velocity_update
\ rows: 12
core.velocity_update[UAV-1,0,0]: -0.02 core.ax[UAV-1,0] -1 core.vx[UAV-1,0] +1 core.vx[UAV-1,1] == 0
core.velocity_update[UAV-1,0,1]: -0.02 core.ay[UAV-1,0] -1 core.vy[UAV-1,0] +1 core.vy[UAV-1,1] == 0
core.velocity_update[UAV-1,1,0]: -0.02 core.ax[UAV-1,1] -1 core.vx[UAV-1,1] +1 core.vx[UAV-1,2] == 0
core.velocity_update[UAV-1,1,1]: -0.02 core.ay[UAV-1,1] -1 core.vy[UAV-1,1] +1 core.vy[UAV-1,2] == 0
core.velocity_update[UAV-1,2,0]: -0.02 core.ax[UAV-1,2] -1 core.vx[UAV-1,2] +1 core.vx[UAV-1,3] == 0
core.velocity_update[UAV-1,2,1]: -0.02 core.ay[UAV-1,2] -1 core.vy[UAV-1,2] +1 core.vy[UAV-1,3] == 0
core.velocity_update[UAV-2,0,0]: -0.02 core.ax[UAV-2,0] -1 core.vx[UAV-2,0] +1 core.vx[UAV-2,1] == 0
core.velocity_update[UAV-2,0,1]: -0.02 core.ay[UAV-2,0] -1 core.vy[UAV-2,0] +1 core.vy[UAV-2,1] == 0
core.velocity_update[UAV-2,1,0]: -0.02 core.ax[UAV-2,1] -1 core.vx[UAV-2,1] +1 core.vx[UAV-2,2] == 0
core.velocity_update[UAV-2,1,1]: -0.02 core.ay[UAV-2,1] -1 core.vy[UAV-2,1] +1 core.vy[UAV-2,2] == 0
core.velocity_update[UAV-2,2,0]: -0.02 core.ax[UAV-2,2] -1 core.vx[UAV-2,2] +1 core.vx[UAV-2,3] == 0
core.velocity_update[UAV-2,2,1]: -0.02 core.ay[UAV-2,2] -1 core.vy[UAV-2,2] +1 core.vy[UAV-2,3] == 0
