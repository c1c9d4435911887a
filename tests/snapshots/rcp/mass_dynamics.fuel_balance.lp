\ family: mass_dynamics.fuel_balance
\ equations: (2.20i)–(2.20iv)
\ mission: rcp
\ components: fuel_balance_i, fuel_balance_ii, fuel_balance_iii, fuel_balance_iv
\ rows: 24
mass_dynamics.fuel_balance_i[UAV-1,0]: +0.0666666667 core.climb[UAV-1,0] -1 core.fuel[UAV-1,0] +1 core.fuel[UAV-1,1] +1.596 core.s[UAV-1,band-3,cruise,0] +1.272 core.s[UAV-1,band-3,loiter,0] +3.192 core.s[UAV-1,band-3,military,0] -6.276 flight_dynamics.b_bar[UAV-1,0] <= -6.276
mass_dynamics.fuel_balance_i[UAV-1,1]: +8.196 core.b[UAV-1,1] +0.0666666667 core.climb[UAV-1,1] -1 core.fuel[UAV-1,1] +1 core.fuel[UAV-1,2] +1.596 core.s[UAV-1,band-3,cruise,1] +1.272 core.s[UAV-1,band-3,loiter,1] +3.192 core.s[UAV-1,band-3,military,1] -6.276 flight_dynamics.b_bar[UAV-1,1] <= 1.92
mass_dynamics.fuel_balance_i[UAV-1,2]: +8.196 core.b[UAV-1,2] +0.0666666667 core.climb[UAV-1,2] -1 core.fuel[UAV-1,2] +1 core.fuel[UAV-1,3] +1.596 core.s[UAV-1,band-3,cruise,2] +1.272 core.s[UAV-1,band-3,loiter,2] +3.192 core.s[UAV-1,band-3,military,2] -6.276 flight_dynamics.b_bar[UAV-1,2] <= 1.92
mass_dynamics.fuel_balance_i[UAV-2,0]: +0.0666666667 core.climb[UAV-2,0] -1 core.fuel[UAV-2,0] +1 core.fuel[UAV-2,1] +1.596 core.s[UAV-2,band-3,cruise,0] +1.272 core.s[UAV-2,band-3,loiter,0] +3.192 core.s[UAV-2,band-3,military,0] -6.276 flight_dynamics.b_bar[UAV-2,0] <= -6.276
mass_dynamics.fuel_balance_i[UAV-2,1]: +8.196 core.b[UAV-2,1] +0.0666666667 core.climb[UAV-2,1] -1 core.fuel[UAV-2,1] +1 core.fuel[UAV-2,2] +1.596 core.s[UAV-2,band-3,cruise,1] +1.272 core.s[UAV-2,band-3,loiter,1] +3.192 core.s[UAV-2,band-3,military,1] -6.276 flight_dynamics.b_bar[UAV-2,1] <= 1.92
mass_dynamics.fuel_balance_i[UAV-2,2]: +8.196 core.b[UAV-2,2] +0.0666666667 core.climb[UAV-2,2] -1 core.fuel[UAV-2,2] +1 core.fuel[UAV-2,3] +1.596 core.s[UAV-2,band-3,cruise,2] +1.272 core.s[UAV-2,band-3,loiter,2] +3.192 core.s[UAV-2,band-3,military,2] -6.276 flight_dynamics.b_bar[UAV-2,2] <= 1.92
mass_dynamics.fuel_balance_ii[UAV-1,0]: -0.0666666667 core.climb[UAV-1,0] +1 core.fuel[UAV-1,0] -1 core.fuel[UAV-1,1] -1.596 core.s[UAV-1,band-3,cruise,0] -1.272 core.s[UAV-1,band-3,loiter,0] -3.192 core.s[UAV-1,band-3,military,0] +6.276 flight_dynamics.b_bar[UAV-1,0] <= 6.276
mass_dynamics.fuel_balance_ii[UAV-1,1]: -6.276 core.b[UAV-1,1] -0.0666666667 core.climb[UAV-1,1] +1 core.fuel[UAV-1,1] -1 core.fuel[UAV-1,2] -1.596 core.s[UAV-1,band-3,cruise,1] -1.272 core.s[UAV-1,band-3,loiter,1] -3.192 core.s[UAV-1,band-3,military,1] +6.276 flight_dynamics.b_bar[UAV-1,1] <= 0
mass_dynamics.fuel_balance_ii[UAV-1,2]: -6.276 core.b[UAV-1,2] -0.0666666667 core.climb[UAV-1,2] +1 core.fuel[UAV-1,2] -1 core.fuel[UAV-1,3] -1.596 core.s[UAV-1,band-3,cruise,2] -1.272 core.s[UAV-1,band-3,loiter,2] -3.192 core.s[UAV-1,band-3,military,2] +6.276 flight_dynamics.b_bar[UAV-1,2] <= 0
mass_dynamics.fuel_balance_ii[UAV-2,0]: -0.0666666667 core.climb[UAV-2,0] +1 core.fuel[UAV-2,0] -1 core.fuel[UAV-2,1] -1.596 core.s[UAV-2,band-3,cruise,0] -1.272 core.s[UAV-2,band-3,loiter,0] -3.192 core.s[UAV-2,band-3,military,0] +6.276 flight_dynamics.b_bar[UAV-2,0] <= 6.276
mass_dynamics.fuel_balance_ii[UAV-2,1]: -6.276 core.b[UAV-2,1] -0.0666666667 core.climb[UAV-2,1] +1 core.fuel[UAV-2,1] -1 core.fuel[UAV-2,2] -1.596 core.s[UAV-2,band-3,cruise,1] -1.272 core.s[UAV-2,band-3,loiter,1] -3.192 core.s[UAV-2,band-3,military,1] +6.276 flight_dynamics.b_bar[UAV-2,1] <= 0
mass_dynamics.fuel_balance_ii[UAV-2,2]: -6.276 core.b[UAV-2,2] -0.0666666667 core.climb[UAV-2,2] +1 core.fuel[UAV-2,2] -1 core.fuel[UAV-2,3] -1.596 core.s[UAV-2,band-3,cruise,2] -1.272 core.s[UAV-2,band-3,loiter,2] -3.192 core.s[UAV-2,band-3,military,2] +6.276 flight_dynamics.b_bar[UAV-2,2] <= 0
mass_dynamics.fuel_balance_iii[UAV-1,0]: -1 core.fuel[UAV-1,0] +1 core.fuel[UAV-1,1] <= 0
mass_dynamics.fuel_balance_iii[UAV-1,1]: -1 core.fuel[UAV-1,1] +1 core.fuel[UAV-1,2] <= 0
mass_dynamics.fuel_balance_iii[UAV-1,2]: -1 core.fuel[UAV-1,2] +1 core.fuel[UAV-1,3] <= 0
mass_dynamics.fuel_balance_iii[UAV-2,0]: -1 core.fuel[UAV-2,0] +1 core.fuel[UAV-2,1] <= 0
mass_dynamics.fuel_balance_iii[UAV-2,1]: -1 core.fuel[UAV-2,1] +1 core.fuel[UAV-2,2] <= 0
mass_dynamics.fuel_balance_iii[UAV-2,2]: -1 core.fuel[UAV-2,2] +1 core.fuel[UAV-2,3] <= 0
mass_dynamics.fuel_balance_iv[UAV-1,0]: +1 core.fuel[UAV-1,0] -1 core.fuel[UAV-1,1] <= 14.472
mass_dynamics.fuel_balance_iv[UAV-1,1]: -14.472 core.b[UAV-1,1] +1 core.fuel[UAV-1,1] -1 core.fuel[UAV-1,2] <= 0
mass_dynamics.fuel_balance_iv[UAV-1,2]: -14.472 core.b[UAV-1,2] +1 core.fuel[UAV-1,2] -1 core.fuel[UAV-1,3] <= 0
mass_dynamics.fuel_balance_iv[UAV-2,0]: +1 core.fuel[UAV-2,0] -1 core.fuel[UAV-2,1] <= 14.472
mass_dynamics.fuel_balance_iv[UAV-2,1]: -14.472 core.b[UAV-2,1] +1 core.fuel[UAV-2,1] -1 core.fuel[UAV-2,2] <= 0
mass_dynamics.fuel_balance_iv[UAV-2,2]: -14.472 core.b[UAV-2,2] +1 core.fuel[UAV-2,2] -1 core.fuel[UAV-2,3] <= 0
