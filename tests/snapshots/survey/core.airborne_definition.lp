\ family: core.airborne_definition
\ equations: (2.10)
\ mission: survey
\ components: airborne_definition
\ rows: 5
core.airborne_definition[UAV-1,0]: -1 core.b_minus[UAV-1,0] -1 core.b_plus[UAV-1,0] == -1
core.airborne_definition[UAV-1,1]: +1 core.b[UAV-1,1] -1 core.b_minus[UAV-1,1] -1 core.b_plus[UAV-1,1] == -1
core.airborne_definition[UAV-1,2]: +1 core.b[UAV-1,2] -1 core.b_minus[UAV-1,2] -1 core.b_plus[UAV-1,2] == -1
core.airborne_definition[UAV-1,3]: +1 core.b[UAV-1,3] -1 core.b_minus[UAV-1,3] -1 core.b_plus[UAV-1,3] == -1
core.airborne_definition[UAV-1,4]: -1 core.b_minus[UAV-1,4] -1 core.b_plus[UAV-1,4] == -1
