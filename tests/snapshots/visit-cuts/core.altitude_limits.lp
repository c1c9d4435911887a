\ family: core.altitude_limits
\ equations: (2.4)
\ mission: visit-cuts
\ components: altitude_limits_lo, altitude_limits_hi
\ rows: 12
core.altitude_limits_hi[UAV-1,0]: +1 core.z[UAV-1,0] <= 0
core.altitude_limits_hi[UAV-1,1]: -13.716 core.b[UAV-1,1] +1 core.z[UAV-1,1] <= 0
core.altitude_limits_hi[UAV-1,2]: -13.716 core.b[UAV-1,2] +1 core.z[UAV-1,2] <= 0
core.altitude_limits_hi[UAV-1,3]: -13.716 core.b[UAV-1,3] +1 core.z[UAV-1,3] <= 0
core.altitude_limits_hi[UAV-1,4]: -13.716 core.b[UAV-1,4] +1 core.z[UAV-1,4] <= 0
core.altitude_limits_hi[UAV-1,5]: -13.716 core.b[UAV-1,5] +1 core.z[UAV-1,5] <= 0
core.altitude_limits_hi[UAV-1,6]: +1 core.z[UAV-1,6] <= 0
core.altitude_limits_lo[UAV-1,1]: +0.001 core.b[UAV-1,1] -1 core.z[UAV-1,1] <= 0
core.altitude_limits_lo[UAV-1,2]: +0.001 core.b[UAV-1,2] -1 core.z[UAV-1,2] <= 0
core.altitude_limits_lo[UAV-1,3]: +0.001 core.b[UAV-1,3] -1 core.z[UAV-1,3] <= 0
core.altitude_limits_lo[UAV-1,4]: +0.001 core.b[UAV-1,4] -1 core.z[UAV-1,4] <= 0
core.altitude_limits_lo[UAV-1,5]: +0.001 core.b[UAV-1,5] -1 core.z[UAV-1,5] <= 0
