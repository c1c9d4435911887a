"""Reachability: boxes that contain every position a UAV can have at each fine step.

Per fine step a UAV moves ``Δr = Δt_f (v(t) + v(t+1))/2 + Δt_f w̃`` (combine (2.5) and (2.6)),
so with ``‖v‖ ≤ v̄`` (inscribed polygons) and wind at most ``w̄`` it moves at most
``Δt_f (v̄ + w̄)`` — the envelope's ground speed. Horizontally it is in the lens of a disc around
the start that grows with ``t`` and a disc around the end that shrinks towards ``N``; the lens's
bounding box (much smaller than the two squares' overlap when the horizon is tight and the
flight diagonal), intersected with the static confinement (area, range), bounds the position
variables, prunes visit and collision binaries and yields every big-M of the position-dependent
disjunctions.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from uavdsl.plugin import Box, Envelope, TimeGrid, UavParams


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
        lens = lens_box(
            u.start[:2], env.max_ground_speed * fwd, u.end[:2], env.max_ground_speed * back
        )
        if lens is None:
            lo[0] = hi[0] + 1.0  # the discs do not meet: reported below
        else:
            for i in range(2):
                lo[i], hi[i] = max(lo[i], lens[0][i]), min(hi[i], lens[1][i])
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


def lens_box(
    a: Sequence[float], ra: float, b: Sequence[float], rb: float
) -> tuple[tuple[float, float], tuple[float, float]] | None:
    """Bounding box ``(lo, hi)`` of the discs ``‖x − a‖ ≤ ra`` and ``‖x − b‖ ≤ rb`` (2-D);
    ``None`` when they do not meet. Exact: the extreme points of the lens are the circles'
    intersection points and those axis extremes of either circle that lie in the other disc."""
    ax, ay, bx, by = float(a[0]), float(a[1]), float(b[0]), float(b[1])
    d = math.hypot(bx - ax, by - ay)
    slack = 1e-9 * max(1.0, ra, rb)
    if d > ra + rb + slack:
        return None
    if d + rb <= ra + slack:
        return ((bx - rb, by - rb), (bx + rb, by + rb))
    if d + ra <= rb + slack:
        return ((ax - ra, ay - ra), (ax + ra, ay + ra))
    pts: list[tuple[float, float]] = []
    along = (d * d + ra * ra - rb * rb) / (2 * d)
    half = math.sqrt(max(ra * ra - along * along, 0.0))
    ux, uy = (bx - ax) / d, (by - ay) / d
    mx, my = ax + along * ux, ay + along * uy
    pts += [(mx - half * uy, my + half * ux), (mx + half * uy, my - half * ux)]
    for (cx, cy, r), (ox, oy, orad) in (((ax, ay, ra), (bx, by, rb)), ((bx, by, rb), (ax, ay, ra))):
        for px, py in ((cx + r, cy), (cx - r, cy), (cx, cy + r), (cx, cy - r)):
            if math.hypot(px - ox, py - oy) <= orad + slack:
                pts.append((px, py))
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    return ((min(xs), min(ys)), (max(xs), max(ys)))


def box_distance(p: Sequence[float], box: Box) -> float:
    """Euclidean distance from point ``p`` to ``box`` (0 inside)."""
    lo, hi = box
    return math.sqrt(sum(max(lo[i] - p[i], 0.0, p[i] - hi[i]) ** 2 for i in range(len(p))))


def horizontal_distance(a: Sequence[float], b: Sequence[float]) -> float:
    return math.hypot(a[0] - b[0], a[1] - b[1])
