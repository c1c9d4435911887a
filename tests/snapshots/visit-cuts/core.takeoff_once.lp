\ family: core.takeoff_once
\ equations: (2.12)
\ mission: visit-cuts
\ components: takeoff_once
\ rows: 6
core.takeoff_once[UAV-1,0]: +1 core.b_plus[UAV-1,0] -1 core.b_plus[UAV-1,1] <= 0
core.takeoff_once[UAV-1,1]: +1 core.b_plus[UAV-1,1] -1 core.b_plus[UAV-1,2] <= 0
core.takeoff_once[UAV-1,2]: +1 core.b_plus[UAV-1,2] -1 core.b_plus[UAV-1,3] <= 0
core.takeoff_once[UAV-1,3]: +1 core.b_plus[UAV-1,3] -1 core.b_plus[UAV-1,4] <= 0
core.takeoff_once[UAV-1,4]: +1 core.b_plus[UAV-1,4] -1 core.b_plus[UAV-1,5] <= 0
core.takeoff_once[UAV-1,5]: +1 core.b_plus[UAV-1,5] -1 core.b_plus[UAV-1,6] <= 0
