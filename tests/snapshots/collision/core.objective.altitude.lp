\ objective term (maximised): core.objective.altitude
\ equations: (3)
\ mission: collision
\ components: objective_altitude
\ terms: 14
core.objective_altitude:
  +0.000142857143 core.z[UAV-1,0]
  +0.000142857143 core.z[UAV-1,1]
  +0.000142857143 core.z[UAV-1,2]
  +0.000142857143 core.z[UAV-1,3]
  +0.000142857143 core.z[UAV-1,4]
  +0.000142857143 core.z[UAV-1,5]
  +0.000142857143 core.z[UAV-1,6]
  +0.000142857143 core.z[UAV-2,0]
  +0.000142857143 core.z[UAV-2,1]
  +0.000142857143 core.z[UAV-2,2]
  +0.000142857143 core.z[UAV-2,3]
  +0.000142857143 core.z[UAV-2,4]
  +0.000142857143 core.z[UAV-2,5]
  +0.000142857143 core.z[UAV-2,6]
