\ variables of plugin collision (declared outside its families)
\ variables: 4 (4 free, 0 fixed)
\ mission: rcp
collision.apart[UAV-1,UAV-2,1,z+]: binary
collision.apart[UAV-1,UAV-2,1,z-]: binary
collision.apart[UAV-1,UAV-2,2,z+]: binary
collision.apart[UAV-1,UAV-2,2,z-]: binary
