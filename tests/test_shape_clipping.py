"""Clipping shapes to the mission area: the fast ways agree with every-triple enumeration.

``clip_to_box`` decides which airspaces and wind zones reach into the area (pruning) and draws
their footprints; prisms take a linear way in their corners, hand-written half-spaces every
triple of planes at once. Both are checked against the plain definition: a vertex is the
solution of three planes that satisfies all of them.
"""

from __future__ import annotations

import itertools
import math
import random
from collections.abc import Sequence

import numpy as np
import pytest

from uavdsl.mission import shapes
from uavdsl.mission.shapes import HalfSpace3, clip_to_box, interior_volume, prism_halfspaces

LO, HI = (0.0, 0.0, 0.0), (100.0, 100.0, 14.0)


def reference_vertices(hs: Sequence[HalfSpace3]) -> list[np.ndarray]:
    planes = [*hs, *shapes.box_halfspaces(LO, HI)]
    a = np.array([n for n, _ in planes])
    b = np.array([o for _, o in planes])
    out = []
    for combo in itertools.combinations(range(len(planes)), 3):
        sub = a[list(combo)]
        if abs(np.linalg.det(sub)) < 1e-10:
            continue
        x = np.linalg.solve(sub, b[list(combo)])
        if np.all(a @ x <= b + 1e-7):
            out.append(x)
    return out


def has_volume(verts: list[np.ndarray]) -> bool:
    if len(verts) < 4:
        return False
    pts = np.array(verts)
    return bool(np.linalg.matrix_rank(pts - pts.mean(axis=0), tol=1e-6) == 3)


def hull_area(verts: list[np.ndarray]) -> float:
    from shapely.geometry import MultiPoint

    return float(MultiPoint([(v[0], v[1]) for v in verts]).convex_hull.area) if verts else 0.0


def random_prism(rng: random.Random) -> list[HalfSpace3]:
    n = rng.randint(3, 9)
    cx, cy, r = rng.uniform(-20, 120), rng.uniform(-20, 120), rng.uniform(0.1, 60)
    corners = [
        (cx + r * math.cos(t), cy + r * math.sin(t))
        for t in sorted(rng.uniform(0, 2 * math.pi) for _ in range(n))
    ]
    if rng.random() < 0.2:  # flush with the area's sides
        x0 = rng.choice([0.0, 50.0, 100.0])
        corners = [(x0, 10.0), (x0 + 10, 10.0), (x0 + 10, 20.0), (x0, 20.0)]
    floor = rng.choice([0.0, 2.0, 14.0, -3.0])
    hs = prism_halfspaces(corners, floor, floor + rng.choice([0.5, 3.0, 20.0]))
    pad = rng.choice([0.0, 1e-3, 2.0])
    return [(n_, o + pad) for n_, o in hs]


def random_vertical(rng: random.Random) -> list[HalfSpace3]:
    """Vertical planes in any order, some of them redundant, maybe a floor and a ceiling."""
    hs: list[HalfSpace3] = []
    for _ in range(rng.randint(3, 12)):
        t = rng.uniform(0, 2 * math.pi)
        n = (math.cos(t), math.sin(t), 0.0)
        hs.append((n, 50 * n[0] + 50 * n[1] + rng.uniform(-10, 80)))
    if rng.random() < 0.5:
        hs += [((0.0, 0.0, 1.0), rng.uniform(-1, 15)), ((0.0, 0.0, -1.0), -rng.uniform(-2, 10))]
    rng.shuffle(hs)
    return hs


def random_general(rng: random.Random) -> list[HalfSpace3]:
    hs: list[HalfSpace3] = []
    for _ in range(rng.randint(4, 10)):
        v = [rng.gauss(0, 1) for _ in range(3)]
        length = math.sqrt(sum(x * x for x in v))
        n = (v[0] / length, v[1] / length, v[2] / length)
        hs.append((n, 50 * n[0] + 50 * n[1] + 7 * n[2] + rng.uniform(-5, 40)))
    return hs


@pytest.mark.parametrize("make", [random_prism, random_vertical, random_general])
def test_clipping_agrees_with_every_triple_of_planes(make: object) -> None:
    rng = random.Random(7)
    for _ in range(300):
        hs = make(rng)  # type: ignore[operator]
        want, got = reference_vertices(hs), clip_to_box(hs, LO, HI)
        assert has_volume(got) == has_volume(want), hs
        assert interior_volume(hs, LO, HI) == has_volume(want)
        assert hull_area(got) == pytest.approx(hull_area(want), rel=1e-6, abs=1e-9), hs
        for v in got:
            assert all(np.dot(n, v) <= o + 1e-6 for n, o in hs)


def test_a_prism_of_20000_corners_is_clipped_in_one_pass(monkeypatch: pytest.MonkeyPatch) -> None:
    """The footprint's corners come from one pass over its edges; only the area's four sides
    cut it afterwards (an edge-by-edge cut would grow the polygon 20 000 times)."""
    n = 20_000
    circle = [
        (50 + 40 * math.cos(2 * math.pi * i / n), 50 + 40 * math.sin(2 * math.pi * i / n))
        for i in range(n)
    ]
    cuts = 0
    clip = shapes._clip_polygon

    def counting(*args: object) -> object:
        nonlocal cuts
        cuts += 1
        return clip(*args)  # type: ignore[arg-type]

    monkeypatch.setattr(shapes, "_clip_polygon", counting)
    hs = prism_halfspaces(circle, 0.0, 5.0)
    verts = clip_to_box(hs, LO, HI)
    assert cuts == 4
    assert len(verts) == 2 * n
    assert hull_area(verts) == pytest.approx(math.pi * 40**2, rel=1e-6)
