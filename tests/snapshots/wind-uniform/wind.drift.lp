\ family: wind.drift
\ equations: (2.5), (2.5'), (12), (2.34)
\ mission: wind-uniform
\ components: drift
\ rows: 8
wind.drift[UAV-1,2,0]: -20 core.b[UAV-1,1] +1 wind.drift_x[UAV-1,2] == 0
wind.drift[UAV-1,2,1]: +1 wind.drift_y[UAV-1,2] == 0
wind.drift[UAV-1,3,0]: -15 core.b[UAV-1,1] +1 wind.drift_x[UAV-1,3] == 0
wind.drift[UAV-1,3,1]: -5 core.b[UAV-1,1] +1 wind.drift_y[UAV-1,3] == 0
wind.drift[UAV-1,4,0]: -10 core.b[UAV-1,2] +1 wind.drift_x[UAV-1,4] == 0
wind.drift[UAV-1,4,1]: -10 core.b[UAV-1,2] +1 wind.drift_y[UAV-1,4] == 0
wind.drift[UAV-1,5,0]: -20 core.b[UAV-1,2] +1 wind.drift_x[UAV-1,5] == 0
wind.drift[UAV-1,5,1]: -5 core.b[UAV-1,2] +1 wind.drift_y[UAV-1,5] == 0
