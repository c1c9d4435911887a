\ variables of plugin flight_dynamics (declared outside its families)
\ variables: 4 (2 free, 2 fixed)
\ mission: mass-nominal
flight_dynamics.b_bar[UAV-1,0]: fixed 0 (continuous)
flight_dynamics.b_bar[UAV-1,1]: continuous [0, 1]
flight_dynamics.b_bar[UAV-1,2]: continuous [0, 1]
flight_dynamics.b_bar[UAV-1,3]: fixed 0 (continuous)
