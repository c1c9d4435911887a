\ family: core.motion_vertical
\ equations: (2.7)
\ mission: survey
\ components: motion_vertical
\ rows: 12
core.motion_vertical[UAV-1,0]: -0.0333333333 core.climb[UAV-1,0] +0.0333333333 core.descent[UAV-1,0] -1 core.z[UAV-1,0] +1 core.z[UAV-1,1] == 0
core.motion_vertical[UAV-1,1]: -0.0333333333 core.climb[UAV-1,1] +0.0333333333 core.descent[UAV-1,1] -1 core.z[UAV-1,1] +1 core.z[UAV-1,2] == 0
core.motion_vertical[UAV-1,2]: -0.0333333333 core.climb[UAV-1,2] +0.0333333333 core.descent[UAV-1,2] -1 core.z[UAV-1,2] +1 core.z[UAV-1,3] == 0
core.motion_vertical[UAV-1,3]: -0.0333333333 core.climb[UAV-1,3] +0.0333333333 core.descent[UAV-1,3] -1 core.z[UAV-1,3] +1 core.z[UAV-1,4] == 0
core.motion_vertical[UAV-1,4]: -0.0333333333 core.climb[UAV-1,4] +0.0333333333 core.descent[UAV-1,4] -1 core.z[UAV-1,4] +1 core.z[UAV-1,5] == 0
core.motion_vertical[UAV-1,5]: -0.0333333333 core.climb[UAV-1,5] +0.0333333333 core.descent[UAV-1,5] -1 core.z[UAV-1,5] +1 core.z[UAV-1,6] == 0
core.motion_vertical[UAV-1,6]: -0.0333333333 core.climb[UAV-1,6] +0.0333333333 core.descent[UAV-1,6] -1 core.z[UAV-1,6] +1 core.z[UAV-1,7] == 0
core.motion_vertical[UAV-1,7]: -0.0333333333 core.climb[UAV-1,7] +0.0333333333 core.descent[UAV-1,7] -1 core.z[UAV-1,7] +1 core.z[UAV-1,8] == 0
core.motion_vertical[UAV-1,8]: -0.0333333333 core.climb[UAV-1,8] +0.0333333333 core.descent[UAV-1,8] -1 core.z[UAV-1,8] +1 core.z[UAV-1,9] == 0
core.motion_vertical[UAV-1,9]: -0.0333333333 core.climb[UAV-1,9] +0.0333333333 core.descent[UAV-1,9] -1 core.z[UAV-1,9] +1 core.z[UAV-1,10] == 0
core.motion_vertical[UAV-1,10]: -0.0333333333 core.climb[UAV-1,10] +0.0333333333 core.descent[UAV-1,10] -1 core.z[UAV-1,10] +1 core.z[UAV-1,11] == 0
core.motion_vertical[UAV-1,11]: -0.0333333333 core.climb[UAV-1,11] +0.0333333333 core.descent[UAV-1,11] -1 core.z[UAV-1,11] +1 core.z[UAV-1,12] == 0
