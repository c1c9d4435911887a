\ family: wind.zone_outside
\ equations: (2.31)
\ mission: wind-zones
\ components: zone_outside
\ rows: 4
wind.zone_outside[UAV-1,gust,1]: +1 core.b[UAV-1,1] -1 wind.omega[UAV-1,gust,1] -1 wind.outside[UAV-1,gust,1,1] -1 wind.outside[UAV-1,gust,1,3] -1 wind.outside[UAV-1,gust,1,5] <= 0
wind.zone_outside[UAV-1,gust,2]: +1 core.b[UAV-1,2] -1 wind.omega[UAV-1,gust,2] -1 wind.outside[UAV-1,gust,2,1] -1 wind.outside[UAV-1,gust,2,3] -1 wind.outside[UAV-1,gust,2,5] <= 0
wind.zone_outside[UAV-1,west,1]: +1 core.b[UAV-1,1] -1 wind.omega[UAV-1,west,1] -1 wind.outside[UAV-1,west,1,0] -1 wind.outside[UAV-1,west,1,1] -1 wind.outside[UAV-1,west,1,3] -1 wind.outside[UAV-1,west,1,5] <= 0
wind.zone_outside[UAV-1,west,2]: +1 core.b[UAV-1,2] -1 wind.omega[UAV-1,west,2] -1 wind.outside[UAV-1,west,2,1] -1 wind.outside[UAV-1,west,2,3] -1 wind.outside[UAV-1,west,2,5] <= 0
