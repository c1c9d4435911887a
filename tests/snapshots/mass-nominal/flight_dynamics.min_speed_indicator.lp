\ family: flight_dynamics.min_speed_indicator
\ equations: (2.24)
\ mission: mass-nominal
\ components: min_speed_indicator, min_speed_indicator_le
\ rows: 4
flight_dynamics.min_speed_indicator[UAV-1,1]: +1 core.b[UAV-1,1] +1 core.b[UAV-1,2] -1 flight_dynamics.b_bar[UAV-1,1] <= 2
flight_dynamics.min_speed_indicator[UAV-1,2]: +1 core.b[UAV-1,1] +1 core.b[UAV-1,2] -1 flight_dynamics.b_bar[UAV-1,2] <= 2
flight_dynamics.min_speed_indicator_le[UAV-1,1]: -1 core.b[UAV-1,1] +1 flight_dynamics.b_bar[UAV-1,1] <= 0
flight_dynamics.min_speed_indicator_le[UAV-1,2]: -1 core.b[UAV-1,2] +1 flight_dynamics.b_bar[UAV-1,2] <= 0
