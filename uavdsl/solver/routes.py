"""A quick team-orienteering route plan, used to seed HiGHS with a good first solution.

HiGHS finds trajectories easily once it knows which UAV visits which waypoint when (a few
seconds on paper-sized missions), but it may search for minutes for that assignment itself.
This module builds the assignment combinatorially: greedy insertion for the team orienteering
problem with time windows, with travel times from straight-line distances at a cautious
planning speed. It only proposes; :mod:`uavdsl.solver.start` lets the model decide whether the
plan can be flown.

Candidate visit steps come from the core's pruned visit index, so windows, reach boxes and
range are already respected.
"""

from __future__ import annotations

import heapq
import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

#: Share of the (polygon-reduced) top speed used for planning: room for turns, climbs, detours.
PLANNING_SPEED_SHARE = 0.8


@dataclass(frozen=True)
class Stop:
    waypoint: str
    step: int


@dataclass
class Route:
    uav: str
    stops: list[Stop] = field(default_factory=list)


@dataclass(frozen=True)
class PlanningUav:
    """What the planner needs of a UAV."""

    id: str
    start: tuple[float, float]
    end: tuple[float, float]
    speed: float
    """Planning ground speed (km/h)."""
    first_step: int
    """Earliest coarse step it can be airborne at speed (take-off and acceleration done)."""
    last_step: int
    """Latest coarse step it may still be away from its end (landing still possible)."""
    forbidden: tuple[tuple[tuple[float, float], ...], ...] = ()
    """Convex footprints (corners, km) a leg must go round (the plugins' planning hints)."""

    def hours(self, a: tuple[float, float], b: tuple[float, float]) -> float:
        """Flight time of the leg a → b: straight, or round the forbidden footprints."""
        return leg_length(a, b, self.forbidden) / self.speed


Point = tuple[float, float]


def _crosses(a: Point, b: Point, poly: Sequence[Point]) -> bool:
    """True when the open segment a–b passes through the interior of the convex polygon."""
    lo, hi = 0.0, 1.0
    n = len(poly)
    area2 = sum(
        poly[i][0] * poly[(i + 1) % n][1] - poly[(i + 1) % n][0] * poly[i][1] for i in range(n)
    )
    sign = 1.0 if area2 > 0 else -1.0
    d = (b[0] - a[0], b[1] - a[1])
    for i in range(n):
        p, q = poly[i], poly[(i + 1) % n]
        normal = (sign * (q[1] - p[1]), -sign * (q[0] - p[0]))  # outward
        room = normal[0] * (p[0] - a[0]) + normal[1] * (p[1] - a[1])  # inside: normal·x < ...
        slope = normal[0] * d[0] + normal[1] * d[1]
        if abs(slope) < 1e-12:
            if room <= 1e-9:
                return False
            continue
        s = room / slope
        if slope > 0:
            hi = min(hi, s)
        else:
            lo = max(lo, s)
        if hi - lo <= 1e-9:
            return False
    return True


def leg_length(a: Point, b: Point, forbidden: Sequence[Sequence[Point]]) -> float:
    """Shortest path from a to b round convex footprints: straight when clear, else over their
    corners (visibility graph, Dijkstra). A start or end inside a footprint counts as clear."""
    blocking = [poly for poly in forbidden if _crosses(a, b, poly)]
    if not blocking:
        return math.dist(a, b)
    nodes: list[Point] = [a, b, *(c for poly in forbidden for c in _inflated(poly))]

    def clear(p: Point, q: Point) -> bool:
        return not any(_crosses(p, q, poly) for poly in forbidden)

    best = {0: 0.0}
    queue = [(0.0, 0)]
    while queue:
        dist, i = heapq.heappop(queue)
        if i == 1:
            return dist
        if dist > best.get(i, math.inf):
            continue
        for j in range(len(nodes)):
            if j != i and clear(nodes[i], nodes[j]):
                nd = dist + math.dist(nodes[i], nodes[j])
                if nd < best.get(j, math.inf):
                    best[j] = nd
                    heapq.heappush(queue, (nd, j))
    return math.dist(a, b)  # boxed in: the model will tell


def _inflated(poly: Sequence[Point], pad: float = 1e-3) -> list[Point]:
    """Corners moved out from the centroid by ``pad`` km, so paths along a face stay clear."""
    cx = sum(p[0] for p in poly) / len(poly)
    cy = sum(p[1] for p in poly) / len(poly)
    out = []
    for x, y in poly:
        d = math.hypot(x - cx, y - cy) or 1.0
        out.append((x + pad * (x - cx) / d, y + pad * (y - cy) / d))
    return out


def feasible(
    uav: PlanningUav,
    stops: list[Stop],
    positions: dict[str, tuple[float, float]],
    dt: float,
) -> bool:
    """Can ``uav`` fly start → stops (each at its coarse step) → end at its planning speed?"""
    here, step = uav.start, uav.first_step
    for stop in stops:
        if stop.step < step:
            return False
        there = positions[stop.waypoint]
        if uav.hours(here, there) > (stop.step - step) * dt + 1e-9:
            return False
        here, step = there, stop.step
    return uav.hours(here, uav.end) <= (uav.last_step - step) * dt + 1e-9


def plan_routes(
    uavs: list[PlanningUav],
    positions: dict[str, tuple[float, float]],
    scores: dict[str, float],
    candidates: dict[tuple[str, str], list[int]],
    dt: float,
) -> list[Route]:
    """Greedy insertion: repeatedly add the (waypoint, UAV, place, step) with the best score per
    extra hour of flight until nothing fits. ``candidates[(uav, waypoint)]`` lists the coarse
    steps at which the model allows that visit."""
    routes = {u.id: Route(u.id) for u in uavs}
    by_id = {u.id: u for u in uavs}
    open_ = set(positions)

    def length(uav: PlanningUav, stops: list[Stop]) -> float:
        pts = [uav.start, *(positions[s.waypoint] for s in stops), uav.end]
        return sum(uav.hours(a, b) for a, b in itertools.pairwise(pts))

    while open_:
        best: tuple[float, str, list[Stop]] | None = None
        for w in sorted(open_):
            for uid, route in routes.items():
                uav = by_id[uid]
                steps = candidates.get((uid, w), [])
                if not steps:
                    continue
                base = length(uav, route.stops)
                for place in range(len(route.stops) + 1):
                    lo = route.stops[place - 1].step + 1 if place else uav.first_step
                    hi = route.stops[place].step - 1 if place < len(route.stops) else uav.last_step
                    for k in steps:
                        if not lo <= k <= hi:
                            continue
                        trial = [*route.stops[:place], Stop(w, k), *route.stops[place:]]
                        if not feasible(uav, trial, positions, dt):
                            continue
                        value = scores[w] / (1.0 + length(uav, trial) - base)
                        if best is None or value > best[0] + 1e-12:
                            best = (value, uid, trial)
                        break  # the earliest feasible step at this place is the best one
        if best is None:
            break
        _, uid, trial = best
        routes[uid].stops = trial
        open_ -= {s.waypoint for s in trial}
    return [routes[u.id] for u in uavs]
