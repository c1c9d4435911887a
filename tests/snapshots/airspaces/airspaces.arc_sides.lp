\ family: airspaces.arc_sides
\ equations: (2.15')
\ mission: airspaces
\ components: arc_sides
\ rows: 11
airspaces.arc_sides[UAV-1,Q1,0,1,1]: +5.9 airspaces.side[UAV-1,Q1,0,1] +1 core.x[UAV-1,1] <= 27.4
airspaces.arc_sides[UAV-1,Q1,1,0,2]: +34.3 airspaces.side[UAV-1,Q1,1,0] -0.025 core.vx[UAV-1,2] -1 core.x[UAV-1,2] <= 5.8
airspaces.arc_sides[UAV-1,Q1,1,0,3]: +34.3 airspaces.side[UAV-1,Q1,1,0] -0.025 core.vx[UAV-1,3] -1 core.x[UAV-1,3] <= 5.8
airspaces.arc_sides[UAV-1,Q1,1,1,2]: +17.5 airspaces.side[UAV-1,Q1,1,1] +0.025 core.vx[UAV-1,2] +1 core.x[UAV-1,2] <= 39
airspaces.arc_sides[UAV-1,Q1,1,1,3]: +29.1 airspaces.side[UAV-1,Q1,1,1] +0.025 core.vx[UAV-1,3] +1 core.x[UAV-1,3] <= 50.6
airspaces.arc_sides[UAV-1,Q1,1,2,2]: +24.3 airspaces.side[UAV-1,Q1,1,2] -0.025 core.vy[UAV-1,2] -1 core.y[UAV-1,2] <= 5.8
airspaces.arc_sides[UAV-1,Q1,1,2,3]: +24.3 airspaces.side[UAV-1,Q1,1,2] -0.025 core.vy[UAV-1,3] -1 core.y[UAV-1,3] <= 5.8
airspaces.arc_sides[UAV-1,Q1,1,3,2]: +34.5 airspaces.side[UAV-1,Q1,1,3] +0.025 core.vy[UAV-1,2] +1 core.y[UAV-1,2] <= 39
airspaces.arc_sides[UAV-1,Q1,1,3,3]: +46.1 airspaces.side[UAV-1,Q1,1,3] +0.025 core.vy[UAV-1,3] +1 core.y[UAV-1,3] <= 50.6
airspaces.arc_sides[UAV-1,Q1,2,1,4]: +17.5 airspaces.side[UAV-1,Q1,2,1] +0.025 core.vx[UAV-1,4] +1 core.x[UAV-1,4] <= 39
airspaces.arc_sides[UAV-1,Q1,2,1,5]: +5.9 airspaces.side[UAV-1,Q1,2,1] +0.025 core.vx[UAV-1,5] +1 core.x[UAV-1,5] <= 27.4
