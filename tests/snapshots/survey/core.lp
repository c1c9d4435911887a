\ variables of plugin core (declared outside its families)
\ variables: 279 (241 free, 38 fixed)
\ mission: survey
core.ax[UAV-1,0]: fixed 0 (continuous)
core.ax[UAV-1,1]: fixed 0 (continuous)
core.ax[UAV-1,2]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,3]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,4]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,5]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,6]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,7]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,8]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,9]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,10]: continuous [-26478.9, 26478.9]
core.ax[UAV-1,11]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,0]: fixed 0 (continuous)
core.ay[UAV-1,1]: fixed 0 (continuous)
core.ay[UAV-1,2]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,3]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,4]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,5]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,6]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,7]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,8]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,9]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,10]: continuous [-26478.9, 26478.9]
core.ay[UAV-1,11]: continuous [-26478.9, 26478.9]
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
core.climb[UAV-1,8]: continuous [0, 28.8]
core.climb[UAV-1,9]: continuous [0, 28.8]
core.climb[UAV-1,10]: continuous [0, 28.8]
core.climb[UAV-1,11]: continuous [0, 28.8]
core.d[UAV-1,BRIDGE,1]: binary
core.d[UAV-1,BRIDGE,2]: binary
core.d[UAV-1,BRIDGE,3]: binary
core.d[UAV-1,DAM,1]: binary
core.d[UAV-1,DAM,2]: binary
core.d[UAV-1,DAM,3]: binary
core.descent[UAV-1,0]: continuous [0, 86.4]
core.descent[UAV-1,1]: continuous [0, 86.4]
core.descent[UAV-1,2]: continuous [0, 86.4]
core.descent[UAV-1,3]: continuous [0, 86.4]
core.descent[UAV-1,4]: continuous [0, 86.4]
core.descent[UAV-1,5]: continuous [0, 86.4]
core.descent[UAV-1,6]: continuous [0, 86.4]
core.descent[UAV-1,7]: continuous [0, 86.4]
core.descent[UAV-1,8]: continuous [0, 86.4]
core.descent[UAV-1,9]: continuous [0, 86.4]
core.descent[UAV-1,10]: continuous [0, 86.4]
core.descent[UAV-1,11]: continuous [0, 86.4]
core.fuel[UAV-1,0]: continuous [0, 2000]
core.fuel[UAV-1,1]: continuous [0, 2000]
core.fuel[UAV-1,2]: continuous [0, 2000]
core.fuel[UAV-1,3]: continuous [0, 2000]
core.fuel[UAV-1,4]: continuous [0, 2000]
core.fuel[UAV-1,5]: continuous [0, 2000]
core.fuel[UAV-1,6]: continuous [0, 2000]
core.fuel[UAV-1,7]: continuous [0, 2000]
core.fuel[UAV-1,8]: continuous [0, 2000]
core.fuel[UAV-1,9]: continuous [0, 2000]
core.fuel[UAV-1,10]: continuous [0, 2000]
core.fuel[UAV-1,11]: continuous [0, 2000]
core.fuel[UAV-1,12]: continuous [0, 2000]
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
core.heading[UAV-1,8,0]: binary
core.heading[UAV-1,8,1]: binary
core.heading[UAV-1,8,2]: binary
core.heading[UAV-1,8,3]: binary
core.heading[UAV-1,8,4]: binary
core.heading[UAV-1,8,5]: binary
core.heading[UAV-1,8,6]: binary
core.heading[UAV-1,8,7]: binary
core.heading[UAV-1,9,0]: binary
core.heading[UAV-1,9,1]: binary
core.heading[UAV-1,9,2]: binary
core.heading[UAV-1,9,3]: binary
core.heading[UAV-1,9,4]: binary
core.heading[UAV-1,9,5]: binary
core.heading[UAV-1,9,6]: binary
core.heading[UAV-1,9,7]: binary
core.heading[UAV-1,10,0]: binary
core.heading[UAV-1,10,1]: binary
core.heading[UAV-1,10,2]: binary
core.heading[UAV-1,10,3]: binary
core.heading[UAV-1,10,4]: binary
core.heading[UAV-1,10,5]: binary
core.heading[UAV-1,10,6]: binary
core.heading[UAV-1,10,7]: binary
core.heading[UAV-1,11,0]: binary
core.heading[UAV-1,11,1]: binary
core.heading[UAV-1,11,2]: binary
core.heading[UAV-1,11,3]: binary
core.heading[UAV-1,11,4]: binary
core.heading[UAV-1,11,5]: binary
core.heading[UAV-1,11,6]: binary
core.heading[UAV-1,11,7]: binary
core.s[UAV-1,band-1,cruise,0]: fixed 0 (binary)
core.s[UAV-1,band-1,cruise,1]: binary
core.s[UAV-1,band-1,cruise,2]: binary
core.s[UAV-1,band-1,cruise,3]: binary
core.s[UAV-1,band-1,cruise,4]: fixed 0 (binary)
core.s[UAV-1,band-1,loiter,0]: fixed 0 (binary)
core.s[UAV-1,band-1,loiter,1]: binary
core.s[UAV-1,band-1,loiter,2]: binary
core.s[UAV-1,band-1,loiter,3]: binary
core.s[UAV-1,band-1,loiter,4]: fixed 0 (binary)
core.s[UAV-1,band-1,military,0]: fixed 0 (binary)
core.s[UAV-1,band-1,military,1]: binary
core.s[UAV-1,band-1,military,2]: binary
core.s[UAV-1,band-1,military,3]: binary
core.s[UAV-1,band-1,military,4]: fixed 0 (binary)
core.s[UAV-1,band-2,cruise,0]: fixed 0 (binary)
core.s[UAV-1,band-2,cruise,1]: binary
core.s[UAV-1,band-2,cruise,2]: binary
core.s[UAV-1,band-2,cruise,3]: binary
core.s[UAV-1,band-2,cruise,4]: fixed 0 (binary)
core.s[UAV-1,band-2,loiter,0]: fixed 0 (binary)
core.s[UAV-1,band-2,loiter,1]: binary
core.s[UAV-1,band-2,loiter,2]: binary
core.s[UAV-1,band-2,loiter,3]: binary
core.s[UAV-1,band-2,loiter,4]: fixed 0 (binary)
core.s[UAV-1,band-2,military,0]: fixed 0 (binary)
core.s[UAV-1,band-2,military,1]: binary
core.s[UAV-1,band-2,military,2]: binary
core.s[UAV-1,band-2,military,3]: binary
core.s[UAV-1,band-2,military,4]: fixed 0 (binary)
core.s[UAV-1,band-3,cruise,0]: fixed 0 (binary)
core.s[UAV-1,band-3,cruise,1]: binary
core.s[UAV-1,band-3,cruise,2]: binary
core.s[UAV-1,band-3,cruise,3]: binary
core.s[UAV-1,band-3,cruise,4]: fixed 0 (binary)
core.s[UAV-1,band-3,loiter,0]: fixed 0 (binary)
core.s[UAV-1,band-3,loiter,1]: binary
core.s[UAV-1,band-3,loiter,2]: binary
core.s[UAV-1,band-3,loiter,3]: binary
core.s[UAV-1,band-3,loiter,4]: fixed 0 (binary)
core.s[UAV-1,band-3,military,0]: fixed 0 (binary)
core.s[UAV-1,band-3,military,1]: binary
core.s[UAV-1,band-3,military,2]: binary
core.s[UAV-1,band-3,military,3]: binary
core.s[UAV-1,band-3,military,4]: fixed 0 (binary)
core.s[UAV-1,band-4,cruise,0]: fixed 0 (binary)
core.s[UAV-1,band-4,cruise,1]: binary
core.s[UAV-1,band-4,cruise,2]: binary
core.s[UAV-1,band-4,cruise,3]: binary
core.s[UAV-1,band-4,cruise,4]: fixed 0 (binary)
core.s[UAV-1,band-4,loiter,0]: fixed 0 (binary)
core.s[UAV-1,band-4,loiter,1]: binary
core.s[UAV-1,band-4,loiter,2]: binary
core.s[UAV-1,band-4,loiter,3]: binary
core.s[UAV-1,band-4,loiter,4]: fixed 0 (binary)
core.s[UAV-1,band-4,military,0]: fixed 0 (binary)
core.s[UAV-1,band-4,military,1]: binary
core.s[UAV-1,band-4,military,2]: binary
core.s[UAV-1,band-4,military,3]: binary
core.s[UAV-1,band-4,military,4]: fixed 0 (binary)
core.vx[UAV-1,0]: fixed 0 (continuous)
core.vx[UAV-1,1]: fixed 0 (continuous)
core.vx[UAV-1,2]: fixed 0 (continuous)
core.vx[UAV-1,3]: continuous [-232, 232]
core.vx[UAV-1,4]: continuous [-232, 232]
core.vx[UAV-1,5]: continuous [-232, 232]
core.vx[UAV-1,6]: continuous [-232, 232]
core.vx[UAV-1,7]: continuous [-232, 232]
core.vx[UAV-1,8]: continuous [-232, 232]
core.vx[UAV-1,9]: continuous [-232, 232]
core.vx[UAV-1,10]: continuous [-232, 232]
core.vx[UAV-1,11]: continuous [-232, 232]
core.vx[UAV-1,12]: fixed 0 (continuous)
core.vy[UAV-1,0]: fixed 0 (continuous)
core.vy[UAV-1,1]: fixed 0 (continuous)
core.vy[UAV-1,2]: fixed 0 (continuous)
core.vy[UAV-1,3]: continuous [-232, 232]
core.vy[UAV-1,4]: continuous [-232, 232]
core.vy[UAV-1,5]: continuous [-232, 232]
core.vy[UAV-1,6]: continuous [-232, 232]
core.vy[UAV-1,7]: continuous [-232, 232]
core.vy[UAV-1,8]: continuous [-232, 232]
core.vy[UAV-1,9]: continuous [-232, 232]
core.vy[UAV-1,10]: continuous [-232, 232]
core.vy[UAV-1,11]: continuous [-232, 232]
core.vy[UAV-1,12]: fixed 0 (continuous)
core.x[UAV-1,0]: continuous [20, 20]
core.x[UAV-1,1]: continuous [12.2666667, 27.7333333]
core.x[UAV-1,2]: continuous [4.53333333, 35.4666667]
core.x[UAV-1,3]: continuous [0, 43.2]
core.x[UAV-1,4]: continuous [0, 50.9333333]
core.x[UAV-1,5]: continuous [0, 58.6666667]
core.x[UAV-1,6]: continuous [0, 66.4]
core.x[UAV-1,7]: continuous [0, 58.6666667]
core.x[UAV-1,8]: continuous [0, 50.9333333]
core.x[UAV-1,9]: continuous [0, 43.2]
core.x[UAV-1,10]: continuous [4.53333333, 35.4666667]
core.x[UAV-1,11]: continuous [12.2666667, 27.7333333]
core.x[UAV-1,12]: continuous [20, 20]
core.y[UAV-1,0]: continuous [30, 30]
core.y[UAV-1,1]: continuous [22.2666667, 37.7333333]
core.y[UAV-1,2]: continuous [14.5333333, 45.4666667]
core.y[UAV-1,3]: continuous [6.8, 53.2]
core.y[UAV-1,4]: continuous [0, 60]
core.y[UAV-1,5]: continuous [0, 60]
core.y[UAV-1,6]: continuous [0, 60]
core.y[UAV-1,7]: continuous [0, 60]
core.y[UAV-1,8]: continuous [0, 60]
core.y[UAV-1,9]: continuous [6.8, 53.2]
core.y[UAV-1,10]: continuous [14.5333333, 45.4666667]
core.y[UAV-1,11]: continuous [22.2666667, 37.7333333]
core.y[UAV-1,12]: continuous [30, 30]
core.z[UAV-1,0]: continuous [0, 0]
core.z[UAV-1,1]: continuous [0, 0.96]
core.z[UAV-1,2]: continuous [0, 1.92]
core.z[UAV-1,3]: continuous [0, 2.88]
core.z[UAV-1,4]: continuous [0, 3.84]
core.z[UAV-1,5]: continuous [0, 4.8]
core.z[UAV-1,6]: continuous [0, 5.76]
core.z[UAV-1,7]: continuous [0, 6]
core.z[UAV-1,8]: continuous [0, 6]
core.z[UAV-1,9]: continuous [0, 6]
core.z[UAV-1,10]: continuous [0, 5.76]
core.z[UAV-1,11]: continuous [0, 2.88]
core.z[UAV-1,12]: continuous [0, 0]
