"""The core's share of the model size (the ``size`` hook): model (2) per UAV on its index sets,
the visits pruned to the coarse steps the UAV can reach each waypoint at in its window."""

from __future__ import annotations

from uavdsl.plugin import (
    LoadedMission,
    ModelSize,
    approach_steps,
    dwell_steps,
    lands,
    reachable_steps,
    selector,
    size_grid,
    sphere_direction_count,
)


def core_size(mission: LoadedMission) -> ModelSize:
    """Rows, columns, binaries and nonzeros of the core's families and variables."""
    t = ModelSize()
    sphere = sphere_direction_count(mission)
    lin = mission.spec.linearization
    P = lin.directions
    log = lin.heading_encoding == "log"
    heading = selector.bits(P) if log else P
    for u in mission.uavs.values():
        n, B = size_grid(mission, u), len(u.bands)
        t.add(6, 1)  # start, end
        t.add(n.F + n.N, 2)  # altitude limits
        t.add(2 * n.M, 5)  # horizontal motion
        t.add(2 * n.M, 3)  # velocity update
        t.add(n.M, 4)  # vertical motion
        t.add(P * n.F, 3)  # speed limits
        t.add(P * n.F, 3.5)  # acceleration limits
        t.add(3 * n.K, 2.5)  # airborne definition, landing and take-off once
        t.add(n.M + 1, 3 + B)  # fuel balance and start
        t.add(n.K, B + 1)  # band choice
        t.add(2 * P * n.F, B + 3)  # speed definition
        t.add(n.F * (len(selector.unused_codes(P)) if log else 1), heading + 1)  # one edge
        t.add(2 * n.F, B + 1)  # altitude bands
        t.add(columns=6 * n.N + 4 * n.M + 2 * n.K, binaries=n.Kf * (1 + B) + heading * n.F)
        per_waypoint = [
            len(reachable_steps(mission, u, w.position, mission.sensor_radius(i, u), w.window))
            for i, w in enumerate(mission.spec.waypoints)
        ]
        visits = sum(per_waypoint)
        for w, count in zip(mission.spec.waypoints, per_waypoint, strict=True):
            dwell = dwell_steps(w, mission.grid)
            if w.visit_altitude is not None:  # survey altitude, on every point of the visit
                t.add(2 * count * (dwell + 1), 2)
            t.add(count * dwell * sphere, 4)  # survey dwell
        t.add(visits * sphere, 4)  # visit distance
        t.add(3 * visits, 3)  # visit once, in flight, airborne long enough
        t.add(binaries=visits)
        if lands(u):  # the final approach: per coarse step, closed form (no per-step work)
            steps, per = mission.grid.steps, mission.grid.per_coarse
            n_app = approach_steps(u, mission.grid.dt_fine)
            t.add(steps * min(n_app, per) * P, heading + 6)  # glide slope, per edge
            if not log:
                t.add(steps * min(n_app, per), P + 3)  # no edge: no descent
            t.add(steps * min(max(n_app - 1, 0), per) * P, 2 * heading + 2)  # straight in
    return t
