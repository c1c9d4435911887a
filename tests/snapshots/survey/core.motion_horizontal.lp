\ family: core.motion_horizontal
\ equations: (2.5)
\ mission: survey
\ components: motion_horizontal
\ rows: 24
core.motion_horizontal[UAV-1,0,0]: -1 core.x[UAV-1,0] +1 core.x[UAV-1,1] == 0
core.motion_horizontal[UAV-1,0,1]: -1 core.y[UAV-1,0] +1 core.y[UAV-1,1] == 0
core.motion_horizontal[UAV-1,1,0]: -1 core.x[UAV-1,1] +1 core.x[UAV-1,2] == 0
core.motion_horizontal[UAV-1,1,1]: -1 core.y[UAV-1,1] +1 core.y[UAV-1,2] == 0
core.motion_horizontal[UAV-1,2,0]: -0.000555555556 core.ax[UAV-1,2] -1 core.x[UAV-1,2] +1 core.x[UAV-1,3] == 0
core.motion_horizontal[UAV-1,2,1]: -0.000555555556 core.ay[UAV-1,2] -1 core.y[UAV-1,2] +1 core.y[UAV-1,3] == 0
core.motion_horizontal[UAV-1,3,0]: -0.000555555556 core.ax[UAV-1,3] -0.0333333333 core.vx[UAV-1,3] -1 core.x[UAV-1,3] +1 core.x[UAV-1,4] == 0
core.motion_horizontal[UAV-1,3,1]: -0.000555555556 core.ay[UAV-1,3] -0.0333333333 core.vy[UAV-1,3] -1 core.y[UAV-1,3] +1 core.y[UAV-1,4] == 0
core.motion_horizontal[UAV-1,4,0]: -0.000555555556 core.ax[UAV-1,4] -0.0333333333 core.vx[UAV-1,4] -1 core.x[UAV-1,4] +1 core.x[UAV-1,5] == 0
core.motion_horizontal[UAV-1,4,1]: -0.000555555556 core.ay[UAV-1,4] -0.0333333333 core.vy[UAV-1,4] -1 core.y[UAV-1,4] +1 core.y[UAV-1,5] == 0
core.motion_horizontal[UAV-1,5,0]: -0.000555555556 core.ax[UAV-1,5] -0.0333333333 core.vx[UAV-1,5] -1 core.x[UAV-1,5] +1 core.x[UAV-1,6] == 0
core.motion_horizontal[UAV-1,5,1]: -0.000555555556 core.ay[UAV-1,5] -0.0333333333 core.vy[UAV-1,5] -1 core.y[UAV-1,5] +1 core.y[UAV-1,6] == 0
core.motion_horizontal[UAV-1,6,0]: -0.000555555556 core.ax[UAV-1,6] -0.0333333333 core.vx[UAV-1,6] -1 core.x[UAV-1,6] +1 core.x[UAV-1,7] == 0
core.motion_horizontal[UAV-1,6,1]: -0.000555555556 core.ay[UAV-1,6] -0.0333333333 core.vy[UAV-1,6] -1 core.y[UAV-1,6] +1 core.y[UAV-1,7] == 0
core.motion_horizontal[UAV-1,7,0]: -0.000555555556 core.ax[UAV-1,7] -0.0333333333 core.vx[UAV-1,7] -1 core.x[UAV-1,7] +1 core.x[UAV-1,8] == 0
core.motion_horizontal[UAV-1,7,1]: -0.000555555556 core.ay[UAV-1,7] -0.0333333333 core.vy[UAV-1,7] -1 core.y[UAV-1,7] +1 core.y[UAV-1,8] == 0
core.motion_horizontal[UAV-1,8,0]: -0.000555555556 core.ax[UAV-1,8] -0.0333333333 core.vx[UAV-1,8] -1 core.x[UAV-1,8] +1 core.x[UAV-1,9] == 0
core.motion_horizontal[UAV-1,8,1]: -0.000555555556 core.ay[UAV-1,8] -0.0333333333 core.vy[UAV-1,8] -1 core.y[UAV-1,8] +1 core.y[UAV-1,9] == 0
core.motion_horizontal[UAV-1,9,0]: -0.000555555556 core.ax[UAV-1,9] -0.0333333333 core.vx[UAV-1,9] -1 core.x[UAV-1,9] +1 core.x[UAV-1,10] == 0
core.motion_horizontal[UAV-1,9,1]: -0.000555555556 core.ay[UAV-1,9] -0.0333333333 core.vy[UAV-1,9] -1 core.y[UAV-1,9] +1 core.y[UAV-1,10] == 0
core.motion_horizontal[UAV-1,10,0]: -0.000555555556 core.ax[UAV-1,10] -0.0333333333 core.vx[UAV-1,10] -1 core.x[UAV-1,10] +1 core.x[UAV-1,11] == 0
core.motion_horizontal[UAV-1,10,1]: -0.000555555556 core.ay[UAV-1,10] -0.0333333333 core.vy[UAV-1,10] -1 core.y[UAV-1,10] +1 core.y[UAV-1,11] == 0
core.motion_horizontal[UAV-1,11,0]: -0.000555555556 core.ax[UAV-1,11] -0.0333333333 core.vx[UAV-1,11] -1 core.x[UAV-1,11] +1 core.x[UAV-1,12] == 0
core.motion_horizontal[UAV-1,11,1]: -0.000555555556 core.ay[UAV-1,11] -0.0333333333 core.vy[UAV-1,11] -1 core.y[UAV-1,11] +1 core.y[UAV-1,12] == 0
