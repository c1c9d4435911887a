# A demonstration mission for the airtime_cap plugin (see README.md).
# Without the `airtime_cap` section the UAV sees all three waypoints in 0.8 h airborne;
# with `max_hours: 0.4` it can only reach `near` and `mid` and be home again.
name: airtime-cap-demo
time: {steps: 10, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [200, 200, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}
waypoints:
  - {id: near, position: [45, 20, 1], window: [0.1, 0.9]}
  - {id: mid, position: [65, 20, 1], window: [0.1, 0.9]}
  - {id: far, position: [100, 20, 1], window: [0.1, 0.9]}
airtime_cap:
  max_hours: 0.4        # or "24 min", or {default: ..., types: {...}, uavs: {...}}
