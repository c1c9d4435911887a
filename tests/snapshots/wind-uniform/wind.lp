\ variables of plugin wind (declared outside its families)
\ variables: 8 (8 free, 0 fixed)
\ mission: wind-uniform
wind.drift_x[UAV-1,2]: continuous [-30, 30]
wind.drift_x[UAV-1,3]: continuous [-30, 30]
wind.drift_x[UAV-1,4]: continuous [-30, 30]
wind.drift_x[UAV-1,5]: continuous [-30, 30]
wind.drift_y[UAV-1,2]: continuous [-30, 30]
wind.drift_y[UAV-1,3]: continuous [-30, 30]
wind.drift_y[UAV-1,4]: continuous [-30, 30]
wind.drift_y[UAV-1,5]: continuous [-30, 30]
