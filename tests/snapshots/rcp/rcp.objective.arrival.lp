\ objective term (maximised): rcp.objective.arrival
\ equations: (Sect. 3)
\ mission: rcp
\ components: objective_arrival
\ terms: 1
rcp.objective_arrival:
  -1 rcp.arrival
