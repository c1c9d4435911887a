\ variables of plugin airspaces (declared outside its families)
\ variables: 6 (6 free, 0 fixed)
\ mission: airspaces
airspaces.side[UAV-1,Q1,0,1]: binary
airspaces.side[UAV-1,Q1,1,0]: binary
airspaces.side[UAV-1,Q1,1,1]: binary
airspaces.side[UAV-1,Q1,1,2]: binary
airspaces.side[UAV-1,Q1,1,3]: binary
airspaces.side[UAV-1,Q1,2,1]: binary
