# Formulation snapshot: operating_range mode altitude (2.3'), the radio horizon grows with the
# altitude. The line (8) is fitted for a toy planet of 200 km radius, so that the range at the
# ground (about 22 km) cuts the reach boxes of this small area. One Heron TP, one waypoint,
# T = 3, n_f = 1. Regenerate with `make snapshots`.
name: range-altitude
time: {steps: 3, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [60, 60, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [10, 10, 0]}
waypoints:
  - {id: W1, position: [40, 20, 0]}
operating_range: {mode: altitude, earth_radius: 200 km}
