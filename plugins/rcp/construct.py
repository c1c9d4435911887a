"""The constructive solution behind Propositions 4 and 5, as a warm start.

Every UAV flies straight at the centre until the first pair would come within ``‖ε‖`` (radius
``r^ub``), half a circle round the centre at that radius (all in the same sense, so the pairwise
distances stay those at ``r^ub``), and straight out to its end point (the mirror image of the way
in). In 3-D the UAVs are dealt into altitude layers ``h̲ + i ε^z`` first (Proposition 5), each
layer flying its own 2-D construction; a UAV changes to its layer's altitude on the way in and
back on the way out.

The construction is sized with :func:`model_steps` — Proposition 4/5 at the speed the model can
hold (:func:`uavdsl_plugins.rcp.instance.model_speed`), not at ``v̄`` — and flown in exactly ``T``
steps. From it :func:`fixings` takes the combinatorial part: every UAV airborne until ``T`` and,
for every pair and step, the face of the safety box the construction keeps (the one it clears
by the widest margin); HiGHS completes speeds, headings and bands in a short solve
(``uavdsl.solver.start``), and the complete assignment is the MIP start.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from uavdsl.plugin import BuildContext, LoadedMission, selector
from uavdsl_plugins.rcp import bounds
from uavdsl_plugins.rcp.instance import Instance, model_speed, paper_bounds

Point3 = tuple[float, float, float]

#: A face counts as kept by the construction when it clears the safety box up to this share
#: (layers are exactly ε^z apart).
FACE_TOL = 1e-9

#: The construction keeps every pair ``(1 + MARGIN)‖ε‖`` apart, so the linear programme that
#: completes it has room to fly the exact model speeds.
MARGIN = 0.03


@dataclass(frozen=True)
class Construction:
    """Positions of every UAV at every coarse step ``0..T`` (``tracks[u][k]``)."""

    steps: int
    tracks: tuple[tuple[Point3, ...], ...]
    layers: tuple[int, ...]
    r_ub: tuple[float, ...]
    """Inner radius per layer."""


@dataclass(frozen=True)
class Sizing:
    """How long the construction takes in this model: ``steps`` at ``speed`` (km/h), with the
    layers of Proposition 5 (``None`` in 2-D)."""

    steps: int
    speed: float
    layers: tuple[int, ...] | None


def model_steps(mission: LoadedMission) -> Sizing:
    """The steps the construction needs in this model: Proposition 4 (2-D) or 5 (3-D) at
    :func:`model_speed`, which depends on the flight time through the fuel aboard — iterated
    until the step count settles (it only grows)."""
    inst = Instance.from_mission(mission)
    steps = paper_bounds(inst).t_upper
    for _ in range(50):
        speed = model_speed(mission, steps)
        b = paper_bounds(inst, speed=speed)
        # the paths as flown keep the pairs MARGIN further apart than the bound assumes, so
        # their inner circle is wider and the path longer: they must fit too
        flown = max(
            math.ceil(leg.length / (speed * inst.dt) + 0.5) for leg in legs(inst, b.layers, speed)
        )
        need = max(b.t_upper, flown)
        if need <= steps:
            return Sizing(steps, speed, b.layers)
        steps = need
    raise RuntimeError("the construction's step count does not settle")


def _along(
    start: tuple[float, float], center: tuple[float, float], r_ub: float, s: float
) -> tuple[float, float]:
    """Position after arc length ``s`` on the construction's path from ``start``."""
    dx, dy = start[0] - center[0], start[1] - center[1]
    d = math.hypot(dx, dy)
    alpha = math.atan2(dy, dx)
    end_r = d  # the end point is opposite, as far out as the start
    legs = (d - r_ub, math.pi * r_ub, end_r - r_ub)
    if s <= legs[0]:
        rho, ang = d - s, alpha
    elif s <= legs[0] + legs[1]:
        rho, ang = r_ub, alpha + (s - legs[0]) / r_ub if r_ub > 0 else alpha
    else:
        rho, ang = r_ub + min(s - legs[0] - legs[1], legs[2]), alpha + math.pi
    return (center[0] + rho * math.cos(ang), center[1] + rho * math.sin(ang))


def path_length(start: tuple[float, float], center: tuple[float, float], r_ub: float) -> float:
    """In to ``r^ub``, half a circle, out again: ``2(d − r^ub) + π r^ub``."""
    return 2 * (math.dist(start, center) - r_ub) + math.pi * r_ub


def layer_radii(
    inst: Instance, layer_of: Sequence[int], speed: float, margin: float = MARGIN
) -> dict[int, float]:
    """``r^ub`` per altitude layer, with the pair distance kept at ``(1 + margin)‖ε‖``."""
    radii: dict[int, float] = {}
    for i in sorted(set(layer_of)):
        members = [inst.starts2d[u] for u in range(len(layer_of)) if layer_of[u] == i]
        eps = inst.safety_norm * (1 + margin)
        radii[i] = bounds.straight_in(members, inst.center, speed, inst.dt, eps).r_ub
    return radii


@dataclass(frozen=True)
class Leg:
    """One UAV's path in the construction: its layer and altitude, inner radius and length."""

    layer: int
    level: float
    r_ub: float
    length: float


def legs(inst: Instance, layers: Sequence[int] | None, speed: float) -> list[Leg]:
    """Every UAV's path: ``r^ub`` of its layer from the straight flight at ``speed``; in 3-D the
    altitude ``h̲ + i ε^z`` of layer ``i``, else the start altitude."""
    layer_of = list(layers) if layers is not None else [0] * len(inst.starts)
    radii = layer_radii(inst, layer_of, speed)
    out = []
    for u, start in enumerate(inst.starts):
        level = start[2]
        if layers is not None and inst.altitude is not None:
            level = inst.altitude[0] + layer_of[u] * inst.safety[2]
        r_ub = radii[layer_of[u]]
        out.append(Leg(layer_of[u], level, r_ub, path_length(start[:2], inst.center, r_ub)))
    return out


def construct(
    inst: Instance, steps: int, paths: Sequence[Leg], flown: Sequence[Sequence[float]]
) -> Construction:
    """Positions at every coarse step ``0..T``: UAV ``u`` has flown ``flown[u][k]`` km of its
    path at step ``k``; it changes altitude to its layer's as early as its rates allow and back
    as late as they allow."""
    tracks = []
    for u, start in enumerate(inst.starts):
        leg, level = paths[u], paths[u].level
        track = []
        for k in range(steps + 1):
            x, y = _along(start[:2], inst.center, leg.r_ub, flown[u][k])
            hours = k * inst.dt
            left = (steps - k) * inst.dt
            gap = abs(start[2] - level)
            away = min(gap, inst.descent * hours if level < start[2] else inst.climb * hours)
            back = min(gap, inst.climb * left if level < start[2] else inst.descent * left)
            z = start[2] + math.copysign(min(away, back), level - start[2])
            track.append((x, y, z))
        tracks.append(tuple(track))
    return Construction(
        steps,
        tuple(tracks),
        tuple(leg.layer for leg in paths),
        tuple(sorted({leg.r_ub for leg in paths})),
    )


@dataclass(frozen=True)
class Schedule:
    """Per coarse step ``0..T−1`` the throttle band flown (``None``: stopped) and the planned
    true speed (km/h), and the arc length flown at every step ``0..T``."""

    throttle: tuple[int | None, ...]
    speed: tuple[float, ...]
    flown: tuple[float, ...]


def schedule(length: float, speeds: Sequence[float], steps: int, dt: float) -> Schedule | None:
    """Fly ``length`` km with the throttle bands of planned ``speeds`` (km/h), the faster one of
    two neighbouring bands first, so that the trapezoidal positions of the model
    (``Δr = Δt (v_k + v_{k+1})/2``, at rest at arrival) reach the end exactly; early arrival
    (then stop) when even the slowest band is too fast. ``None`` if the fastest is too slow."""
    order = sorted(range(len(speeds)), key=lambda j: speeds[j])
    need = length / dt  # Σ_{k<T0} p_k − p_0/2
    if need > (steps - 0.5) * speeds[order[-1]]:
        return None
    arrive = steps
    if need < (steps - 0.5) * speeds[order[0]]:
        arrive = max(1, math.floor(need / speeds[order[0]] + 0.5))
    lo, hi = order[0], order[0]
    for a, b in itertools.pairwise(order):
        if need >= (arrive - 0.5) * speeds[a]:
            lo, hi = a, b
    # n steps at hi (the first one included) and arrive − n at lo
    n = round((need - (arrive - 0.5) * speeds[lo]) / (speeds[hi] - speeds[lo] or 1.0))
    n = min(max(n, 0), arrive)
    throttle: list[int | None] = [hi if k < n else lo for k in range(arrive)]
    throttle += [None] * (steps - arrive)
    planned = [speeds[j] if j is not None else 0.0 for j in throttle]
    total = sum(planned) - planned[0] / 2
    planned = [p * need / total for p in planned]  # the small rest, spread over every step
    flown = [0.0]
    for k in range(steps):
        nxt = planned[k + 1] if k + 1 < steps else 0.0
        flown.append(min(flown[-1] + dt * (planned[k] + nxt) / 2, length))
    return Schedule(tuple(throttle), tuple(planned), tuple(flown))


def face_ratios(p: Point3, q: Point3, safety: tuple[float, float, float]) -> dict[str, float]:
    """How far ``p − q`` lies beyond each face of the safety box, in units of ``ε``."""
    out = {}
    for a, axis in enumerate("xyz"):
        if safety[a] > 0:
            out[f"{axis}+"] = (p[a] - q[a]) / safety[a]
            out[f"{axis}-"] = (q[a] - p[a]) / safety[a]
    return out


def fixings(ctx: BuildContext, pairs: Sequence[tuple[str, str]]) -> list[tuple[Any, float]]:
    """Every binary of the model as the construction sets it, for ``T`` steps: airborne until
    arrival, the polygon edge nearest the path's direction, the altitude and throttle band of
    the speed schedule, and per pair and step the safety face kept by the widest margin (the
    others 0). ``[]`` when ``T`` is shorter than the construction needs (:func:`model_steps`)
    or a UAV cannot keep the schedule's speeds. What is left is a linear programme."""
    mission, grid = ctx.mission, ctx.grid
    steps = grid.steps
    size = model_steps(mission)
    if steps < size.steps or grid.fine_steps != 0:
        return []
    inst = Instance.from_mission(mission)
    ids = list(mission.uavs)
    plans: dict[str, tuple[int, Schedule]] = {}
    paths = legs(inst, size.layers, size.speed)
    for idx, uid in enumerate(ids):
        band = band_at(ctx, uid, paths[idx].level)
        if band is None:
            return []
        plan = schedule(paths[idx].length, band_speeds(ctx, uid, band), steps, inst.dt)
        if plan is None:
            return []
        plans[uid] = (band, plan)
    built = construct(inst, steps, paths, [plans[uid][1].flown for uid in ids])
    flights = {uid: Flight(*plans[uid], built.tracks[i]) for i, uid in enumerate(ids)}
    return flight_fixings(ctx, pairs, inst, flights)


@dataclass(frozen=True)
class Flight:
    """One UAV's planned flight for :func:`flight_fixings`: its altitude band, speed schedule
    and the positions at every coarse step ``0..T``."""

    band: int
    schedule: Schedule
    track: Sequence[Point3]


def flight_fixings(
    ctx: BuildContext,
    pairs: Sequence[tuple[str, str]],
    inst: Instance,
    flights: dict[str, Flight],
) -> list[tuple[Any, float]]:
    """Every binary as planned ``flights`` set it (airborne until arrival, the polygon edge
    nearest the path's direction, the bands of the schedule, per pair and step the safety face
    kept by the widest margin); what is left is a linear programme."""
    mission, model, grid = ctx.mission, ctx.model, ctx.grid
    steps = grid.steps
    ids = list(mission.uavs)
    core = ctx.core
    out: list[tuple[Any, float]] = []

    def put(var: Any, value: float) -> None:
        if not var.fixed:
            out.append((var, value))

    log = mission.spec.linearization.heading_encoding == "log"
    fly_t = set(ctx.index.fly_t)
    width = selector.bits(ctx.polygon.size)
    for uid in ids:
        u, flight = ctx.uavs[uid], flights[uid]
        band, plan, track = flight.band, flight.schedule, flight.track
        for k in range(steps):
            flying = plan.throttle[k] is not None
            put(core.b[uid, k], 1.0 if flying else 0.0)
            for i, j in u.bands:
                chosen = flying and i == band and j == plan.throttle[k]
                put(core.s[uid, u.band_names[i], u.throttle_names[j], k], 1.0 if chosen else 0.0)
            t = grid.fine_of(k)
            if (uid, t) not in fly_t:
                continue
            edge = _edge(ctx, _direction(inst, track, k)) if flying else None
            if log:
                code = selector.gray_code(edge, width) if edge is not None else (0,) * width
                for bit in range(width):
                    put(core.heading[uid, t, bit], float(code[bit]))
            else:
                for e in range(ctx.polygon.size):
                    put(core.heading[uid, t, e], 1.0 if e == edge else 0.0)
    apart = getattr(getattr(model, "collision", None), "apart", None)
    if apart is None:
        return out
    for a, b in pairs:
        for k in range(steps + 1):
            ratios = face_ratios(flights[a].track[k], flights[b].track[k], inst.safety)
            present = {f: r for f, r in ratios.items() if (a, b, k, f) in apart}
            if not present:
                continue
            face, ratio = max(present.items(), key=lambda fr: fr[1])
            if ratio < 1 - FACE_TOL:
                continue
            for f in present:
                put(apart[a, b, k, f], 1.0 if f == face else 0.0)
    return out


def band_speeds(ctx: BuildContext, uid: str, band: int) -> list[float]:
    """The true speeds (km/h) the model holds in every direction in each throttle band of an
    altitude band: ``cos(π/K) θ``, at least the type's minimum speed."""
    c, u = ctx.polygon.factor, ctx.uavs[uid]
    return [max(c * th, u.min_speed) for th in ctx.slots.band_speed[uid][band]]


def band_at(ctx: BuildContext, uid: str, z: float) -> int | None:
    """The altitude band the model may fly at altitude ``z`` (its band binaries not pruned)."""
    u, core = ctx.uavs[uid], ctx.core
    for i in range(len(u.band_names)):
        if not u.band_floors[i] <= z <= u.band_ceilings[i]:
            continue
        var = core.s[uid, u.band_names[i], u.throttle_names[-1], 0]
        if not (var.fixed and var.value == 0):
            return i
    return None


def _direction(inst: Instance, track: Sequence[Point3], k: int) -> tuple[float, float]:
    """The flight direction at step ``k``: towards the centre at the start (14), else the
    central difference of the planned positions."""
    if k == 0:
        s = track[0]
        return (inst.center[0] - s[0], inst.center[1] - s[1])
    a, b = track[k - 1], track[min(k + 1, len(track) - 1)]
    return (b[0] - a[0], b[1] - a[1])


def _edge(ctx: BuildContext, direction: tuple[float, float]) -> int:
    """The polygon edge whose normal is nearest ``direction``."""
    dirs = ctx.polygon.directions
    return max(
        range(len(dirs)), key=lambda e: dirs[e][0] * direction[0] + dirs[e][1] * direction[1]
    )
