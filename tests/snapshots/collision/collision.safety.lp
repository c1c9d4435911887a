\ family: collision.safety
\ equations: (2.17)
\ mission: collision
\ components: safety
\ rows: 22
collision.safety[UAV-1,UAV-2,1,x+,2]: +39.66 collision.apart[UAV-1,UAV-2,1,x+] -1 core.x[UAV-1,2] +1 core.x[UAV-2,2] <= 30.4
collision.safety[UAV-1,UAV-2,1,x+,3]: +49.86 collision.apart[UAV-1,UAV-2,1,x+] -1 core.x[UAV-1,3] +1 core.x[UAV-2,3] <= 40.6
collision.safety[UAV-1,UAV-2,1,x-,2]: +42.46 collision.apart[UAV-1,UAV-2,1,x-] +1 core.x[UAV-1,2] -1 core.x[UAV-2,2] <= 33.2
collision.safety[UAV-1,UAV-2,1,x-,3]: +54.06 collision.apart[UAV-1,UAV-2,1,x-] +1 core.x[UAV-1,3] -1 core.x[UAV-2,3] <= 44.8
collision.safety[UAV-1,UAV-2,1,y+,2]: +59.66 collision.apart[UAV-1,UAV-2,1,y+] -1 core.y[UAV-1,2] +1 core.y[UAV-2,2] <= 50.4
collision.safety[UAV-1,UAV-2,1,y+,3]: +69.26 collision.apart[UAV-1,UAV-2,1,y+] -1 core.y[UAV-1,3] +1 core.y[UAV-2,3] <= 60
collision.safety[UAV-1,UAV-2,1,y-,2]: +32.86 collision.apart[UAV-1,UAV-2,1,y-] +1 core.y[UAV-1,2] -1 core.y[UAV-2,2] <= 23.6
collision.safety[UAV-1,UAV-2,1,y-,3]: +54.06 collision.apart[UAV-1,UAV-2,1,y-] +1 core.y[UAV-1,3] -1 core.y[UAV-2,3] <= 44.8
collision.safety[UAV-1,UAV-2,1,z+,2]: +1.0248 collision.apart[UAV-1,UAV-2,1,z+] -1 core.z[UAV-1,2] +1 core.z[UAV-2,2] <= 0.72
collision.safety[UAV-1,UAV-2,1,z+,3]: +1.3848 collision.apart[UAV-1,UAV-2,1,z+] -1 core.z[UAV-1,3] +1 core.z[UAV-2,3] <= 1.08
collision.safety[UAV-1,UAV-2,1,z-,2]: +3.1848 collision.apart[UAV-1,UAV-2,1,z-] +1 core.z[UAV-1,2] -1 core.z[UAV-2,2] <= 2.88
collision.safety[UAV-1,UAV-2,1,z-,3]: +4.6248 collision.apart[UAV-1,UAV-2,1,z-] +1 core.z[UAV-1,3] -1 core.z[UAV-2,3] <= 4.32
collision.safety[UAV-1,UAV-2,2,x+,4]: +39.66 collision.apart[UAV-1,UAV-2,2,x+] -1 core.x[UAV-1,4] +1 core.x[UAV-2,4] <= 30.4
collision.safety[UAV-1,UAV-2,2,x+,5]: +29.46 collision.apart[UAV-1,UAV-2,2,x+] -1 core.x[UAV-1,5] +1 core.x[UAV-2,5] <= 20.2
collision.safety[UAV-1,UAV-2,2,x-,4]: +42.46 collision.apart[UAV-1,UAV-2,2,x-] +1 core.x[UAV-1,4] -1 core.x[UAV-2,4] <= 33.2
collision.safety[UAV-1,UAV-2,2,x-,5]: +30.86 collision.apart[UAV-1,UAV-2,2,x-] +1 core.x[UAV-1,5] -1 core.x[UAV-2,5] <= 21.6
collision.safety[UAV-1,UAV-2,2,y-,4]: +32.86 collision.apart[UAV-1,UAV-2,2,y-] +1 core.y[UAV-1,4] -1 core.y[UAV-2,4] <= 23.6
collision.safety[UAV-1,UAV-2,2,y-,5]: +11.06 collision.apart[UAV-1,UAV-2,2,y-] +1 core.y[UAV-1,5] -1 core.y[UAV-2,5] <= 1.8
collision.safety[UAV-1,UAV-2,2,z+,4]: +1.7448 collision.apart[UAV-1,UAV-2,2,z+] -1 core.z[UAV-1,4] +1 core.z[UAV-2,4] <= 1.44
collision.safety[UAV-1,UAV-2,2,z+,5]: +1.3848 collision.apart[UAV-1,UAV-2,2,z+] -1 core.z[UAV-1,5] +1 core.z[UAV-2,5] <= 1.08
collision.safety[UAV-1,UAV-2,2,z-,4]: +6.0648 collision.apart[UAV-1,UAV-2,2,z-] +1 core.z[UAV-1,4] -1 core.z[UAV-2,4] <= 5.76
collision.safety[UAV-1,UAV-2,2,z-,5]: +4.6248 collision.apart[UAV-1,UAV-2,2,z-] +1 core.z[UAV-1,5] -1 core.z[UAV-2,5] <= 4.32
