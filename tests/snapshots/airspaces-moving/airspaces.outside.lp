\ family: airspaces.outside
\ equations: (2.16')
\ mission: airspaces-moving
\ components: outside
\ rows: 3
airspaces.outside[UAV-1,closed-early,1]: +1 airspaces.side[UAV-1,closed-early,1,0] +1 airspaces.side[UAV-1,closed-early,1,1] +1 airspaces.side[UAV-1,closed-early,1,2] +1 airspaces.side[UAV-1,closed-early,1,3] +1 airspaces.side[UAV-1,closed-early,1,5] >= 1
airspaces.outside[UAV-1,drifting,1]: +1 airspaces.side[UAV-1,drifting,1,0] +1 airspaces.side[UAV-1,drifting,1,2] +1 airspaces.side[UAV-1,drifting,1,4] >= 1
airspaces.outside[UAV-1,drifting,2]: +1 airspaces.side[UAV-1,drifting,2,0] +1 airspaces.side[UAV-1,drifting,2,2] +1 airspaces.side[UAV-1,drifting,2,4] >= 1
