\ family: wind.zone_sides
\ equations: (13), (2.30)
\ mission: wind-zones
\ components: zone_sides
\ rows: 25
wind.zone_sides[UAV-1,gust,1,1,2]: +1 core.x[UAV-1,2] +14.2 wind.outside[UAV-1,gust,1,1] <= 39.2
wind.zone_sides[UAV-1,gust,1,1,3]: +1 core.x[UAV-1,3] +28.8 wind.outside[UAV-1,gust,1,1] <= 53.8
wind.zone_sides[UAV-1,gust,1,3,2]: +1 core.y[UAV-1,2] +39.2 wind.outside[UAV-1,gust,1,3] <= 39.2
wind.zone_sides[UAV-1,gust,1,3,3]: +1 core.y[UAV-1,3] +53.8 wind.outside[UAV-1,gust,1,3] <= 53.8
wind.zone_sides[UAV-1,gust,1,5,2]: +1 core.z[UAV-1,2] +2.88 wind.outside[UAV-1,gust,1,5] <= 2.88
wind.zone_sides[UAV-1,gust,1,5,3]: +1 core.z[UAV-1,3] +4.32 wind.outside[UAV-1,gust,1,5] <= 4.32
wind.zone_sides[UAV-1,gust,2,1,4]: +1 core.x[UAV-1,4] +14.2 wind.outside[UAV-1,gust,2,1] <= 39.2
wind.zone_sides[UAV-1,gust,2,3,4]: +1 core.y[UAV-1,4] +39.2 wind.outside[UAV-1,gust,2,3] <= 39.2
wind.zone_sides[UAV-1,gust,2,3,5]: +1 core.y[UAV-1,5] +24.6 wind.outside[UAV-1,gust,2,3] <= 24.6
wind.zone_sides[UAV-1,gust,2,5,4]: +1 core.z[UAV-1,4] +5.76 wind.outside[UAV-1,gust,2,5] <= 5.76
wind.zone_sides[UAV-1,gust,2,5,5]: +1 core.z[UAV-1,5] +4.32 wind.outside[UAV-1,gust,2,5] <= 4.32
wind.zone_sides[UAV-1,west,1,0,2]: -1 core.x[UAV-1,2] +25 wind.outside[UAV-1,west,1,0] <= 0
wind.zone_sides[UAV-1,west,1,0,3]: -1 core.x[UAV-1,3] +25 wind.outside[UAV-1,west,1,0] <= 0
wind.zone_sides[UAV-1,west,1,1,2]: +1 core.x[UAV-1,2] +39.2 wind.outside[UAV-1,west,1,1] <= 39.2
wind.zone_sides[UAV-1,west,1,1,3]: +1 core.x[UAV-1,3] +53.8 wind.outside[UAV-1,west,1,1] <= 53.8
wind.zone_sides[UAV-1,west,1,3,2]: +1 core.y[UAV-1,2] +39.2 wind.outside[UAV-1,west,1,3] <= 39.2
wind.zone_sides[UAV-1,west,1,3,3]: +1 core.y[UAV-1,3] +53.8 wind.outside[UAV-1,west,1,3] <= 53.8
wind.zone_sides[UAV-1,west,1,5,2]: +1 core.z[UAV-1,2] +2.88 wind.outside[UAV-1,west,1,5] <= 2.88
wind.zone_sides[UAV-1,west,1,5,3]: +1 core.z[UAV-1,3] +4.32 wind.outside[UAV-1,west,1,5] <= 4.32
wind.zone_sides[UAV-1,west,2,1,4]: +1 core.x[UAV-1,4] +39.2 wind.outside[UAV-1,west,2,1] <= 39.2
wind.zone_sides[UAV-1,west,2,1,5]: +1 core.x[UAV-1,5] +24.6 wind.outside[UAV-1,west,2,1] <= 24.6
wind.zone_sides[UAV-1,west,2,3,4]: +1 core.y[UAV-1,4] +39.2 wind.outside[UAV-1,west,2,3] <= 39.2
wind.zone_sides[UAV-1,west,2,3,5]: +1 core.y[UAV-1,5] +24.6 wind.outside[UAV-1,west,2,3] <= 24.6
wind.zone_sides[UAV-1,west,2,5,4]: +1 core.z[UAV-1,4] +5.76 wind.outside[UAV-1,west,2,5] <= 5.76
wind.zone_sides[UAV-1,west,2,5,5]: +1 core.z[UAV-1,5] +4.32 wind.outside[UAV-1,west,2,5] <= 4.32
