\ variables of plugin wind (declared outside its families)
\ variables: 27 (27 free, 0 fixed)
\ mission: wind-zones
wind.carry_zone[UAV-1,gust,1]: continuous [0, 1]
wind.carry_zone[UAV-1,west,1]: continuous [0, 1]
wind.drift_x[UAV-1,2]: continuous [-60, 60]
wind.drift_x[UAV-1,3]: continuous [-60, 60]
wind.drift_x[UAV-1,4]: continuous [-60, 60]
wind.drift_x[UAV-1,5]: continuous [-60, 60]
wind.drift_y[UAV-1,2]: continuous [-60, 60]
wind.drift_y[UAV-1,3]: continuous [-60, 60]
wind.drift_y[UAV-1,4]: continuous [-60, 60]
wind.drift_y[UAV-1,5]: continuous [-60, 60]
wind.omega[UAV-1,gust,1]: binary
wind.omega[UAV-1,gust,2]: binary
wind.omega[UAV-1,west,1]: binary
wind.omega[UAV-1,west,2]: binary
wind.outside[UAV-1,gust,1,1]: binary
wind.outside[UAV-1,gust,1,3]: binary
wind.outside[UAV-1,gust,1,5]: binary
wind.outside[UAV-1,gust,2,1]: binary
wind.outside[UAV-1,gust,2,3]: binary
wind.outside[UAV-1,gust,2,5]: binary
wind.outside[UAV-1,west,1,0]: binary
wind.outside[UAV-1,west,1,1]: binary
wind.outside[UAV-1,west,1,3]: binary
wind.outside[UAV-1,west,1,5]: binary
wind.outside[UAV-1,west,2,1]: binary
wind.outside[UAV-1,west,2,3]: binary
wind.outside[UAV-1,west,2,5]: binary
