\ variables of plugin core (declared outside its families)
\ variables: 294 (238 free, 56 fixed)
\ mission: collision
core.ax[UAV-1,0]: fixed 0 (continuous)
core.ax[UAV-1,1]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,2]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,3]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,4]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,5]: continuous [-26478.9, 26478.9]
core.ax[UAV-2,0]: fixed 0 (continuous)
core.ax[UAV-2,1]: continuous [-11788.8668, 11788.8668]
core.ax[UAV-2,2]: continuous [-11788.8668, 11788.8668]
core.ax[UAV-2,3]: continuous [-11788.8668, 11788.8668]
core.ax[UAV-2,4]: continuous [-11788.8668, 11788.8668]
core.ax[UAV-2,5]: continuous [-11788.8668, 11788.8668]
core.ay[UAV-1,0]: fixed 0 (continuous)
core.ay[UAV-1,1]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,2]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,3]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,4]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,5]: continuous [-26478.9, 26478.9]
core.ay[UAV-2,0]: fixed 0 (continuous)
core.ay[UAV-2,1]: continuous [-11788.8668, 11788.8668]
core.ay[UAV-2,2]: continuous [-11788.8668, 11788.8668]
core.ay[UAV-2,3]: continuous [-11788.8668, 11788.8668]
core.ay[UAV-2,4]: continuous [-11788.8668, 11788.8668]
core.ay[UAV-2,5]: continuous [-11788.8668, 11788.8668]
core.b[UAV-1,0]: fixed 0 (binary)
core.b[UAV-1,1]: binary
core.b[UAV-1,2]: binary
core.b[UAV-1,3]: fixed 0 (binary)
core.b[UAV-2,0]: fixed 0 (binary)
core.b[UAV-2,1]: binary
core.b[UAV-2,2]: binary
core.b[UAV-2,3]: fixed 0 (binary)
core.b_minus[UAV-1,0]: continuous [0, 1]
core.b_minus[UAV-1,1]: continuous [0, 1]
core.b_minus[UAV-1,2]: continuous [0, 1]
core.b_minus[UAV-1,3]: continuous [0, 1]
core.b_minus[UAV-2,0]: continuous [0, 1]
core.b_minus[UAV-2,1]: continuous [0, 1]
core.b_minus[UAV-2,2]: continuous [0, 1]
core.b_minus[UAV-2,3]: continuous [0, 1]
core.b_plus[UAV-1,0]: continuous [0, 1]
core.b_plus[UAV-1,1]: continuous [0, 1]
core.b_plus[UAV-1,2]: continuous [0, 1]
core.b_plus[UAV-1,3]: continuous [0, 1]
core.b_plus[UAV-2,0]: continuous [0, 1]
core.b_plus[UAV-2,1]: continuous [0, 1]
core.b_plus[UAV-2,2]: continuous [0, 1]
core.b_plus[UAV-2,3]: continuous [0, 1]
core.climb[UAV-1,0]: continuous [0, 28.8]
core.climb[UAV-1,1]: continuous [0, 28.8]
core.climb[UAV-1,2]: continuous [0, 28.8]
core.climb[UAV-1,3]: continuous [0, 28.8]
core.climb[UAV-1,4]: continuous [0, 28.8]
core.climb[UAV-1,5]: continuous [0, 28.8]
core.climb[UAV-2,0]: continuous [0, 7.2]
core.climb[UAV-2,1]: continuous [0, 7.2]
core.climb[UAV-2,2]: continuous [0, 7.2]
core.climb[UAV-2,3]: continuous [0, 7.2]
core.climb[UAV-2,4]: continuous [0, 7.2]
core.climb[UAV-2,5]: continuous [0, 7.2]
core.d[UAV-1,W1,1]: binary
core.d[UAV-1,W1,2]: binary
core.descent[UAV-1,0]: continuous [0, 86.4]
core.descent[UAV-1,1]: continuous [0, 86.4]
core.descent[UAV-1,2]: continuous [0, 86.4]
core.descent[UAV-1,3]: continuous [0, 86.4]
core.descent[UAV-1,4]: continuous [0, 86.4]
core.descent[UAV-1,5]: continuous [0, 86.4]
core.descent[UAV-2,0]: continuous [0, 21.6]
core.descent[UAV-2,1]: continuous [0, 21.6]
core.descent[UAV-2,2]: continuous [0, 21.6]
core.descent[UAV-2,3]: continuous [0, 21.6]
core.descent[UAV-2,4]: continuous [0, 21.6]
core.descent[UAV-2,5]: continuous [0, 21.6]
core.fuel[UAV-1,0]: continuous [0, 2000]
core.fuel[UAV-1,1]: continuous [0, 2000]
core.fuel[UAV-1,2]: continuous [0, 2000]
core.fuel[UAV-1,3]: continuous [0, 2000]
core.fuel[UAV-1,4]: continuous [0, 2000]
core.fuel[UAV-1,5]: continuous [0, 2000]
core.fuel[UAV-1,6]: continuous [0, 2000]
core.fuel[UAV-2,0]: continuous [0, 150]
core.fuel[UAV-2,1]: continuous [0, 150]
core.fuel[UAV-2,2]: continuous [0, 150]
core.fuel[UAV-2,3]: continuous [0, 150]
core.fuel[UAV-2,4]: continuous [0, 150]
core.fuel[UAV-2,5]: continuous [0, 150]
core.fuel[UAV-2,6]: continuous [0, 150]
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
core.heading[UAV-2,4,0]: binary
core.heading[UAV-2,4,1]: binary
core.heading[UAV-2,4,2]: binary
core.heading[UAV-2,4,3]: binary
core.heading[UAV-2,4,4]: binary
core.heading[UAV-2,4,5]: binary
core.heading[UAV-2,4,6]: binary
core.heading[UAV-2,4,7]: binary
core.heading[UAV-2,5,0]: binary
core.heading[UAV-2,5,1]: binary
core.heading[UAV-2,5,2]: binary
core.heading[UAV-2,5,3]: binary
core.heading[UAV-2,5,4]: binary
core.heading[UAV-2,5,5]: binary
core.heading[UAV-2,5,6]: binary
core.heading[UAV-2,5,7]: binary
core.s[UAV-1,band-1,cruise,0]: fixed 0 (binary)
core.s[UAV-1,band-1,cruise,1]: binary
core.s[UAV-1,band-1,cruise,2]: binary
core.s[UAV-1,band-1,cruise,3]: fixed 0 (binary)
core.s[UAV-1,band-1,loiter,0]: fixed 0 (binary)
core.s[UAV-1,band-1,loiter,1]: binary
core.s[UAV-1,band-1,loiter,2]: binary
core.s[UAV-1,band-1,loiter,3]: fixed 0 (binary)
core.s[UAV-1,band-1,military,0]: fixed 0 (binary)
core.s[UAV-1,band-1,military,1]: binary
core.s[UAV-1,band-1,military,2]: binary
core.s[UAV-1,band-1,military,3]: fixed 0 (binary)
core.s[UAV-1,band-2,cruise,0]: fixed 0 (binary)
core.s[UAV-1,band-2,cruise,1]: binary
core.s[UAV-1,band-2,cruise,2]: binary
core.s[UAV-1,band-2,cruise,3]: fixed 0 (binary)
core.s[UAV-1,band-2,loiter,0]: fixed 0 (binary)
core.s[UAV-1,band-2,loiter,1]: binary
core.s[UAV-1,band-2,loiter,2]: binary
core.s[UAV-1,band-2,loiter,3]: fixed 0 (binary)
core.s[UAV-1,band-2,military,0]: fixed 0 (binary)
core.s[UAV-1,band-2,military,1]: binary
core.s[UAV-1,band-2,military,2]: binary
core.s[UAV-1,band-2,military,3]: fixed 0 (binary)
core.s[UAV-1,band-3,cruise,0]: fixed 0 (binary)
core.s[UAV-1,band-3,cruise,1]: binary
core.s[UAV-1,band-3,cruise,2]: binary
core.s[UAV-1,band-3,cruise,3]: fixed 0 (binary)
core.s[UAV-1,band-3,loiter,0]: fixed 0 (binary)
core.s[UAV-1,band-3,loiter,1]: binary
core.s[UAV-1,band-3,loiter,2]: binary
core.s[UAV-1,band-3,loiter,3]: fixed 0 (binary)
core.s[UAV-1,band-3,military,0]: fixed 0 (binary)
core.s[UAV-1,band-3,military,1]: binary
core.s[UAV-1,band-3,military,2]: binary
core.s[UAV-1,band-3,military,3]: fixed 0 (binary)
core.s[UAV-1,band-4,cruise,0]: fixed 0 (binary)
core.s[UAV-1,band-4,cruise,1]: binary
core.s[UAV-1,band-4,cruise,2]: binary
core.s[UAV-1,band-4,cruise,3]: fixed 0 (binary)
core.s[UAV-1,band-4,loiter,0]: fixed 0 (binary)
core.s[UAV-1,band-4,loiter,1]: binary
core.s[UAV-1,band-4,loiter,2]: binary
core.s[UAV-1,band-4,loiter,3]: fixed 0 (binary)
core.s[UAV-1,band-4,military,0]: fixed 0 (binary)
core.s[UAV-1,band-4,military,1]: binary
core.s[UAV-1,band-4,military,2]: binary
core.s[UAV-1,band-4,military,3]: fixed 0 (binary)
core.s[UAV-2,band-1,cruise,0]: fixed 0 (binary)
core.s[UAV-2,band-1,cruise,1]: binary
core.s[UAV-2,band-1,cruise,2]: binary
core.s[UAV-2,band-1,cruise,3]: fixed 0 (binary)
core.s[UAV-2,band-1,loiter,0]: fixed 0 (binary)
core.s[UAV-2,band-1,loiter,1]: binary
core.s[UAV-2,band-1,loiter,2]: binary
core.s[UAV-2,band-1,loiter,3]: fixed 0 (binary)
core.s[UAV-2,band-1,military,0]: fixed 0 (binary)
core.s[UAV-2,band-1,military,1]: binary
core.s[UAV-2,band-1,military,2]: binary
core.s[UAV-2,band-1,military,3]: fixed 0 (binary)
core.s[UAV-2,band-2,cruise,0]: fixed 0 (binary)
core.s[UAV-2,band-2,cruise,1]: binary
core.s[UAV-2,band-2,cruise,2]: binary
core.s[UAV-2,band-2,cruise,3]: fixed 0 (binary)
core.s[UAV-2,band-2,loiter,0]: fixed 0 (binary)
core.s[UAV-2,band-2,loiter,1]: binary
core.s[UAV-2,band-2,loiter,2]: binary
core.s[UAV-2,band-2,loiter,3]: fixed 0 (binary)
core.s[UAV-2,band-2,military,0]: fixed 0 (binary)
core.s[UAV-2,band-2,military,1]: binary
core.s[UAV-2,band-2,military,2]: binary
core.s[UAV-2,band-2,military,3]: fixed 0 (binary)
core.vx[UAV-1,0]: fixed 0 (continuous)
core.vx[UAV-1,1]: fixed 0 (continuous)
core.vx[UAV-1,2]: continuous [-232, 232]
core.vx[UAV-1,3]: continuous [-232, 232]
core.vx[UAV-1,4]: continuous [-232, 232]
core.vx[UAV-1,5]: continuous [-232, 232]
core.vx[UAV-1,6]: fixed 0 (continuous)
core.vx[UAV-2,0]: fixed 0 (continuous)
core.vx[UAV-2,1]: fixed 0 (continuous)
core.vx[UAV-2,2]: continuous [-204, 204]
core.vx[UAV-2,3]: continuous [-204, 204]
core.vx[UAV-2,4]: continuous [-204, 204]
core.vx[UAV-2,5]: continuous [-204, 204]
core.vx[UAV-2,6]: fixed 0 (continuous)
core.vy[UAV-1,0]: fixed 0 (continuous)
core.vy[UAV-1,1]: fixed 0 (continuous)
core.vy[UAV-1,2]: continuous [-232, 232]
core.vy[UAV-1,3]: continuous [-232, 232]
core.vy[UAV-1,4]: continuous [-232, 232]
core.vy[UAV-1,5]: continuous [-232, 232]
core.vy[UAV-1,6]: fixed 0 (continuous)
core.vy[UAV-2,0]: fixed 0 (continuous)
core.vy[UAV-2,1]: fixed 0 (continuous)
core.vy[UAV-2,2]: continuous [-204, 204]
core.vy[UAV-2,3]: continuous [-204, 204]
core.vy[UAV-2,4]: continuous [-204, 204]
core.vy[UAV-2,5]: continuous [-204, 204]
core.vy[UAV-2,6]: fixed 0 (continuous)
core.x[UAV-1,0]: continuous [10, 10]
core.x[UAV-1,1]: continuous [0, 21.6]
core.x[UAV-1,2]: continuous [0, 33.2]
core.x[UAV-1,3]: continuous [0, 44.8]
core.x[UAV-1,4]: continuous [0, 33.2]
core.x[UAV-1,5]: continuous [0, 21.6]
core.x[UAV-1,6]: continuous [10, 10]
core.x[UAV-2,0]: continuous [10, 10]
core.x[UAV-2,1]: continuous [0, 20.2]
core.x[UAV-2,2]: continuous [0, 30.4]
core.x[UAV-2,3]: continuous [0, 40.6]
core.x[UAV-2,4]: continuous [0, 30.4]
core.x[UAV-2,5]: continuous [0, 20.2]
core.x[UAV-2,6]: continuous [10, 10]
core.y[UAV-1,0]: continuous [10, 10]
core.y[UAV-1,1]: continuous [0, 21.6]
core.y[UAV-1,2]: continuous [0, 33.2]
core.y[UAV-1,3]: continuous [0, 44.8]
core.y[UAV-1,4]: continuous [0, 33.2]
core.y[UAV-1,5]: continuous [0, 21.6]
core.y[UAV-1,6]: continuous [10, 10]
core.y[UAV-2,0]: continuous [30, 30]
core.y[UAV-2,1]: continuous [19.8, 40.2]
core.y[UAV-2,2]: continuous [9.6, 50.4]
core.y[UAV-2,3]: continuous [0, 60]
core.y[UAV-2,4]: continuous [9.6, 50.4]
core.y[UAV-2,5]: continuous [19.8, 40.2]
core.y[UAV-2,6]: continuous [30, 30]
core.z[UAV-1,0]: continuous [0, 0]
core.z[UAV-1,1]: continuous [0, 1.44]
core.z[UAV-1,2]: continuous [0, 2.88]
core.z[UAV-1,3]: continuous [0, 4.32]
core.z[UAV-1,4]: continuous [0, 5.76]
core.z[UAV-1,5]: continuous [0, 4.32]
core.z[UAV-1,6]: continuous [0, 0]
core.z[UAV-2,0]: continuous [0, 0]
core.z[UAV-2,1]: continuous [0, 0.36]
core.z[UAV-2,2]: continuous [0, 0.72]
core.z[UAV-2,3]: continuous [0, 1.08]
core.z[UAV-2,4]: continuous [0, 1.44]
core.z[UAV-2,5]: continuous [0, 1.08]
core.z[UAV-2,6]: continuous [0, 0]
