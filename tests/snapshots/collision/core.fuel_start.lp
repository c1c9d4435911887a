\ family: core.fuel_start
\ equations: (2.19)
\ mission: collision
\ components: fuel_start
\ rows: 2
core.fuel_start[UAV-1]: +1 core.fuel[UAV-1,0] == 2000
core.fuel_start[UAV-2]: +1 core.fuel[UAV-2,0] == 150
