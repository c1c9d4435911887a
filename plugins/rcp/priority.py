"""Prioritised planning: a quick plan below the construction's horizon, for the upper side.

The UAVs are planned one at a time against the trajectories of those planned before them. Each
chooses, among a small family of candidate flights, the one that arrives earliest while keeping
every earlier UAV outside its safety box (by a margin) at every coarse step both fly: a path
from its start through a point beside its straight line (``offset`` along the line's normal, at
the centre or moved a quarter of the half line either way; ``0``: straight) to its end, flown in
``A`` steps with the model's band speeds, the fast bands first or the slow ones first (to pass
behind another). Several UAV orders are tried; the
plan whose last arrival is earliest wins.

Only the combinatorial part is taken from the plan (:func:`~.construct.flight_fixings`): the
airborne steps, the polygon edge nearest the path's direction, the bands, and per pair and step
the face kept by the widest margin. HiGHS completes the rest — a linear programme — and only a
completed plan counts; the margin leaves the programme room for the model's exact speeds.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

from uavdsl_plugins.rcp.construct import Flight, Point3, Schedule, face_ratios, schedule

#: Lateral offsets of the via point tried, in units of the larger horizontal ``ε``.
OFFSETS = (0.0, 0.25, -0.25, 0.5, -0.5, 0.75, -0.75, 1.0, -1.0, 1.5, -1.5, 2.0, -2.0, 3.0, -3.0)
#: Where along the straight line the via point lies, as a share of the way from the centre to
#: the end (negative: towards the start).
SHIFTS = (0.0, -0.25, 0.25)
#: Steps beyond a candidate's earliest arrival that are tried (slower flights pass behind).
MAX_DELAY = 12
#: Every pair stays this share beyond its safety box's face (the construction's margin).
MARGIN = 0.03
#: UAV orders tried (:func:`orders`).
MAX_ORDERS = 24


@dataclass(frozen=True)
class Candidate:
    """One UAV's planned flight."""

    arrival: int
    offset: float
    schedule: Schedule
    track: tuple[Point3, ...]


def _along(path: Sequence[tuple[float, float]], s: float) -> tuple[float, float]:
    """The point after arc length ``s`` on the polyline ``path``."""
    for a, b in itertools.pairwise(path):
        leg = math.dist(a, b)
        if s <= leg or b == path[-1]:
            f = min(max(s / leg, 0.0), 1.0) if leg > 0 else 1.0
            return (a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]))
        s -= leg
    return path[-1]


def _path(
    start: Point3, end: Point3, center: tuple[float, float], offset: float, shift: float
) -> list[tuple[float, float]]:
    """Start, the point ``offset`` km beside the straight line (at the centre, moved by
    ``shift`` of the half line towards the end), end."""
    dx, dy = end[0] - start[0], end[1] - start[1]
    norm = math.hypot(dx, dy) or 1.0
    half = norm / 2
    mid = (
        center[0] + dx / norm * shift * half - dy / norm * offset,
        center[1] + dy / norm * shift * half + dx / norm * offset,
    )
    if offset == 0.0:
        return [start[:2], end[:2]]
    return [start[:2], mid, end[:2]]


def _slow_first(plan: Schedule, length: float, dt: float) -> Schedule:
    """The same throttle steps in the reverse order (slow first), re-scaled to ``length``."""
    flying = [j for j in plan.throttle if j is not None]
    speeds = [plan.speed[k] for k in range(len(flying))][::-1]
    throttle = (*flying[::-1], *plan.throttle[len(flying) :])
    planned = [*speeds, *plan.speed[len(flying) :]]
    total = sum(planned) - planned[0] / 2
    need = length / dt
    planned = [p * need / total for p in planned]
    flown = [0.0]
    steps = len(planned)
    for k in range(steps):
        nxt = planned[k + 1] if k + 1 < steps else 0.0
        flown.append(min(flown[-1] + dt * (planned[k] + nxt) / 2, length))
    return Schedule(throttle, tuple(planned), tuple(flown))


def _apart(
    mine: Candidate, others: Sequence[Candidate], safety: tuple[float, float, float]
) -> bool:
    """Whether ``mine`` keeps every other planned flight beyond a face of the safety box at
    every coarse step both are airborne."""
    for other in others:
        for k in range(min(mine.arrival, other.arrival)):
            ratios = face_ratios(mine.track[k], other.track[k], safety)
            if max(ratios.values()) < 1 + MARGIN:
                return False
    return True


def candidates(
    start: Point3,
    end: Point3,
    center: tuple[float, float],
    speeds: Sequence[float],
    horizon: int,
    dt: float,
    unit: float,
) -> list[Candidate]:
    """Every candidate flight of one UAV within ``horizon`` steps, earliest arrival first."""
    out: list[Candidate] = []
    for offset, shift in itertools.product(OFFSETS, SHIFTS):
        if offset == 0.0 and shift != 0.0:
            continue  # the straight line has no via point to move
        path = _path(start, end, center, offset * unit, shift)
        length = sum(math.dist(a, b) for a, b in itertools.pairwise(path))
        first = next(
            (a for a in range(1, horizon + 1) if schedule(length, speeds, a, dt) is not None),
            None,
        )
        if first is None:
            continue
        for arrival in range(first, min(first + MAX_DELAY, horizon) + 1):
            fast = schedule(length, speeds, arrival, dt)
            if fast is None:
                continue
            flown = [i for i, j in enumerate(fast.throttle) if j is not None]
            if len(flown) != arrival:
                break  # even the slowest band arrives earlier: slower is not possible
            for plan in (fast, _slow_first(fast, length, dt)):
                track = tuple((*_along(path, s), start[2]) for s in plan.flown)
                out.append(Candidate(arrival, offset * unit, plan, track))
    out.sort(key=lambda c: (c.arrival, abs(c.offset)))
    return out


def prioritised(
    starts: Sequence[Point3],
    ends: Sequence[Point3],
    center: tuple[float, float],
    speeds: Sequence[Sequence[float]],
    horizon: int,
    dt: float,
    safety: tuple[float, float, float],
) -> list[Candidate] | None:
    """The best prioritised plan within ``horizon`` steps (per UAV, in mission order), or
    ``None`` when no order finds one. ``speeds[u]`` are the UAV's band speeds (km/h)."""
    n = len(starts)
    unit = max(safety[0], safety[1])
    options = [
        candidates(starts[u], ends[u], center, speeds[u], horizon, dt, unit) for u in range(n)
    ]
    best: list[Candidate] | None = None
    for order in orders(n):
        planned: dict[int, Candidate] = {}
        for u in order:
            found = next((c for c in options[u] if _apart(c, list(planned.values()), safety)), None)
            if found is None:
                break
            planned[u] = found
        if len(planned) < n:
            continue
        plan = [planned[u] for u in range(n)]
        if best is None or max(c.arrival for c in plan) < max(c.arrival for c in best):
            best = plan
    return best


def orders(n: int) -> list[list[int]]:
    """The UAV orders tried: every permutation for a small fleet, else the rotations of the
    mission order and of its reverse (at most :data:`MAX_ORDERS`)."""
    base = list(range(n))
    if math.factorial(n) <= MAX_ORDERS:
        return [list(p) for p in itertools.permutations(base)]
    rotations = [base[i:] + base[:i] for i in range(n)]
    mixed = [r for pair in zip(rotations, [o[::-1] for o in rotations], strict=True) for r in pair]
    return mixed[:MAX_ORDERS]


def flights(plan: Sequence[Candidate], bands: Sequence[int], horizon: int) -> list[Flight]:
    """The plan as :class:`~.construct.Flight` s of a model with ``horizon`` steps: a UAV that
    arrives early stays stopped at its end point."""
    out = []
    for c, band in zip(plan, bands, strict=True):
        pad = horizon - c.arrival
        sched = Schedule(
            (*c.schedule.throttle[: c.arrival], *([None] * pad)),
            (*c.schedule.speed[: c.arrival], *([0.0] * pad)),
            (*c.schedule.flown[: c.arrival + 1], *([c.schedule.flown[c.arrival]] * pad)),
        )
        track = (*c.track[: c.arrival + 1], *([c.track[c.arrival]] * pad))
        out.append(Flight(band, sched, track))
    return out
