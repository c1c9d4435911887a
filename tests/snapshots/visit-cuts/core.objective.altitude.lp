\ objective term (maximised): core.objective.altitude
\ equations: (3)
\ mission: visit-cuts
\ components: objective_altitude
\ terms: 7
core.objective_altitude:
  +0.000142857143 core.z[UAV-1,0]
  +0.000142857143 core.z[UAV-1,1]
  +0.000142857143 core.z[UAV-1,2]
  +0.000142857143 core.z[UAV-1,3]
  +0.000142857143 core.z[UAV-1,4]
  +0.000142857143 core.z[UAV-1,5]
  +0.000142857143 core.z[UAV-1,6]
