name: survey
time: {steps: 10, dt: 0.1, fine_steps: 2}
area: {min: [0, 0, 0], max: [200, 200, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}
waypoints:
  - {id: A, position: [60, 30, 0], window: [0.2, 0.5]}
  - {id: B, position: [80, 70, 0], window: [0.3, 0.8]}
  - {id: C, position: [35, 75, 0], window: [0.5, 0.9]}
