"""The exact convex decomposition of an imported zone's footprint.

A non-convex footprint is split exactly into convex pieces (:func:`convex_pieces`): GEOS's
constrained Delaunay triangulation, then one greedy Hertel–Mehlhorn pass over its dual graph
(:func:`hertel_mehlhorn`) in O(n log n), at most four times the fewest pieces; 20 000 corners
take about a second, where merging all pairs took minutes for 500. The pieces keep the
polygon's own corners, unrounded, so their union is the polygon and nothing is dropped as a
sliver; only corners that turn inward by float noise, within :data:`STRAIGHT_KM` of their
neighbours' chord, are straightened outward. Turns are decided exactly (:func:`orient2d`: a float
filter, then rationals).

Plain geometry in the local frame (km): it knows nothing of files, zones or the mission.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

#: A corner that turns inward by less than this (km) off the chord of its neighbours is float
#: noise: it is straightened outward (the zone grows by a sliver) instead of costing a prism.
STRAIGHT_KM = 1e-6
#: Relative area difference below which two areas are the same (float noise of GEOS overlays).
AREA_RTOL = 1e-9

XY = tuple[float, float]


def orient2d(a: XY, b: XY, c: XY) -> int:
    """The exact sign of the turn ``a → b → c`` (1 left, -1 right, 0 straight): a float filter,
    and exact rationals when the float result is too close to zero to trust."""
    dx1, dy1, dx2, dy2 = b[0] - a[0], b[1] - a[1], c[0] - b[0], c[1] - b[1]
    det = dx1 * dy2 - dy1 * dx2
    if abs(det) > 1e-12 * (abs(dx1 * dy2) + abs(dy1 * dx2)):
        return 1 if det > 0 else -1
    fa, fb, fc = [(Fraction(p[0]), Fraction(p[1])) for p in (a, b, c)]
    exact = (fb[0] - fa[0]) * (fc[1] - fb[1]) - (fb[1] - fa[1]) * (fc[0] - fb[0])
    return (exact > 0) - (exact < 0)


def _clean(ring: list[XY]) -> list[XY]:
    """A ring without repeated and exactly collinear corners: the same point set, fewer
    half-spaces (and binaries) in the MILP."""
    out: list[XY] = []
    for p in ring:
        if out and out[-1] == p:
            continue
        while len(out) >= 2 and orient2d(out[-2], out[-1], p) == 0:
            out.pop()
        out.append(p)
    while len(out) >= 3:
        if out[-1] == out[0] or orient2d(out[-2], out[-1], out[0]) == 0:
            out.pop()
        elif orient2d(out[-1], out[0], out[1]) == 0:
            out.pop(0)
        else:
            break
    return out if len(out) >= 3 else []


def _straighten(ring: list[XY]) -> list[XY]:
    """The ring (polygon on its left) without the corners that turn inward (right) by float
    noise: within :data:`STRAIGHT_KM` of the chord of their neighbours. Each corner dropped
    adds a sliver to the polygon as it is then, so the result holds the ring's polygon (the
    caller checks it); the DB arc's ends and corners rounded to the micrometre would each
    otherwise split the zone into one more prism."""
    out = list(ring)
    for _ in range(3):  # one pass nearly always does it; a dent left costs a prism, no area
        kept: list[XY] = []
        n = len(out)
        for i, b in enumerate(out):
            a = kept[-1] if kept else out[-1]
            c = out[i + 1] if i + 1 < n else (kept[0] if kept else out[0])
            if len(kept) + n - i > 3 and _dent(a, b, c):
                continue
            kept.append(b)
        if len(kept) == n:
            break
        out = kept
    return out


def _dent(a: XY, b: XY, c: XY) -> bool:
    """Whether ``b`` turns right within :data:`STRAIGHT_KM` of the line ``a → c``."""
    chord = math.dist(a, c)
    if chord == 0 or orient2d(a, b, c) >= 0:
        return False
    height = abs((c[0] - a[0]) * (b[1] - a[1]) - (c[1] - a[1]) * (b[0] - a[0])) / chord
    return height <= STRAIGHT_KM


def shoelace(ring: Sequence[XY]) -> float:
    """The signed area of a ring (km²): positive if it runs counter-clockwise."""
    n = len(ring)
    return 0.5 * sum(
        ring[i][0] * ring[(i + 1) % n][1] - ring[(i + 1) % n][0] * ring[i][1] for i in range(n)
    )


def _convex_ring(ring: list[XY]) -> bool:
    """Whether a counter-clockwise ring turns left (or goes straight) at every corner."""
    n = len(ring)
    return all(orient2d(ring[i - 1], ring[i], ring[(i + 1) % n]) >= 0 for i in range(n))


def hertel_mehlhorn(points: list[XY], triangles: list[tuple[int, int, int]]) -> list[list[int]]:
    """Convex pieces (corner indices, counter-clockwise) of a triangulated polygon.

    One greedy pass over the interior edges of the triangulation (its dual graph): an edge is
    removed when the two pieces it separates stay convex at both its ends (Hertel and
    Mehlhorn: at most four times the fewest convex pieces). Pieces are half-edge cycles, so a
    removal is O(1) and the pass O(n α(n)) after the edge map: no all-pairs scan. Triangles
    must be counter-clockwise.
    """
    m = len(triangles)
    org = [0] * (3 * m)
    nxt = [0] * (3 * m)
    prv = [0] * (3 * m)
    edge: dict[tuple[int, int], int] = {}
    shared: set[tuple[int, int]] = set()
    for t, (a, b, c) in enumerate(triangles):
        for k, (u, v) in enumerate(((a, b), (b, c), (c, a))):
            h = 3 * t + k
            org[h], nxt[h], prv[h] = u, 3 * t + (k + 1) % 3, 3 * t + (k + 2) % 3
            if (u, v) in edge:
                shared.add((u, v))  # a degenerate triangulation: never merge across it
            edge[(u, v)] = h
    diagonals = [
        (h, g)
        for (u, v), h in edge.items()
        if (g := edge.get((v, u))) is not None
        and h < g
        and (u, v) not in shared
        and (v, u) not in shared
    ]
    # longest first: the edges most worth removing are the ones least likely to stay
    diagonals.sort(key=lambda hg: -_length2(points[org[hg[0]]], points[org[hg[1]]]))
    parent = list(range(m))

    def find(t: int) -> int:
        while parent[t] != t:
            parent[t] = parent[parent[t]]
            t = parent[t]
        return t

    for h, g in diagonals:
        fa, fb = find(h // 3), find(g // 3)
        if fa == fb:
            continue
        u, v = org[h], org[g]
        a, b = org[prv[h]], org[nxt[nxt[g]]]  # a → u → b once h is gone
        c, d = org[prv[g]], org[nxt[nxt[h]]]  # c → v → d
        pu, pv = points[u], points[v]
        if orient2d(points[a], pu, points[b]) < 0 or orient2d(points[c], pv, points[d]) < 0:
            continue
        ph, nh, pg, ng = prv[h], nxt[h], prv[g], nxt[g]
        nxt[ph], prv[ng] = ng, ph
        nxt[pg], prv[nh] = nh, pg
        org[h] = org[g] = -1  # removed
        parent[fb] = fa
    pieces: list[list[int]] = []
    seen = [False] * (3 * m)
    for start in range(3 * m):
        if seen[start] or org[start] < 0:
            continue
        cycle: list[int] = []
        h = start
        while not seen[h]:
            seen[h] = True
            cycle.append(org[h])
            h = nxt[h]
        pieces.append(cycle)
    return pieces


def _length2(p: XY, q: XY) -> float:
    return (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2


@dataclass
class Decomposition:
    """Convex pieces of a polygon and the work it took (for tests that bound it)."""

    pieces: list[list[XY]]
    """Counter-clockwise corners, the polygon's own coordinates."""
    triangles: int = 0
    """Triangles of the constrained Delaunay triangulation (0: the polygon was convex)."""


def convex_pieces(polygon: Any) -> Decomposition:
    """Convex pieces whose union holds ``polygon`` (a valid shapely Polygon, holes allowed) and
    is exactly it but for the float-noise dents :func:`_straighten` fills: the pieces' corners
    are the polygon's own, so nothing is lost to rounding or slivers. Raises
    :class:`ValueError` if the pieces do not add up to the polygon's area."""
    import shapely
    from shapely.geometry import Polygon
    from shapely.geometry.polygon import orient

    polygon = orient(polygon, 1.0)  # shell counter-clockwise, holes clockwise: inside on the left
    rings = [[(float(x), float(y)) for x, y in polygon.exterior.coords[:-1]]]
    rings += [[(float(x), float(y)) for x, y in r.coords[:-1]] for r in polygon.interiors]
    straight = [_straighten(r) for r in rings]
    if any(len(a) != len(b) for a, b in zip(straight, rings, strict=True)):
        filled = Polygon(straight[0], straight[1:])
        lost = shapely.difference(polygon, filled).area if filled.is_valid else math.inf
        if lost <= AREA_RTOL * polygon.area:
            polygon, rings = filled, straight
    if not polygon.interiors and _convex_ring(rings[0]):
        cleaned = _clean(rings[0])
        return Decomposition([cleaned] if cleaned else [])
    parts = shapely.get_parts(shapely.constrained_delaunay_triangles(polygon))
    corners = shapely.get_coordinates(parts).reshape(len(parts), 4, 2)[:, :3, :].tolist()
    index: dict[XY, int] = {}
    points: list[XY] = []
    triangles: list[tuple[int, int, int]] = []
    for tri in corners:
        ids = []
        for x, y in tri:
            key = (x, y)
            if key not in index:
                index[key] = len(points)
                points.append(key)
            ids.append(index[key])
        a, b, c = ids
        turn = orient2d(points[a], points[b], points[c])
        if turn > 0:
            triangles.append((a, b, c))
        elif turn < 0:
            triangles.append((a, c, b))
        # a flat triangle has no area: leaving it out loses nothing
    pieces = [_clean([points[i] for i in p]) for p in hertel_mehlhorn(points, triangles)]
    pieces = [p for p in pieces if p]
    total = sum(shoelace(p) for p in pieces)
    if not math.isclose(total, polygon.area, rel_tol=AREA_RTOL, abs_tol=1e-12):
        raise ValueError(f"its convex pieces cover {total:.9g} km², not its {polygon.area:.9g} km²")
    return Decomposition(pieces, len(triangles))
