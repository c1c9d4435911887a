\ objective term (maximised): core.objective.fuel
\ equations: (3)
\ mission: survey
\ components: objective_fuel
\ terms: 13
core.objective_fuel:
  +3.84615385e-06 core.fuel[UAV-1,0]
  +3.84615385e-06 core.fuel[UAV-1,1]
  +3.84615385e-06 core.fuel[UAV-1,2]
  +3.84615385e-06 core.fuel[UAV-1,3]
  +3.84615385e-06 core.fuel[UAV-1,4]
  +3.84615385e-06 core.fuel[UAV-1,5]
  +3.84615385e-06 core.fuel[UAV-1,6]
  +3.84615385e-06 core.fuel[UAV-1,7]
  +3.84615385e-06 core.fuel[UAV-1,8]
  +3.84615385e-06 core.fuel[UAV-1,9]
  +3.84615385e-06 core.fuel[UAV-1,10]
  +3.84615385e-06 core.fuel[UAV-1,11]
  +3.84615385e-06 core.fuel[UAV-1,12]
