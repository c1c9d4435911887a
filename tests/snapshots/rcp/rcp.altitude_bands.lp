\ family: rcp.altitude_bands
\ equations: (2.23) with b⁻
\ mission: rcp
\ components: altitude_bands_lo, altitude_bands_hi
\ rows: 16
rcp.altitude_bands_hi[UAV-1,0]: -10.972 core.s[UAV-1,band-3,cruise,0] -10.972 core.s[UAV-1,band-3,loiter,0] -10.972 core.s[UAV-1,band-3,military,0] +1 core.z[UAV-1,0] <= 0
rcp.altitude_bands_hi[UAV-1,1]: +10.972 core.b[UAV-1,1] -10.972 core.s[UAV-1,band-3,cruise,1] -10.972 core.s[UAV-1,band-3,loiter,1] -10.972 core.s[UAV-1,band-3,military,1] +1 core.z[UAV-1,1] <= 10.972
rcp.altitude_bands_hi[UAV-1,2]: +10.972 core.b[UAV-1,2] -10.972 core.s[UAV-1,band-3,cruise,2] -10.972 core.s[UAV-1,band-3,loiter,2] -10.972 core.s[UAV-1,band-3,military,2] +1 core.z[UAV-1,2] <= 10.972
rcp.altitude_bands_hi[UAV-1,3]: +10.972 core.b[UAV-1,3] -10.972 core.s[UAV-1,band-3,cruise,3] -10.972 core.s[UAV-1,band-3,loiter,3] -10.972 core.s[UAV-1,band-3,military,3] +1 core.z[UAV-1,3] <= 10.972
rcp.altitude_bands_hi[UAV-2,0]: -10.972 core.s[UAV-2,band-3,cruise,0] -10.972 core.s[UAV-2,band-3,loiter,0] -10.972 core.s[UAV-2,band-3,military,0] +1 core.z[UAV-2,0] <= 0
rcp.altitude_bands_hi[UAV-2,1]: +10.972 core.b[UAV-2,1] -10.972 core.s[UAV-2,band-3,cruise,1] -10.972 core.s[UAV-2,band-3,loiter,1] -10.972 core.s[UAV-2,band-3,military,1] +1 core.z[UAV-2,1] <= 10.972
rcp.altitude_bands_hi[UAV-2,2]: +10.972 core.b[UAV-2,2] -10.972 core.s[UAV-2,band-3,cruise,2] -10.972 core.s[UAV-2,band-3,loiter,2] -10.972 core.s[UAV-2,band-3,military,2] +1 core.z[UAV-2,2] <= 10.972
rcp.altitude_bands_hi[UAV-2,3]: +10.972 core.b[UAV-2,3] -10.972 core.s[UAV-2,band-3,cruise,3] -10.972 core.s[UAV-2,band-3,loiter,3] -10.972 core.s[UAV-2,band-3,military,3] +1 core.z[UAV-2,3] <= 10.972
rcp.altitude_bands_lo[UAV-1,0]: +7.315 core.s[UAV-1,band-3,cruise,0] +7.315 core.s[UAV-1,band-3,loiter,0] +7.315 core.s[UAV-1,band-3,military,0] -1 core.z[UAV-1,0] <= 0
rcp.altitude_bands_lo[UAV-1,1]: +7.315 core.s[UAV-1,band-3,cruise,1] +7.315 core.s[UAV-1,band-3,loiter,1] +7.315 core.s[UAV-1,band-3,military,1] -1 core.z[UAV-1,1] <= 0
rcp.altitude_bands_lo[UAV-1,2]: +7.315 core.s[UAV-1,band-3,cruise,2] +7.315 core.s[UAV-1,band-3,loiter,2] +7.315 core.s[UAV-1,band-3,military,2] -1 core.z[UAV-1,2] <= 0
rcp.altitude_bands_lo[UAV-1,3]: +7.315 core.s[UAV-1,band-3,cruise,3] +7.315 core.s[UAV-1,band-3,loiter,3] +7.315 core.s[UAV-1,band-3,military,3] -1 core.z[UAV-1,3] <= 0
rcp.altitude_bands_lo[UAV-2,0]: +7.315 core.s[UAV-2,band-3,cruise,0] +7.315 core.s[UAV-2,band-3,loiter,0] +7.315 core.s[UAV-2,band-3,military,0] -1 core.z[UAV-2,0] <= 0
rcp.altitude_bands_lo[UAV-2,1]: +7.315 core.s[UAV-2,band-3,cruise,1] +7.315 core.s[UAV-2,band-3,loiter,1] +7.315 core.s[UAV-2,band-3,military,1] -1 core.z[UAV-2,1] <= 0
rcp.altitude_bands_lo[UAV-2,2]: +7.315 core.s[UAV-2,band-3,cruise,2] +7.315 core.s[UAV-2,band-3,loiter,2] +7.315 core.s[UAV-2,band-3,military,2] -1 core.z[UAV-2,2] <= 0
rcp.altitude_bands_lo[UAV-2,3]: +7.315 core.s[UAV-2,band-3,cruise,3] +7.315 core.s[UAV-2,band-3,loiter,3] +7.315 core.s[UAV-2,band-3,military,3] -1 core.z[UAV-2,3] <= 0
