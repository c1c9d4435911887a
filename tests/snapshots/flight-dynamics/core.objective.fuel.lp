\ objective term (maximised): core.objective.fuel
\ equations: (3)
\ mission: flight-dynamics
\ components: objective_fuel
\ terms: 9
core.objective_fuel:
  +5.55555556e-06 core.fuel[UAV-1,0]
  +5.55555556e-06 core.fuel[UAV-1,1]
  +5.55555556e-06 core.fuel[UAV-1,2]
  +5.55555556e-06 core.fuel[UAV-1,3]
  +5.55555556e-06 core.fuel[UAV-1,4]
  +5.55555556e-06 core.fuel[UAV-1,5]
  +5.55555556e-06 core.fuel[UAV-1,6]
  +5.55555556e-06 core.fuel[UAV-1,7]
  +5.55555556e-06 core.fuel[UAV-1,8]
