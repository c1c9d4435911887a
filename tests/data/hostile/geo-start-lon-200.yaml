name: hostile-geo
origin: {lat: 47.0, lon: 8.2, alt: 430 m}
time: {steps: 8, dt: 6 min, fine_steps: 0}
area: {south: 46.8, west: 7.9, north: 47.35, east: 8.7, ceiling: 14}
uavs:
  - {id: U1, type: heron-tp, start: {lat: 46.85, lon: 200}}
