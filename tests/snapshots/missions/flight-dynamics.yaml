# Formulation snapshot: flight dynamics of Sect. 2.1, (2.24)-(2.26) and (2.4'), (2.8''),
# (2.9'), (2.21'), (2.22'), (2.23) relaxed, which replace six core families. A Heron TP with two
# altitude bands of their own top speed and climb rates (so that (2.8'') and (2.26) have rows),
# T = 4 (so that b̄ can be 1 on the middle step), n_f = 1. Regenerate with `make snapshots`.
name: flight-dynamics
time: {steps: 4, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [60, 60, 14]}
uav_types:
  heron-bands:
    base: heron-tp
    altitude_bands:
      - name: low
        ceiling: 5 km
        max_speed: 220 km/h
        descent_rate: [8 m/s, 24 m/s, 24 m/s]
        climb_rate: [8 m/s, 6 m/s, 4 m/s]
        fuel_flow: [2.08 kg/min, 2.60 kg/min, 5.23 kg/min]
      - name: high
        ceiling: 13.716 km
        descent_rate: [8 m/s, 24 m/s, 24 m/s]
        climb_rate: [5 m/s, 4 m/s, 3 m/s]
        fuel_flow: [1.06 kg/min, 1.33 kg/min, 2.66 kg/min]
uavs:
  - {id: UAV-1, type: heron-bands, start: [10, 10, 0]}
waypoints:
  - {id: W1, position: [40, 20, 0]}
flight_dynamics: {}
