\ family: core.acceleration_limits
\ equations: (2.9)
\ mission: visit-cuts
\ components: acceleration_limits
\ rows: 48
core.acceleration_limits[UAV-1,0,0]: +1 core.ax[UAV-1,0] -24463.3138 core.b_minus[UAV-1,0] -24463.3138 core.b_plus[UAV-1,1] <= -24463.3138
core.acceleration_limits[UAV-1,0,1]: +0.707106781 core.ax[UAV-1,0] +0.707106781 core.ay[UAV-1,0] -24463.3138 core.b_minus[UAV-1,0] -24463.3138 core.b_plus[UAV-1,1] <= -24463.3138
core.acceleration_limits[UAV-1,0,2]: +1 core.ay[UAV-1,0] -24463.3138 core.b_minus[UAV-1,0] -24463.3138 core.b_plus[UAV-1,1] <= -24463.3138
core.acceleration_limits[UAV-1,0,3]: -0.707106781 core.ax[UAV-1,0] +0.707106781 core.ay[UAV-1,0] -24463.3138 core.b_minus[UAV-1,0] -24463.3138 core.b_plus[UAV-1,1] <= -24463.3138
core.acceleration_limits[UAV-1,0,4]: -1 core.ax[UAV-1,0] -24463.3138 core.b_minus[UAV-1,0] -24463.3138 core.b_plus[UAV-1,1] <= -24463.3138
core.acceleration_limits[UAV-1,0,5]: -0.707106781 core.ax[UAV-1,0] -0.707106781 core.ay[UAV-1,0] -24463.3138 core.b_minus[UAV-1,0] -24463.3138 core.b_plus[UAV-1,1] <= -24463.3138
core.acceleration_limits[UAV-1,0,6]: -1 core.ay[UAV-1,0] -24463.3138 core.b_minus[UAV-1,0] -24463.3138 core.b_plus[UAV-1,1] <= -24463.3138
core.acceleration_limits[UAV-1,0,7]: +0.707106781 core.ax[UAV-1,0] -0.707106781 core.ay[UAV-1,0] -24463.3138 core.b_minus[UAV-1,0] -24463.3138 core.b_plus[UAV-1,1] <= -24463.3138
core.acceleration_limits[UAV-1,1,0]: +1 core.ax[UAV-1,1] -24463.3138 core.b_minus[UAV-1,1] -24463.3138 core.b_plus[UAV-1,2] <= -24463.3138
core.acceleration_limits[UAV-1,1,1]: +0.707106781 core.ax[UAV-1,1] +0.707106781 core.ay[UAV-1,1] -24463.3138 core.b_minus[UAV-1,1] -24463.3138 core.b_plus[UAV-1,2] <= -24463.3138
core.acceleration_limits[UAV-1,1,2]: +1 core.ay[UAV-1,1] -24463.3138 core.b_minus[UAV-1,1] -24463.3138 core.b_plus[UAV-1,2] <= -24463.3138
core.acceleration_limits[UAV-1,1,3]: -0.707106781 core.ax[UAV-1,1] +0.707106781 core.ay[UAV-1,1] -24463.3138 core.b_minus[UAV-1,1] -24463.3138 core.b_plus[UAV-1,2] <= -24463.3138
core.acceleration_limits[UAV-1,1,4]: -1 core.ax[UAV-1,1] -24463.3138 core.b_minus[UAV-1,1] -24463.3138 core.b_plus[UAV-1,2] <= -24463.3138
core.acceleration_limits[UAV-1,1,5]: -0.707106781 core.ax[UAV-1,1] -0.707106781 core.ay[UAV-1,1] -24463.3138 core.b_minus[UAV-1,1] -24463.3138 core.b_plus[UAV-1,2] <= -24463.3138
core.acceleration_limits[UAV-1,1,6]: -1 core.ay[UAV-1,1] -24463.3138 core.b_minus[UAV-1,1] -24463.3138 core.b_plus[UAV-1,2] <= -24463.3138
core.acceleration_limits[UAV-1,1,7]: +0.707106781 core.ax[UAV-1,1] -0.707106781 core.ay[UAV-1,1] -24463.3138 core.b_minus[UAV-1,1] -24463.3138 core.b_plus[UAV-1,2] <= -24463.3138
core.acceleration_limits[UAV-1,2,0]: +1 core.ax[UAV-1,2] -24463.3138 core.b_minus[UAV-1,2] -24463.3138 core.b_plus[UAV-1,3] <= -24463.3138
core.acceleration_limits[UAV-1,2,1]: +0.707106781 core.ax[UAV-1,2] +0.707106781 core.ay[UAV-1,2] -24463.3138 core.b_minus[UAV-1,2] -24463.3138 core.b_plus[UAV-1,3] <= -24463.3138
core.acceleration_limits[UAV-1,2,2]: +1 core.ay[UAV-1,2] -24463.3138 core.b_minus[UAV-1,2] -24463.3138 core.b_plus[UAV-1,3] <= -24463.3138
core.acceleration_limits[UAV-1,2,3]: -0.707106781 core.ax[UAV-1,2] +0.707106781 core.ay[UAV-1,2] -24463.3138 core.b_minus[UAV-1,2] -24463.3138 core.b_plus[UAV-1,3] <= -24463.3138
core.acceleration_limits[UAV-1,2,4]: -1 core.ax[UAV-1,2] -24463.3138 core.b_minus[UAV-1,2] -24463.3138 core.b_plus[UAV-1,3] <= -24463.3138
core.acceleration_limits[UAV-1,2,5]: -0.707106781 core.ax[UAV-1,2] -0.707106781 core.ay[UAV-1,2] -24463.3138 core.b_minus[UAV-1,2] -24463.3138 core.b_plus[UAV-1,3] <= -24463.3138
core.acceleration_limits[UAV-1,2,6]: -1 core.ay[UAV-1,2] -24463.3138 core.b_minus[UAV-1,2] -24463.3138 core.b_plus[UAV-1,3] <= -24463.3138
core.acceleration_limits[UAV-1,2,7]: +0.707106781 core.ax[UAV-1,2] -0.707106781 core.ay[UAV-1,2] -24463.3138 core.b_minus[UAV-1,2] -24463.3138 core.b_plus[UAV-1,3] <= -24463.3138
core.acceleration_limits[UAV-1,3,0]: +1 core.ax[UAV-1,3] -24463.3138 core.b_minus[UAV-1,3] -24463.3138 core.b_plus[UAV-1,4] <= -24463.3138
core.acceleration_limits[UAV-1,3,1]: +0.707106781 core.ax[UAV-1,3] +0.707106781 core.ay[UAV-1,3] -24463.3138 core.b_minus[UAV-1,3] -24463.3138 core.b_plus[UAV-1,4] <= -24463.3138
core.acceleration_limits[UAV-1,3,2]: +1 core.ay[UAV-1,3] -24463.3138 core.b_minus[UAV-1,3] -24463.3138 core.b_plus[UAV-1,4] <= -24463.3138
core.acceleration_limits[UAV-1,3,3]: -0.707106781 core.ax[UAV-1,3] +0.707106781 core.ay[UAV-1,3] -24463.3138 core.b_minus[UAV-1,3] -24463.3138 core.b_plus[UAV-1,4] <= -24463.3138
core.acceleration_limits[UAV-1,3,4]: -1 core.ax[UAV-1,3] -24463.3138 core.b_minus[UAV-1,3] -24463.3138 core.b_plus[UAV-1,4] <= -24463.3138
core.acceleration_limits[UAV-1,3,5]: -0.707106781 core.ax[UAV-1,3] -0.707106781 core.ay[UAV-1,3] -24463.3138 core.b_minus[UAV-1,3] -24463.3138 core.b_plus[UAV-1,4] <= -24463.3138
core.acceleration_limits[UAV-1,3,6]: -1 core.ay[UAV-1,3] -24463.3138 core.b_minus[UAV-1,3] -24463.3138 core.b_plus[UAV-1,4] <= -24463.3138
core.acceleration_limits[UAV-1,3,7]: +0.707106781 core.ax[UAV-1,3] -0.707106781 core.ay[UAV-1,3] -24463.3138 core.b_minus[UAV-1,3] -24463.3138 core.b_plus[UAV-1,4] <= -24463.3138
core.acceleration_limits[UAV-1,4,0]: +1 core.ax[UAV-1,4] -24463.3138 core.b_minus[UAV-1,4] -24463.3138 core.b_plus[UAV-1,5] <= -24463.3138
core.acceleration_limits[UAV-1,4,1]: +0.707106781 core.ax[UAV-1,4] +0.707106781 core.ay[UAV-1,4] -24463.3138 core.b_minus[UAV-1,4] -24463.3138 core.b_plus[UAV-1,5] <= -24463.3138
core.acceleration_limits[UAV-1,4,2]: +1 core.ay[UAV-1,4] -24463.3138 core.b_minus[UAV-1,4] -24463.3138 core.b_plus[UAV-1,5] <= -24463.3138
core.acceleration_limits[UAV-1,4,3]: -0.707106781 core.ax[UAV-1,4] +0.707106781 core.ay[UAV-1,4] -24463.3138 core.b_minus[UAV-1,4] -24463.3138 core.b_plus[UAV-1,5] <= -24463.3138
core.acceleration_limits[UAV-1,4,4]: -1 core.ax[UAV-1,4] -24463.3138 core.b_minus[UAV-1,4] -24463.3138 core.b_plus[UAV-1,5] <= -24463.3138
core.acceleration_limits[UAV-1,4,5]: -0.707106781 core.ax[UAV-1,4] -0.707106781 core.ay[UAV-1,4] -24463.3138 core.b_minus[UAV-1,4] -24463.3138 core.b_plus[UAV-1,5] <= -24463.3138
core.acceleration_limits[UAV-1,4,6]: -1 core.ay[UAV-1,4] -24463.3138 core.b_minus[UAV-1,4] -24463.3138 core.b_plus[UAV-1,5] <= -24463.3138
core.acceleration_limits[UAV-1,4,7]: +0.707106781 core.ax[UAV-1,4] -0.707106781 core.ay[UAV-1,4] -24463.3138 core.b_minus[UAV-1,4] -24463.3138 core.b_plus[UAV-1,5] <= -24463.3138
core.acceleration_limits[UAV-1,5,0]: +1 core.ax[UAV-1,5] -24463.3138 core.b_minus[UAV-1,5] -24463.3138 core.b_plus[UAV-1,6] <= -24463.3138
core.acceleration_limits[UAV-1,5,1]: +0.707106781 core.ax[UAV-1,5] +0.707106781 core.ay[UAV-1,5] -24463.3138 core.b_minus[UAV-1,5] -24463.3138 core.b_plus[UAV-1,6] <= -24463.3138
core.acceleration_limits[UAV-1,5,2]: +1 core.ay[UAV-1,5] -24463.3138 core.b_minus[UAV-1,5] -24463.3138 core.b_plus[UAV-1,6] <= -24463.3138
core.acceleration_limits[UAV-1,5,3]: -0.707106781 core.ax[UAV-1,5] +0.707106781 core.ay[UAV-1,5] -24463.3138 core.b_minus[UAV-1,5] -24463.3138 core.b_plus[UAV-1,6] <= -24463.3138
core.acceleration_limits[UAV-1,5,4]: -1 core.ax[UAV-1,5] -24463.3138 core.b_minus[UAV-1,5] -24463.3138 core.b_plus[UAV-1,6] <= -24463.3138
core.acceleration_limits[UAV-1,5,5]: -0.707106781 core.ax[UAV-1,5] -0.707106781 core.ay[UAV-1,5] -24463.3138 core.b_minus[UAV-1,5] -24463.3138 core.b_plus[UAV-1,6] <= -24463.3138
core.acceleration_limits[UAV-1,5,6]: -1 core.ay[UAV-1,5] -24463.3138 core.b_minus[UAV-1,5] -24463.3138 core.b_plus[UAV-1,6] <= -24463.3138
core.acceleration_limits[UAV-1,5,7]: +0.707106781 core.ax[UAV-1,5] -0.707106781 core.ay[UAV-1,5] -24463.3138 core.b_minus[UAV-1,5] -24463.3138 core.b_plus[UAV-1,6] <= -24463.3138
