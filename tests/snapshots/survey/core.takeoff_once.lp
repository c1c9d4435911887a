\ family: core.takeoff_once
\ equations: (2.12)
\ mission: survey
\ components: takeoff_once
\ rows: 4
core.takeoff_once[UAV-1,0]: +1 core.b_plus[UAV-1,0] -1 core.b_plus[UAV-1,1] <= 0
core.takeoff_once[UAV-1,1]: +1 core.b_plus[UAV-1,1] -1 core.b_plus[UAV-1,2] <= 0
core.takeoff_once[UAV-1,2]: +1 core.b_plus[UAV-1,2] -1 core.b_plus[UAV-1,3] <= 0
core.takeoff_once[UAV-1,3]: +1 core.b_plus[UAV-1,3] -1 core.b_plus[UAV-1,4] <= 0
