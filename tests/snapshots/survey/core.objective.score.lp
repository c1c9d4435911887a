\ objective term (maximised): core.objective.score
\ equations: (3)
\ mission: survey
\ components: objective_score
\ terms: 6
core.objective_score:
  +1 core.d[UAV-1,BRIDGE,1]
  +1 core.d[UAV-1,BRIDGE,2]
  +1 core.d[UAV-1,BRIDGE,3]
  +1 core.d[UAV-1,DAM,1]
  +1 core.d[UAV-1,DAM,2]
  +1 core.d[UAV-1,DAM,3]
