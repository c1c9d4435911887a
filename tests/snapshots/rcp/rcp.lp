\ variables of plugin rcp (declared outside its families)
\ variables: 3 (3 free, 0 fixed)
\ mission: rcp
rcp.arrival: continuous [0, 3]
rcp.gamma[UAV-1]: continuous [0, 38.6666667]
rcp.gamma[UAV-2]: continuous [0, 38.6666667]
