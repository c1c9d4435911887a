\ variables of plugin wind (declared outside its families)
\ variables: 14 (14 free, 0 fixed)
\ mission: wind-bands
wind.carry_band[UAV-1,band-3,cruise,1]: continuous [0, 1]
wind.carry_band[UAV-1,band-3,loiter,1]: continuous [0, 1]
wind.carry_band[UAV-1,band-3,military,1]: continuous [0, 1]
wind.carry_band[UAV-1,band-4,cruise,1]: continuous [0, 1]
wind.carry_band[UAV-1,band-4,loiter,1]: continuous [0, 1]
wind.carry_band[UAV-1,band-4,military,1]: continuous [0, 1]
wind.drift_x[UAV-1,2]: continuous [-150, 150]
wind.drift_x[UAV-1,3]: continuous [-150, 150]
wind.drift_x[UAV-1,4]: continuous [-150, 150]
wind.drift_x[UAV-1,5]: continuous [-150, 150]
wind.drift_y[UAV-1,2]: continuous [-150, 150]
wind.drift_y[UAV-1,3]: continuous [-150, 150]
wind.drift_y[UAV-1,4]: continuous [-150, 150]
wind.drift_y[UAV-1,5]: continuous [-150, 150]
