"""Exact geometry of the flown path against convex polyhedra ``{x : n_i · x ≤ o_i}``.

Between two fine points the model flies the straight chord only in the limit; the true path is
the parabola ``r(τ) = r_t + (v_t + w̃_t) τ + a_t τ²/2`` with a linear altitude, i.e. the
quadratic Bézier curve with control points ``r_t``, ``r_t + (v_t + w̃_t) Δt_f/2`` and
``r_{t+1}``. Sampling the end points alone cannot see a segment or arc cutting a corner between
two outside points; these functions clip exactly (per face a linear or quadratic inequality in
the curve parameter).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from uavdsl.mission.shapes import HalfSpace3
from uavdsl.results.report import SEGMENT_MIN_LENGTH

Point = Sequence[float]
Interval = tuple[float, float]


def _dot(n: Point, p: Point) -> float:
    return n[0] * p[0] + n[1] * p[1] + n[2] * p[2]


def segment_interior(
    halfspaces: Sequence[HalfSpace3], p0: Point, p1: Point, shrink: float = 0.0
) -> Interval | None:
    """The open interval of ``s ∈ (0, 1)`` where ``p0 + s (p1 − p0)`` lies strictly inside.

    Inside means ``n_i · p(s) < o_i − shrink`` for every half-space (``shrink`` > 0 ignores
    grazing contacts within that distance, as the point check does). ``None`` when the straight
    segment does not pass through the (shrunk) interior, i.e. when the interval is empty or
    shorter than :data:`SEGMENT_MIN_LENGTH`.
    """
    lo, hi = 0.0, 1.0
    d = [p1[a] - p0[a] for a in range(3)]
    for n, o in halfspaces:
        slope = _dot(n, d)
        room = o - shrink - _dot(n, p0)  # need slope · s < room
        if abs(slope) < 1e-15:
            if room <= 0.0:
                return None
        elif slope > 0.0:
            hi = min(hi, room / slope)
        else:
            lo = max(lo, room / slope)
        if hi - lo <= SEGMENT_MIN_LENGTH:
            return None
    return (lo, hi)


def segment_depth(halfspaces: Sequence[HalfSpace3], p0: Point, p1: Point) -> float:
    """``min_{s∈[0,1]} signed_depth(p(s))``: how deep the segment gets (negative: inside).

    ``signed_depth`` along the segment is a maximum of affine functions of ``s``, hence convex
    and piecewise linear: its minimum lies at an end or where two of the pieces cross.
    """
    d = [p1[a] - p0[a] for a in range(3)]
    lines = [(_dot(n, d), _dot(n, p0) - o) for n, o in halfspaces]
    candidates = [0.0, 1.0]
    for i, (a1, c1) in enumerate(lines):
        for a2, c2 in lines[i + 1 :]:
            if abs(a1 - a2) > 1e-15:
                s = (c2 - c1) / (a1 - a2)
                if 0.0 < s < 1.0:
                    candidates.append(s)
    return min(max(a * s + c for a, c in lines) for s in candidates)


def _below_zero(a: float, b: float, c: float) -> list[Interval]:
    """``{s ∈ [0, 1] : a s² + b s + c < 0}`` as disjoint intervals."""
    if abs(a) < 1e-15:
        if abs(b) < 1e-15:
            return [(0.0, 1.0)] if c < 0 else []
        root = -c / b
        part = (0.0, min(1.0, root)) if b > 0 else (max(0.0, root), 1.0)
        return [part] if part[1] > part[0] else []
    disc = b * b - 4 * a * c
    if disc <= 0:
        return [(0.0, 1.0)] if a < 0 else []  # one sign everywhere (but a root)
    r = math.sqrt(disc)
    s1, s2 = sorted(((-b - r) / (2 * a), (-b + r) / (2 * a)))
    inner = [(max(0.0, s1), min(1.0, s2))]  # a > 0: negative between the roots
    parts = inner if a > 0 else [(0.0, min(1.0, s1)), (max(0.0, s2), 1.0)]
    return [p for p in parts if p[1] > p[0]]


def _intersect(a: list[Interval], b: list[Interval]) -> list[Interval]:
    out = []
    for lo1, hi1 in a:
        for lo2, hi2 in b:
            lo, hi = max(lo1, lo2), min(hi1, hi2)
            if hi > lo:
                out.append((lo, hi))
    return out


def bezier(p0: Point, p1: Point, p2: Point, s: float) -> tuple[float, float, float]:
    """The quadratic Bézier point ``(1−s)² p0 + 2s(1−s) p1 + s² p2``."""
    a, b, c = (1 - s) ** 2, 2 * s * (1 - s), s * s
    return (
        a * p0[0] + b * p1[0] + c * p2[0],
        a * p0[1] + b * p1[1] + c * p2[1],
        a * p0[2] + b * p1[2] + c * p2[2],
    )


def arc_interior(
    halfspaces: Sequence[HalfSpace3], p0: Point, p1: Point, p2: Point, shrink: float = 0.0
) -> Interval | None:
    """The longest interval of ``s ∈ [0, 1]`` on which the Bézier arc ``p0, p1, p2`` lies
    strictly inside (``n_i · B(s) < o_i − shrink`` for all ``i``); ``None`` when the arc stays
    out (or touches the interior on less than :data:`SEGMENT_MIN_LENGTH`)."""
    inside: list[Interval] = [(0.0, 1.0)]
    for n, o in halfspaces:
        a0, a1, a2 = (_dot(n, p) - (o - shrink) for p in (p0, p1, p2))
        # n·B(s) − (o − shrink) = a0 + 2 s (a1 − a0) + s² (a0 − 2 a1 + a2)
        inside = _intersect(inside, _below_zero(a0 - 2 * a1 + a2, 2 * (a1 - a0), a0))
        if not inside:
            return None
    best = max(inside, key=lambda iv: iv[1] - iv[0])
    return best if best[1] - best[0] > SEGMENT_MIN_LENGTH else None


def arc_depth(
    halfspaces: Sequence[HalfSpace3], p0: Point, p1: Point, p2: Point, interval: Interval
) -> float:
    """How deep the arc gets inside on ``interval`` (km, ≥ 0), sampled finely."""
    lo, hi = interval
    best = 0.0
    for i in range(65):
        p = bezier(p0, p1, p2, lo + (hi - lo) * i / 64)
        best = max(best, -max(_dot(n, p) - o for n, o in halfspaces))
    return best
