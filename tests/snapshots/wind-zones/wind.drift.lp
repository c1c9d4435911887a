\ family: wind.drift
\ equations: (2.5), (2.5'), (12), (2.34)
\ mission: wind-zones
\ components: drift
\ rows: 8
wind.drift[UAV-1,2,0]: +1 wind.drift_x[UAV-1,2] +60 wind.omega[UAV-1,gust,1] -40 wind.omega[UAV-1,west,1] == 0
wind.drift[UAV-1,2,1]: +1 wind.drift_y[UAV-1,2] == 0
wind.drift[UAV-1,3,0]: +30 wind.carry_zone[UAV-1,gust,1] -20 wind.carry_zone[UAV-1,west,1] +1 wind.drift_x[UAV-1,3] +30 wind.omega[UAV-1,gust,1] -20 wind.omega[UAV-1,west,1] == 0
wind.drift[UAV-1,3,1]: +1 wind.drift_y[UAV-1,3] == 0
wind.drift[UAV-1,4,0]: +1 wind.drift_x[UAV-1,4] +60 wind.omega[UAV-1,gust,2] -40 wind.omega[UAV-1,west,2] == 0
wind.drift[UAV-1,4,1]: +1 wind.drift_y[UAV-1,4] == 0
wind.drift[UAV-1,5,0]: +1 wind.drift_x[UAV-1,5] +30 wind.omega[UAV-1,gust,2] -20 wind.omega[UAV-1,west,2] == 0
wind.drift[UAV-1,5,1]: +1 wind.drift_y[UAV-1,5] == 0
