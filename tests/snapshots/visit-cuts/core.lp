\ variables of plugin core (declared outside its families)
\ variables: 218 (188 free, 30 fixed)
\ mission: visit-cuts
core.ax[UAV-1,0]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,1]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,2]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,3]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,4]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,5]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,0]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,1]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,2]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,3]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,4]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,5]: continuous [-26478.9, 26478.9]
core.b[UAV-1,0]: fixed 0 (binary)
core.b[UAV-1,1]: binary
core.b[UAV-1,2]: binary
core.b[UAV-1,3]: binary
core.b[UAV-1,4]: binary
core.b[UAV-1,5]: binary
core.b[UAV-1,6]: fixed 0 (binary)
core.b_minus[UAV-1,0]: continuous [0, 1]
core.b_minus[UAV-1,1]: continuous [0, 1]
core.b_minus[UAV-1,2]: continuous [0, 1]
core.b_minus[UAV-1,3]: continuous [0, 1]
core.b_minus[UAV-1,4]: continuous [0, 1]
core.b_minus[UAV-1,5]: continuous [0, 1]
core.b_minus[UAV-1,6]: continuous [0, 1]
core.b_plus[UAV-1,0]: continuous [0, 1]
core.b_plus[UAV-1,1]: continuous [0, 1]
core.b_plus[UAV-1,2]: continuous [0, 1]
core.b_plus[UAV-1,3]: continuous [0, 1]
core.b_plus[UAV-1,4]: continuous [0, 1]
core.b_plus[UAV-1,5]: continuous [0, 1]
core.b_plus[UAV-1,6]: continuous [0, 1]
core.climb[UAV-1,0]: continuous [0, 28.8]
core.climb[UAV-1,1]: continuous [0, 28.8]
core.climb[UAV-1,2]: continuous [0, 28.8]
core.climb[UAV-1,3]: continuous [0, 28.8]
core.climb[UAV-1,4]: continuous [0, 28.8]
core.climb[UAV-1,5]: continuous [0, 28.8]
core.d[UAV-1,W1,1]: binary
core.d[UAV-1,W1,2]: binary
core.d[UAV-1,W1,3]: binary
core.d[UAV-1,W2,2]: binary
core.d[UAV-1,W2,3]: binary
core.d[UAV-1,W2,4]: binary
core.d[UAV-1,W3,3]: binary
core.descent[UAV-1,0]: continuous [0, 86.4]
core.descent[UAV-1,1]: continuous [0, 86.4]
core.descent[UAV-1,2]: continuous [0, 86.4]
core.descent[UAV-1,3]: continuous [0, 86.4]
core.descent[UAV-1,4]: continuous [0, 86.4]
core.descent[UAV-1,5]: continuous [0, 86.4]
core.fuel[UAV-1,0]: continuous [0, 2000]
core.fuel[UAV-1,1]: continuous [0, 2000]
core.fuel[UAV-1,2]: continuous [0, 2000]
core.fuel[UAV-1,3]: continuous [0, 2000]
core.fuel[UAV-1,4]: continuous [0, 2000]
core.fuel[UAV-1,5]: continuous [0, 2000]
core.fuel[UAV-1,6]: continuous [0, 2000]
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
core.heading[UAV-1,4,0]: binary
core.heading[UAV-1,4,1]: binary
core.heading[UAV-1,4,2]: binary
core.heading[UAV-1,4,3]: binary
core.heading[UAV-1,4,4]: binary
core.heading[UAV-1,4,5]: binary
core.heading[UAV-1,4,6]: binary
core.heading[UAV-1,4,7]: binary
core.heading[UAV-1,5,0]: binary
core.heading[UAV-1,5,1]: binary
core.heading[UAV-1,5,2]: binary
core.heading[UAV-1,5,3]: binary
core.heading[UAV-1,5,4]: binary
core.heading[UAV-1,5,5]: binary
core.heading[UAV-1,5,6]: binary
core.heading[UAV-1,5,7]: binary
core.s[UAV-1,band-1,cruise,0]: fixed 0 (binary)
core.s[UAV-1,band-1,cruise,1]: binary
core.s[UAV-1,band-1,cruise,2]: binary
core.s[UAV-1,band-1,cruise,3]: binary
core.s[UAV-1,band-1,cruise,4]: binary
core.s[UAV-1,band-1,cruise,5]: binary
core.s[UAV-1,band-1,cruise,6]: fixed 0 (binary)
core.s[UAV-1,band-1,loiter,0]: fixed 0 (binary)
core.s[UAV-1,band-1,loiter,1]: binary
core.s[UAV-1,band-1,loiter,2]: binary
core.s[UAV-1,band-1,loiter,3]: binary
core.s[UAV-1,band-1,loiter,4]: binary
core.s[UAV-1,band-1,loiter,5]: binary
core.s[UAV-1,band-1,loiter,6]: fixed 0 (binary)
core.s[UAV-1,band-1,military,0]: fixed 0 (binary)
core.s[UAV-1,band-1,military,1]: binary
core.s[UAV-1,band-1,military,2]: binary
core.s[UAV-1,band-1,military,3]: binary
core.s[UAV-1,band-1,military,4]: binary
core.s[UAV-1,band-1,military,5]: binary
core.s[UAV-1,band-1,military,6]: fixed 0 (binary)
core.s[UAV-1,band-2,cruise,0]: fixed 0 (binary)
core.s[UAV-1,band-2,cruise,1]: binary
core.s[UAV-1,band-2,cruise,2]: binary
core.s[UAV-1,band-2,cruise,3]: binary
core.s[UAV-1,band-2,cruise,4]: binary
core.s[UAV-1,band-2,cruise,5]: binary
core.s[UAV-1,band-2,cruise,6]: fixed 0 (binary)
core.s[UAV-1,band-2,loiter,0]: fixed 0 (binary)
core.s[UAV-1,band-2,loiter,1]: binary
core.s[UAV-1,band-2,loiter,2]: binary
core.s[UAV-1,band-2,loiter,3]: binary
core.s[UAV-1,band-2,loiter,4]: binary
core.s[UAV-1,band-2,loiter,5]: binary
core.s[UAV-1,band-2,loiter,6]: fixed 0 (binary)
core.s[UAV-1,band-2,military,0]: fixed 0 (binary)
core.s[UAV-1,band-2,military,1]: binary
core.s[UAV-1,band-2,military,2]: binary
core.s[UAV-1,band-2,military,3]: binary
core.s[UAV-1,band-2,military,4]: binary
core.s[UAV-1,band-2,military,5]: binary
core.s[UAV-1,band-2,military,6]: fixed 0 (binary)
core.s[UAV-1,band-3,cruise,0]: fixed 0 (binary)
core.s[UAV-1,band-3,cruise,1]: binary
core.s[UAV-1,band-3,cruise,2]: binary
core.s[UAV-1,band-3,cruise,3]: binary
core.s[UAV-1,band-3,cruise,4]: binary
core.s[UAV-1,band-3,cruise,5]: binary
core.s[UAV-1,band-3,cruise,6]: fixed 0 (binary)
core.s[UAV-1,band-3,loiter,0]: fixed 0 (binary)
core.s[UAV-1,band-3,loiter,1]: binary
core.s[UAV-1,band-3,loiter,2]: binary
core.s[UAV-1,band-3,loiter,3]: binary
core.s[UAV-1,band-3,loiter,4]: binary
core.s[UAV-1,band-3,loiter,5]: binary
core.s[UAV-1,band-3,loiter,6]: fixed 0 (binary)
core.s[UAV-1,band-3,military,0]: fixed 0 (binary)
core.s[UAV-1,band-3,military,1]: binary
core.s[UAV-1,band-3,military,2]: binary
core.s[UAV-1,band-3,military,3]: binary
core.s[UAV-1,band-3,military,4]: binary
core.s[UAV-1,band-3,military,5]: binary
core.s[UAV-1,band-3,military,6]: fixed 0 (binary)
core.s[UAV-1,band-4,cruise,0]: fixed 0 (binary)
core.s[UAV-1,band-4,cruise,1]: binary
core.s[UAV-1,band-4,cruise,2]: binary
core.s[UAV-1,band-4,cruise,3]: binary
core.s[UAV-1,band-4,cruise,4]: binary
core.s[UAV-1,band-4,cruise,5]: binary
core.s[UAV-1,band-4,cruise,6]: fixed 0 (binary)
core.s[UAV-1,band-4,loiter,0]: fixed 0 (binary)
core.s[UAV-1,band-4,loiter,1]: binary
core.s[UAV-1,band-4,loiter,2]: binary
core.s[UAV-1,band-4,loiter,3]: binary
core.s[UAV-1,band-4,loiter,4]: binary
core.s[UAV-1,band-4,loiter,5]: binary
core.s[UAV-1,band-4,loiter,6]: fixed 0 (binary)
core.s[UAV-1,band-4,military,0]: fixed 0 (binary)
core.s[UAV-1,band-4,military,1]: binary
core.s[UAV-1,band-4,military,2]: binary
core.s[UAV-1,band-4,military,3]: binary
core.s[UAV-1,band-4,military,4]: binary
core.s[UAV-1,band-4,military,5]: binary
core.s[UAV-1,band-4,military,6]: fixed 0 (binary)
core.vx[UAV-1,0]: fixed 0 (continuous)
core.vx[UAV-1,1]: continuous [-232, 232]
core.vx[UAV-1,2]: continuous [-232, 232]
core.vx[UAV-1,3]: continuous [-232, 232]
core.vx[UAV-1,4]: continuous [-232, 232]
core.vx[UAV-1,5]: continuous [-232, 232]
core.vx[UAV-1,6]: fixed 0 (continuous)
core.vy[UAV-1,0]: fixed 0 (continuous)
core.vy[UAV-1,1]: continuous [-232, 232]
core.vy[UAV-1,2]: continuous [-232, 232]
core.vy[UAV-1,3]: continuous [-232, 232]
core.vy[UAV-1,4]: continuous [-232, 232]
core.vy[UAV-1,5]: continuous [-232, 232]
core.vy[UAV-1,6]: fixed 0 (continuous)
core.x[UAV-1,0]: continuous [40, 40]
core.x[UAV-1,1]: continuous [16.8, 63.2]
core.x[UAV-1,2]: continuous [0, 86.4]
core.x[UAV-1,3]: continuous [0, 109.6]
core.x[UAV-1,4]: continuous [0, 86.4]
core.x[UAV-1,5]: continuous [16.8, 63.2]
core.x[UAV-1,6]: continuous [40, 40]
core.y[UAV-1,0]: continuous [40, 40]
core.y[UAV-1,1]: continuous [16.8, 63.2]
core.y[UAV-1,2]: continuous [0, 80]
core.y[UAV-1,3]: continuous [0, 80]
core.y[UAV-1,4]: continuous [0, 80]
core.y[UAV-1,5]: continuous [16.8, 63.2]
core.y[UAV-1,6]: continuous [40, 40]
core.z[UAV-1,0]: continuous [0, 0]
core.z[UAV-1,1]: continuous [0, 2.88]
core.z[UAV-1,2]: continuous [0, 5.76]
core.z[UAV-1,3]: continuous [0, 8.64]
core.z[UAV-1,4]: continuous [0, 11.52]
core.z[UAV-1,5]: continuous [0, 8.64]
core.z[UAV-1,6]: continuous [0, 0]
