# yaml-language-server: $schema=../schemas/mission.schema.json
#
# Sect. 4.2.3 analogue: fuel-dependent flight dynamics, ten waypoints, two airspaces.
#
# The paper's instance data is not published, so this is a comparable instance: a Heron TP and
# an RQ-5A Hunter, 2.5 h (T = 25, n_f = 4), ten waypoints with windows, an airport control zone
# (prism up to 6 km, which the Hunter cannot overfly) and a restricted box up to 14 km.
# Mass dependencies as in the paper: φ^fuel = 0.01 /h, φ^{alt,1} = 0.05, φ^{alt,2} = 0.5, and
# φ^acc from eq. (4) (−0.591 and −0.554). Take-off fuel is free; objective (3').
# mass-absent.yaml is the same mission without mass dependencies (the paper's comparison).
#
# Full size: 4184 s on 32-thread Gurobi in the paper. Tested by validate, build and a short
# time-limited solve whose incumbent passes `uavdsl verify`; mass-dynamics-small.yaml solves
# to optimality.
name: mass-dynamics
description: Heron TP and RQ-5A Hunter with fuel-dependent dynamics, ten waypoints, two airspaces.

time: {steps: 25, dt: 0.1, fine_steps: 4}
area: {min: [0, 0, 0], max: [300, 300, 14]}

uavs:
  - {id: UAV-1, type: heron-tp, start: [40, 40, 0]}
  - {id: UAV-2, type: rq-5a-hunter, start: [250, 60, 0]}

waypoints:
  - {id: WP-1, position: [90, 60, 0], window: [0.2, 1.0]}
  - {id: WP-2, position: [130, 120, 0], window: [0.5, 1.5]}
  - {id: WP-3, position: [70, 170, 0], window: [0.8, 2.0]}
  - {id: WP-4, position: [150, 210, 0], window: [1.0, 2.2]}
  - {id: WP-5, position: [220, 120, 0], window: [0.3, 1.2]}
  - {id: WP-6, position: [260, 180, 0], window: [0.6, 1.8]}
  - {id: WP-7, position: [200, 240, 0], window: [1.0, 2.2]}
  - {id: WP-8, position: [110, 230, 0], window: [1.2, 2.4]}
  - {id: WP-9, position: [190, 70, 0], window: [0.2, 1.0]}
  - {id: WP-10, position: [50, 110, 0], window: [1.8, 2.5]}

airspaces:
  zones:
    - id: airport
      prism: {footprint: [[120, 60], [160, 55], [170, 90], [130, 100]], floor: 0, ceiling: 6}
    - id: range
      box: {min: [80, 180, 0], max: [120, 220, 14]}

mass_dynamics:
  phi_fuel: 0.01
  phi_alt1: 0.05
  phi_alt2: 0.5

solver:
  time_limit: 10 min
