\ family: airspaces.sides
\ equations: (2.15')
\ mission: airspaces
\ components: sides
\ rows: 16
airspaces.sides[UAV-1,Q1,0,1,1]: +0.1 airspaces.side[UAV-1,Q1,0,1] +1 core.x[UAV-1,1] <= 21.6
airspaces.sides[UAV-1,Q1,0,1,2]: +11.7 airspaces.side[UAV-1,Q1,0,1] +1 core.x[UAV-1,2] <= 33.2
airspaces.sides[UAV-1,Q1,1,0,2]: +28.5 airspaces.side[UAV-1,Q1,1,0] -1 core.x[UAV-1,2] <= 0
airspaces.sides[UAV-1,Q1,1,0,3]: +28.5 airspaces.side[UAV-1,Q1,1,0] -1 core.x[UAV-1,3] <= 0
airspaces.sides[UAV-1,Q1,1,0,4]: +28.5 airspaces.side[UAV-1,Q1,1,0] -1 core.x[UAV-1,4] <= 0
airspaces.sides[UAV-1,Q1,1,1,2]: +11.7 airspaces.side[UAV-1,Q1,1,1] +1 core.x[UAV-1,2] <= 33.2
airspaces.sides[UAV-1,Q1,1,1,3]: +23.3 airspaces.side[UAV-1,Q1,1,1] +1 core.x[UAV-1,3] <= 44.8
airspaces.sides[UAV-1,Q1,1,1,4]: +11.7 airspaces.side[UAV-1,Q1,1,1] +1 core.x[UAV-1,4] <= 33.2
airspaces.sides[UAV-1,Q1,1,2,2]: +18.5 airspaces.side[UAV-1,Q1,1,2] -1 core.y[UAV-1,2] <= 0
airspaces.sides[UAV-1,Q1,1,2,3]: +18.5 airspaces.side[UAV-1,Q1,1,2] -1 core.y[UAV-1,3] <= 0
airspaces.sides[UAV-1,Q1,1,2,4]: +18.5 airspaces.side[UAV-1,Q1,1,2] -1 core.y[UAV-1,4] <= 0
airspaces.sides[UAV-1,Q1,1,3,2]: +28.7 airspaces.side[UAV-1,Q1,1,3] +1 core.y[UAV-1,2] <= 33.2
airspaces.sides[UAV-1,Q1,1,3,3]: +40.3 airspaces.side[UAV-1,Q1,1,3] +1 core.y[UAV-1,3] <= 44.8
airspaces.sides[UAV-1,Q1,1,3,4]: +28.7 airspaces.side[UAV-1,Q1,1,3] +1 core.y[UAV-1,4] <= 33.2
airspaces.sides[UAV-1,Q1,2,1,4]: +11.7 airspaces.side[UAV-1,Q1,2,1] +1 core.x[UAV-1,4] <= 33.2
airspaces.sides[UAV-1,Q1,2,1,5]: +0.1 airspaces.side[UAV-1,Q1,2,1] +1 core.x[UAV-1,5] <= 21.6
