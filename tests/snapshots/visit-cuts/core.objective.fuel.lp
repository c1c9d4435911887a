\ objective term (maximised): core.objective.fuel
\ equations: (3)
\ mission: visit-cuts
\ components: objective_fuel
\ terms: 7
core.objective_fuel:
  +7.14285714e-06 core.fuel[UAV-1,0]
  +7.14285714e-06 core.fuel[UAV-1,1]
  +7.14285714e-06 core.fuel[UAV-1,2]
  +7.14285714e-06 core.fuel[UAV-1,3]
  +7.14285714e-06 core.fuel[UAV-1,4]
  +7.14285714e-06 core.fuel[UAV-1,5]
  +7.14285714e-06 core.fuel[UAV-1,6]
