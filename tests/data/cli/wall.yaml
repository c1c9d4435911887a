# Infeasible by an airspace wall: the Heron TP must land at (180, 20), 160 km east, but a 10 km
# thick wall crosses the whole mission area (and sticks out of it on every side, so no path
# along the area's edge or above the ceiling exists). Without the wall the mission is feasible
# (the tests check that too), so the infeasibility is the wall's. Validation and build accept it.
# Note: a wall ending exactly at the area's faces ([100, 0, 0]-[110, 200, 14]) is NOT infeasible:
# the UAV flies along the face y = 0, which is outside the (closed) airspace's interior.
name: cli-wall
time: {steps: 10, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [200, 200, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0], end: [180, 20, 0]}
waypoints:
  - {id: harbour, position: [60, 30, 0], window: [0.2, 0.5]}
airspaces:
  zones:
    - {id: wall, box: {min: [100, -10, -1], max: [110, 210, 20]}}
