\ family: core.altitude_limits
\ equations: (2.4)
\ mission: survey
\ components: altitude_limits_lo, altitude_limits_hi
\ rows: 22
core.altitude_limits_hi[UAV-1,0]: +1 core.z[UAV-1,0] <= 0
core.altitude_limits_hi[UAV-1,1]: +1 core.z[UAV-1,1] <= 0
core.altitude_limits_hi[UAV-1,2]: +1 core.z[UAV-1,2] <= 0
core.altitude_limits_hi[UAV-1,3]: -6 core.b[UAV-1,1] +1 core.z[UAV-1,3] <= 0
core.altitude_limits_hi[UAV-1,4]: -6 core.b[UAV-1,1] +1 core.z[UAV-1,4] <= 0
core.altitude_limits_hi[UAV-1,5]: -6 core.b[UAV-1,1] +1 core.z[UAV-1,5] <= 0
core.altitude_limits_hi[UAV-1,6]: -6 core.b[UAV-1,2] +1 core.z[UAV-1,6] <= 0
core.altitude_limits_hi[UAV-1,7]: -6 core.b[UAV-1,2] +1 core.z[UAV-1,7] <= 0
core.altitude_limits_hi[UAV-1,8]: -6 core.b[UAV-1,2] +1 core.z[UAV-1,8] <= 0
core.altitude_limits_hi[UAV-1,9]: -6 core.b[UAV-1,3] +1 core.z[UAV-1,9] <= 0
core.altitude_limits_hi[UAV-1,10]: -6 core.b[UAV-1,3] +1 core.z[UAV-1,10] <= 0
core.altitude_limits_hi[UAV-1,11]: -6 core.b[UAV-1,3] +1 core.z[UAV-1,11] <= 0
core.altitude_limits_hi[UAV-1,12]: +1 core.z[UAV-1,12] <= 0
core.altitude_limits_lo[UAV-1,3]: +0.001 core.b[UAV-1,1] -1 core.z[UAV-1,3] <= 0
core.altitude_limits_lo[UAV-1,4]: +0.001 core.b[UAV-1,1] -1 core.z[UAV-1,4] <= 0
core.altitude_limits_lo[UAV-1,5]: +0.001 core.b[UAV-1,1] -1 core.z[UAV-1,5] <= 0
core.altitude_limits_lo[UAV-1,6]: +0.001 core.b[UAV-1,2] -1 core.z[UAV-1,6] <= 0
core.altitude_limits_lo[UAV-1,7]: +0.001 core.b[UAV-1,2] -1 core.z[UAV-1,7] <= 0
core.altitude_limits_lo[UAV-1,8]: +0.001 core.b[UAV-1,2] -1 core.z[UAV-1,8] <= 0
core.altitude_limits_lo[UAV-1,9]: +0.001 core.b[UAV-1,3] -1 core.z[UAV-1,9] <= 0
core.altitude_limits_lo[UAV-1,10]: +0.001 core.b[UAV-1,3] -1 core.z[UAV-1,10] <= 0
core.altitude_limits_lo[UAV-1,11]: +0.001 core.b[UAV-1,3] -1 core.z[UAV-1,11] <= 0
