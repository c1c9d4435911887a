\ family: airspaces.sides
\ equations: (2.15')
\ mission: airspaces-moving
\ components: sides
\ rows: 21
airspaces.sides[UAV-1,closed-early,1,0,2]: +24 airspaces.side[UAV-1,closed-early,1,0] -1 core.x[UAV-1,2] <= 0
airspaces.sides[UAV-1,closed-early,1,0,3]: +24 airspaces.side[UAV-1,closed-early,1,0] -1 core.x[UAV-1,3] <= 0
airspaces.sides[UAV-1,closed-early,1,1,2]: +15.2 airspaces.side[UAV-1,closed-early,1,1] +1 core.x[UAV-1,2] <= 33.2
airspaces.sides[UAV-1,closed-early,1,1,3]: +26.8 airspaces.side[UAV-1,closed-early,1,1] +1 core.x[UAV-1,3] <= 44.8
airspaces.sides[UAV-1,closed-early,1,2,2]: +14 airspaces.side[UAV-1,closed-early,1,2] -1 core.y[UAV-1,2] <= 0
airspaces.sides[UAV-1,closed-early,1,2,3]: +14 airspaces.side[UAV-1,closed-early,1,2] -1 core.y[UAV-1,3] <= 0
airspaces.sides[UAV-1,closed-early,1,3,2]: +33.2 airspaces.side[UAV-1,closed-early,1,3] +1 core.y[UAV-1,2] <= 33.2
airspaces.sides[UAV-1,closed-early,1,3,3]: +44.8 airspaces.side[UAV-1,closed-early,1,3] +1 core.y[UAV-1,3] <= 44.8
airspaces.sides[UAV-1,closed-early,1,5,2]: +2.88 airspaces.side[UAV-1,closed-early,1,5] +1 core.z[UAV-1,2] <= 2.88
airspaces.sides[UAV-1,closed-early,1,5,3]: +4.32 airspaces.side[UAV-1,closed-early,1,5] +1 core.z[UAV-1,3] <= 4.32
airspaces.sides[UAV-1,drifting,1,0,2]: +7.2 airspaces.side[UAV-1,drifting,1,0] +1 core.y[UAV-1,2] <= 33.2
airspaces.sides[UAV-1,drifting,1,0,3]: +18.8 airspaces.side[UAV-1,drifting,1,0] +1 core.y[UAV-1,3] <= 44.8
airspaces.sides[UAV-1,drifting,1,2,2]: +18.1895636 airspaces.side[UAV-1,drifting,1,2] +0.847998304 core.x[UAV-1,2] -0.52999894 core.y[UAV-1,2] <= 28.1535437
airspaces.sides[UAV-1,drifting,1,2,3]: +28.0263439 airspaces.side[UAV-1,drifting,1,2] +0.847998304 core.x[UAV-1,3] -0.52999894 core.y[UAV-1,3] <= 37.990324
airspaces.sides[UAV-1,drifting,1,4,2]: +2.88 airspaces.side[UAV-1,drifting,1,4] +1 core.z[UAV-1,2] <= 2.88
airspaces.sides[UAV-1,drifting,1,4,3]: +4.32 airspaces.side[UAV-1,drifting,1,4] +1 core.z[UAV-1,3] <= 4.32
airspaces.sides[UAV-1,drifting,2,0,4]: +7.2 airspaces.side[UAV-1,drifting,2,0] +1 core.y[UAV-1,4] <= 33.2
airspaces.sides[UAV-1,drifting,2,2,4]: +23.2775534 airspaces.side[UAV-1,drifting,2,2] +0.847998304 core.x[UAV-1,4] -0.52999894 core.y[UAV-1,4] <= 28.1535437
airspaces.sides[UAV-1,drifting,2,2,5]: +13.4407731 airspaces.side[UAV-1,drifting,2,2] +0.847998304 core.x[UAV-1,5] -0.52999894 core.y[UAV-1,5] <= 18.3167634
airspaces.sides[UAV-1,drifting,2,4,4]: +5.76 airspaces.side[UAV-1,drifting,2,4] +1 core.z[UAV-1,4] <= 5.76
airspaces.sides[UAV-1,drifting,2,4,5]: +4.32 airspaces.side[UAV-1,drifting,2,4] +1 core.z[UAV-1,5] <= 4.32
