\ objective term (maximised): mass_dynamics.objective.takeoff_fuel
\ equations: (3')
\ mission: mass-nominal
\ components: objective_takeoff_fuel
\ terms: 1
mass_dynamics.objective_takeoff_fuel:
  -5e-05 core.fuel[UAV-1,0]
