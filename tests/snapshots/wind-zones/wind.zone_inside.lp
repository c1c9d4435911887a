\ family: wind.zone_inside
\ equations: extension (not in the paper)
\ mission: wind-zones
\ components: zone_inside
\ rows: 7
wind.zone_inside[UAV-1,gust,1,1,2]: -1 core.x[UAV-1,2] +25 wind.omega[UAV-1,gust,1] <= 0
wind.zone_inside[UAV-1,gust,1,1,3]: -1 core.x[UAV-1,3] +25 wind.omega[UAV-1,gust,1] <= 0
wind.zone_inside[UAV-1,gust,1,2,4]: -1 core.x[UAV-1,4] +25 wind.omega[UAV-1,gust,2] <= 0
wind.zone_inside[UAV-1,gust,1,2,5]: -1 core.x[UAV-1,5] +25 wind.omega[UAV-1,gust,2] <= 0
wind.zone_inside[UAV-1,west,0,1,2]: +1 core.x[UAV-1,2] +14.2 wind.omega[UAV-1,west,1] <= 39.2
wind.zone_inside[UAV-1,west,0,1,3]: +1 core.x[UAV-1,3] +28.8 wind.omega[UAV-1,west,1] <= 53.8
wind.zone_inside[UAV-1,west,0,2,4]: +1 core.x[UAV-1,4] +14.2 wind.omega[UAV-1,west,2] <= 39.2
