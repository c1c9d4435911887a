\ family: core.speed_limits
\ equations: (2.8)
\ mission: visit-cuts
\ components: speed_limits
\ rows: 40
core.speed_limits[UAV-1,1,0]: -214.340052 core.b[UAV-1,1] +1 core.vx[UAV-1,1] <= 0
core.speed_limits[UAV-1,1,1]: -214.340052 core.b[UAV-1,1] +0.707106781 core.vx[UAV-1,1] +0.707106781 core.vy[UAV-1,1] <= 0
core.speed_limits[UAV-1,1,2]: -214.340052 core.b[UAV-1,1] +1 core.vy[UAV-1,1] <= 0
core.speed_limits[UAV-1,1,3]: -214.340052 core.b[UAV-1,1] -0.707106781 core.vx[UAV-1,1] +0.707106781 core.vy[UAV-1,1] <= 0
core.speed_limits[UAV-1,1,4]: -214.340052 core.b[UAV-1,1] -1 core.vx[UAV-1,1] <= 0
core.speed_limits[UAV-1,1,5]: -214.340052 core.b[UAV-1,1] -0.707106781 core.vx[UAV-1,1] -0.707106781 core.vy[UAV-1,1] <= 0
core.speed_limits[UAV-1,1,6]: -214.340052 core.b[UAV-1,1] -1 core.vy[UAV-1,1] <= 0
core.speed_limits[UAV-1,1,7]: -214.340052 core.b[UAV-1,1] +0.707106781 core.vx[UAV-1,1] -0.707106781 core.vy[UAV-1,1] <= 0
core.speed_limits[UAV-1,2,0]: -214.340052 core.b[UAV-1,2] +1 core.vx[UAV-1,2] <= 0
core.speed_limits[UAV-1,2,1]: -214.340052 core.b[UAV-1,2] +0.707106781 core.vx[UAV-1,2] +0.707106781 core.vy[UAV-1,2] <= 0
core.speed_limits[UAV-1,2,2]: -214.340052 core.b[UAV-1,2] +1 core.vy[UAV-1,2] <= 0
core.speed_limits[UAV-1,2,3]: -214.340052 core.b[UAV-1,2] -0.707106781 core.vx[UAV-1,2] +0.707106781 core.vy[UAV-1,2] <= 0
core.speed_limits[UAV-1,2,4]: -214.340052 core.b[UAV-1,2] -1 core.vx[UAV-1,2] <= 0
core.speed_limits[UAV-1,2,5]: -214.340052 core.b[UAV-1,2] -0.707106781 core.vx[UAV-1,2] -0.707106781 core.vy[UAV-1,2] <= 0
core.speed_limits[UAV-1,2,6]: -214.340052 core.b[UAV-1,2] -1 core.vy[UAV-1,2] <= 0
core.speed_limits[UAV-1,2,7]: -214.340052 core.b[UAV-1,2] +0.707106781 core.vx[UAV-1,2] -0.707106781 core.vy[UAV-1,2] <= 0
core.speed_limits[UAV-1,3,0]: -214.340052 core.b[UAV-1,3] +1 core.vx[UAV-1,3] <= 0
core.speed_limits[UAV-1,3,1]: -214.340052 core.b[UAV-1,3] +0.707106781 core.vx[UAV-1,3] +0.707106781 core.vy[UAV-1,3] <= 0
core.speed_limits[UAV-1,3,2]: -214.340052 core.b[UAV-1,3] +1 core.vy[UAV-1,3] <= 0
core.speed_limits[UAV-1,3,3]: -214.340052 core.b[UAV-1,3] -0.707106781 core.vx[UAV-1,3] +0.707106781 core.vy[UAV-1,3] <= 0
core.speed_limits[UAV-1,3,4]: -214.340052 core.b[UAV-1,3] -1 core.vx[UAV-1,3] <= 0
core.speed_limits[UAV-1,3,5]: -214.340052 core.b[UAV-1,3] -0.707106781 core.vx[UAV-1,3] -0.707106781 core.vy[UAV-1,3] <= 0
core.speed_limits[UAV-1,3,6]: -214.340052 core.b[UAV-1,3] -1 core.vy[UAV-1,3] <= 0
core.speed_limits[UAV-1,3,7]: -214.340052 core.b[UAV-1,3] +0.707106781 core.vx[UAV-1,3] -0.707106781 core.vy[UAV-1,3] <= 0
core.speed_limits[UAV-1,4,0]: -214.340052 core.b[UAV-1,4] +1 core.vx[UAV-1,4] <= 0
core.speed_limits[UAV-1,4,1]: -214.340052 core.b[UAV-1,4] +0.707106781 core.vx[UAV-1,4] +0.707106781 core.vy[UAV-1,4] <= 0
core.speed_limits[UAV-1,4,2]: -214.340052 core.b[UAV-1,4] +1 core.vy[UAV-1,4] <= 0
core.speed_limits[UAV-1,4,3]: -214.340052 core.b[UAV-1,4] -0.707106781 core.vx[UAV-1,4] +0.707106781 core.vy[UAV-1,4] <= 0
core.speed_limits[UAV-1,4,4]: -214.340052 core.b[UAV-1,4] -1 core.vx[UAV-1,4] <= 0
core.speed_limits[UAV-1,4,5]: -214.340052 core.b[UAV-1,4] -0.707106781 core.vx[UAV-1,4] -0.707106781 core.vy[UAV-1,4] <= 0
core.speed_limits[UAV-1,4,6]: -214.340052 core.b[UAV-1,4] -1 core.vy[UAV-1,4] <= 0
core.speed_limits[UAV-1,4,7]: -214.340052 core.b[UAV-1,4] +0.707106781 core.vx[UAV-1,4] -0.707106781 core.vy[UAV-1,4] <= 0
core.speed_limits[UAV-1,5,0]: -214.340052 core.b[UAV-1,5] +1 core.vx[UAV-1,5] <= 0
core.speed_limits[UAV-1,5,1]: -214.340052 core.b[UAV-1,5] +0.707106781 core.vx[UAV-1,5] +0.707106781 core.vy[UAV-1,5] <= 0
core.speed_limits[UAV-1,5,2]: -214.340052 core.b[UAV-1,5] +1 core.vy[UAV-1,5] <= 0
core.speed_limits[UAV-1,5,3]: -214.340052 core.b[UAV-1,5] -0.707106781 core.vx[UAV-1,5] +0.707106781 core.vy[UAV-1,5] <= 0
core.speed_limits[UAV-1,5,4]: -214.340052 core.b[UAV-1,5] -1 core.vx[UAV-1,5] <= 0
core.speed_limits[UAV-1,5,5]: -214.340052 core.b[UAV-1,5] -0.707106781 core.vx[UAV-1,5] -0.707106781 core.vy[UAV-1,5] <= 0
core.speed_limits[UAV-1,5,6]: -214.340052 core.b[UAV-1,5] -1 core.vy[UAV-1,5] <= 0
core.speed_limits[UAV-1,5,7]: -214.340052 core.b[UAV-1,5] +0.707106781 core.vx[UAV-1,5] -0.707106781 core.vy[UAV-1,5] <= 0
