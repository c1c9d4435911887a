\ family: core.visit_once
\ equations: (2.14)
\ mission: survey
\ components: visit_once
\ rows: 2
core.visit_once[BRIDGE]: +1 core.d[UAV-1,BRIDGE,1] +1 core.d[UAV-1,BRIDGE,2] +1 core.d[UAV-1,BRIDGE,3] <= 1
core.visit_once[DAM]: +1 core.d[UAV-1,DAM,1] +1 core.d[UAV-1,DAM,2] +1 core.d[UAV-1,DAM,3] <= 1
