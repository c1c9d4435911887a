\ family: flight_dynamics.band_choice
\ equations: (2.21')
\ mission: rcp
\ components: band_choice
\ rows: 8
flight_dynamics.band_choice[UAV-1,0]: +1 core.s[UAV-1,band-3,cruise,0] +1 core.s[UAV-1,band-3,loiter,0] +1 core.s[UAV-1,band-3,military,0] -1 flight_dynamics.b_bar[UAV-1,0] == 0
flight_dynamics.band_choice[UAV-1,1]: +1 core.s[UAV-1,band-3,cruise,1] +1 core.s[UAV-1,band-3,loiter,1] +1 core.s[UAV-1,band-3,military,1] -1 flight_dynamics.b_bar[UAV-1,1] == 0
flight_dynamics.band_choice[UAV-1,2]: +1 core.s[UAV-1,band-3,cruise,2] +1 core.s[UAV-1,band-3,loiter,2] +1 core.s[UAV-1,band-3,military,2] -1 flight_dynamics.b_bar[UAV-1,2] == 0
flight_dynamics.band_choice[UAV-1,3]: +1 core.s[UAV-1,band-3,cruise,3] +1 core.s[UAV-1,band-3,loiter,3] +1 core.s[UAV-1,band-3,military,3] -1 flight_dynamics.b_bar[UAV-1,3] == 0
flight_dynamics.band_choice[UAV-2,0]: +1 core.s[UAV-2,band-3,cruise,0] +1 core.s[UAV-2,band-3,loiter,0] +1 core.s[UAV-2,band-3,military,0] -1 flight_dynamics.b_bar[UAV-2,0] == 0
flight_dynamics.band_choice[UAV-2,1]: +1 core.s[UAV-2,band-3,cruise,1] +1 core.s[UAV-2,band-3,loiter,1] +1 core.s[UAV-2,band-3,military,1] -1 flight_dynamics.b_bar[UAV-2,1] == 0
flight_dynamics.band_choice[UAV-2,2]: +1 core.s[UAV-2,band-3,cruise,2] +1 core.s[UAV-2,band-3,loiter,2] +1 core.s[UAV-2,band-3,military,2] -1 flight_dynamics.b_bar[UAV-2,2] == 0
flight_dynamics.band_choice[UAV-2,3]: +1 core.s[UAV-2,band-3,cruise,3] +1 core.s[UAV-2,band-3,loiter,3] +1 core.s[UAV-2,band-3,military,3] -1 flight_dynamics.b_bar[UAV-2,3] == 0
