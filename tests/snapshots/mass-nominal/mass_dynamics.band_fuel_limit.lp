\ family: mass_dynamics.band_fuel_limit
\ equations: (2.28) valid inequality
\ mission: mass-nominal
\ components: band_fuel_limit
\ rows: 4
mass_dynamics.band_fuel_limit[UAV-1,2]: +1 core.fuel[UAV-1,2] +94.6009953 core.s[UAV-1,band-1,cruise,1] +1226.96188 core.s[UAV-1,band-1,military,1] +94.6009953 core.s[UAV-1,band-2,cruise,1] +1226.96188 core.s[UAV-1,band-2,military,1] +94.6009953 core.s[UAV-1,band-3,cruise,1] +1226.96188 core.s[UAV-1,band-3,military,1] +94.6009953 core.s[UAV-1,band-4,cruise,1] +1226.96188 core.s[UAV-1,band-4,military,1] <= 2000
mass_dynamics.band_fuel_limit[UAV-1,3]: +1 core.fuel[UAV-1,3] +94.6009953 core.s[UAV-1,band-1,cruise,1] +1226.96188 core.s[UAV-1,band-1,military,1] +94.6009953 core.s[UAV-1,band-2,cruise,1] +1226.96188 core.s[UAV-1,band-2,military,1] +94.6009953 core.s[UAV-1,band-3,cruise,1] +1226.96188 core.s[UAV-1,band-3,military,1] +94.6009953 core.s[UAV-1,band-4,cruise,1] +1226.96188 core.s[UAV-1,band-4,military,1] <= 2000
mass_dynamics.band_fuel_limit[UAV-1,4]: +1 core.fuel[UAV-1,4] +94.6009953 core.s[UAV-1,band-1,cruise,2] +1226.96188 core.s[UAV-1,band-1,military,2] +94.6009953 core.s[UAV-1,band-2,cruise,2] +1226.96188 core.s[UAV-1,band-2,military,2] +94.6009953 core.s[UAV-1,band-3,cruise,2] +1226.96188 core.s[UAV-1,band-3,military,2] +94.6009953 core.s[UAV-1,band-4,cruise,2] +1226.96188 core.s[UAV-1,band-4,military,2] <= 2000
mass_dynamics.band_fuel_limit[UAV-1,5]: +1 core.fuel[UAV-1,5] +94.6009953 core.s[UAV-1,band-1,cruise,2] +1226.96188 core.s[UAV-1,band-1,military,2] +94.6009953 core.s[UAV-1,band-2,cruise,2] +1226.96188 core.s[UAV-1,band-2,military,2] +94.6009953 core.s[UAV-1,band-3,cruise,2] +1226.96188 core.s[UAV-1,band-3,military,2] +94.6009953 core.s[UAV-1,band-4,cruise,2] +1226.96188 core.s[UAV-1,band-4,military,2] <= 2000
