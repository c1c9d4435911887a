\ variables of plugin airspaces (declared outside its families)
\ variables: 11 (11 free, 0 fixed)
\ mission: airspaces-moving
airspaces.side[UAV-1,closed-early,1,0]: binary
airspaces.side[UAV-1,closed-early,1,1]: binary
airspaces.side[UAV-1,closed-early,1,2]: binary
airspaces.side[UAV-1,closed-early,1,3]: binary
airspaces.side[UAV-1,closed-early,1,5]: binary
airspaces.side[UAV-1,drifting,1,0]: binary
airspaces.side[UAV-1,drifting,1,2]: binary
airspaces.side[UAV-1,drifting,1,4]: binary
airspaces.side[UAV-1,drifting,2,0]: binary
airspaces.side[UAV-1,drifting,2,2]: binary
airspaces.side[UAV-1,drifting,2,4]: binary
