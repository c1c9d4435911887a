\ objective term (maximised): core.objective.speed
\ equations: (3)
\ mission: flight-dynamics
\ components: objective_speed
\ terms: 18
core.objective_speed:
  -0.000453333333 core.s[UAV-1,high,cruise,1]
  -0.000453333333 core.s[UAV-1,high,cruise,2]
  -0.000453333333 core.s[UAV-1,high,cruise,3]
  -0.000288888889 core.s[UAV-1,high,loiter,1]
  -0.000288888889 core.s[UAV-1,high,loiter,2]
  -0.000288888889 core.s[UAV-1,high,loiter,3]
  -0.000515555556 core.s[UAV-1,high,military,1]
  -0.000515555556 core.s[UAV-1,high,military,2]
  -0.000515555556 core.s[UAV-1,high,military,3]
  -0.000453333333 core.s[UAV-1,low,cruise,1]
  -0.000453333333 core.s[UAV-1,low,cruise,2]
  -0.000453333333 core.s[UAV-1,low,cruise,3]
  -0.000288888889 core.s[UAV-1,low,loiter,1]
  -0.000288888889 core.s[UAV-1,low,loiter,2]
  -0.000288888889 core.s[UAV-1,low,loiter,3]
  -0.000515555556 core.s[UAV-1,low,military,1]
  -0.000515555556 core.s[UAV-1,low,military,2]
  -0.000515555556 core.s[UAV-1,low,military,3]
