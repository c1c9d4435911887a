"""Convex polyhedra of the mission language (restricted airspaces, wind zones).

A shape is given in exactly one of three ways and always compiles to half-spaces
``n_i · x ≤ o_i`` with unit normals ``n_i`` (so a safety margin is simply added to ``o_i``):

* ``halfspaces``: the paper's form (11)/(13), a list of ``{normal, offset}``;
* ``box``: an axis-parallel box ``{min, max}`` (6 half-spaces);
* ``prism``: a convex polygon ``footprint`` extruded from ``floor`` to ``ceiling``.

A shape may also change with time, as (11) and (13) allow (``c_{q,i}(⌊t⌋)``, ``n_{p,i}(⌊t⌋)``):
``active`` limits it to a time window and ``velocity`` lets it translate. The model samples a
shape once per coarse step, at the step's time ``kΔt``; :func:`halfspaces_at_step` gives the
half-spaces of coarse index ``k`` (``None`` when the shape does not exist then).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from pydantic import Field, model_validator

from uavdsl.mission.base import Hours, Km, Section, Speed
from uavdsl.mission.points import Vec2, Vec3
from uavdsl.mission.zones import MapZone
from uavdsl.timegrid import TimeGrid

HalfSpace3 = tuple[tuple[float, float, float], float]

#: Most half-spaces of a hand-written ``halfspaces`` shape (its clipping is cubic in them).
MAX_HALFSPACES = 64
#: Tolerance (h) of the ``active`` window's edges against a coarse step's time.
TIME_EDGE_TOL = 1e-9


class HalfSpaceSpec(Section):
    """``normal · x ≤ offset`` holds inside the shape."""

    normal: tuple[float, float, float]
    """Outward normal (any length; normalised at load time)."""
    offset: Km
    """Right-hand side, in km times the normal's length."""

    @model_validator(mode="after")
    def _nonzero(self) -> HalfSpaceSpec:
        if math.hypot(*self.normal) < 1e-12:
            raise ValueError("normal must not be the zero vector")
        return self


class BoxSpec(Section):
    """Axis-parallel box."""

    min: Vec3
    """Lower corner (km)."""
    max: Vec3
    """Upper corner (km)."""

    @model_validator(mode="after")
    def _ordered(self) -> BoxSpec:
        if any(a >= b for a, b in zip(self.min, self.max, strict=True)):
            raise ValueError("box min must be below max in every coordinate")
        return self


class PrismSpec(Section):
    """Vertical prism over a convex polygon."""

    footprint: list[Vec2] = Field(min_length=3)
    """Corners ``[x, y]`` of a convex polygon, in either orientation (km)."""
    floor: Km = 0.0
    """Bottom altitude (km)."""
    ceiling: Km
    """Top altitude (km)."""

    @model_validator(mode="after")
    def _valid(self) -> PrismSpec:
        if self.floor >= self.ceiling:
            raise ValueError("floor must lie below ceiling")
        if not _is_convex(self.footprint):
            raise ValueError("footprint must be a convex polygon with distinct corners")
        return self


class ShapeSpec(Section):
    """A convex polyhedron: give exactly one of ``halfspaces``, ``box`` or ``prism``."""

    halfspaces: list[HalfSpaceSpec] | None = Field(
        default=None, min_length=1, max_length=MAX_HALFSPACES
    )
    """Half-spaces ``normal · x ≤ offset`` whose intersection is the shape (at most 64; a
    polygon with more sides is a ``prism``)."""
    box: BoxSpec | None = None
    """Axis-parallel box shorthand."""
    prism: PrismSpec | None = None
    """Vertical prism over a convex polygon."""
    active: tuple[Hours, Hours] | None = None
    """Time window ``[from, to]`` (h) in which the shape exists; outside it there is none. The
    model samples the shape at each coarse step's time ``kΔt``, so step ``k`` (which lasts until
    ``(k+1)Δt``) has it when ``from ≤ kΔt < to``: a shape active during ``[0, 0.5]`` is gone on the
    step that starts at 0.5 h. Default: always."""
    velocity: tuple[Speed, Speed, Speed] | None = None
    """The shape translates at ``[vx, vy, vz]`` (km/h) from where it is given at ``t = 0``: on
    coarse step ``k`` every offset is ``o_i + n_i · v · kΔt`` (unit normals ``n_i``). Default:
    static."""

    @model_validator(mode="after")
    def _exactly_one(self) -> ShapeSpec:
        given = [k for k in ("halfspaces", "box", "prism") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(
                "give exactly one of halfspaces, box, prism"
                + (f" (got {', '.join(given)})" if given else "")
            )
        return self

    @model_validator(mode="after")
    def _window(self) -> ShapeSpec:
        if self.active is not None and not self.active[0] < self.active[1]:
            raise ValueError("active: the window [from, to] needs from < to")
        return self

    @property
    def varies(self) -> bool:
        """True when the shape has a time window or moves."""
        return self.active is not None or self.velocity is not None

    def halfspaces_list(self) -> list[HalfSpace3]:
        """The shape as unit-normal half-spaces ``n · x ≤ o``."""
        if self.halfspaces is not None:
            out = []
            for h in self.halfspaces:
                n = math.hypot(*h.normal)
                normal = (h.normal[0] / n, h.normal[1] / n, h.normal[2] / n)
                out.append((normal, h.offset / n))
            return out
        if self.box is not None:
            return box_halfspaces(self.box.min, self.box.max)
        assert self.prism is not None
        return prism_halfspaces(self.prism.footprint, self.prism.floor, self.prism.ceiling)

    def exists_at(self, hours: float) -> bool:
        """Whether the shape exists at time ``hours`` (``from ≤ hours < to`` of ``active``)."""
        if self.active is None:
            return True
        start, stop = self.active
        return start - TIME_EDGE_TOL <= hours < stop - TIME_EDGE_TOL

    def halfspaces_at(self, hours: float) -> list[HalfSpace3] | None:
        """The half-spaces ``n_i · x ≤ o_i + n_i · v · hours`` at a time, ``None`` if it does not
        exist then (the time-dependent form (11) / (13))."""
        if not self.exists_at(hours):
            return None
        hs = self.halfspaces_list()
        if self.velocity is None:
            return hs
        shift = [self.velocity[a] * hours for a in range(3)]
        return [(n, o + sum(n[a] * shift[a] for a in range(3))) for n, o in hs]


def halfspaces_at_step(shape: ShapeSpec, grid: TimeGrid, k: int) -> list[HalfSpace3] | None:
    """``c_{q,i}(⌊t⌋), c^{rhs}_{q,i}(⌊t⌋)`` of (11) / (13) for the coarse index ``k``: the shape
    sampled at ``kΔt``; ``None`` when it does not exist on that step."""
    return shape.halfspaces_at(grid.coarse_time(k))


def halfspaces_per_step(shape: ShapeSpec, grid: TimeGrid) -> list[list[HalfSpace3] | None]:
    """:func:`halfspaces_at_step` for every coarse index ``k = 0..T``."""
    return [halfspaces_at_step(shape, grid, k) for k in grid.K]


def _cross(o: Sequence[float], a: Sequence[float], b: Sequence[float]) -> float:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def _is_convex(poly: Sequence[Sequence[float]]) -> bool:
    n = len(poly)
    signs = {
        math.copysign(1.0, turn)
        for i in range(n)
        if abs(turn := _cross(poly[i], poly[(i + 1) % n], poly[(i + 2) % n])) > 1e-12
    }
    if len(signs) != 1:
        return False
    # a convex polygon winds once: the angles turned sum to 2π (rules out star shapes)
    total = 0.0
    for i in range(n):
        a, b, c = poly[i], poly[(i + 1) % n], poly[(i + 2) % n]
        d1 = math.atan2(b[1] - a[1], b[0] - a[0])
        d2 = math.atan2(c[1] - b[1], c[0] - b[0])
        total += (d2 - d1 + math.pi) % (2 * math.pi) - math.pi
    return abs(abs(total) - 2 * math.pi) < 1e-6


def prism_halfspaces(
    footprint: Sequence[Sequence[float]], floor: float, ceiling: float
) -> list[HalfSpace3]:
    """Edges of a convex polygon (either orientation) with outward unit normals; floor, ceiling."""
    n = len(footprint)
    area2 = sum(_cross((0.0, 0.0), footprint[i], footprint[(i + 1) % n]) for i in range(n))
    sign = 1.0 if area2 > 0 else -1.0  # counter-clockwise: outward normal is (dy, −dx)
    out: list[HalfSpace3] = []
    for i in range(n):
        a, b = footprint[i], footprint[(i + 1) % n]
        nx, ny = sign * (b[1] - a[1]), sign * -(b[0] - a[0])
        length = math.hypot(nx, ny)
        if length < 1e-12:
            continue
        nx, ny = nx / length, ny / length
        out.append(((nx, ny, 0.0), nx * a[0] + ny * a[1]))
    out += [((0.0, 0.0, 1.0), ceiling), ((0.0, 0.0, -1.0), -floor)]
    return out


def signed_depth(halfspaces: Sequence[HalfSpace3], p: Sequence[float]) -> float:
    """``max_i (n_i · p − o_i)``: negative strictly inside; outside, at most the distance."""
    return max(sum(n[a] * p[a] for a in range(3)) - o for n, o in halfspaces)


#: A plane counts as vertical (or horizontal) when its normal's z (or x and y) is below this.
_AXIS_TOL = 1e-12
#: A point satisfies ``n · x ≤ o`` when ``n · x − o`` is at most this (km).
_CLIP_TOL = 1e-7


def clip_to_box(
    halfspaces: Sequence[HalfSpace3], lo: Sequence[float], hi: Sequence[float]
) -> list[np.ndarray]:
    """Vertices of the shape intersected with the box ``[lo, hi]`` (empty: they do not meet).

    A prism (every plane vertical or horizontal: boxes, prisms, imported zones, moving ones)
    is clipped in the plane, one edge at a time, linear in its corners; any other shape by
    every triple of its planes at once (numpy), which is cubic in the planes but only
    hand-written shapes take that way, and they have few (:data:`MAX_HALFSPACES`)."""
    prism = _prism_clip(halfspaces, lo, hi)
    if prism is not None:
        return prism
    planes = [*halfspaces, *box_halfspaces(lo, hi)]
    a = np.array([n for n, _ in planes], dtype=float)
    b = np.array([o for _, o in planes], dtype=float)
    triples = np.array(list(itertools.combinations(range(len(planes)), 3)), dtype=int)
    sub = a[triples]
    regular = np.abs(np.linalg.det(sub)) >= 1e-10
    x = np.linalg.solve(sub[regular], b[triples[regular]][..., None])[..., 0]
    inside = np.all(x @ a.T <= b + _CLIP_TOL, axis=1)
    return list(x[inside])


def _prism_clip(
    halfspaces: Sequence[HalfSpace3], lo: Sequence[float], hi: Sequence[float]
) -> list[np.ndarray] | None:
    """:func:`clip_to_box` of a prism: its footprint clipped to the box's rectangle, times the
    altitude range; ``None`` when some plane is neither vertical nor horizontal."""
    z_lo, z_hi = float(lo[2]), float(hi[2])
    lines: list[tuple[float, float, float]] = []
    for (nx, ny, nz), o in halfspaces:
        if abs(nz) < _AXIS_TOL:
            lines.append((nx, ny, o))
        elif abs(nx) < _AXIS_TOL and abs(ny) < _AXIS_TOL:
            if nz > 0:
                z_hi = min(z_hi, o / nz)
            else:
                z_lo = max(z_lo, o / nz)
        else:
            return None
    if z_lo > z_hi + _CLIP_TOL:
        return []
    rectangle = [(1.0, 0.0, hi[0]), (-1.0, 0.0, -lo[0]), (0.0, 1.0, hi[1]), (0.0, -1.0, -lo[1])]
    polygon = _edges_polygon(lines)
    if polygon is None:  # some line bounds no edge: cut the rectangle by each line instead
        polygon, cuts = (
            np.array([[lo[0], lo[1]], [hi[0], lo[1]], [hi[0], hi[1]], [lo[0], hi[1]]]),
            lines,
        )
    else:
        cuts = rectangle
    for nx, ny, o in cuts:
        polygon = _clip_polygon(polygon, nx, ny, o)
        if not len(polygon):
            return []
    return [np.array([x, y, z]) for x, y in polygon for z in (z_lo, z_hi)]


def _edges_polygon(lines: Sequence[tuple[float, float, float]]) -> np.ndarray | None:
    """The corners of ``{nx x + ny y ≤ o}`` (counter-clockwise) when every line bounds an edge
    of it, as a prism's footprint does: the lines sorted by the normal's angle, each cut with
    the next, in one pass. ``None`` when the lines leave it open or one of them is redundant
    (then its edge would run backwards), for the general cut."""
    if len(lines) < 3:
        return None
    arr = np.array(lines, dtype=float)
    angle = np.arctan2(arr[:, 1], arr[:, 0])
    order = np.argsort(angle, kind="stable")
    arr, angle = arr[order], angle[order]
    if np.any(np.diff(np.append(angle, angle[0] + 2 * math.pi)) >= math.pi - 1e-9):
        return None  # a gap of 180° or more in the normals: unbounded
    nxt = np.roll(arr, -1, axis=0)
    det = arr[:, 0] * nxt[:, 1] - arr[:, 1] * nxt[:, 0]
    if np.any(np.abs(det) < 1e-12):
        return None
    corners = np.stack(
        [
            (arr[:, 2] * nxt[:, 1] - arr[:, 1] * nxt[:, 2]) / det,
            (arr[:, 0] * nxt[:, 2] - arr[:, 2] * nxt[:, 0]) / det,
        ],
        axis=1,
    )  # corner i: lines i and i + 1
    along = np.stack([-arr[:, 1], arr[:, 0]], axis=1)  # each line's edge direction
    length = np.sum((corners - np.roll(corners, 1, axis=0)) * along, axis=1)
    if np.any(length < -_CLIP_TOL):
        return None
    return corners


def _clip_polygon(polygon: np.ndarray, nx: float, ny: float, o: float) -> np.ndarray:
    """The convex ``polygon`` (k×2, in order) cut by ``nx x + ny y ≤ o`` (Sutherland–Hodgman;
    the corners inside a line are one run, so the cut keeps a slice plus two new corners)."""
    d = polygon @ np.array([nx, ny]) - o
    inside = d <= _CLIP_TOL
    if inside.all():
        return polygon
    if not inside.any():
        return polygon[:0]
    k = len(polygon)
    leave = np.flatnonzero(inside & ~np.roll(inside, -1))  # edges i → i+1 that go out
    enter = np.flatnonzero(~inside & np.roll(inside, -1))  # edges i → i+1 that come in
    if len(leave) != 1 or len(enter) != 1:  # not one run (rounding): keep every inside corner
        return np.asarray(polygon[inside])

    def crossing(i: int) -> np.ndarray:
        j = (i + 1) % k
        t = min(max(d[i] / (d[i] - d[j]), 0.0), 1.0)
        return np.asarray(polygon[i] + t * (polygon[j] - polygon[i]))

    first, last = (int(enter[0]) + 1) % k, int(leave[0])
    run = np.arange(first, first + (last - first) % k + 1) % k
    return np.vstack([crossing(int(enter[0])), polygon[run], crossing(last)])


def box_halfspaces(lo: Sequence[float], hi: Sequence[float]) -> list[HalfSpace3]:
    """The six unit-normal half-spaces of the box ``[lo, hi]``."""
    return [
        ((1.0, 0.0, 0.0), hi[0]),
        ((-1.0, 0.0, 0.0), -lo[0]),
        ((0.0, 1.0, 0.0), hi[1]),
        ((0.0, -1.0, 0.0), -lo[1]),
        ((0.0, 0.0, 1.0), hi[2]),
        ((0.0, 0.0, -1.0), -lo[2]),
    ]


def interior_volume(
    halfspaces: Sequence[HalfSpace3], lo: Sequence[float], hi: Sequence[float]
) -> bool:
    """True when the shape has interior points inside the box (not just a face or an edge)."""
    verts = clip_to_box(halfspaces, lo, hi)
    if len(verts) < 4:
        return False
    pts = np.array(verts)
    centred = pts - pts.mean(axis=0)
    return bool(np.linalg.matrix_rank(centred, tol=1e-6) == 3)


#: Boxes are enlarged by this much (km) before the volume test of :func:`boxes_outside`, so that a
#: flat or point box (a fixed start position) is tested as well.
BOX_PAD = 1e-3


def boxes_outside(
    halfspaces: Sequence[HalfSpace3], boxes: Sequence[tuple[Sequence[float], Sequence[float]]]
) -> bool:
    """True when no straight segment between points of the boxes enters the shape's interior.

    Either one half-space keeps every box out (``min_box n · x ≥ o``), or the shape has no volume
    inside the boxes' common bounding box, which contains all those segments. Used to prune
    (u, q, k) of airspaces and wind zones from reach boxes; ``False`` means "may enter".
    """
    if not boxes:
        return True

    def min_dot(n: Sequence[float], lo: Sequence[float], hi: Sequence[float]) -> float:
        return sum(n[a] * (lo[a] if n[a] > 0 else hi[a]) for a in range(3))

    if any(all(min_dot(n, lo, hi) >= o for lo, hi in boxes) for n, o in halfspaces):
        return True
    lo = [min(b[0][a] for b in boxes) - BOX_PAD for a in range(3)]
    hi = [max(b[1][a] for b in boxes) + BOX_PAD for a in range(3)]
    return not interior_volume(halfspaces, lo, hi)


def footprint(
    halfspaces: Sequence[HalfSpace3], lo: Sequence[float], hi: Sequence[float]
) -> tuple[list[tuple[float, float]], float, float]:
    """The shape within the box ``[lo, hi]`` seen from above: the convex hull of its corners'
    ``(x, y)`` (counter-clockwise; empty when it misses the box) and its altitude range."""
    verts = clip_to_box(halfspaces, lo, hi)
    if not verts:
        return [], 0.0, 0.0
    pts = sorted({(round(float(v[0]), 9), round(float(v[1]), 9)) for v in verts})
    zs = [float(v[2]) for v in verts]
    if len(pts) < 3:
        return pts, min(zs), max(zs)

    def half(points: list[tuple[float, float]]) -> list[tuple[float, float]]:
        out: list[tuple[float, float]] = []
        for p in points:
            while len(out) >= 2 and _cross(out[-2], out[-1], p) <= 0:
                out.pop()
            out.append(p)
        return out

    lower, upper = half(pts), half(pts[::-1])
    return lower[:-1] + upper[:-1], min(zs), max(zs)


def shape_zone(
    shape: ShapeSpec,
    zone_id: str,
    kind: str,
    area: tuple[Sequence[float], Sequence[float]],
    exclusion: bool = False,
    properties: dict[str, Any] | None = None,
) -> MapZone | None:
    """The shape as a :class:`~uavdsl.mission.zones.MapZone` for maps and exports: its
    footprint as given at ``t = 0`` inside the mission ``area`` (``None`` when nothing of it
    is inside), its altitude range, and its time window and velocity as properties."""
    hull, floor, ceiling = footprint(shape.halfspaces_list(), area[0], area[1])
    if len(hull) < 3:
        return None
    props = dict(properties or {})
    if shape.active is not None:
        props["active_h"] = list(shape.active)
    if shape.velocity is not None:
        props["velocity_kmh"] = list(shape.velocity)
    moving = " (moves)" if shape.velocity else ""
    timed = f" ({shape.active[0]:g}–{shape.active[1]:g} h)" if shape.active else ""
    return MapZone(
        zone_id, kind, hull, floor, ceiling, f"{zone_id}{moving}{timed}", exclusion, props
    )
