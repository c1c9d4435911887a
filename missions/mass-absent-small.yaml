# yaml-language-server: $schema=../schemas/mission.schema.json
#
# Reduced Sect. 4.2.3 analogue without mass dependencies: the twin of mass-dynamics-small.yaml.
#
# A Heron TP and an RQ-5A Hunter, 1.2 h (T = 12, n_f = 1), four waypoints, an airport control
# zone (prism to 6 km) and a restricted box; the plugin stays on with the paper's "absence"
# settings φ^fuel = 0, φ^acc = 0, φ^{alt,2} = 1 (free take-off fuel, objective (3')).
#
# Solves to optimality (gap 1e-4) in about 15 s with HiGHS on 2 cores.
name: mass-absent-small
description: The reduced mass-dynamics mission without mass dependencies.

time: {steps: 12, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [300, 200, 14]}

uavs:
  - {id: UAV-1, type: heron-tp, start: [40, 40, 0]}
  - {id: UAV-2, type: rq-5a-hunter, start: [200, 40, 0]}

waypoints:
  - {id: WP-1, position: [85, 55, 0], window: [0.2, 0.7]}
  - {id: WP-2, position: [95, 115, 0], window: [0.4, 1.0]}
  - {id: WP-3, position: [235, 80, 0], window: [0.2, 0.7]}
  - {id: WP-4, position: [185, 110, 0], window: [0.4, 1.0]}

airspaces:
  zones:
    - id: airport
      prism: {footprint: [[55, 70], [80, 65], [85, 90], [60, 95]], floor: 0, ceiling: 6}
    - id: range
      box: {min: [200, 85, 0], max: [225, 105, 14]}

mass_dynamics:
  phi_fuel: 0
  phi_acc: 0
  phi_alt2: 1
