"""A quick team-orienteering route plan, used to seed HiGHS with a good first solution.

HiGHS finds trajectories easily once it knows which UAV visits which waypoint when (a few
seconds on paper-sized missions), but it may search for minutes for that assignment itself.
This module builds the assignment combinatorially: greedy insertion for the team orienteering
problem with time windows, with travel times from straight-line distances at a cautious
planning speed. It only proposes; :mod:`uavdsl.solve.start` lets the model decide whether the
plan can be flown.

Candidate visit steps come from the core's pruned visit index, so windows, reach boxes and
range are already respected.
"""

from __future__ import annotations

import itertools
import math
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


def _hours(a: tuple[float, float], b: tuple[float, float], speed: float) -> float:
    return math.dist(a, b) / speed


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
        if _hours(here, there, uav.speed) > (stop.step - step) * dt + 1e-9:
            return False
        here, step = there, stop.step
    return _hours(here, uav.end, uav.speed) <= (uav.last_step - step) * dt + 1e-9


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
        return sum(_hours(a, b, uav.speed) for a, b in itertools.pairwise(pts))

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
