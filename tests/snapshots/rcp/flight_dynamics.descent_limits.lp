\ family: flight_dynamics.descent_limits
\ equations: (2.25)
\ mission: rcp
\ components: descent_limits
\ rows: 6
flight_dynamics.descent_limits[UAV-1,0]: +1 core.descent[UAV-1,0] -86.4 core.s[UAV-1,band-3,cruise,0] -28.8 core.s[UAV-1,band-3,loiter,0] -86.4 core.s[UAV-1,band-3,military,0] +86.4 flight_dynamics.b_bar[UAV-1,0] <= 86.4
flight_dynamics.descent_limits[UAV-1,1]: -86.4 core.b[UAV-1,1] +1 core.descent[UAV-1,1] -86.4 core.s[UAV-1,band-3,cruise,1] -28.8 core.s[UAV-1,band-3,loiter,1] -86.4 core.s[UAV-1,band-3,military,1] +86.4 flight_dynamics.b_bar[UAV-1,1] <= 0
flight_dynamics.descent_limits[UAV-1,2]: -86.4 core.b[UAV-1,2] +1 core.descent[UAV-1,2] -86.4 core.s[UAV-1,band-3,cruise,2] -28.8 core.s[UAV-1,band-3,loiter,2] -86.4 core.s[UAV-1,band-3,military,2] +86.4 flight_dynamics.b_bar[UAV-1,2] <= 0
flight_dynamics.descent_limits[UAV-2,0]: +1 core.descent[UAV-2,0] -86.4 core.s[UAV-2,band-3,cruise,0] -28.8 core.s[UAV-2,band-3,loiter,0] -86.4 core.s[UAV-2,band-3,military,0] +86.4 flight_dynamics.b_bar[UAV-2,0] <= 86.4
flight_dynamics.descent_limits[UAV-2,1]: -86.4 core.b[UAV-2,1] +1 core.descent[UAV-2,1] -86.4 core.s[UAV-2,band-3,cruise,1] -28.8 core.s[UAV-2,band-3,loiter,1] -86.4 core.s[UAV-2,band-3,military,1] +86.4 flight_dynamics.b_bar[UAV-2,1] <= 0
flight_dynamics.descent_limits[UAV-2,2]: -86.4 core.b[UAV-2,2] +1 core.descent[UAV-2,2] -86.4 core.s[UAV-2,band-3,cruise,2] -28.8 core.s[UAV-2,band-3,loiter,2] -86.4 core.s[UAV-2,band-3,military,2] +86.4 flight_dynamics.b_bar[UAV-2,2] <= 0
