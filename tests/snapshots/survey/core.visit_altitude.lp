\ family: core.visit_altitude
\ equations: (2.13) survey altitude (ours)
\ mission: survey
\ components: visit_altitude_low, visit_altitude_high
\ rows: 6
core.visit_altitude_high[UAV-1,BRIDGE,1,3]: +0.38 core.d[UAV-1,BRIDGE,1] +1 core.z[UAV-1,3] <= 2.88
core.visit_altitude_high[UAV-1,BRIDGE,2,6]: +3.26 core.d[UAV-1,BRIDGE,2] +1 core.z[UAV-1,6] <= 5.76
core.visit_altitude_high[UAV-1,BRIDGE,3,9]: +3.5 core.d[UAV-1,BRIDGE,3] +1 core.z[UAV-1,9] <= 6
core.visit_altitude_low[UAV-1,BRIDGE,1,3]: +1.5 core.d[UAV-1,BRIDGE,1] -1 core.z[UAV-1,3] <= 0
core.visit_altitude_low[UAV-1,BRIDGE,2,6]: +1.5 core.d[UAV-1,BRIDGE,2] -1 core.z[UAV-1,6] <= 0
core.visit_altitude_low[UAV-1,BRIDGE,3,9]: +1.5 core.d[UAV-1,BRIDGE,3] -1 core.z[UAV-1,9] <= 0
