# Tiny mission (4 coarse steps, one waypoint) for the output-folder tests: solves in ~0.1 s.
name: cli-tiny
time: {steps: 4, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [100, 100, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}
waypoints:
  - {id: mast, position: [40, 30, 0], window: [0.1, 0.3]}
