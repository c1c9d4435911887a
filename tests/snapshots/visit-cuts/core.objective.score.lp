\ objective term (maximised): core.objective.score
\ equations: (3)
\ mission: visit-cuts
\ components: objective_score
\ terms: 7
core.objective_score:
  +1 core.d[UAV-1,W1,1]
  +1 core.d[UAV-1,W1,2]
  +1 core.d[UAV-1,W1,3]
  +1 core.d[UAV-1,W2,2]
  +1 core.d[UAV-1,W2,3]
  +1 core.d[UAV-1,W2,4]
  +1 core.d[UAV-1,W3,3]
