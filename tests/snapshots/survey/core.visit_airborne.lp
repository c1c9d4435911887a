\ family: core.visit_airborne
\ equations: (2.13) valid inequality
\ mission: survey
\ components: visit_airborne
\ rows: 8
core.visit_airborne[UAV-1,BRIDGE,0]: +1 core.d[UAV-1,BRIDGE,1] <= 0
core.visit_airborne[UAV-1,BRIDGE,1]: -1 core.b[UAV-1,1] +1 core.d[UAV-1,BRIDGE,1] +1 core.d[UAV-1,BRIDGE,2] <= 0
core.visit_airborne[UAV-1,BRIDGE,2]: -1 core.b[UAV-1,2] +1 core.d[UAV-1,BRIDGE,2] +1 core.d[UAV-1,BRIDGE,3] <= 0
core.visit_airborne[UAV-1,BRIDGE,3]: -1 core.b[UAV-1,3] +1 core.d[UAV-1,BRIDGE,3] <= 0
core.visit_airborne[UAV-1,DAM,0]: +1 core.d[UAV-1,DAM,1] <= 0
core.visit_airborne[UAV-1,DAM,1]: -1 core.b[UAV-1,1] +1 core.d[UAV-1,DAM,1] +1 core.d[UAV-1,DAM,2] <= 0
core.visit_airborne[UAV-1,DAM,2]: -1 core.b[UAV-1,2] +1 core.d[UAV-1,DAM,2] +1 core.d[UAV-1,DAM,3] <= 0
core.visit_airborne[UAV-1,DAM,3]: -1 core.b[UAV-1,3] +1 core.d[UAV-1,DAM,3] <= 0
