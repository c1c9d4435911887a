# Heron TP (Eitan), Israel Air Force, since 2012: UAV-1 of Schmidt & Fügenschuh (2023),
# Tables 6 and 7 (data from their reference [9]). Units are written out; the loader converts.
description: Heron TP (Eitan) MALE UAV, paper's UAV-1 (Tables 6-7)
min_speed: 130 km/h
max_speed: 232 km/h
static_thrust: 1250 kp          # military static thrust at sea level F^N
acceleration_mass: gross        # eq. (28) with m + F reproduces the paper's 26478.9 km/h^2
initial_climb_rate: 8 m/s
fuel_capacity: 2000 kg
empty_mass: 4000 kg
climb_fuel: 0.2 kg/min/(m/s)     # Table 6 "0.2 kg/min", per m/s of climb rate (3.33 kg/km)
min_altitude: 0.001 km
sensor_radius: 10 km            # Sect. 4: delta_{1,w}
throttle_bands:
  - {name: loiter, speed: 130 km/h}
  - {name: cruise, speed: 204 km/h}
  - {name: military, speed: 232 km/h}
altitude_bands:                  # per throttle band: loiter, cruise, military
  - name: band-1
    ceiling: 3.658 km
    descent_rate: [8 m/s, 24 m/s, 24 m/s]
    fuel_flow: [2.08 kg/min, 2.60 kg/min, 5.23 kg/min]
  - name: band-2
    ceiling: 7.315 km
    descent_rate: [8 m/s, 24 m/s, 24 m/s]
    fuel_flow: [1.53 kg/min, 1.91 kg/min, 3.85 kg/min]
  - name: band-3
    ceiling: 10.972 km
    descent_rate: [8 m/s, 24 m/s, 24 m/s]
    fuel_flow: [1.06 kg/min, 1.33 kg/min, 2.66 kg/min]
  - name: band-4
    ceiling: 13.716 km
    descent_rate: [8 m/s, 24 m/s, 24 m/s]
    fuel_flow: [0.70 kg/min, 0.88 kg/min, 1.78 kg/min]
# Take-off and landing of the exports and the model's final approach (not in the paper):
takeoff_altitude: 150 m         # NAV_TAKEOFF climbs to this height above the field
glide_slope: 4 deg              # steepest final-approach path angle
approach_altitude: 300 m        # the final approach begins this high above the field
max_bank: 30 deg                # turn radius v^2/(g tan 30 deg) = 230 m at 130 km/h
