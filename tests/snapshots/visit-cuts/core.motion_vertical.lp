\ family: core.motion_vertical
\ equations: (2.7)
\ mission: visit-cuts
\ components: motion_vertical
\ rows: 6
core.motion_vertical[UAV-1,0]: -0.1 core.climb[UAV-1,0] +0.1 core.descent[UAV-1,0] -1 core.z[UAV-1,0] +1 core.z[UAV-1,1] == 0
core.motion_vertical[UAV-1,1]: -0.1 core.climb[UAV-1,1] +0.1 core.descent[UAV-1,1] -1 core.z[UAV-1,1] +1 core.z[UAV-1,2] == 0
core.motion_vertical[UAV-1,2]: -0.1 core.climb[UAV-1,2] +0.1 core.descent[UAV-1,2] -1 core.z[UAV-1,2] +1 core.z[UAV-1,3] == 0
core.motion_vertical[UAV-1,3]: -0.1 core.climb[UAV-1,3] +0.1 core.descent[UAV-1,3] -1 core.z[UAV-1,3] +1 core.z[UAV-1,4] == 0
core.motion_vertical[UAV-1,4]: -0.1 core.climb[UAV-1,4] +0.1 core.descent[UAV-1,4] -1 core.z[UAV-1,4] +1 core.z[UAV-1,5] == 0
core.motion_vertical[UAV-1,5]: -0.1 core.climb[UAV-1,5] +0.1 core.descent[UAV-1,5] -1 core.z[UAV-1,5] +1 core.z[UAV-1,6] == 0
