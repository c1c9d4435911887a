# yaml-language-server: $schema=../schemas/mission.schema.json
#
# Sect. 4.2.2 analogue: the altitude-dependent operating range (2.3') along the x-axis.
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
# Full size (the paper needed 3908 s on 32-thread Gurobi): tested by validate, build and a
# short time-limited solve whose incumbent passes `uavdsl verify`; altitude-range-small.yaml
# (Δt = 0.1 h, T = 50) solves to optimality.
name: altitude-range
description: Altitude-dependent operating range (2.3') with two waypoints on the x-axis.

time: {steps: 200, dt: 0.025, fine_steps: 0}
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

solver:
  time_limit: 10 min
