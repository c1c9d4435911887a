# Formulation snapshot: polyhedral wind zones (13), (2.30)-(2.34) with the ω = 1 ⇒ inside
# correction: a static box and a box that exists only from 0.1 h. One Heron TP, T = 3, n_f = 1.
# Regenerate with `make snapshots`.
name: wind-zones
time: {steps: 3, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [60, 60, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [10, 10, 0]}
waypoints:
  - {id: W1, position: [40, 20, 0]}
wind:
  zones:
    - id: west
      box: {min: [0, 0, 0], max: [25, 60, 7]}
      wind: [40, 0]
    - id: gust
      box: {min: [25, 0, 0], max: [60, 60, 7]}
      wind: {speed: 60, from_deg: 90}
      active: [0.1, 0.3]
