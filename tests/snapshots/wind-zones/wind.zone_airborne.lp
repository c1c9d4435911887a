\ family: wind.zone_airborne
\ equations: (2.33)
\ mission: wind-zones
\ components: zone_airborne
\ rows: 2
wind.zone_airborne[UAV-1,1]: -1 core.b[UAV-1,1] +1 wind.omega[UAV-1,gust,1] +1 wind.omega[UAV-1,west,1] <= 0
wind.zone_airborne[UAV-1,2]: -1 core.b[UAV-1,2] +1 wind.omega[UAV-1,gust,2] +1 wind.omega[UAV-1,west,2] <= 0
