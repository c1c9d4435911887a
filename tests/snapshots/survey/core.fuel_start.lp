\ family: core.fuel_start
\ equations: (2.19)
\ mission: survey
\ components: fuel_start
\ rows: 1
core.fuel_start[UAV-1]: +1 core.fuel[UAV-1,0] == 2000
