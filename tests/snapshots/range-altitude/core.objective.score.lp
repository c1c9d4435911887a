\ objective term (maximised): core.objective.score
\ equations: (3)
\ mission: range-altitude
\ components: objective_score
\ terms: 2
core.objective_score:
  +1 core.d[UAV-1,W1,1]
  +1 core.d[UAV-1,W1,2]
