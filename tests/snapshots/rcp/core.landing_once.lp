\ family: core.landing_once
\ equations: (2.11)
\ mission: rcp
\ components: landing_once
\ rows: 6
core.landing_once[UAV-1,0]: -1 core.b_minus[UAV-1,0] +1 core.b_minus[UAV-1,1] <= 0
core.landing_once[UAV-1,1]: -1 core.b_minus[UAV-1,1] +1 core.b_minus[UAV-1,2] <= 0
core.landing_once[UAV-1,2]: -1 core.b_minus[UAV-1,2] +1 core.b_minus[UAV-1,3] <= 0
core.landing_once[UAV-2,0]: -1 core.b_minus[UAV-2,0] +1 core.b_minus[UAV-2,1] <= 0
core.landing_once[UAV-2,1]: -1 core.b_minus[UAV-2,1] +1 core.b_minus[UAV-2,2] <= 0
core.landing_once[UAV-2,2]: -1 core.b_minus[UAV-2,2] +1 core.b_minus[UAV-2,3] <= 0
