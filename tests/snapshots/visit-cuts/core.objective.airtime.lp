\ objective term (maximised): core.objective.airtime
\ equations: (3)
\ mission: visit-cuts
\ components: objective_airtime
\ terms: 5
core.objective_airtime:
  -0.00166666667 core.b[UAV-1,1]
  -0.00333333333 core.b[UAV-1,2]
  -0.005 core.b[UAV-1,3]
  -0.00666666667 core.b[UAV-1,4]
  -0.00833333333 core.b[UAV-1,5]
