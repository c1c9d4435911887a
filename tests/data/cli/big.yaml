# Too big to solve in 0.5 s: 2 UAVs, 8 waypoints, 30 coarse steps with 3 fine steps each
# (~19k rows, ~2.7k binaries; builds in under 1 s).
name: cli-big
time: {steps: 30, dt: 0.1, fine_steps: 3}
area: {min: [0, 0, 0], max: [200, 200, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}
  - {id: UAV-2, type: rq-5a-hunter, start: [180, 180, 0]}
waypoints:
  - {id: w1, position: [60, 30, 0], window: [0.2, 1.5]}
  - {id: w2, position: [50, 70, 0], window: [0.3, 2.0]}
  - {id: w3, position: [120, 40, 2], window: [0.5, 2.5]}
  - {id: w4, position: [150, 120, 1], window: [0.4, 2.2]}
  - {id: w5, position: [100, 100, 3], window: [0.6, 2.8]}
  - {id: w6, position: [30, 150, 0], window: [0.8, 2.9]}
  - {id: w7, position: [170, 60, 2], window: [0.3, 2.6]}
  - {id: w8, position: [90, 170, 1], window: [1.0, 2.9]}
