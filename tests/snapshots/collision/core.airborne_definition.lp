\ family: core.airborne_definition
\ equations: (2.10)
\ mission: collision
\ components: airborne_definition
\ rows: 8
core.airborne_definition[UAV-1,0]: -1 core.b_minus[UAV-1,0] -1 core.b_plus[UAV-1,0] == -1
core.airborne_definition[UAV-1,1]: +1 core.b[UAV-1,1] -1 core.b_minus[UAV-1,1] -1 core.b_plus[UAV-1,1] == -1
core.airborne_definition[UAV-1,2]: +1 core.b[UAV-1,2] -1 core.b_minus[UAV-1,2] -1 core.b_plus[UAV-1,2] == -1
core.airborne_definition[UAV-1,3]: -1 core.b_minus[UAV-1,3] -1 core.b_plus[UAV-1,3] == -1
core.airborne_definition[UAV-2,0]: -1 core.b_minus[UAV-2,0] -1 core.b_plus[UAV-2,0] == -1
core.airborne_definition[UAV-2,1]: +1 core.b[UAV-2,1] -1 core.b_minus[UAV-2,1] -1 core.b_plus[UAV-2,1] == -1
core.airborne_definition[UAV-2,2]: +1 core.b[UAV-2,2] -1 core.b_minus[UAV-2,2] -1 core.b_plus[UAV-2,2] == -1
core.airborne_definition[UAV-2,3]: -1 core.b_minus[UAV-2,3] -1 core.b_plus[UAV-2,3] == -1
