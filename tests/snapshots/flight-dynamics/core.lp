\ variables of plugin core (declared outside its families)
\ variables: 182 (158 free, 24 fixed)
\ mission: flight-dynamics
core.ax[UAV-1,0]: fixed 0 (continuous)
core.ax[UAV-1,1]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,2]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,3]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,4]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,5]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,6]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,7]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,0]: fixed 0 (continuous)
core.ay[UAV-1,1]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,2]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,3]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,4]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,5]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,6]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,7]: continuous [-26478.9, 26478.9]
core.b[UAV-1,0]: fixed 0 (binary)
core.b[UAV-1,1]: binary
core.b[UAV-1,2]: binary
core.b[UAV-1,3]: binary
core.b[UAV-1,4]: fixed 0 (binary)
core.b_minus[UAV-1,0]: continuous [0, 1]
core.b_minus[UAV-1,1]: continuous [0, 1]
core.b_minus[UAV-1,2]: continuous [0, 1]
core.b_minus[UAV-1,3]: continuous [0, 1]
core.b_minus[UAV-1,4]: continuous [0, 1]
core.b_plus[UAV-1,0]: continuous [0, 1]
core.b_plus[UAV-1,1]: continuous [0, 1]
core.b_plus[UAV-1,2]: continuous [0, 1]
core.b_plus[UAV-1,3]: continuous [0, 1]
core.b_plus[UAV-1,4]: continuous [0, 1]
core.climb[UAV-1,0]: continuous [0, 28.8]
core.climb[UAV-1,1]: continuous [0, 28.8]
core.climb[UAV-1,2]: continuous [0, 28.8]
core.climb[UAV-1,3]: continuous [0, 28.8]
core.climb[UAV-1,4]: continuous [0, 28.8]
core.climb[UAV-1,5]: continuous [0, 28.8]
core.climb[UAV-1,6]: continuous [0, 28.8]
core.climb[UAV-1,7]: continuous [0, 28.8]
core.d[UAV-1,W1,1]: binary
core.d[UAV-1,W1,2]: binary
core.d[UAV-1,W1,3]: binary
core.descent[UAV-1,0]: fixed 0 (continuous)
core.descent[UAV-1,1]: fixed 0 (continuous)
core.descent[UAV-1,2]: continuous [0, 86.4]
core.descent[UAV-1,3]: continuous [0, 86.4]
core.descent[UAV-1,4]: continuous [0, 86.4]
core.descent[UAV-1,5]: continuous [0, 86.4]
core.descent[UAV-1,6]: continuous [0, 86.4]
core.descent[UAV-1,7]: continuous [0, 86.4]
core.fuel[UAV-1,0]: continuous [0, 2000]
core.fuel[UAV-1,1]: continuous [0, 2000]
core.fuel[UAV-1,2]: continuous [0, 2000]
core.fuel[UAV-1,3]: continuous [0, 2000]
core.fuel[UAV-1,4]: continuous [0, 2000]
core.fuel[UAV-1,5]: continuous [0, 2000]
core.fuel[UAV-1,6]: continuous [0, 2000]
core.fuel[UAV-1,7]: continuous [0, 2000]
core.fuel[UAV-1,8]: continuous [0, 2000]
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
core.heading[UAV-1,6,0]: binary
core.heading[UAV-1,6,1]: binary
core.heading[UAV-1,6,2]: binary
core.heading[UAV-1,6,3]: binary
core.heading[UAV-1,6,4]: binary
core.heading[UAV-1,6,5]: binary
core.heading[UAV-1,6,6]: binary
core.heading[UAV-1,6,7]: binary
core.heading[UAV-1,7,0]: binary
core.heading[UAV-1,7,1]: binary
core.heading[UAV-1,7,2]: binary
core.heading[UAV-1,7,3]: binary
core.heading[UAV-1,7,4]: binary
core.heading[UAV-1,7,5]: binary
core.heading[UAV-1,7,6]: binary
core.heading[UAV-1,7,7]: binary
core.s[UAV-1,high,cruise,0]: fixed 0 (binary)
core.s[UAV-1,high,cruise,1]: binary
core.s[UAV-1,high,cruise,2]: binary
core.s[UAV-1,high,cruise,3]: binary
core.s[UAV-1,high,cruise,4]: fixed 0 (binary)
core.s[UAV-1,high,loiter,0]: fixed 0 (binary)
core.s[UAV-1,high,loiter,1]: binary
core.s[UAV-1,high,loiter,2]: binary
core.s[UAV-1,high,loiter,3]: binary
core.s[UAV-1,high,loiter,4]: fixed 0 (binary)
core.s[UAV-1,high,military,0]: fixed 0 (binary)
core.s[UAV-1,high,military,1]: binary
core.s[UAV-1,high,military,2]: binary
core.s[UAV-1,high,military,3]: binary
core.s[UAV-1,high,military,4]: fixed 0 (binary)
core.s[UAV-1,low,cruise,0]: fixed 0 (binary)
core.s[UAV-1,low,cruise,1]: binary
core.s[UAV-1,low,cruise,2]: binary
core.s[UAV-1,low,cruise,3]: binary
core.s[UAV-1,low,cruise,4]: fixed 0 (binary)
core.s[UAV-1,low,loiter,0]: fixed 0 (binary)
core.s[UAV-1,low,loiter,1]: binary
core.s[UAV-1,low,loiter,2]: binary
core.s[UAV-1,low,loiter,3]: binary
core.s[UAV-1,low,loiter,4]: fixed 0 (binary)
core.s[UAV-1,low,military,0]: fixed 0 (binary)
core.s[UAV-1,low,military,1]: binary
core.s[UAV-1,low,military,2]: binary
core.s[UAV-1,low,military,3]: binary
core.s[UAV-1,low,military,4]: fixed 0 (binary)
core.vx[UAV-1,0]: fixed 0 (continuous)
core.vx[UAV-1,1]: fixed 0 (continuous)
core.vx[UAV-1,2]: continuous [-232, 232]
core.vx[UAV-1,3]: continuous [-232, 232]
core.vx[UAV-1,4]: continuous [-232, 232]
core.vx[UAV-1,5]: continuous [-232, 232]
core.vx[UAV-1,6]: continuous [-232, 232]
core.vx[UAV-1,7]: continuous [-232, 232]
core.vx[UAV-1,8]: fixed 0 (continuous)
core.vy[UAV-1,0]: fixed 0 (continuous)
core.vy[UAV-1,1]: fixed 0 (continuous)
core.vy[UAV-1,2]: continuous [-232, 232]
core.vy[UAV-1,3]: continuous [-232, 232]
core.vy[UAV-1,4]: continuous [-232, 232]
core.vy[UAV-1,5]: continuous [-232, 232]
core.vy[UAV-1,6]: continuous [-232, 232]
core.vy[UAV-1,7]: continuous [-232, 232]
core.vy[UAV-1,8]: fixed 0 (continuous)
core.x[UAV-1,0]: continuous [10, 10]
core.x[UAV-1,1]: continuous [0, 21.6]
core.x[UAV-1,2]: continuous [0, 33.2]
core.x[UAV-1,3]: continuous [0, 44.8]
core.x[UAV-1,4]: continuous [0, 56.4]
core.x[UAV-1,5]: continuous [0, 44.8]
core.x[UAV-1,6]: continuous [0, 33.2]
core.x[UAV-1,7]: continuous [0, 21.6]
core.x[UAV-1,8]: continuous [10, 10]
core.y[UAV-1,0]: continuous [10, 10]
core.y[UAV-1,1]: continuous [0, 21.6]
core.y[UAV-1,2]: continuous [0, 33.2]
core.y[UAV-1,3]: continuous [0, 44.8]
core.y[UAV-1,4]: continuous [0, 56.4]
core.y[UAV-1,5]: continuous [0, 44.8]
core.y[UAV-1,6]: continuous [0, 33.2]
core.y[UAV-1,7]: continuous [0, 21.6]
core.y[UAV-1,8]: continuous [10, 10]
core.z[UAV-1,0]: continuous [0, 0]
core.z[UAV-1,1]: continuous [0, 1.44]
core.z[UAV-1,2]: continuous [0, 2.88]
core.z[UAV-1,3]: continuous [0, 4.32]
core.z[UAV-1,4]: continuous [0, 5.76]
core.z[UAV-1,5]: continuous [0, 7.2]
core.z[UAV-1,6]: continuous [0, 8.64]
core.z[UAV-1,7]: continuous [0, 4.32]
core.z[UAV-1,8]: continuous [0, 0]
