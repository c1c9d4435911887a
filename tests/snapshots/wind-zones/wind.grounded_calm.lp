\ family: wind.grounded_calm
\ equations: extension (not in the paper)
\ mission: wind-zones
\ components: grounded_calm_band, grounded_calm_zone
\ rows: 6
wind.grounded_calm_zone[UAV-1,gust,1,ge_both]: +1 core.b[UAV-1,1] -1 wind.carry_zone[UAV-1,gust,1] +1 wind.omega[UAV-1,gust,2] <= 1
wind.grounded_calm_zone[UAV-1,gust,1,le_airborne]: -1 core.b[UAV-1,1] +1 wind.carry_zone[UAV-1,gust,1] <= 0
wind.grounded_calm_zone[UAV-1,gust,1,le_next]: +1 wind.carry_zone[UAV-1,gust,1] -1 wind.omega[UAV-1,gust,2] <= 0
wind.grounded_calm_zone[UAV-1,west,1,ge_both]: +1 core.b[UAV-1,1] -1 wind.carry_zone[UAV-1,west,1] +1 wind.omega[UAV-1,west,2] <= 1
wind.grounded_calm_zone[UAV-1,west,1,le_airborne]: -1 core.b[UAV-1,1] +1 wind.carry_zone[UAV-1,west,1] <= 0
wind.grounded_calm_zone[UAV-1,west,1,le_next]: +1 wind.carry_zone[UAV-1,west,1] -1 wind.omega[UAV-1,west,2] <= 0
