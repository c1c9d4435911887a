# Formulation snapshot: fuel-dependent flight dynamics of Sect. 2.2: ceiling (2.27), the speed
# and acceleration caps (2.28)-(2.29) through the core's extra_caps slot, mass-limited band
# speeds (2.22') with (2.28), fuel balance (2.20i)-(2.20iv) and objective (3');
# flight_dynamics comes with it (required).
# One Heron TP, T = 3, n_f = 1.
# Regenerate with `make snapshots`.
name: mass-dynamics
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
