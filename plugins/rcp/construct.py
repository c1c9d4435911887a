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

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from uavdsl.mission.loader import LoadedMission
from uavdsl_plugins.rcp import bounds
from uavdsl_plugins.rcp.instance import Instance, model_speed, paper_bounds

Point3 = tuple[float, float, float]

#: A face counts as kept by the construction when it clears the safety box up to this share
#: (layers are exactly ε^z apart).
FACE_TOL = 1e-9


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
        if b.t_upper <= steps:
            return Sizing(steps, speed, b.layers)
        steps = b.t_upper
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


def construct(
    inst: Instance, steps: int, layers: Sequence[int] | None, speed: float
) -> Construction:
    """The construction flown in exactly ``steps`` coarse steps, each layer at the speed that
    takes its path that long; ``r^ub`` from the straight flight at ``speed`` (the caller checks
    that the model can fly it)."""
    n = len(inst.starts)
    layer_of = list(layers) if layers is not None else [0] * n
    eps = inst.safety_norm
    radii: dict[int, float] = {}
    for i in sorted(set(layer_of)):
        members = [inst.starts2d[u] for u in range(n) if layer_of[u] == i]
        radii[i] = bounds.straight_in(members, inst.center, speed, inst.dt, eps).r_ub
    tracks = []
    for u, start in enumerate(inst.starts):
        r_ub = radii[layer_of[u]]
        d = math.dist(start[:2], inst.center)
        length = 2 * (d - r_ub) + math.pi * r_ub
        if layers is not None and inst.altitude is not None:
            level = inst.altitude[0] + layer_of[u] * inst.safety[2]
        else:
            level = start[2]
        track = []
        for k in range(steps + 1):
            x, y = _along(start[:2], inst.center, r_ub, length * k / steps)
            hours = k * inst.dt
            left = (steps - k) * inst.dt
            gap = abs(start[2] - level)
            away = min(gap, inst.descent * hours if level < start[2] else inst.climb * hours)
            back = min(gap, inst.climb * left if level < start[2] else inst.descent * left)
            z = start[2] + math.copysign(min(away, back), level - start[2])
            track.append((x, y, z))
        tracks.append(tuple(track))
    return Construction(
        steps, tuple(tracks), tuple(layer_of), tuple(radii[i] for i in sorted(radii))
    )


def face_ratios(p: Point3, q: Point3, safety: tuple[float, float, float]) -> dict[str, float]:
    """How far ``p − q`` lies beyond each face of the safety box, in units of ``ε``."""
    out = {}
    for a, axis in enumerate("xyz"):
        if safety[a] > 0:
            out[f"{axis}+"] = (p[a] - q[a]) / safety[a]
            out[f"{axis}-"] = (q[a] - p[a]) / safety[a]
    return out


def fixings(
    mission: LoadedMission, model: Any, pairs: Sequence[tuple[str, str]]
) -> list[tuple[Any, float]]:
    """What the construction decides for a model of ``T`` steps: every UAV airborne on
    ``0..T−1``, and per pair and step the face it keeps; ``[]`` when ``T`` is shorter than the
    construction needs (:func:`model_steps`)."""
    steps = mission.grid.steps
    size = model_steps(mission)
    if steps < size.steps:
        return []
    inst = Instance.from_mission(mission)
    plan = construct(inst, steps, size.layers, size.speed)
    index = {uid: i for i, uid in enumerate(mission.uavs)}
    out: list[tuple[Any, float]] = []
    for uid in mission.uavs:
        out += [(model.core.b[uid, k], 1.0) for k in range(steps)]
    apart = getattr(getattr(model, "collision", None), "apart", None)
    if apart is None:
        return out
    for u, v in pairs:
        for k in range(steps + 1):
            ratios = face_ratios(plan.tracks[index[u]][k], plan.tracks[index[v]][k], inst.safety)
            face, ratio = max(ratios.items(), key=lambda fr: fr[1])
            if ratio >= 1 - FACE_TOL and (u, v, k, face) in apart:
                out.append((apart[u, v, k, face], 1.0))
    return out
