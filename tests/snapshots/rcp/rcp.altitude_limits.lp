\ family: rcp.altitude_limits
\ equations: (27)
\ mission: rcp
\ components: altitude_limits_lo, altitude_limits_hi
\ rows: 16
rcp.altitude_limits_hi[UAV-1,0]: +1 core.z[UAV-1,0] <= 10.972
rcp.altitude_limits_hi[UAV-1,1]: +1 core.z[UAV-1,1] <= 10.972
rcp.altitude_limits_hi[UAV-1,2]: +1 core.z[UAV-1,2] <= 10.972
rcp.altitude_limits_hi[UAV-1,3]: +1 core.z[UAV-1,3] <= 10.972
rcp.altitude_limits_hi[UAV-2,0]: +1 core.z[UAV-2,0] <= 10.972
rcp.altitude_limits_hi[UAV-2,1]: +1 core.z[UAV-2,1] <= 10.972
rcp.altitude_limits_hi[UAV-2,2]: +1 core.z[UAV-2,2] <= 10.972
rcp.altitude_limits_hi[UAV-2,3]: +1 core.z[UAV-2,3] <= 10.972
rcp.altitude_limits_lo[UAV-1,0]: +1 core.z[UAV-1,0] >= 9
rcp.altitude_limits_lo[UAV-1,1]: +1 core.z[UAV-1,1] >= 9
rcp.altitude_limits_lo[UAV-1,2]: +1 core.z[UAV-1,2] >= 9
rcp.altitude_limits_lo[UAV-1,3]: +1 core.z[UAV-1,3] >= 9
rcp.altitude_limits_lo[UAV-2,0]: +1 core.z[UAV-2,0] >= 9
rcp.altitude_limits_lo[UAV-2,1]: +1 core.z[UAV-2,1] >= 9
rcp.altitude_limits_lo[UAV-2,2]: +1 core.z[UAV-2,2] >= 9
rcp.altitude_limits_lo[UAV-2,3]: +1 core.z[UAV-2,3] >= 9
