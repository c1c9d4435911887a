\ objective term (maximised): core.objective.altitude
\ equations: (3)
\ mission: survey
\ components: objective_altitude
\ terms: 13
core.objective_altitude:
  +7.69230769e-05 core.z[UAV-1,0]
  +7.69230769e-05 core.z[UAV-1,1]
  +7.69230769e-05 core.z[UAV-1,2]
  +7.69230769e-05 core.z[UAV-1,3]
  +7.69230769e-05 core.z[UAV-1,4]
  +7.69230769e-05 core.z[UAV-1,5]
  +7.69230769e-05 core.z[UAV-1,6]
  +7.69230769e-05 core.z[UAV-1,7]
  +7.69230769e-05 core.z[UAV-1,8]
  +7.69230769e-05 core.z[UAV-1,9]
  +7.69230769e-05 core.z[UAV-1,10]
  +7.69230769e-05 core.z[UAV-1,11]
  +7.69230769e-05 core.z[UAV-1,12]
