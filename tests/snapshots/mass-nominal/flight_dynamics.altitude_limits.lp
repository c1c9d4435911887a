\ family: flight_dynamics.altitude_limits
\ equations: (2.4')
\ mission: mass-nominal
\ components: altitude_limits_lo, altitude_limits_hi
\ rows: 11
flight_dynamics.altitude_limits_hi[UAV-1,0]: +1 core.z[UAV-1,0] <= 0
flight_dynamics.altitude_limits_hi[UAV-1,1]: +1 core.z[UAV-1,1] <= 0
flight_dynamics.altitude_limits_hi[UAV-1,2]: -13.716 core.b[UAV-1,1] +1 core.z[UAV-1,2] <= 0
flight_dynamics.altitude_limits_hi[UAV-1,3]: -13.716 core.b[UAV-1,1] +1 core.z[UAV-1,3] <= 0
flight_dynamics.altitude_limits_hi[UAV-1,4]: -13.716 core.b[UAV-1,2] +1 core.z[UAV-1,4] <= 0
flight_dynamics.altitude_limits_hi[UAV-1,5]: -13.716 core.b[UAV-1,2] +1 core.z[UAV-1,5] <= 0
flight_dynamics.altitude_limits_hi[UAV-1,6]: +1 core.z[UAV-1,6] <= 0
flight_dynamics.altitude_limits_lo[UAV-1,2]: -1 core.z[UAV-1,2] +0.001 flight_dynamics.b_bar[UAV-1,1] <= 0
flight_dynamics.altitude_limits_lo[UAV-1,3]: -1 core.z[UAV-1,3] +0.001 flight_dynamics.b_bar[UAV-1,1] <= 0
flight_dynamics.altitude_limits_lo[UAV-1,4]: -1 core.z[UAV-1,4] +0.001 flight_dynamics.b_bar[UAV-1,2] <= 0
flight_dynamics.altitude_limits_lo[UAV-1,5]: -1 core.z[UAV-1,5] +0.001 flight_dynamics.b_bar[UAV-1,2] <= 0
