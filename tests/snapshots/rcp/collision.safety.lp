\ family: collision.safety
\ equations: (2.17)
\ mission: rcp
\ components: safety
\ rows: 4
collision.safety[UAV-1,UAV-2,1,z+,1]: +2.576 collision.apart[UAV-1,UAV-2,1,z+] -1 core.z[UAV-1,1] +1 core.z[UAV-2,1] <= 1.576
collision.safety[UAV-1,UAV-2,1,z-,1]: +2.576 collision.apart[UAV-1,UAV-2,1,z-] +1 core.z[UAV-1,1] -1 core.z[UAV-2,1] <= 1.576
collision.safety[UAV-1,UAV-2,2,z+,2]: +2.548 collision.apart[UAV-1,UAV-2,2,z+] -1 core.z[UAV-1,2] +1 core.z[UAV-2,2] <= 1.548
collision.safety[UAV-1,UAV-2,2,z-,2]: +2.548 collision.apart[UAV-1,UAV-2,2,z-] +1 core.z[UAV-1,2] -1 core.z[UAV-2,2] <= 1.548
