\ objective term (maximised): core.objective.fuel
\ equations: (3)
\ mission: collision
\ components: objective_fuel
\ terms: 14
core.objective_fuel:
  +7.14285714e-06 core.fuel[UAV-1,0]
  +7.14285714e-06 core.fuel[UAV-1,1]
  +7.14285714e-06 core.fuel[UAV-1,2]
  +7.14285714e-06 core.fuel[UAV-1,3]
  +7.14285714e-06 core.fuel[UAV-1,4]
  +7.14285714e-06 core.fuel[UAV-1,5]
  +7.14285714e-06 core.fuel[UAV-1,6]
  +9.52380952e-05 core.fuel[UAV-2,0]
  +9.52380952e-05 core.fuel[UAV-2,1]
  +9.52380952e-05 core.fuel[UAV-2,2]
  +9.52380952e-05 core.fuel[UAV-2,3]
  +9.52380952e-05 core.fuel[UAV-2,4]
  +9.52380952e-05 core.fuel[UAV-2,5]
  +9.52380952e-05 core.fuel[UAV-2,6]
