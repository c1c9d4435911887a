# Every built-in plugin at once (the examples of docs/mission-language.md).
name: docex
time: {steps: 8, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [300, 300, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}
  - {id: UAV-2, type: rq-5a-hunter, start: [20, 200, 0]}
waypoints:
  - {id: W, position: [60, 30, 0]}
  - {id: W2, position: [60, 190, 0]}
operating_range:
  mode: altitude
  antenna_height: 0.005 km
  C: 15 km
  earth_radius: 6371 km
airspaces:
  zones:
    - id: exercise
      box: {min: [100, 0, 0], max: [110, 150, 14]}
      active: [0, 0.5]
    - id: storm-cell
      prism: {footprint: [[60, 60], [80, 60], [70, 80]], floor: 0, ceiling: 12}
      velocity: [40, 0, 0]
flight_dynamics: {}
mass_dynamics:
  phi_fuel: 0.01
  phi_alt1: 0.05
  phi_alt2: 0.5
  acceleration_reference: gross
wind:
  uniform: [20, 0]
  bands:
    - {floor: 7.315, ceiling: 10.972, wind: {speed: 150, from_deg: 270}}
collision:
  safety: [5 nmi, 5 nmi, 1000 ft]
  pairs: [[UAV-1, UAV-2]]
