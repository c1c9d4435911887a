\ family: flight_dynamics.acceleration_limits
\ equations: (2.9')
\ mission: rcp
\ components: acceleration_limits
\ rows: 48
flight_dynamics.acceleration_limits[UAV-1,0,0]: +1 core.ax[UAV-1,0] -24463.3138 core.b_minus[UAV-1,0] +1223.16569 flight_dynamics.b_bar[UAV-1,0] <= 0
flight_dynamics.acceleration_limits[UAV-1,0,1]: +0.707106781 core.ax[UAV-1,0] +0.707106781 core.ay[UAV-1,0] -24463.3138 core.b_minus[UAV-1,0] +1223.16569 flight_dynamics.b_bar[UAV-1,0] <= 0
flight_dynamics.acceleration_limits[UAV-1,0,2]: +1 core.ay[UAV-1,0] -24463.3138 core.b_minus[UAV-1,0] +1223.16569 flight_dynamics.b_bar[UAV-1,0] <= 0
flight_dynamics.acceleration_limits[UAV-1,0,3]: -0.707106781 core.ax[UAV-1,0] +0.707106781 core.ay[UAV-1,0] -24463.3138 core.b_minus[UAV-1,0] +1223.16569 flight_dynamics.b_bar[UAV-1,0] <= 0
flight_dynamics.acceleration_limits[UAV-1,0,4]: -1 core.ax[UAV-1,0] -24463.3138 core.b_minus[UAV-1,0] +1223.16569 flight_dynamics.b_bar[UAV-1,0] <= 0
flight_dynamics.acceleration_limits[UAV-1,0,5]: -0.707106781 core.ax[UAV-1,0] -0.707106781 core.ay[UAV-1,0] -24463.3138 core.b_minus[UAV-1,0] +1223.16569 flight_dynamics.b_bar[UAV-1,0] <= 0
flight_dynamics.acceleration_limits[UAV-1,0,6]: -1 core.ay[UAV-1,0] -24463.3138 core.b_minus[UAV-1,0] +1223.16569 flight_dynamics.b_bar[UAV-1,0] <= 0
flight_dynamics.acceleration_limits[UAV-1,0,7]: +0.707106781 core.ax[UAV-1,0] -0.707106781 core.ay[UAV-1,0] -24463.3138 core.b_minus[UAV-1,0] +1223.16569 flight_dynamics.b_bar[UAV-1,0] <= 0
flight_dynamics.acceleration_limits[UAV-1,1,0]: +1 core.ax[UAV-1,1] -24463.3138 core.b_minus[UAV-1,1] +1223.16569 flight_dynamics.b_bar[UAV-1,1] <= 0
flight_dynamics.acceleration_limits[UAV-1,1,1]: +0.707106781 core.ax[UAV-1,1] +0.707106781 core.ay[UAV-1,1] -24463.3138 core.b_minus[UAV-1,1] +1223.16569 flight_dynamics.b_bar[UAV-1,1] <= 0
flight_dynamics.acceleration_limits[UAV-1,1,2]: +1 core.ay[UAV-1,1] -24463.3138 core.b_minus[UAV-1,1] +1223.16569 flight_dynamics.b_bar[UAV-1,1] <= 0
flight_dynamics.acceleration_limits[UAV-1,1,3]: -0.707106781 core.ax[UAV-1,1] +0.707106781 core.ay[UAV-1,1] -24463.3138 core.b_minus[UAV-1,1] +1223.16569 flight_dynamics.b_bar[UAV-1,1] <= 0
flight_dynamics.acceleration_limits[UAV-1,1,4]: -1 core.ax[UAV-1,1] -24463.3138 core.b_minus[UAV-1,1] +1223.16569 flight_dynamics.b_bar[UAV-1,1] <= 0
flight_dynamics.acceleration_limits[UAV-1,1,5]: -0.707106781 core.ax[UAV-1,1] -0.707106781 core.ay[UAV-1,1] -24463.3138 core.b_minus[UAV-1,1] +1223.16569 flight_dynamics.b_bar[UAV-1,1] <= 0
flight_dynamics.acceleration_limits[UAV-1,1,6]: -1 core.ay[UAV-1,1] -24463.3138 core.b_minus[UAV-1,1] +1223.16569 flight_dynamics.b_bar[UAV-1,1] <= 0
flight_dynamics.acceleration_limits[UAV-1,1,7]: +0.707106781 core.ax[UAV-1,1] -0.707106781 core.ay[UAV-1,1] -24463.3138 core.b_minus[UAV-1,1] +1223.16569 flight_dynamics.b_bar[UAV-1,1] <= 0
flight_dynamics.acceleration_limits[UAV-1,2,0]: +1 core.ax[UAV-1,2] -24463.3138 core.b_minus[UAV-1,2] +1223.16569 flight_dynamics.b_bar[UAV-1,2] <= 0
flight_dynamics.acceleration_limits[UAV-1,2,1]: +0.707106781 core.ax[UAV-1,2] +0.707106781 core.ay[UAV-1,2] -24463.3138 core.b_minus[UAV-1,2] +1223.16569 flight_dynamics.b_bar[UAV-1,2] <= 0
flight_dynamics.acceleration_limits[UAV-1,2,2]: +1 core.ay[UAV-1,2] -24463.3138 core.b_minus[UAV-1,2] +1223.16569 flight_dynamics.b_bar[UAV-1,2] <= 0
flight_dynamics.acceleration_limits[UAV-1,2,3]: -0.707106781 core.ax[UAV-1,2] +0.707106781 core.ay[UAV-1,2] -24463.3138 core.b_minus[UAV-1,2] +1223.16569 flight_dynamics.b_bar[UAV-1,2] <= 0
flight_dynamics.acceleration_limits[UAV-1,2,4]: -1 core.ax[UAV-1,2] -24463.3138 core.b_minus[UAV-1,2] +1223.16569 flight_dynamics.b_bar[UAV-1,2] <= 0
flight_dynamics.acceleration_limits[UAV-1,2,5]: -0.707106781 core.ax[UAV-1,2] -0.707106781 core.ay[UAV-1,2] -24463.3138 core.b_minus[UAV-1,2] +1223.16569 flight_dynamics.b_bar[UAV-1,2] <= 0
flight_dynamics.acceleration_limits[UAV-1,2,6]: -1 core.ay[UAV-1,2] -24463.3138 core.b_minus[UAV-1,2] +1223.16569 flight_dynamics.b_bar[UAV-1,2] <= 0
flight_dynamics.acceleration_limits[UAV-1,2,7]: +0.707106781 core.ax[UAV-1,2] -0.707106781 core.ay[UAV-1,2] -24463.3138 core.b_minus[UAV-1,2] +1223.16569 flight_dynamics.b_bar[UAV-1,2] <= 0
flight_dynamics.acceleration_limits[UAV-2,0,0]: +1 core.ax[UAV-2,0] -24463.3138 core.b_minus[UAV-2,0] +1223.16569 flight_dynamics.b_bar[UAV-2,0] <= 0
flight_dynamics.acceleration_limits[UAV-2,0,1]: +0.707106781 core.ax[UAV-2,0] +0.707106781 core.ay[UAV-2,0] -24463.3138 core.b_minus[UAV-2,0] +1223.16569 flight_dynamics.b_bar[UAV-2,0] <= 0
flight_dynamics.acceleration_limits[UAV-2,0,2]: +1 core.ay[UAV-2,0] -24463.3138 core.b_minus[UAV-2,0] +1223.16569 flight_dynamics.b_bar[UAV-2,0] <= 0
flight_dynamics.acceleration_limits[UAV-2,0,3]: -0.707106781 core.ax[UAV-2,0] +0.707106781 core.ay[UAV-2,0] -24463.3138 core.b_minus[UAV-2,0] +1223.16569 flight_dynamics.b_bar[UAV-2,0] <= 0
flight_dynamics.acceleration_limits[UAV-2,0,4]: -1 core.ax[UAV-2,0] -24463.3138 core.b_minus[UAV-2,0] +1223.16569 flight_dynamics.b_bar[UAV-2,0] <= 0
flight_dynamics.acceleration_limits[UAV-2,0,5]: -0.707106781 core.ax[UAV-2,0] -0.707106781 core.ay[UAV-2,0] -24463.3138 core.b_minus[UAV-2,0] +1223.16569 flight_dynamics.b_bar[UAV-2,0] <= 0
flight_dynamics.acceleration_limits[UAV-2,0,6]: -1 core.ay[UAV-2,0] -24463.3138 core.b_minus[UAV-2,0] +1223.16569 flight_dynamics.b_bar[UAV-2,0] <= 0
flight_dynamics.acceleration_limits[UAV-2,0,7]: +0.707106781 core.ax[UAV-2,0] -0.707106781 core.ay[UAV-2,0] -24463.3138 core.b_minus[UAV-2,0] +1223.16569 flight_dynamics.b_bar[UAV-2,0] <= 0
flight_dynamics.acceleration_limits[UAV-2,1,0]: +1 core.ax[UAV-2,1] -24463.3138 core.b_minus[UAV-2,1] +1223.16569 flight_dynamics.b_bar[UAV-2,1] <= 0
flight_dynamics.acceleration_limits[UAV-2,1,1]: +0.707106781 core.ax[UAV-2,1] +0.707106781 core.ay[UAV-2,1] -24463.3138 core.b_minus[UAV-2,1] +1223.16569 flight_dynamics.b_bar[UAV-2,1] <= 0
flight_dynamics.acceleration_limits[UAV-2,1,2]: +1 core.ay[UAV-2,1] -24463.3138 core.b_minus[UAV-2,1] +1223.16569 flight_dynamics.b_bar[UAV-2,1] <= 0
flight_dynamics.acceleration_limits[UAV-2,1,3]: -0.707106781 core.ax[UAV-2,1] +0.707106781 core.ay[UAV-2,1] -24463.3138 core.b_minus[UAV-2,1] +1223.16569 flight_dynamics.b_bar[UAV-2,1] <= 0
flight_dynamics.acceleration_limits[UAV-2,1,4]: -1 core.ax[UAV-2,1] -24463.3138 core.b_minus[UAV-2,1] +1223.16569 flight_dynamics.b_bar[UAV-2,1] <= 0
flight_dynamics.acceleration_limits[UAV-2,1,5]: -0.707106781 core.ax[UAV-2,1] -0.707106781 core.ay[UAV-2,1] -24463.3138 core.b_minus[UAV-2,1] +1223.16569 flight_dynamics.b_bar[UAV-2,1] <= 0
flight_dynamics.acceleration_limits[UAV-2,1,6]: -1 core.ay[UAV-2,1] -24463.3138 core.b_minus[UAV-2,1] +1223.16569 flight_dynamics.b_bar[UAV-2,1] <= 0
flight_dynamics.acceleration_limits[UAV-2,1,7]: +0.707106781 core.ax[UAV-2,1] -0.707106781 core.ay[UAV-2,1] -24463.3138 core.b_minus[UAV-2,1] +1223.16569 flight_dynamics.b_bar[UAV-2,1] <= 0
flight_dynamics.acceleration_limits[UAV-2,2,0]: +1 core.ax[UAV-2,2] -24463.3138 core.b_minus[UAV-2,2] +1223.16569 flight_dynamics.b_bar[UAV-2,2] <= 0
flight_dynamics.acceleration_limits[UAV-2,2,1]: +0.707106781 core.ax[UAV-2,2] +0.707106781 core.ay[UAV-2,2] -24463.3138 core.b_minus[UAV-2,2] +1223.16569 flight_dynamics.b_bar[UAV-2,2] <= 0
flight_dynamics.acceleration_limits[UAV-2,2,2]: +1 core.ay[UAV-2,2] -24463.3138 core.b_minus[UAV-2,2] +1223.16569 flight_dynamics.b_bar[UAV-2,2] <= 0
flight_dynamics.acceleration_limits[UAV-2,2,3]: -0.707106781 core.ax[UAV-2,2] +0.707106781 core.ay[UAV-2,2] -24463.3138 core.b_minus[UAV-2,2] +1223.16569 flight_dynamics.b_bar[UAV-2,2] <= 0
flight_dynamics.acceleration_limits[UAV-2,2,4]: -1 core.ax[UAV-2,2] -24463.3138 core.b_minus[UAV-2,2] +1223.16569 flight_dynamics.b_bar[UAV-2,2] <= 0
flight_dynamics.acceleration_limits[UAV-2,2,5]: -0.707106781 core.ax[UAV-2,2] -0.707106781 core.ay[UAV-2,2] -24463.3138 core.b_minus[UAV-2,2] +1223.16569 flight_dynamics.b_bar[UAV-2,2] <= 0
flight_dynamics.acceleration_limits[UAV-2,2,6]: -1 core.ay[UAV-2,2] -24463.3138 core.b_minus[UAV-2,2] +1223.16569 flight_dynamics.b_bar[UAV-2,2] <= 0
flight_dynamics.acceleration_limits[UAV-2,2,7]: +0.707106781 core.ax[UAV-2,2] -0.707106781 core.ay[UAV-2,2] -24463.3138 core.b_minus[UAV-2,2] +1223.16569 flight_dynamics.b_bar[UAV-2,2] <= 0
