\ objective term (maximised): core.objective.score
\ equations: (3)
\ mission: mass-nominal
\ components: objective_score
\ terms: 2
core.objective_score:
  +1 core.d[UAV-1,W1,1]
  +1 core.d[UAV-1,W1,2]
