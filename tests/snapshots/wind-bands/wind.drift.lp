\ family: wind.drift
\ equations: (2.5), (2.5'), (12), (2.34)
\ mission: wind-bands
\ components: drift
\ rows: 8
wind.drift[UAV-1,2,0]: -150 core.s[UAV-1,band-3,cruise,1] -150 core.s[UAV-1,band-3,loiter,1] -150 core.s[UAV-1,band-3,military,1] +1 wind.drift_x[UAV-1,2] == 0
wind.drift[UAV-1,2,1]: -50 core.s[UAV-1,band-4,cruise,1] -50 core.s[UAV-1,band-4,loiter,1] -50 core.s[UAV-1,band-4,military,1] +1 wind.drift_y[UAV-1,2] == 0
wind.drift[UAV-1,3,0]: -75 core.s[UAV-1,band-3,cruise,1] -75 core.s[UAV-1,band-3,loiter,1] -75 core.s[UAV-1,band-3,military,1] -75 wind.carry_band[UAV-1,band-3,cruise,1] -75 wind.carry_band[UAV-1,band-3,loiter,1] -75 wind.carry_band[UAV-1,band-3,military,1] -25 wind.carry_band[UAV-1,band-4,cruise,1] -25 wind.carry_band[UAV-1,band-4,loiter,1] -25 wind.carry_band[UAV-1,band-4,military,1] +1 wind.drift_x[UAV-1,3] == 0
wind.drift[UAV-1,3,1]: -25 core.s[UAV-1,band-4,cruise,1] -25 core.s[UAV-1,band-4,loiter,1] -25 core.s[UAV-1,band-4,military,1] +1 wind.drift_y[UAV-1,3] == 0
wind.drift[UAV-1,4,0]: -150 core.s[UAV-1,band-3,cruise,2] -150 core.s[UAV-1,band-3,loiter,2] -150 core.s[UAV-1,band-3,military,2] -50 core.s[UAV-1,band-4,cruise,2] -50 core.s[UAV-1,band-4,loiter,2] -50 core.s[UAV-1,band-4,military,2] +1 wind.drift_x[UAV-1,4] == 0
wind.drift[UAV-1,4,1]: +1 wind.drift_y[UAV-1,4] == 0
wind.drift[UAV-1,5,0]: -75 core.s[UAV-1,band-3,cruise,2] -75 core.s[UAV-1,band-3,loiter,2] -75 core.s[UAV-1,band-3,military,2] -25 core.s[UAV-1,band-4,cruise,2] -25 core.s[UAV-1,band-4,loiter,2] -25 core.s[UAV-1,band-4,military,2] +1 wind.drift_x[UAV-1,5] == 0
wind.drift[UAV-1,5,1]: +1 wind.drift_y[UAV-1,5] == 0
