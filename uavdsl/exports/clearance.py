"""Exported legs that keep clear of restricted airspace.

An autopilot flies a straight line from one mission item to the next, but the model's trajectory
bends at every fine step, and it is the fine trajectory that the model and ``uavdsl verify``
keep out of the airspaces. A straight leg between two coarse steps may therefore cut a zone the
trajectory went round, and a loiter circle may reach into one. :func:`refine` keeps a coarse
leg only where it stays at least a turn radius ``R`` from every exclusion zone (and so does the
loiter at its end, if the aircraft would wait there); elsewhere the export writes the leg's fine
points, the path the model planned and verify checked.

The test is conservative: a zone is a convex prism (:class:`~uavdsl.mission.zones.MapZone`:
footprint, floor, ceiling), a moving zone is tested in its own frame (the leg's ends less the
zone's displacement, exact for a straight leg at constant speed), a zone with a time window is
tested whenever the window meets the leg, and :func:`~uavdsl.mission.shapes.signed_depth`
under-estimates the distance to a prism. Refining only adds waypoints.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from uavdsl.mission.shapes import HalfSpace3, prism_halfspaces, signed_depth
from uavdsl.mission.zones import MapZone
from uavdsl.verify.geometry import segment_depth

Point = tuple[float, float, float]


@dataclass(frozen=True)
class Obstacle:
    """A restricted zone as half-spaces in local km, with its motion and time window."""

    id: str
    halfspaces: list[HalfSpace3]
    velocity: Point
    """km/h; the footprint is the one at ``t = 0``."""
    active: tuple[float, float] | None
    """Hours; ``None``: always."""

    def at(self, p: Point, hours: float) -> Point:
        """``p`` in the zone's frame at ``hours``."""
        return (
            p[0] - self.velocity[0] * hours,
            p[1] - self.velocity[1] * hours,
            p[2] - self.velocity[2] * hours,
        )

    def meets(self, t0: float, t1: float) -> bool:
        """Whether the zone exists at some time of ``[t0, t1]``."""
        return self.active is None or (self.active[0] <= t1 and t0 <= self.active[1])


def obstacles(zones: Sequence[MapZone]) -> list[Obstacle]:
    """The exclusion zones (restricted airspaces) among a plan's map zones."""
    out: list[Obstacle] = []
    for z in zones:
        if not z.exclusion:
            continue
        v = z.properties.get("velocity_kmh") or (0.0, 0.0, 0.0)
        window = z.properties.get("active_h")
        out.append(
            Obstacle(
                z.id,
                prism_halfspaces(z.footprint, z.floor, z.ceiling),
                (float(v[0]), float(v[1]), float(v[2])),
                (float(window[0]), float(window[1])) if window else None,
            )
        )
    return out


def leg_clear(
    obs: Sequence[Obstacle], a: Point, ta: float, b: Point, tb: float, pad: float
) -> bool:
    """Whether the straight leg from ``a`` (at ``ta`` h) to ``b`` keeps ``pad`` km from every
    zone that exists during it."""
    return all(
        not o.meets(ta, tb) or segment_depth(o.halfspaces, o.at(a, ta), o.at(b, tb)) >= pad
        for o in obs
    )


def circle_clear(obs: Sequence[Obstacle], c: Point, t0: float, t1: float, radius: float) -> bool:
    """Whether a loiter of ``radius`` km round ``c`` from ``t0`` to ``t1`` h keeps out of every
    zone: the centre is more than the radius plus the zone's travel meanwhile away."""
    for o in obs:
        if not o.meets(t0, t1):
            continue
        travel = math.hypot(*o.velocity) * (t1 - t0)
        depth = min(signed_depth(o.halfspaces, o.at(c, t)) for t in (t0, t1))
        if depth < radius + travel:
            return False
    return True


def refine(
    points: Sequence[int],
    start: int | None,
    position: Callable[[int], Point],
    hours: Callable[[int], float],
    blocked_wait: Callable[[int, int], bool],
    pad: Callable[[int, int], float],
    obs: Sequence[Obstacle],
) -> list[int]:
    """The fine indices to write: ``points`` (the coarse steps, ascending), with every fine
    index between two of them inserted where the leg from the previous one (``start`` before
    the first) comes within ``pad(prev, next)`` km of a zone or ``blocked_wait(prev, next)``
    says its loiter would."""
    if not obs:
        return list(points)
    out: list[int] = []
    prev = start
    for q in points:
        if prev is not None and q - prev > 1:
            clear = leg_clear(obs, position(prev), hours(prev), position(q), hours(q), pad(prev, q))
            if not clear or blocked_wait(prev, q):
                out.extend(range(prev + 1, q))
        out.append(q)
        prev = q
    return out
