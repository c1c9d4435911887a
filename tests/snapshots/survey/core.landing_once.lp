\ family: core.landing_once
\ equations: (2.11)
\ mission: survey
\ components: landing_once
\ rows: 4
core.landing_once[UAV-1,0]: -1 core.b_minus[UAV-1,0] +1 core.b_minus[UAV-1,1] <= 0
core.landing_once[UAV-1,1]: -1 core.b_minus[UAV-1,1] +1 core.b_minus[UAV-1,2] <= 0
core.landing_once[UAV-1,2]: -1 core.b_minus[UAV-1,2] +1 core.b_minus[UAV-1,3] <= 0
core.landing_once[UAV-1,3]: -1 core.b_minus[UAV-1,3] +1 core.b_minus[UAV-1,4] <= 0
