\ family: core.visit_distance
\ equations: (2.13)
\ mission: mass-nominal
\ components: visit_distance
\ rows: 50
core.visit_distance[UAV-1,W1,1,2]: +1.24199153 core.d[UAV-1,W1,1] +0.309016994 core.x[UAV-1,2] +0.951056516 core.y[UAV-1,2] <= 41.8344406
core.visit_distance[UAV-1,W1,1,3]: +15.7039869 core.d[UAV-1,W1,1] -0.309016994 core.x[UAV-1,2] +0.951056516 core.y[UAV-1,2] <= 31.5750763
core.visit_distance[UAV-1,W1,1,4]: +30.9088062 core.d[UAV-1,W1,1] -0.809016994 core.x[UAV-1,2] +0.587785252 core.y[UAV-1,2] <= 19.5144704
core.visit_distance[UAV-1,W1,1,5]: +30.7893611 core.d[UAV-1,W1,1] -1 core.x[UAV-1,2] <= 0
core.visit_distance[UAV-1,W1,1,6]: +34.9057459 core.d[UAV-1,W1,1] -0.809016994 core.x[UAV-1,2] -0.587785252 core.y[UAV-1,2] <= 0
core.visit_distance[UAV-1,W1,1,7]: +22.1711712 core.d[UAV-1,W1,1] -0.309016994 core.x[UAV-1,2] -0.951056516 core.y[UAV-1,2] <= 0
core.visit_distance[UAV-1,W1,1,8]: +7.70917584 core.d[UAV-1,W1,1] +0.309016994 core.x[UAV-1,2] -0.951056516 core.y[UAV-1,2] <= 10.2593642
core.visit_distance[UAV-1,W1,1,14]: +9.50257503 core.d[UAV-1,W1,1] -0.150383733 core.x[UAV-1,2] +0.852868532 core.y[UAV-1,2] +0.5 core.z[UAV-1,2] <= 29.7552353
core.visit_distance[UAV-1,W1,1,15]: +8.06257503 core.d[UAV-1,W1,1] -0.150383733 core.x[UAV-1,2] +0.852868532 core.y[UAV-1,2] -0.5 core.z[UAV-1,2] <= 28.3152353
core.visit_distance[UAV-1,W1,1,16]: +26.1139683 core.d[UAV-1,W1,1] -0.663413948 core.x[UAV-1,2] +0.556670399 core.y[UAV-1,2] +0.5 core.z[UAV-1,2] <= 19.9214573
core.visit_distance[UAV-1,W1,1,17]: +24.6739683 core.d[UAV-1,W1,1] -0.663413948 core.x[UAV-1,2] +0.556670399 core.y[UAV-1,2] -0.5 core.z[UAV-1,2] <= 18.4814573
core.visit_distance[UAV-1,W1,1,18]: +26.8703772 core.d[UAV-1,W1,1] -0.866025404 core.x[UAV-1,2] +0.5 core.z[UAV-1,2] <= 1.44
core.visit_distance[UAV-1,W1,1,19]: +25.4303772 core.d[UAV-1,W1,1] -0.866025404 core.x[UAV-1,2] -0.5 core.z[UAV-1,2] <= 0
core.visit_distance[UAV-1,W1,1,20]: +29.899327 core.d[UAV-1,W1,1] -0.663413948 core.x[UAV-1,2] -0.556670399 core.y[UAV-1,2] +0.5 core.z[UAV-1,2] <= 1.44
core.visit_distance[UAV-1,W1,1,21]: +28.459327 core.d[UAV-1,W1,1] -0.663413948 core.x[UAV-1,2] -0.556670399 core.y[UAV-1,2] -0.5 core.z[UAV-1,2] <= 0
core.visit_distance[UAV-1,W1,1,22]: +15.302081 core.d[UAV-1,W1,1] -0.150383733 core.x[UAV-1,2] -0.852868532 core.y[UAV-1,2] +0.5 core.z[UAV-1,2] <= 1.44
core.visit_distance[UAV-1,W1,1,23]: +13.862081 core.d[UAV-1,W1,1] -0.150383733 core.x[UAV-1,2] -0.852868532 core.y[UAV-1,2] -0.5 core.z[UAV-1,2] <= 0
core.visit_distance[UAV-1,W1,1,24]: +4.28487471 core.d[UAV-1,W1,1] +0.433012702 core.x[UAV-1,2] -0.75 core.y[UAV-1,2] +0.5 core.z[UAV-1,2] <= 15.8160217
core.visit_distance[UAV-1,W1,1,25]: +2.84487471 core.d[UAV-1,W1,1] +0.433012702 core.x[UAV-1,2] -0.75 core.y[UAV-1,2] -0.5 core.z[UAV-1,2] <= 14.3760217
core.visit_distance[UAV-1,W1,1,32]: +13.3432368 core.d[UAV-1,W1,1] -0.404508497 core.x[UAV-1,2] +0.293892626 core.y[UAV-1,2] +0.866025404 core.z[UAV-1,2] <= 12.2513884
core.visit_distance[UAV-1,W1,1,33]: +10.8490836 core.d[UAV-1,W1,1] -0.404508497 core.x[UAV-1,2] +0.293892626 core.y[UAV-1,2] -0.866025404 core.z[UAV-1,2] <= 9.75723519
core.visit_distance[UAV-1,W1,1,34]: +15.3417067 core.d[UAV-1,W1,1] -0.404508497 core.x[UAV-1,2] -0.293892626 core.y[UAV-1,2] +0.866025404 core.z[UAV-1,2] <= 2.49415316
core.visit_distance[UAV-1,W1,1,35]: +12.8475535 core.d[UAV-1,W1,1] -0.404508497 core.x[UAV-1,2] -0.293892626 core.y[UAV-1,2] -0.866025404 core.z[UAV-1,2] <= 0
core.visit_distance[UAV-1,W1,1,36]: +1.74342162 core.d[UAV-1,W1,1] +0.154508497 core.x[UAV-1,2] -0.475528258 core.y[UAV-1,2] +0.866025404 core.z[UAV-1,2] <= 7.62383527
core.visit_distance[UAV-1,W1,2,2]: +1.24199153 core.d[UAV-1,W1,2] +0.309016994 core.x[UAV-1,4] +0.951056516 core.y[UAV-1,4] <= 41.8344406
core.visit_distance[UAV-1,W1,2,3]: +15.7039869 core.d[UAV-1,W1,2] -0.309016994 core.x[UAV-1,4] +0.951056516 core.y[UAV-1,4] <= 31.5750763
core.visit_distance[UAV-1,W1,2,4]: +30.9088062 core.d[UAV-1,W1,2] -0.809016994 core.x[UAV-1,4] +0.587785252 core.y[UAV-1,4] <= 19.5144704
core.visit_distance[UAV-1,W1,2,5]: +30.7893611 core.d[UAV-1,W1,2] -1 core.x[UAV-1,4] <= 0
core.visit_distance[UAV-1,W1,2,6]: +34.9057459 core.d[UAV-1,W1,2] -0.809016994 core.x[UAV-1,4] -0.587785252 core.y[UAV-1,4] <= 0
core.visit_distance[UAV-1,W1,2,7]: +22.1711712 core.d[UAV-1,W1,2] -0.309016994 core.x[UAV-1,4] -0.951056516 core.y[UAV-1,4] <= 0
core.visit_distance[UAV-1,W1,2,8]: +7.70917584 core.d[UAV-1,W1,2] +0.309016994 core.x[UAV-1,4] -0.951056516 core.y[UAV-1,4] <= 10.2593642
core.visit_distance[UAV-1,W1,2,12]: +0.624874707 core.d[UAV-1,W1,2] +0.433012702 core.x[UAV-1,4] +0.75 core.y[UAV-1,4] +0.5 core.z[UAV-1,4] <= 42.1560217
core.visit_distance[UAV-1,W1,2,14]: +10.942575 core.d[UAV-1,W1,2] -0.150383733 core.x[UAV-1,4] +0.852868532 core.y[UAV-1,4] +0.5 core.z[UAV-1,4] <= 31.1952353
core.visit_distance[UAV-1,W1,2,15]: +8.06257503 core.d[UAV-1,W1,2] -0.150383733 core.x[UAV-1,4] +0.852868532 core.y[UAV-1,4] -0.5 core.z[UAV-1,4] <= 28.3152353
core.visit_distance[UAV-1,W1,2,16]: +27.5539683 core.d[UAV-1,W1,2] -0.663413948 core.x[UAV-1,4] +0.556670399 core.y[UAV-1,4] +0.5 core.z[UAV-1,4] <= 21.3614573
core.visit_distance[UAV-1,W1,2,17]: +24.6739683 core.d[UAV-1,W1,2] -0.663413948 core.x[UAV-1,4] +0.556670399 core.y[UAV-1,4] -0.5 core.z[UAV-1,4] <= 18.4814573
core.visit_distance[UAV-1,W1,2,18]: +28.3103772 core.d[UAV-1,W1,2] -0.866025404 core.x[UAV-1,4] +0.5 core.z[UAV-1,4] <= 2.88
core.visit_distance[UAV-1,W1,2,19]: +25.4303772 core.d[UAV-1,W1,2] -0.866025404 core.x[UAV-1,4] -0.5 core.z[UAV-1,4] <= 0
core.visit_distance[UAV-1,W1,2,20]: +31.339327 core.d[UAV-1,W1,2] -0.663413948 core.x[UAV-1,4] -0.556670399 core.y[UAV-1,4] +0.5 core.z[UAV-1,4] <= 2.88
core.visit_distance[UAV-1,W1,2,21]: +28.459327 core.d[UAV-1,W1,2] -0.663413948 core.x[UAV-1,4] -0.556670399 core.y[UAV-1,4] -0.5 core.z[UAV-1,4] <= 0
core.visit_distance[UAV-1,W1,2,22]: +16.742081 core.d[UAV-1,W1,2] -0.150383733 core.x[UAV-1,4] -0.852868532 core.y[UAV-1,4] +0.5 core.z[UAV-1,4] <= 2.88
core.visit_distance[UAV-1,W1,2,23]: +13.862081 core.d[UAV-1,W1,2] -0.150383733 core.x[UAV-1,4] -0.852868532 core.y[UAV-1,4] -0.5 core.z[UAV-1,4] <= 0
core.visit_distance[UAV-1,W1,2,24]: +5.72487471 core.d[UAV-1,W1,2] +0.433012702 core.x[UAV-1,4] -0.75 core.y[UAV-1,4] +0.5 core.z[UAV-1,4] <= 17.2560217
core.visit_distance[UAV-1,W1,2,25]: +2.84487471 core.d[UAV-1,W1,2] +0.433012702 core.x[UAV-1,4] -0.75 core.y[UAV-1,4] -0.5 core.z[UAV-1,4] <= 14.3760217
core.visit_distance[UAV-1,W1,2,30]: +1.00398263 core.d[UAV-1,W1,2] +0.154508497 core.x[UAV-1,4] +0.475528258 core.y[UAV-1,4] +0.866025404 core.z[UAV-1,4] <= 25.9055266
core.visit_distance[UAV-1,W1,2,32]: +15.83739 core.d[UAV-1,W1,2] -0.404508497 core.x[UAV-1,4] +0.293892626 core.y[UAV-1,4] +0.866025404 core.z[UAV-1,4] <= 14.7455415
core.visit_distance[UAV-1,W1,2,33]: +10.8490836 core.d[UAV-1,W1,2] -0.404508497 core.x[UAV-1,4] +0.293892626 core.y[UAV-1,4] -0.866025404 core.z[UAV-1,4] <= 9.75723519
core.visit_distance[UAV-1,W1,2,34]: +17.8358598 core.d[UAV-1,W1,2] -0.404508497 core.x[UAV-1,4] -0.293892626 core.y[UAV-1,4] +0.866025404 core.z[UAV-1,4] <= 4.98830633
core.visit_distance[UAV-1,W1,2,35]: +12.8475535 core.d[UAV-1,W1,2] -0.404508497 core.x[UAV-1,4] -0.293892626 core.y[UAV-1,4] -0.866025404 core.z[UAV-1,4] <= 0
core.visit_distance[UAV-1,W1,2,36]: +4.23757479 core.d[UAV-1,W1,2] +0.154508497 core.x[UAV-1,4] -0.475528258 core.y[UAV-1,4] +0.866025404 core.z[UAV-1,4] <= 10.1179884
