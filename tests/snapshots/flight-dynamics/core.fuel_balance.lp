\ family: core.fuel_balance
\ equations: (2.20)
\ mission: flight-dynamics
\ components: fuel_balance
\ rows: 8
core.fuel_balance[UAV-1,0]: +0.166666667 core.climb[UAV-1,0] -1 core.fuel[UAV-1,0] +1 core.fuel[UAV-1,1] == 0
core.fuel_balance[UAV-1,1]: +0.166666667 core.climb[UAV-1,1] -1 core.fuel[UAV-1,1] +1 core.fuel[UAV-1,2] == 0
core.fuel_balance[UAV-1,2]: +15.69 core.b[UAV-1,1] +0.166666667 core.climb[UAV-1,2] -1 core.fuel[UAV-1,2] +1 core.fuel[UAV-1,3] +3.99 core.s[UAV-1,high,cruise,1] +3.18 core.s[UAV-1,high,loiter,1] +7.98 core.s[UAV-1,high,military,1] +7.8 core.s[UAV-1,low,cruise,1] +6.24 core.s[UAV-1,low,loiter,1] +15.69 core.s[UAV-1,low,military,1] -15.69 flight_dynamics.b_bar[UAV-1,1] == 0
core.fuel_balance[UAV-1,3]: +15.69 core.b[UAV-1,1] +0.166666667 core.climb[UAV-1,3] -1 core.fuel[UAV-1,3] +1 core.fuel[UAV-1,4] +3.99 core.s[UAV-1,high,cruise,1] +3.18 core.s[UAV-1,high,loiter,1] +7.98 core.s[UAV-1,high,military,1] +7.8 core.s[UAV-1,low,cruise,1] +6.24 core.s[UAV-1,low,loiter,1] +15.69 core.s[UAV-1,low,military,1] -15.69 flight_dynamics.b_bar[UAV-1,1] == 0
core.fuel_balance[UAV-1,4]: +15.69 core.b[UAV-1,2] +0.166666667 core.climb[UAV-1,4] -1 core.fuel[UAV-1,4] +1 core.fuel[UAV-1,5] +3.99 core.s[UAV-1,high,cruise,2] +3.18 core.s[UAV-1,high,loiter,2] +7.98 core.s[UAV-1,high,military,2] +7.8 core.s[UAV-1,low,cruise,2] +6.24 core.s[UAV-1,low,loiter,2] +15.69 core.s[UAV-1,low,military,2] -15.69 flight_dynamics.b_bar[UAV-1,2] == 0
core.fuel_balance[UAV-1,5]: +15.69 core.b[UAV-1,2] +0.166666667 core.climb[UAV-1,5] -1 core.fuel[UAV-1,5] +1 core.fuel[UAV-1,6] +3.99 core.s[UAV-1,high,cruise,2] +3.18 core.s[UAV-1,high,loiter,2] +7.98 core.s[UAV-1,high,military,2] +7.8 core.s[UAV-1,low,cruise,2] +6.24 core.s[UAV-1,low,loiter,2] +15.69 core.s[UAV-1,low,military,2] -15.69 flight_dynamics.b_bar[UAV-1,2] == 0
core.fuel_balance[UAV-1,6]: +15.69 core.b[UAV-1,3] +0.166666667 core.climb[UAV-1,6] -1 core.fuel[UAV-1,6] +1 core.fuel[UAV-1,7] +3.99 core.s[UAV-1,high,cruise,3] +3.18 core.s[UAV-1,high,loiter,3] +7.98 core.s[UAV-1,high,military,3] +7.8 core.s[UAV-1,low,cruise,3] +6.24 core.s[UAV-1,low,loiter,3] +15.69 core.s[UAV-1,low,military,3] -15.69 flight_dynamics.b_bar[UAV-1,3] == 0
core.fuel_balance[UAV-1,7]: +15.69 core.b[UAV-1,3] +0.166666667 core.climb[UAV-1,7] -1 core.fuel[UAV-1,7] +1 core.fuel[UAV-1,8] +3.99 core.s[UAV-1,high,cruise,3] +3.18 core.s[UAV-1,high,loiter,3] +7.98 core.s[UAV-1,high,military,3] +7.8 core.s[UAV-1,low,cruise,3] +6.24 core.s[UAV-1,low,loiter,3] +15.69 core.s[UAV-1,low,military,3] -15.69 flight_dynamics.b_bar[UAV-1,3] == 0
