# Formulation snapshot: a tiny 3-D Random Circle Problem (Sect. 3.2) with the latest-arrival
# objective: two Heron TP swap sides of a 6 km circle in 3 steps, (14), (27), b⁻, (2.23) with b⁻,
# the stopped rows and the arrival rows. Regenerate with `make snapshots`.
name: rcp
description: Formulation snapshot of the rcp plugin
time: {steps: 3, dt: 0.02, fine_steps: 0}
area: {min: [0, 0, 0], max: [20, 20, 14]}
linearization: {directions: 8}
uavs:
  - {id: UAV-1, type: heron-tp, start: [4, 10, 10], end: [16, 10, 10], ground_station: [10, 10, 0]}
  - {id: UAV-2, type: heron-tp, start: [16, 10, 10], end: [4, 10, 10], ground_station: [10, 10, 0]}
waypoints: []
collision: {safety: [9.26, 9.26, 1]}
mass_dynamics: {}
rcp: {center: [10, 10], radius: 6, dim: 3, altitude: [9, 10.972], objective: arrival}
