\ objective term (maximised): core.objective.airtime
\ equations: (3)
\ mission: mass-nominal
\ components: objective_airtime
\ terms: 2
core.objective_airtime:
  -0.00333333333 core.b[UAV-1,1]
  -0.00666666667 core.b[UAV-1,2]
