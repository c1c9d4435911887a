\ family: collision.separated
\ equations: (2.18)
\ mission: rcp
\ components: separated
\ rows: 2
collision.separated[UAV-1,UAV-2,1]: -1 collision.apart[UAV-1,UAV-2,1,z+] -1 collision.apart[UAV-1,UAV-2,1,z-] +1 core.b[UAV-1,1] +1 core.b[UAV-2,1] <= 1
collision.separated[UAV-1,UAV-2,2]: -1 collision.apart[UAV-1,UAV-2,2,z+] -1 collision.apart[UAV-1,UAV-2,2,z-] +1 core.b[UAV-1,2] +1 core.b[UAV-2,2] <= 1
