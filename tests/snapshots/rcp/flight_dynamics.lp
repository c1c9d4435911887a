\ variables of plugin flight_dynamics (declared outside its families)
\ variables: 8 (8 free, 0 fixed)
\ mission: rcp
flight_dynamics.b_bar[UAV-1,0]: continuous [0, 1]
flight_dynamics.b_bar[UAV-1,1]: continuous [0, 1]
flight_dynamics.b_bar[UAV-1,2]: continuous [0, 1]
flight_dynamics.b_bar[UAV-1,3]: continuous [0, 1]
flight_dynamics.b_bar[UAV-2,0]: continuous [0, 1]
flight_dynamics.b_bar[UAV-2,1]: continuous [0, 1]
flight_dynamics.b_bar[UAV-2,2]: continuous [0, 1]
flight_dynamics.b_bar[UAV-2,3]: continuous [0, 1]
