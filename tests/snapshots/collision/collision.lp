\ variables of plugin collision (declared outside its families)
\ variables: 11 (11 free, 0 fixed)
\ mission: collision
collision.apart[UAV-1,UAV-2,1,x+]: binary
collision.apart[UAV-1,UAV-2,1,x-]: binary
collision.apart[UAV-1,UAV-2,1,y+]: binary
collision.apart[UAV-1,UAV-2,1,y-]: binary
collision.apart[UAV-1,UAV-2,1,z+]: binary
collision.apart[UAV-1,UAV-2,1,z-]: binary
collision.apart[UAV-1,UAV-2,2,x+]: binary
collision.apart[UAV-1,UAV-2,2,x-]: binary
collision.apart[UAV-1,UAV-2,2,y-]: binary
collision.apart[UAV-1,UAV-2,2,z+]: binary
collision.apart[UAV-1,UAV-2,2,z-]: binary
