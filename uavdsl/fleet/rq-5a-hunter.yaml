# RQ-5A Hunter, United States Army, since 1996: UAV-2 of Schmidt & Fügenschuh (2023),
# Tables 6 and 8 (data from their reference [9]). Units are written out; the loader converts.
description: RQ-5A Hunter tactical UAV, paper's UAV-2 (Tables 6 and 8)
min_speed: 167 km/h
max_speed: 204 km/h
static_thrust: 64 kp            # military static thrust at sea level F^N
acceleration_mass: gross        # eq. (28) with m + F reproduces the paper's 11788.87 km/h^2
initial_climb_rate: 2 m/s
fuel_capacity: 150 kg
empty_mass: 540 kg
climb_fuel: 0.02 kg/min/(m/s)    # Table 6 "0.02 kg/min", per m/s of climb rate (0.33 kg/km)
min_altitude: 0.001 km
sensor_radius: 3 km             # Sect. 4: delta_{2,w}
throttle_bands:
  - {name: loiter, speed: 167 km/h}
  - {name: cruise, speed: 194 km/h}
  - {name: military, speed: 204 km/h}
altitude_bands:                  # per throttle band: loiter, cruise, military
  - name: band-1
    ceiling: 3.658 km
    descent_rate: [2 m/s, 6 m/s, 6 m/s]
    fuel_flow: [0.19 kg/min, 0.23 kg/min, 0.44 kg/min]
  - name: band-2
    ceiling: 4.572 km
    descent_rate: [2 m/s, 6 m/s, 6 m/s]
    fuel_flow: [0.14 kg/min, 0.17 kg/min, 0.32 kg/min]
# Take-off and landing of the exports and the model's final approach (not in the paper):
takeoff_altitude: 100 m         # NAV_TAKEOFF climbs to this height above the field
glide_slope: 5 deg              # steepest final-approach path angle
approach_altitude: 200 m        # the final approach begins this high above the field
max_bank: 30 deg                # turn radius v^2/(g tan 30 deg) = 380 m at 167 km/h
