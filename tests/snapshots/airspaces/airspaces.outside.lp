\ family: airspaces.outside
\ equations: (2.16')
\ mission: airspaces
\ components: outside
\ rows: 3
airspaces.outside[UAV-1,Q1,0]: +1 airspaces.side[UAV-1,Q1,0,1] >= 1
airspaces.outside[UAV-1,Q1,1]: +1 airspaces.side[UAV-1,Q1,1,0] +1 airspaces.side[UAV-1,Q1,1,1] +1 airspaces.side[UAV-1,Q1,1,2] +1 airspaces.side[UAV-1,Q1,1,3] >= 1
airspaces.outside[UAV-1,Q1,2]: +1 airspaces.side[UAV-1,Q1,2,1] >= 1
