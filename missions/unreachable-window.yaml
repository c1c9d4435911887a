# yaml-language-server: $schema=../schemas/mission.schema.json
#
# A waypoint that cannot be reached in its window.
#
# An RQ-5A Hunter (paper's UAV-2, built-in `rq-5a-hunter`: 167-204 km/h, 3 km sensor radius)
# patrols from its field at (40, 40) for 1.4 h. `ridge` is 110 km away but its window closes
# after 0.5 h: even at 204 km/h the Hunter is still about 25 km short when it closes, so
# `uavdsl validate` warns and the optimum visits only the two reachable sites. Moving the window
# later (the test moves it to [0.6, 0.9] h) makes it reachable, and its score of 2 then makes
# it the first choice.
#
# Solves to optimality in a few seconds.
name: unreachable-window
description: One of three waypoints closes before any UAV can reach it.

time: {steps: 14, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [250, 250, 5]}

uavs:
  - id: HUNTER
    type: rq-5a-hunter
    start: [40, 40, 0]

waypoints:
  - {id: depot, position: [70, 50, 0], window: [0.2, 0.7]}
  - {id: ford,  position: [60, 85, 0], window: [0.4, 1.0]}
  - {id: ridge, position: [150, 40, 0], window: [0.1, 0.5], score: 2}   # priority; 110 km away
