\ family: core.motion_vertical
\ equations: (2.7)
\ mission: rcp
\ components: motion_vertical
\ rows: 6
core.motion_vertical[UAV-1,0]: -0.02 core.climb[UAV-1,0] +0.02 core.descent[UAV-1,0] -1 core.z[UAV-1,0] +1 core.z[UAV-1,1] == 0
core.motion_vertical[UAV-1,1]: -0.02 core.climb[UAV-1,1] +0.02 core.descent[UAV-1,1] -1 core.z[UAV-1,1] +1 core.z[UAV-1,2] == 0
core.motion_vertical[UAV-1,2]: -0.02 core.climb[UAV-1,2] +0.02 core.descent[UAV-1,2] -1 core.z[UAV-1,2] +1 core.z[UAV-1,3] == 0
core.motion_vertical[UAV-2,0]: -0.02 core.climb[UAV-2,0] +0.02 core.descent[UAV-2,0] -1 core.z[UAV-2,0] +1 core.z[UAV-2,1] == 0
core.motion_vertical[UAV-2,1]: -0.02 core.climb[UAV-2,1] +0.02 core.descent[UAV-2,1] -1 core.z[UAV-2,1] +1 core.z[UAV-2,2] == 0
core.motion_vertical[UAV-2,2]: -0.02 core.climb[UAV-2,2] +0.02 core.descent[UAV-2,2] -1 core.z[UAV-2,2] +1 core.z[UAV-2,3] == 0
