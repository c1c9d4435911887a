\ family: flight_dynamics.band_choice
\ equations: (2.21')
\ mission: flight-dynamics
\ components: band_choice
\ rows: 5
flight_dynamics.band_choice[UAV-1,0]: 0 == 0
flight_dynamics.band_choice[UAV-1,1]: +1 core.s[UAV-1,high,cruise,1] +1 core.s[UAV-1,high,loiter,1] +1 core.s[UAV-1,high,military,1] +1 core.s[UAV-1,low,cruise,1] +1 core.s[UAV-1,low,loiter,1] +1 core.s[UAV-1,low,military,1] -1 flight_dynamics.b_bar[UAV-1,1] == 0
flight_dynamics.band_choice[UAV-1,2]: +1 core.s[UAV-1,high,cruise,2] +1 core.s[UAV-1,high,loiter,2] +1 core.s[UAV-1,high,military,2] +1 core.s[UAV-1,low,cruise,2] +1 core.s[UAV-1,low,loiter,2] +1 core.s[UAV-1,low,military,2] -1 flight_dynamics.b_bar[UAV-1,2] == 0
flight_dynamics.band_choice[UAV-1,3]: +1 core.s[UAV-1,high,cruise,3] +1 core.s[UAV-1,high,loiter,3] +1 core.s[UAV-1,high,military,3] +1 core.s[UAV-1,low,cruise,3] +1 core.s[UAV-1,low,loiter,3] +1 core.s[UAV-1,low,military,3] -1 flight_dynamics.b_bar[UAV-1,3] == 0
flight_dynamics.band_choice[UAV-1,4]: 0 == 0
