\ family: rcp.stop_indicator
\ equations: (Sect. 3) b = b̄ = b⁻
\ mission: rcp
\ components: stop_indicator, stop_indicator_bar
\ rows: 16
rcp.stop_indicator[UAV-1,0]: -1 core.b_minus[UAV-1,0] == -1
rcp.stop_indicator[UAV-1,1]: +1 core.b[UAV-1,1] -1 core.b_minus[UAV-1,1] == 0
rcp.stop_indicator[UAV-1,2]: +1 core.b[UAV-1,2] -1 core.b_minus[UAV-1,2] == 0
rcp.stop_indicator[UAV-1,3]: +1 core.b[UAV-1,3] -1 core.b_minus[UAV-1,3] == 0
rcp.stop_indicator[UAV-2,0]: -1 core.b_minus[UAV-2,0] == -1
rcp.stop_indicator[UAV-2,1]: +1 core.b[UAV-2,1] -1 core.b_minus[UAV-2,1] == 0
rcp.stop_indicator[UAV-2,2]: +1 core.b[UAV-2,2] -1 core.b_minus[UAV-2,2] == 0
rcp.stop_indicator[UAV-2,3]: +1 core.b[UAV-2,3] -1 core.b_minus[UAV-2,3] == 0
rcp.stop_indicator_bar[UAV-1,0]: +1 flight_dynamics.b_bar[UAV-1,0] == 1
rcp.stop_indicator_bar[UAV-1,1]: -1 core.b[UAV-1,1] +1 flight_dynamics.b_bar[UAV-1,1] == 0
rcp.stop_indicator_bar[UAV-1,2]: -1 core.b[UAV-1,2] +1 flight_dynamics.b_bar[UAV-1,2] == 0
rcp.stop_indicator_bar[UAV-1,3]: -1 core.b[UAV-1,3] +1 flight_dynamics.b_bar[UAV-1,3] == 0
rcp.stop_indicator_bar[UAV-2,0]: +1 flight_dynamics.b_bar[UAV-2,0] == 1
rcp.stop_indicator_bar[UAV-2,1]: -1 core.b[UAV-2,1] +1 flight_dynamics.b_bar[UAV-2,1] == 0
rcp.stop_indicator_bar[UAV-2,2]: -1 core.b[UAV-2,2] +1 flight_dynamics.b_bar[UAV-2,2] == 0
rcp.stop_indicator_bar[UAV-2,3]: -1 core.b[UAV-2,3] +1 flight_dynamics.b_bar[UAV-2,3] == 0
