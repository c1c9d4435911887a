\ family: wind.zone_all_sides
\ equations: (2.32)
\ mission: wind-zones
\ components: zone_all_sides
\ rows: 4
wind.zone_all_sides[UAV-1,gust,1]: +3 wind.omega[UAV-1,gust,1] +1 wind.outside[UAV-1,gust,1,1] +1 wind.outside[UAV-1,gust,1,3] +1 wind.outside[UAV-1,gust,1,5] <= 3
wind.zone_all_sides[UAV-1,gust,2]: +3 wind.omega[UAV-1,gust,2] +1 wind.outside[UAV-1,gust,2,1] +1 wind.outside[UAV-1,gust,2,3] +1 wind.outside[UAV-1,gust,2,5] <= 3
wind.zone_all_sides[UAV-1,west,1]: +4 wind.omega[UAV-1,west,1] +1 wind.outside[UAV-1,west,1,0] +1 wind.outside[UAV-1,west,1,1] +1 wind.outside[UAV-1,west,1,3] +1 wind.outside[UAV-1,west,1,5] <= 4
wind.zone_all_sides[UAV-1,west,2]: +3 wind.omega[UAV-1,west,2] +1 wind.outside[UAV-1,west,2,1] +1 wind.outside[UAV-1,west,2,3] +1 wind.outside[UAV-1,west,2,5] <= 3
