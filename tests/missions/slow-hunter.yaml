name: slow-hunter
time: {steps: 6, dt: 0.1, fine_steps: 5}
area: {min: [0, 0, 0], max: [200, 200, 5]}
uavs:
  - {id: H, type: rq-5a-hunter, start: [20, 20, 0], overrides: {max_acceleration: 9000}}
waypoints:
  - {id: W, position: [40, 30, 0]}
