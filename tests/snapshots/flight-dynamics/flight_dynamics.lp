\ variables of plugin flight_dynamics (declared outside its families)
\ variables: 5 (3 free, 2 fixed)
\ mission: flight-dynamics
flight_dynamics.b_bar[UAV-1,0]: fixed 0 (continuous)
flight_dynamics.b_bar[UAV-1,1]: continuous [0, 1]
flight_dynamics.b_bar[UAV-1,2]: continuous [0, 1]
flight_dynamics.b_bar[UAV-1,3]: continuous [0, 1]
flight_dynamics.b_bar[UAV-1,4]: fixed 0 (continuous)
