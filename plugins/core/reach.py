"""Reachability: boxes that contain every position a UAV can have at each fine step.

Per fine step a UAV moves ``Δr = Δt_f (v(t) + v(t+1))/2 + Δt_f w̃`` (combine (2.5) and (2.6)),
so with ``‖v‖ ≤ v̄`` (inscribed polygons) and wind at most ``w̄`` it moves at most
``Δt_f (v̄ + w̄)`` — the envelope's ground speed. A box around the start that grows with ``t``,
intersected with a box around the end that shrinks towards ``N``, and with the static
confinement (area, range), bounds the position variables, prunes visit binaries and yields every
big-M of the position-dependent disjunctions.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from uavdsl.assembly.context import Box, Envelope
from uavdsl.mission.fleet import UavParams
from uavdsl.timegrid import TimeGrid


def reach_boxes(u: UavParams, env: Envelope, grid: TimeGrid) -> list[Box] | str:
    """One box per fine step; a message instead when start and end cannot be connected."""
    dt, n = grid.dt_fine, grid.n_fine
    out: list[Box] = []
    for t in range(n + 1):
        fwd, back = t * dt, (n - t) * dt
        lo = [0.0, 0.0, 0.0]
        hi = [0.0, 0.0, 0.0]
        for i in range(2):
            lo[i] = max(
                env.lo[i],
                u.start[i] - env.max_ground_speed * fwd,
                u.end[i] - env.max_ground_speed * back,
            )
            hi[i] = min(
                env.hi[i],
                u.start[i] + env.max_ground_speed * fwd,
                u.end[i] + env.max_ground_speed * back,
            )
        lo[2] = max(
            env.lo[2],
            0.0,
            u.start[2] - env.max_descent_rate * fwd,
            u.end[2] - env.max_climb_rate * back,
        )
        hi[2] = min(
            env.hi[2], u.start[2] + env.max_climb_rate * fwd, u.end[2] + env.max_descent_rate * back
        )
        if any(lo[i] > hi[i] + 1e-9 for i in range(3)):
            return (
                f"UAV {u.id} cannot get from its start to its end within the horizon "
                f"(checked at t = {grid.time(t):.3f} h with ground speed "
                f"{env.max_ground_speed:g} km/h)"
            )
        out.append(
            ((lo[0], lo[1], lo[2]), (max(hi[0], lo[0]), max(hi[1], lo[1]), max(hi[2], lo[2])))
        )
    return out


def box_distance(p: Sequence[float], box: Box) -> float:
    """Euclidean distance from point ``p`` to ``box`` (0 inside)."""
    lo, hi = box
    return math.sqrt(sum(max(lo[i] - p[i], 0.0, p[i] - hi[i]) ** 2 for i in range(len(p))))


def horizontal_distance(a: Sequence[float], b: Sequence[float]) -> float:
    return math.hypot(a[0] - b[0], a[1] - b[1])
