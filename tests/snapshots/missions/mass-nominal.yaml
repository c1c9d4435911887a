# Formulation snapshot: mass_dynamics with `band_speeds: nominal`, the paper's literal (2.22')
# beside (2.28): every band at exactly its speed theta, so fast bands need little fuel aboard
# (the band fuel cut has rows here, none with the default mass-limited band speeds).
# One Heron TP, T = 3, n_f = 1.
# Regenerate with `make snapshots`.
name: mass-nominal
time: {steps: 3, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [60, 60, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [10, 10, 0]}
waypoints:
  - {id: W1, position: [40, 20, 0]}
mass_dynamics:
  phi_fuel: 0.01
  phi_alt1: 0.05
  phi_alt2: 0.5
  band_speeds: nominal
