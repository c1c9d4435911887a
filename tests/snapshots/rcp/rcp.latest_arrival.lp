\ family: rcp.latest_arrival
\ equations: (Sect. 3) latest arrival
\ mission: rcp
\ components: latest_arrival
\ rows: 2
rcp.latest_arrival[UAV-1]: +1 core.b[UAV-1,1] +1 core.b[UAV-1,2] -1 rcp.arrival <= -1
rcp.latest_arrival[UAV-2]: +1 core.b[UAV-2,1] +1 core.b[UAV-2,2] -1 rcp.arrival <= -1
