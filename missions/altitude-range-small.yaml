# yaml-language-server: $schema=../schemas/mission.schema.json
#
# Reduced Sect. 4.2.2 analogue: the altitude-range mission on a coarser grid.
#
# The paper's instance data is not published, so this is a comparable instance: both UAVs sit
# at their ground stations (start = end = station, antenna height A_u = 0.005 km), two waypoints
# lie on the x-axis, T = 200 steps of Δt = 0.025 h without fine steps (5 h), and the mass
# dependencies of Sect. 4.2.2 (φ^{alt,1} = 0.05, φ^{alt,2} = 0.5) make the ceiling grow as fuel
# burns. With C = 15 km, E = 6371 km the range is 23.30 z + 124.59 km.
#   WP-1 lies 240 km from the Heron's station: beyond the constant 185 km, reachable only
#        above ~4.6 km, which a Heron can do (sensor radius 10 km); too far for the Hunter.
#   WP-2 lies 350 km from the Heron's station: a Heron could fly there, but would need more
#        altitude than its 10 km sensor radius allows, so the Hunter (150 km away) must go.
# Reduced from altitude-range.yaml: a 0.2 h grid (T = 16, 3.2 h) and no fuel-dependent speed
# caps (phi_acc: 0); the fuel-dependent ceiling stays. Solves to optimality in about 10 s.
name: altitude-range-small
description: The altitude-range mission on a 0.2 h grid (T = 16), mass speed caps off.

time: {steps: 16, dt: 0.2, fine_steps: 0}
area: {min: [0, 0, 0], max: [560, 100, 14]}

uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 50, 0]}       # also end and ground station
  - {id: UAV-2, type: rq-5a-hunter, start: [520, 50, 0]}

waypoints:
  - {id: WP-1, position: [260, 50, 0]}
  - {id: WP-2, position: [370, 50, 0]}

operating_range:
  mode: altitude
  antenna_height: 0.005 km
  C: 15 km
  earth_radius: 6371 km

objective:
  M_air: 1000   # (29): with T = 200 the default 100 lets airtime outweigh a waypoint (T+1)/(2 M_air)

mass_dynamics:
  phi_alt1: 0.05
  phi_alt2: 0.5
  phi_acc: 0          # reduced: no fuel-dependent speed caps (they make it ~10x slower)

solver:
  time_limit: 10 min
