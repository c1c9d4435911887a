\ variables of plugin core (declared outside its families)
\ variables: 256 (174 free, 82 fixed)
\ mission: rcp
core.ax[UAV-1,0]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,1]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,2]: continuous [-26478.9, 26478.9]
core.ax[UAV-2,0]: continuous [-26478.9, 26478.9]
core.ax[UAV-2,1]: continuous [-26478.9, 26478.9]
core.ax[UAV-2,2]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,0]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,1]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,2]: continuous [-26478.9, 26478.9]
core.ay[UAV-2,0]: continuous [-26478.9, 26478.9]
core.ay[UAV-2,1]: continuous [-26478.9, 26478.9]
core.ay[UAV-2,2]: continuous [-26478.9, 26478.9]
core.b[UAV-1,0]: fixed 1 (binary)
core.b[UAV-1,1]: binary
core.b[UAV-1,2]: binary
core.b[UAV-1,3]: binary
core.b[UAV-2,0]: fixed 1 (binary)
core.b[UAV-2,1]: binary
core.b[UAV-2,2]: binary
core.b[UAV-2,3]: binary
core.b_minus[UAV-1,0]: continuous [0, 1]
core.b_minus[UAV-1,1]: continuous [0, 1]
core.b_minus[UAV-1,2]: continuous [0, 1]
core.b_minus[UAV-1,3]: continuous [0, 1]
core.b_minus[UAV-2,0]: continuous [0, 1]
core.b_minus[UAV-2,1]: continuous [0, 1]
core.b_minus[UAV-2,2]: continuous [0, 1]
core.b_minus[UAV-2,3]: continuous [0, 1]
core.b_plus[UAV-1,0]: fixed 1 (continuous)
core.b_plus[UAV-1,1]: fixed 1 (continuous)
core.b_plus[UAV-1,2]: fixed 1 (continuous)
core.b_plus[UAV-1,3]: fixed 1 (continuous)
core.b_plus[UAV-2,0]: fixed 1 (continuous)
core.b_plus[UAV-2,1]: fixed 1 (continuous)
core.b_plus[UAV-2,2]: fixed 1 (continuous)
core.b_plus[UAV-2,3]: fixed 1 (continuous)
core.climb[UAV-1,0]: continuous [0, 28.8]
core.climb[UAV-1,1]: continuous [0, 28.8]
core.climb[UAV-1,2]: continuous [0, 28.8]
core.climb[UAV-2,0]: continuous [0, 28.8]
core.climb[UAV-2,1]: continuous [0, 28.8]
core.climb[UAV-2,2]: continuous [0, 28.8]
core.descent[UAV-1,0]: continuous [0, 86.4]
core.descent[UAV-1,1]: continuous [0, 86.4]
core.descent[UAV-1,2]: continuous [0, 86.4]
core.descent[UAV-2,0]: continuous [0, 86.4]
core.descent[UAV-2,1]: continuous [0, 86.4]
core.descent[UAV-2,2]: continuous [0, 86.4]
core.fuel[UAV-1,0]: continuous [0, 2000]
core.fuel[UAV-1,1]: continuous [0, 2000]
core.fuel[UAV-1,2]: continuous [0, 2000]
core.fuel[UAV-1,3]: continuous [0, 2000]
core.fuel[UAV-2,0]: continuous [0, 2000]
core.fuel[UAV-2,1]: continuous [0, 2000]
core.fuel[UAV-2,2]: continuous [0, 2000]
core.fuel[UAV-2,3]: continuous [0, 2000]
core.heading[UAV-1,0,0]: binary
core.heading[UAV-1,0,1]: binary
core.heading[UAV-1,0,2]: binary
core.heading[UAV-1,0,3]: binary
core.heading[UAV-1,0,4]: binary
core.heading[UAV-1,0,5]: binary
core.heading[UAV-1,0,6]: binary
core.heading[UAV-1,0,7]: binary
core.heading[UAV-1,1,0]: binary
core.heading[UAV-1,1,1]: binary
core.heading[UAV-1,1,2]: binary
core.heading[UAV-1,1,3]: binary
core.heading[UAV-1,1,4]: binary
core.heading[UAV-1,1,5]: binary
core.heading[UAV-1,1,6]: binary
core.heading[UAV-1,1,7]: binary
core.heading[UAV-1,2,0]: binary
core.heading[UAV-1,2,1]: binary
core.heading[UAV-1,2,2]: binary
core.heading[UAV-1,2,3]: binary
core.heading[UAV-1,2,4]: binary
core.heading[UAV-1,2,5]: binary
core.heading[UAV-1,2,6]: binary
core.heading[UAV-1,2,7]: binary
core.heading[UAV-1,3,0]: binary
core.heading[UAV-1,3,1]: binary
core.heading[UAV-1,3,2]: binary
core.heading[UAV-1,3,3]: binary
core.heading[UAV-1,3,4]: binary
core.heading[UAV-1,3,5]: binary
core.heading[UAV-1,3,6]: binary
core.heading[UAV-1,3,7]: binary
core.heading[UAV-2,0,0]: binary
core.heading[UAV-2,0,1]: binary
core.heading[UAV-2,0,2]: binary
core.heading[UAV-2,0,3]: binary
core.heading[UAV-2,0,4]: binary
core.heading[UAV-2,0,5]: binary
core.heading[UAV-2,0,6]: binary
core.heading[UAV-2,0,7]: binary
core.heading[UAV-2,1,0]: binary
core.heading[UAV-2,1,1]: binary
core.heading[UAV-2,1,2]: binary
core.heading[UAV-2,1,3]: binary
core.heading[UAV-2,1,4]: binary
core.heading[UAV-2,1,5]: binary
core.heading[UAV-2,1,6]: binary
core.heading[UAV-2,1,7]: binary
core.heading[UAV-2,2,0]: binary
core.heading[UAV-2,2,1]: binary
core.heading[UAV-2,2,2]: binary
core.heading[UAV-2,2,3]: binary
core.heading[UAV-2,2,4]: binary
core.heading[UAV-2,2,5]: binary
core.heading[UAV-2,2,6]: binary
core.heading[UAV-2,2,7]: binary
core.heading[UAV-2,3,0]: binary
core.heading[UAV-2,3,1]: binary
core.heading[UAV-2,3,2]: binary
core.heading[UAV-2,3,3]: binary
core.heading[UAV-2,3,4]: binary
core.heading[UAV-2,3,5]: binary
core.heading[UAV-2,3,6]: binary
core.heading[UAV-2,3,7]: binary
core.s[UAV-1,band-1,cruise,0]: fixed 0 (binary)
core.s[UAV-1,band-1,cruise,1]: fixed 0 (binary)
core.s[UAV-1,band-1,cruise,2]: fixed 0 (binary)
core.s[UAV-1,band-1,cruise,3]: fixed 0 (binary)
core.s[UAV-1,band-1,loiter,0]: fixed 0 (binary)
core.s[UAV-1,band-1,loiter,1]: fixed 0 (binary)
core.s[UAV-1,band-1,loiter,2]: fixed 0 (binary)
core.s[UAV-1,band-1,loiter,3]: fixed 0 (binary)
core.s[UAV-1,band-1,military,0]: fixed 0 (binary)
core.s[UAV-1,band-1,military,1]: fixed 0 (binary)
core.s[UAV-1,band-1,military,2]: fixed 0 (binary)
core.s[UAV-1,band-1,military,3]: fixed 0 (binary)
core.s[UAV-1,band-2,cruise,0]: fixed 0 (binary)
core.s[UAV-1,band-2,cruise,1]: fixed 0 (binary)
core.s[UAV-1,band-2,cruise,2]: fixed 0 (binary)
core.s[UAV-1,band-2,cruise,3]: fixed 0 (binary)
core.s[UAV-1,band-2,loiter,0]: fixed 0 (binary)
core.s[UAV-1,band-2,loiter,1]: fixed 0 (binary)
core.s[UAV-1,band-2,loiter,2]: fixed 0 (binary)
core.s[UAV-1,band-2,loiter,3]: fixed 0 (binary)
core.s[UAV-1,band-2,military,0]: fixed 0 (binary)
core.s[UAV-1,band-2,military,1]: fixed 0 (binary)
core.s[UAV-1,band-2,military,2]: fixed 0 (binary)
core.s[UAV-1,band-2,military,3]: fixed 0 (binary)
core.s[UAV-1,band-3,cruise,0]: binary
core.s[UAV-1,band-3,cruise,1]: binary
core.s[UAV-1,band-3,cruise,2]: binary
core.s[UAV-1,band-3,cruise,3]: binary
core.s[UAV-1,band-3,loiter,0]: binary
core.s[UAV-1,band-3,loiter,1]: binary
core.s[UAV-1,band-3,loiter,2]: binary
core.s[UAV-1,band-3,loiter,3]: binary
core.s[UAV-1,band-3,military,0]: binary
core.s[UAV-1,band-3,military,1]: binary
core.s[UAV-1,band-3,military,2]: binary
core.s[UAV-1,band-3,military,3]: binary
core.s[UAV-1,band-4,cruise,0]: fixed 0 (binary)
core.s[UAV-1,band-4,cruise,1]: fixed 0 (binary)
core.s[UAV-1,band-4,cruise,2]: fixed 0 (binary)
core.s[UAV-1,band-4,cruise,3]: fixed 0 (binary)
core.s[UAV-1,band-4,loiter,0]: fixed 0 (binary)
core.s[UAV-1,band-4,loiter,1]: fixed 0 (binary)
core.s[UAV-1,band-4,loiter,2]: fixed 0 (binary)
core.s[UAV-1,band-4,loiter,3]: fixed 0 (binary)
core.s[UAV-1,band-4,military,0]: fixed 0 (binary)
core.s[UAV-1,band-4,military,1]: fixed 0 (binary)
core.s[UAV-1,band-4,military,2]: fixed 0 (binary)
core.s[UAV-1,band-4,military,3]: fixed 0 (binary)
core.s[UAV-2,band-1,cruise,0]: fixed 0 (binary)
core.s[UAV-2,band-1,cruise,1]: fixed 0 (binary)
core.s[UAV-2,band-1,cruise,2]: fixed 0 (binary)
core.s[UAV-2,band-1,cruise,3]: fixed 0 (binary)
core.s[UAV-2,band-1,loiter,0]: fixed 0 (binary)
core.s[UAV-2,band-1,loiter,1]: fixed 0 (binary)
core.s[UAV-2,band-1,loiter,2]: fixed 0 (binary)
core.s[UAV-2,band-1,loiter,3]: fixed 0 (binary)
core.s[UAV-2,band-1,military,0]: fixed 0 (binary)
core.s[UAV-2,band-1,military,1]: fixed 0 (binary)
core.s[UAV-2,band-1,military,2]: fixed 0 (binary)
core.s[UAV-2,band-1,military,3]: fixed 0 (binary)
core.s[UAV-2,band-2,cruise,0]: fixed 0 (binary)
core.s[UAV-2,band-2,cruise,1]: fixed 0 (binary)
core.s[UAV-2,band-2,cruise,2]: fixed 0 (binary)
core.s[UAV-2,band-2,cruise,3]: fixed 0 (binary)
core.s[UAV-2,band-2,loiter,0]: fixed 0 (binary)
core.s[UAV-2,band-2,loiter,1]: fixed 0 (binary)
core.s[UAV-2,band-2,loiter,2]: fixed 0 (binary)
core.s[UAV-2,band-2,loiter,3]: fixed 0 (binary)
core.s[UAV-2,band-2,military,0]: fixed 0 (binary)
core.s[UAV-2,band-2,military,1]: fixed 0 (binary)
core.s[UAV-2,band-2,military,2]: fixed 0 (binary)
core.s[UAV-2,band-2,military,3]: fixed 0 (binary)
core.s[UAV-2,band-3,cruise,0]: binary
core.s[UAV-2,band-3,cruise,1]: binary
core.s[UAV-2,band-3,cruise,2]: binary
core.s[UAV-2,band-3,cruise,3]: binary
core.s[UAV-2,band-3,loiter,0]: binary
core.s[UAV-2,band-3,loiter,1]: binary
core.s[UAV-2,band-3,loiter,2]: binary
core.s[UAV-2,band-3,loiter,3]: binary
core.s[UAV-2,band-3,military,0]: binary
core.s[UAV-2,band-3,military,1]: binary
core.s[UAV-2,band-3,military,2]: binary
core.s[UAV-2,band-3,military,3]: binary
core.s[UAV-2,band-4,cruise,0]: fixed 0 (binary)
core.s[UAV-2,band-4,cruise,1]: fixed 0 (binary)
core.s[UAV-2,band-4,cruise,2]: fixed 0 (binary)
core.s[UAV-2,band-4,cruise,3]: fixed 0 (binary)
core.s[UAV-2,band-4,loiter,0]: fixed 0 (binary)
core.s[UAV-2,band-4,loiter,1]: fixed 0 (binary)
core.s[UAV-2,band-4,loiter,2]: fixed 0 (binary)
core.s[UAV-2,band-4,loiter,3]: fixed 0 (binary)
core.s[UAV-2,band-4,military,0]: fixed 0 (binary)
core.s[UAV-2,band-4,military,1]: fixed 0 (binary)
core.s[UAV-2,band-4,military,2]: fixed 0 (binary)
core.s[UAV-2,band-4,military,3]: fixed 0 (binary)
core.vx[UAV-1,0]: continuous [-232, 232]
core.vx[UAV-1,1]: continuous [-232, 232]
core.vx[UAV-1,2]: continuous [-232, 232]
core.vx[UAV-1,3]: continuous [-232, 232]
core.vx[UAV-2,0]: continuous [-232, 232]
core.vx[UAV-2,1]: continuous [-232, 232]
core.vx[UAV-2,2]: continuous [-232, 232]
core.vx[UAV-2,3]: continuous [-232, 232]
core.vy[UAV-1,0]: continuous [-232, 232]
core.vy[UAV-1,1]: continuous [-232, 232]
core.vy[UAV-1,2]: continuous [-232, 232]
core.vy[UAV-1,3]: continuous [-232, 232]
core.vy[UAV-2,0]: continuous [-232, 232]
core.vy[UAV-2,1]: continuous [-232, 232]
core.vy[UAV-2,2]: continuous [-232, 232]
core.vy[UAV-2,3]: continuous [-232, 232]
core.x[UAV-1,0]: continuous [4, 4]
core.x[UAV-1,1]: continuous [6.72, 8.64]
core.x[UAV-1,2]: continuous [11.36, 13.28]
core.x[UAV-1,3]: continuous [16, 16]
core.x[UAV-2,0]: continuous [16, 16]
core.x[UAV-2,1]: continuous [11.36, 13.28]
core.x[UAV-2,2]: continuous [6.72, 8.64]
core.x[UAV-2,3]: continuous [4, 4]
core.y[UAV-1,0]: continuous [10, 10]
core.y[UAV-1,1]: continuous [6.74708707, 13.2529129]
core.y[UAV-1,2]: continuous [6.74708707, 13.2529129]
core.y[UAV-1,3]: continuous [10, 10]
core.y[UAV-2,0]: continuous [10, 10]
core.y[UAV-2,1]: continuous [6.74708707, 13.2529129]
core.y[UAV-2,2]: continuous [6.74708707, 13.2529129]
core.y[UAV-2,3]: continuous [10, 10]
core.z[UAV-1,0]: continuous [10, 10]
core.z[UAV-1,1]: continuous [9, 10.576]
core.z[UAV-1,2]: continuous [9.424, 10.972]
core.z[UAV-1,3]: continuous [10, 10]
core.z[UAV-2,0]: continuous [10, 10]
core.z[UAV-2,1]: continuous [9, 10.576]
core.z[UAV-2,2]: continuous [9.424, 10.972]
core.z[UAV-2,3]: continuous [10, 10]
