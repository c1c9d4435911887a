\ objective term (maximised): core.objective.speed
\ equations: (3)
\ mission: mass-nominal
\ components: objective_speed
\ terms: 24
core.objective_speed:
  -0.000582857143 core.s[UAV-1,band-1,cruise,1]
  -0.000582857143 core.s[UAV-1,band-1,cruise,2]
  -0.000371428571 core.s[UAV-1,band-1,loiter,1]
  -0.000371428571 core.s[UAV-1,band-1,loiter,2]
  -0.000662857143 core.s[UAV-1,band-1,military,1]
  -0.000662857143 core.s[UAV-1,band-1,military,2]
  -0.000582857143 core.s[UAV-1,band-2,cruise,1]
  -0.000582857143 core.s[UAV-1,band-2,cruise,2]
  -0.000371428571 core.s[UAV-1,band-2,loiter,1]
  -0.000371428571 core.s[UAV-1,band-2,loiter,2]
  -0.000662857143 core.s[UAV-1,band-2,military,1]
  -0.000662857143 core.s[UAV-1,band-2,military,2]
  -0.000582857143 core.s[UAV-1,band-3,cruise,1]
  -0.000582857143 core.s[UAV-1,band-3,cruise,2]
  -0.000371428571 core.s[UAV-1,band-3,loiter,1]
  -0.000371428571 core.s[UAV-1,band-3,loiter,2]
  -0.000662857143 core.s[UAV-1,band-3,military,1]
  -0.000662857143 core.s[UAV-1,band-3,military,2]
  -0.000582857143 core.s[UAV-1,band-4,cruise,1]
  -0.000582857143 core.s[UAV-1,band-4,cruise,2]
  -0.000371428571 core.s[UAV-1,band-4,loiter,1]
  -0.000371428571 core.s[UAV-1,band-4,loiter,2]
  -0.000662857143 core.s[UAV-1,band-4,military,1]
  -0.000662857143 core.s[UAV-1,band-4,military,2]
