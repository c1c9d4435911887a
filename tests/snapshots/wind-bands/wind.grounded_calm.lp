\ family: wind.grounded_calm
\ equations: extension (not in the paper)
\ mission: wind-bands
\ components: grounded_calm_band, grounded_calm_zone
\ rows: 18
wind.grounded_calm_band[UAV-1,band-3,cruise,1,ge_both]: +1 core.b[UAV-1,1] +1 core.s[UAV-1,band-3,cruise,2] -1 wind.carry_band[UAV-1,band-3,cruise,1] <= 1
wind.grounded_calm_band[UAV-1,band-3,cruise,1,le_airborne]: -1 core.b[UAV-1,1] +1 wind.carry_band[UAV-1,band-3,cruise,1] <= 0
wind.grounded_calm_band[UAV-1,band-3,cruise,1,le_next]: -1 core.s[UAV-1,band-3,cruise,2] +1 wind.carry_band[UAV-1,band-3,cruise,1] <= 0
wind.grounded_calm_band[UAV-1,band-3,loiter,1,ge_both]: +1 core.b[UAV-1,1] +1 core.s[UAV-1,band-3,loiter,2] -1 wind.carry_band[UAV-1,band-3,loiter,1] <= 1
wind.grounded_calm_band[UAV-1,band-3,loiter,1,le_airborne]: -1 core.b[UAV-1,1] +1 wind.carry_band[UAV-1,band-3,loiter,1] <= 0
wind.grounded_calm_band[UAV-1,band-3,loiter,1,le_next]: -1 core.s[UAV-1,band-3,loiter,2] +1 wind.carry_band[UAV-1,band-3,loiter,1] <= 0
wind.grounded_calm_band[UAV-1,band-3,military,1,ge_both]: +1 core.b[UAV-1,1] +1 core.s[UAV-1,band-3,military,2] -1 wind.carry_band[UAV-1,band-3,military,1] <= 1
wind.grounded_calm_band[UAV-1,band-3,military,1,le_airborne]: -1 core.b[UAV-1,1] +1 wind.carry_band[UAV-1,band-3,military,1] <= 0
wind.grounded_calm_band[UAV-1,band-3,military,1,le_next]: -1 core.s[UAV-1,band-3,military,2] +1 wind.carry_band[UAV-1,band-3,military,1] <= 0
wind.grounded_calm_band[UAV-1,band-4,cruise,1,ge_both]: +1 core.b[UAV-1,1] +1 core.s[UAV-1,band-4,cruise,2] -1 wind.carry_band[UAV-1,band-4,cruise,1] <= 1
wind.grounded_calm_band[UAV-1,band-4,cruise,1,le_airborne]: -1 core.b[UAV-1,1] +1 wind.carry_band[UAV-1,band-4,cruise,1] <= 0
wind.grounded_calm_band[UAV-1,band-4,cruise,1,le_next]: -1 core.s[UAV-1,band-4,cruise,2] +1 wind.carry_band[UAV-1,band-4,cruise,1] <= 0
wind.grounded_calm_band[UAV-1,band-4,loiter,1,ge_both]: +1 core.b[UAV-1,1] +1 core.s[UAV-1,band-4,loiter,2] -1 wind.carry_band[UAV-1,band-4,loiter,1] <= 1
wind.grounded_calm_band[UAV-1,band-4,loiter,1,le_airborne]: -1 core.b[UAV-1,1] +1 wind.carry_band[UAV-1,band-4,loiter,1] <= 0
wind.grounded_calm_band[UAV-1,band-4,loiter,1,le_next]: -1 core.s[UAV-1,band-4,loiter,2] +1 wind.carry_band[UAV-1,band-4,loiter,1] <= 0
wind.grounded_calm_band[UAV-1,band-4,military,1,ge_both]: +1 core.b[UAV-1,1] +1 core.s[UAV-1,band-4,military,2] -1 wind.carry_band[UAV-1,band-4,military,1] <= 1
wind.grounded_calm_band[UAV-1,band-4,military,1,le_airborne]: -1 core.b[UAV-1,1] +1 wind.carry_band[UAV-1,band-4,military,1] <= 0
wind.grounded_calm_band[UAV-1,band-4,military,1,le_next]: -1 core.s[UAV-1,band-4,military,2] +1 wind.carry_band[UAV-1,band-4,military,1] <= 0
