\ family: flight_dynamics.band_choice
\ equations: (2.21')
\ mission: mass-nominal
\ components: band_choice
\ rows: 4
flight_dynamics.band_choice[UAV-1,0]: 0 == 0
flight_dynamics.band_choice[UAV-1,1]: +1 core.s[UAV-1,band-1,cruise,1] +1 core.s[UAV-1,band-1,loiter,1] +1 core.s[UAV-1,band-1,military,1] +1 core.s[UAV-1,band-2,cruise,1] +1 core.s[UAV-1,band-2,loiter,1] +1 core.s[UAV-1,band-2,military,1] +1 core.s[UAV-1,band-3,cruise,1] +1 core.s[UAV-1,band-3,loiter,1] +1 core.s[UAV-1,band-3,military,1] +1 core.s[UAV-1,band-4,cruise,1] +1 core.s[UAV-1,band-4,loiter,1] +1 core.s[UAV-1,band-4,military,1] -1 flight_dynamics.b_bar[UAV-1,1] == 0
flight_dynamics.band_choice[UAV-1,2]: +1 core.s[UAV-1,band-1,cruise,2] +1 core.s[UAV-1,band-1,loiter,2] +1 core.s[UAV-1,band-1,military,2] +1 core.s[UAV-1,band-2,cruise,2] +1 core.s[UAV-1,band-2,loiter,2] +1 core.s[UAV-1,band-2,military,2] +1 core.s[UAV-1,band-3,cruise,2] +1 core.s[UAV-1,band-3,loiter,2] +1 core.s[UAV-1,band-3,military,2] +1 core.s[UAV-1,band-4,cruise,2] +1 core.s[UAV-1,band-4,loiter,2] +1 core.s[UAV-1,band-4,military,2] -1 flight_dynamics.b_bar[UAV-1,2] == 0
flight_dynamics.band_choice[UAV-1,3]: 0 == 0
