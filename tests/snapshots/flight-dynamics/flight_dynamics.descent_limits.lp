\ family: flight_dynamics.descent_limits
\ equations: (2.25)
\ mission: flight-dynamics
\ components: descent_limits
\ rows: 6
flight_dynamics.descent_limits[UAV-1,2]: -86.4 core.b[UAV-1,1] +1 core.descent[UAV-1,2] -86.4 core.s[UAV-1,high,cruise,1] -28.8 core.s[UAV-1,high,loiter,1] -86.4 core.s[UAV-1,high,military,1] -86.4 core.s[UAV-1,low,cruise,1] -28.8 core.s[UAV-1,low,loiter,1] -86.4 core.s[UAV-1,low,military,1] +86.4 flight_dynamics.b_bar[UAV-1,1] <= 0
flight_dynamics.descent_limits[UAV-1,3]: -86.4 core.b[UAV-1,1] +1 core.descent[UAV-1,3] -86.4 core.s[UAV-1,high,cruise,1] -28.8 core.s[UAV-1,high,loiter,1] -86.4 core.s[UAV-1,high,military,1] -86.4 core.s[UAV-1,low,cruise,1] -28.8 core.s[UAV-1,low,loiter,1] -86.4 core.s[UAV-1,low,military,1] +86.4 flight_dynamics.b_bar[UAV-1,1] <= 0
flight_dynamics.descent_limits[UAV-1,4]: -86.4 core.b[UAV-1,2] +1 core.descent[UAV-1,4] -86.4 core.s[UAV-1,high,cruise,2] -28.8 core.s[UAV-1,high,loiter,2] -86.4 core.s[UAV-1,high,military,2] -86.4 core.s[UAV-1,low,cruise,2] -28.8 core.s[UAV-1,low,loiter,2] -86.4 core.s[UAV-1,low,military,2] +86.4 flight_dynamics.b_bar[UAV-1,2] <= 0
flight_dynamics.descent_limits[UAV-1,5]: -86.4 core.b[UAV-1,2] +1 core.descent[UAV-1,5] -86.4 core.s[UAV-1,high,cruise,2] -28.8 core.s[UAV-1,high,loiter,2] -86.4 core.s[UAV-1,high,military,2] -86.4 core.s[UAV-1,low,cruise,2] -28.8 core.s[UAV-1,low,loiter,2] -86.4 core.s[UAV-1,low,military,2] +86.4 flight_dynamics.b_bar[UAV-1,2] <= 0
flight_dynamics.descent_limits[UAV-1,6]: -86.4 core.b[UAV-1,3] +1 core.descent[UAV-1,6] -86.4 core.s[UAV-1,high,cruise,3] -28.8 core.s[UAV-1,high,loiter,3] -86.4 core.s[UAV-1,high,military,3] -86.4 core.s[UAV-1,low,cruise,3] -28.8 core.s[UAV-1,low,loiter,3] -86.4 core.s[UAV-1,low,military,3] +86.4 flight_dynamics.b_bar[UAV-1,3] <= 0
flight_dynamics.descent_limits[UAV-1,7]: -86.4 core.b[UAV-1,3] +1 core.descent[UAV-1,7] -86.4 core.s[UAV-1,high,cruise,3] -28.8 core.s[UAV-1,high,loiter,3] -86.4 core.s[UAV-1,high,military,3] -86.4 core.s[UAV-1,low,cruise,3] -28.8 core.s[UAV-1,low,loiter,3] -86.4 core.s[UAV-1,low,military,3] +86.4 flight_dynamics.b_bar[UAV-1,3] <= 0
