\ objective term (maximised): core.objective.airtime
\ equations: (3)
\ mission: survey
\ components: objective_airtime
\ terms: 3
core.objective_airtime:
  -0.0025 core.b[UAV-1,1]
  -0.005 core.b[UAV-1,2]
  -0.0075 core.b[UAV-1,3]
