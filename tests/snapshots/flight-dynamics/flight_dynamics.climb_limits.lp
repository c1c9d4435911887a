\ family: flight_dynamics.climb_limits
\ equations: (2.26)
\ mission: flight-dynamics
\ components: climb_limits
\ rows: 8
flight_dynamics.climb_limits[UAV-1,0]: +1 core.climb[UAV-1,0] <= 28.8
flight_dynamics.climb_limits[UAV-1,1]: +1 core.climb[UAV-1,1] <= 28.8
flight_dynamics.climb_limits[UAV-1,2]: +1 core.climb[UAV-1,2] +14.4 core.s[UAV-1,high,cruise,1] +10.8 core.s[UAV-1,high,loiter,1] +18 core.s[UAV-1,high,military,1] +7.2 core.s[UAV-1,low,cruise,1] +14.4 core.s[UAV-1,low,military,1] <= 28.8
flight_dynamics.climb_limits[UAV-1,3]: +1 core.climb[UAV-1,3] +14.4 core.s[UAV-1,high,cruise,1] +10.8 core.s[UAV-1,high,loiter,1] +18 core.s[UAV-1,high,military,1] +7.2 core.s[UAV-1,low,cruise,1] +14.4 core.s[UAV-1,low,military,1] <= 28.8
flight_dynamics.climb_limits[UAV-1,4]: +1 core.climb[UAV-1,4] +14.4 core.s[UAV-1,high,cruise,2] +10.8 core.s[UAV-1,high,loiter,2] +18 core.s[UAV-1,high,military,2] +7.2 core.s[UAV-1,low,cruise,2] +14.4 core.s[UAV-1,low,military,2] <= 28.8
flight_dynamics.climb_limits[UAV-1,5]: +1 core.climb[UAV-1,5] +14.4 core.s[UAV-1,high,cruise,2] +10.8 core.s[UAV-1,high,loiter,2] +18 core.s[UAV-1,high,military,2] +7.2 core.s[UAV-1,low,cruise,2] +14.4 core.s[UAV-1,low,military,2] <= 28.8
flight_dynamics.climb_limits[UAV-1,6]: +1 core.climb[UAV-1,6] +14.4 core.s[UAV-1,high,cruise,3] +10.8 core.s[UAV-1,high,loiter,3] +18 core.s[UAV-1,high,military,3] +7.2 core.s[UAV-1,low,cruise,3] +14.4 core.s[UAV-1,low,military,3] <= 28.8
flight_dynamics.climb_limits[UAV-1,7]: +1 core.climb[UAV-1,7] +14.4 core.s[UAV-1,high,cruise,3] +10.8 core.s[UAV-1,high,loiter,3] +18 core.s[UAV-1,high,military,3] +7.2 core.s[UAV-1,low,cruise,3] +14.4 core.s[UAV-1,low,military,3] <= 28.8
