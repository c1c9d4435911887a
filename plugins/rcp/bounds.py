"""The paper's bounds on ``T^min`` for the Random Circle Problem (Sect. 3), as plain functions.

All quantities in model units (km, h, km/h). ``T^min`` is the number of coarse steps after which
every UAV has reached the point opposite its start.

* :func:`t_lower` — ``⌈2r/(v̄Δt)⌉``: one UAV crossing the diameter at top speed;
* :func:`straight_in` — ``t'`` and ``r^ub`` of Proposition 4 by simulating the straight flight
  towards the centre;
* :func:`proposition4` — (16): ``T ≤ ⌈(2r + (π − 2) r^ub)/(v̄Δt)⌉``;
* :func:`corollary1` — (20): ``1 ≤ T^min / T_lower ≤ π/2``;
* :func:`corollary2` — (21): Proposition 4 for evenly spaced UAVs, ``r^ub = ‖ε‖/(2 sin(π/n))``;
* :func:`proposition5` — (23): the 3-D bound with ``n^l`` altitude layers.

Two slips of the paper are corrected here (docs/rcp.md): Proposition 5 states
``n^l = ⌊(h̄ − h̲)/ε^z⌋`` layers, but layers at ``h̲, h̲ + ε^z, …`` fit ``⌊(h̄ − h̲)/ε^z⌋ + 1`` times
(two for [9, 10.972] km and ε^z = 1 km, not one); and (23) reads ``|R^{0,z} − h̲ + (i − 1)ε^z|``
where the altitude change to layer ``i`` is ``|R^{0,z} − (h̲ + (i − 1)ε^z)|``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

#: Slack for ceilings of values that are integral up to rounding (a bound of 39.0000000001 is 39).
_EPS = 1e-9

Point = tuple[float, float]


def ceil_steps(distance: float, speed: float, dt: float) -> int:
    """``⌈distance / (speed Δt)⌉``, robust to rounding noise."""
    return math.ceil(distance / (speed * dt) - _EPS)


def t_lower(radius: float, speed: float, dt: float) -> int:
    """``T_lower = ⌈2r/(v̄Δt)⌉``: the steps one UAV needs for the diameter at top speed
    (39 for r = 90 km, v̄ = 232 km/h, Δt = 0.02 h)."""
    return ceil_steps(2 * radius, speed, dt)


@dataclass(frozen=True)
class StraightIn:
    """Proposition 4's straight flight towards the centre: the last safe step ``t'`` (``None``
    when no pair ever comes within ``‖ε‖``, e.g. a single UAV) and the inner radius ``r^ub``."""

    t_prime: int | None
    r_ub: float


def straight_in(
    starts: Sequence[Point], center: Point, speed: float, dt: float, safety: float
) -> StraightIn:
    """Every UAV flies from its start straight at the centre at ``speed``; ``t'`` is the last
    step before some pair is within ``safety`` (= ``‖ε‖``) of each other, (17)–(18), and
    ``r^ub = ‖C − r_n(t')‖`` (every UAV has the same distance to ``C`` if all start on the
    circle; the largest is taken otherwise, which keeps the construction valid)."""
    if len(starts) < 2:
        return StraightIn(None, 0.0)
    dist = [math.dist(s, center) for s in starts]
    step = speed * dt

    def position(i: int, t: int) -> Point:
        left = max(dist[i] - t * step, 0.0)
        if dist[i] == 0:
            return center
        f = left / dist[i]
        return (
            center[0] + f * (starts[i][0] - center[0]),
            center[1] + f * (starts[i][1] - center[1]),
        )

    last = math.ceil(max(dist) / step) + 1
    for t in range(last + 1):
        pts = [position(i, t + 1) for i in range(len(starts))]
        if any(
            math.dist(pts[a], pts[b]) <= safety
            for a in range(len(pts))
            for b in range(a + 1, len(pts))
        ):
            return StraightIn(t, max(max(d - t * step, 0.0) for d in dist))
    return StraightIn(None, 0.0)


def proposition4(radius: float, r_ub: float, speed: float, dt: float) -> int:
    """(16)/(19): fly in to ``r^ub``, half a circle round, out: ``⌈(2r + (π−2) r^ub)/(v̄Δt)⌉``."""
    return ceil_steps(2 * radius + (math.pi - 2) * r_ub, speed, dt)


def corollary1(t_min: int, t_low: int) -> bool:
    """(20): ``1 ≤ T^min / T_lower ≤ π/2``."""
    return 1 <= t_min / t_low <= math.pi / 2 + _EPS


def corollary2(n: int, radius: float, safety: tuple[float, float], speed: float, dt: float) -> int:
    """(21)–(22): Proposition 4 for ``n`` evenly spaced UAVs, ``r^ub = ‖ε‖ / (2 sin(π/n))`` (at
    most ``r``); 41 / 42 / 44 / 47 for n = 2 / 4 / 8 / 14 with ε = (9.26, 9.26) km."""
    if n < 2:
        return proposition4(radius, 0.0, speed, dt)
    r_ub = min(radius, math.hypot(*safety) / (2 * math.sin(math.pi / n)))
    return proposition4(radius, r_ub, speed, dt)


def layer_count(low: float, high: float, eps_z: float) -> int:
    """``n^l``: altitude layers ``h̲ + (i − 1)ε^z ≤ h̄`` — ``⌊(h̄ − h̲)/ε^z⌋ + 1`` (the paper's
    ``⌊(h̄ − h̲)/ε^z⌋`` leaves out the top one)."""
    return math.floor((high - low) / eps_z + _EPS) + 1


@dataclass(frozen=True)
class Layered:
    """Proposition 5: the bound, the layer of every UAV (0-based, altitude ``h̲ + i ε^z``), and
    per layer ``T_i`` of (26)."""

    bound: int
    layers: tuple[int, ...]
    per_layer: tuple[int, ...]


def proposition5(
    starts: Sequence[tuple[float, float, float]],
    center: Point,
    radius: float,
    safety: tuple[float, float, float],
    altitude: tuple[float, float],
    speed: float,
    climb: float,
    descent: float,
    dt: float,
    layers: Sequence[int],
) -> Layered:
    """(23)/(26) for one partition into layers (``layers[u]``: 0-based layer of UAV ``u``):
    ``max_i ⌈(2r + (π−2) r^ub_i)/(v̄Δt)⌉ + ⌈Δz_i/(v̄^{z,+}Δt)⌉ + ⌈Δz_i/(v̄^{z,−}Δt)⌉`` with
    ``Δz_i = |R^{0,z} − (h̲ + i ε^z)|`` (the change to the layer and back) and ``r^ub_i`` from
    the straight flight of the layer's UAVs alone (24)."""
    eps = math.hypot(safety[0], safety[1])
    per_layer = []
    for i in sorted(set(layers)):
        members = [s for s, layer in zip(starts, layers, strict=True) if layer == i]
        level = altitude[0] + i * safety[2]
        flat = straight_in([(s[0], s[1]) for s in members], center, speed, dt, eps)
        steps = proposition4(radius, flat.r_ub, speed, dt)
        change = max(abs(s[2] - level) for s in members)
        if change > _EPS:
            steps += ceil_steps(change, climb, dt) + ceil_steps(change, descent, dt)
        per_layer.append(steps)
    return Layered(max(per_layer), tuple(layers), tuple(per_layer))


def layer_partitions(
    starts: Sequence[tuple[float, float, float]],
    center: Point,
    count: int,
    altitude: tuple[float, float],
    eps_z: float,
) -> list[list[int]]:
    """Partitions worth trying for Proposition 5 (it holds for every partition; the smallest
    bound of these is reported): everybody in the layer nearest the start altitude (the 2-D
    construction), and, for every rotation of the layers, the UAVs dealt round-robin in the
    order of their angle on the circle, so that neighbours fly in different layers."""
    n = len(starts)
    levels = [altitude[0] + i * eps_z for i in range(count)]
    home = min(range(count), key=lambda i: abs(levels[i] - starts[0][2]) if starts else 0)
    out = [[home] * n]
    order = sorted(
        range(n), key=lambda u: math.atan2(starts[u][1] - center[1], starts[u][0] - center[0])
    )
    for shift in range(count):
        layers = [0] * n
        for rank, u in enumerate(order):
            layers[u] = (rank + shift) % count
        out.append(layers)
    return out
