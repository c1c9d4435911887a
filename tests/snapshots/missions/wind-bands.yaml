# Formulation snapshot: altitude-band wind (12) selected by the band binaries, with the
# grounded-calm products of the next step's band wind. One Heron TP, T = 3, n_f = 1.
# Regenerate with `make snapshots`.
name: wind-bands
time: {steps: 3, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [60, 60, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [10, 10, 0]}
waypoints:
  - {id: W1, position: [40, 20, 0]}
wind:
  bands:
    - {floor: 7.315, ceiling: 10.972, wind: {speed: 150, from_deg: 270}}
    - {floor: 10.972, ceiling: 13.716, wind: [[0, 50], [0, 50], [50, 0], [50, 0]]}
