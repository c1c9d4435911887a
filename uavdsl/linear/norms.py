"""Polygonal and polyhedral linearisations of Euclidean norms.

A norm bound ``‖x‖ ≤ R`` is replaced by ``d_k · x ≤ c·R`` for a set of unit directions ``d_k``.
``c`` decides which side the approximation errs on:

* **inscribed** (default for every limit that must hold): ``c = 1/ρ`` where ``ρ`` is the largest
  vertex norm of ``{x : d_k·x ≤ 1}``. All vertices then lie on the sphere of radius ``R``, so the
  true norm never exceeds ``R``; points with true norm up to ``c·R`` are always admitted.
  For the regular ``K``-gon ``c = cos(π/K)``.
* **circumscribed** (``c = 1``): the polygon contains the ball, so nothing with ``‖x‖ ≤ R`` is cut
  off, and the true norm is at most ``R/cos(π/K)``.

``‖x‖ ≥ R`` and ``‖x‖ = R`` need one binary ``λ_k`` per direction, ``Σ_k λ_k = 1``:
``d_k·x ≥ c·R − M(1 − λ_k)`` puts ``x`` on or outside edge ``k`` of the inscribed polygon. Together
with the ``≤`` side this pins ``x`` onto the polygon's boundary, so its true norm lies in
``[c·R, R]`` — a relative tolerance of ``1 − c`` (7.6 % for K = 8, 1.9 % for K = 16).

This module is pure arithmetic: the dot products work on floats as well as on Pyomo
expressions, so plugins build constraints over their own sparse index sets.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache, cached_property
from typing import Any

import numpy as np


def polygon_directions(k: int, offset: float = 0.0) -> tuple[tuple[float, float], ...]:
    """``k`` unit vectors at angles ``offset + 2πi/k`` (edge normals of a regular k-gon)."""
    if k < 3:
        raise ValueError("a polygon needs at least 3 directions")
    return tuple(
        (
            _exact(math.cos(offset + 2 * math.pi * i / k)),
            _exact(math.sin(offset + 2 * math.pi * i / k)),
        )
        for i in range(k)
    )


def _exact(c: float) -> float:
    """0 for the rounding noise of the trigonometry (``cos 90°`` = 6e-17): never a coefficient."""
    return 0.0 if abs(c) < 1e-12 else c


def sphere_directions(k: int) -> tuple[tuple[float, float, float], ...]:
    """Unit directions covering the sphere, ``k`` of them on the equator.

    Latitude rings at ``±90°·i/(L+1)`` (``L = max(1, k // 4)`` rings per hemisphere) carry about
    ``k·cos(latitude)`` directions each, rotated by half a step against their neighbours, plus the
    two poles. The set is symmetric under ``z → −z`` so climbing and descending err alike.
    """
    if k < 3:
        raise ValueError("a polyhedron needs at least 3 equatorial directions")
    rings = max(1, k // 4)
    dirs: list[tuple[float, float, float]] = [(x, y, 0.0) for x, y in polygon_directions(k)]
    for i in range(1, rings + 1):
        lat = math.pi / 2 * i / (rings + 1)
        n = max(3, round(k * math.cos(lat)))
        off = math.pi / n if i % 2 else 0.0
        for x, y in polygon_directions(n, off):
            for sign in (1.0, -1.0):
                dirs.append(
                    (_exact(x * math.cos(lat)), _exact(y * math.cos(lat)), sign * math.sin(lat))
                )
    dirs += [(0.0, 0.0, 1.0), (0.0, 0.0, -1.0)]
    return tuple(dirs)


def inscribed_factor(directions: Sequence[Sequence[float]]) -> float:
    """``c = 1/ρ`` with ``ρ`` the largest vertex norm of ``{x : d·x ≤ 1 ∀ d}``.

    Exact: vertices are enumerated as intersections of ``n`` planes (``n`` = dimension), solved
    in batches. The result is ``cos(covering radius)`` of the directions; ``cos(π/K)`` for a
    regular K-gon. Cached per direction set (it is called for every build).
    """
    return _inscribed_factor(tuple(tuple(float(c) for c in d) for d in directions))


@cache
def _inscribed_factor(directions: tuple[tuple[float, ...], ...]) -> float:
    d = np.asarray(directions, dtype=float)
    dim = d.shape[1]
    combos = np.array(list(itertools.combinations(range(len(d)), dim)), dtype=np.int64)
    best = 0.0
    for chunk in np.array_split(combos, max(1, len(combos) // 50_000)):
        a = d[chunk]  # (n, dim, dim)
        ok = np.abs(np.linalg.det(a)) >= 1e-9
        if not ok.any():
            continue
        x = np.linalg.solve(a[ok], np.ones((int(ok.sum()), dim, 1)))[..., 0]
        feasible = np.all(x @ d.T <= 1 + 1e-9, axis=1)
        if feasible.any():
            best = max(best, float(np.linalg.norm(x[feasible], axis=1).max()))
    if best == 0.0:
        raise ValueError("directions do not bound a polytope")
    return 1.0 / best


def boundary_radius(target: float, lo: float, hi: float, factor: float) -> float:
    """Radius ``R`` of an inscribed polytope whose boundary keeps the true norm in ``[lo, hi]``.

    A point on the boundary of the inscribed polytope of radius ``R`` has true norm in
    ``[factor·R, R]``. The radius nearest to ``target`` with ``[factor·R, R] ⊆ [lo, hi]`` is
    ``min(max(target, lo/factor), hi)``: a speed equality for the slowest band is scaled outward
    (never below the stall speed ``lo``), one for the fastest inward (never above ``hi``).
    Raises ``ValueError`` when no radius fits (``lo/factor > hi``: too few directions).
    """
    if lo / factor > hi * (1 + 1e-12):
        raise ValueError(
            f"no polytope radius keeps the norm in [{lo:g}, {hi:g}] with factor {factor:.4f}"
        )
    return min(max(target, lo / factor), hi)


def directions_for(lo: float, hi: float) -> int:
    """The fewest polygon directions ``K`` with ``lo/cos(π/K) ≤ hi`` (:func:`boundary_radius`)."""
    if lo >= hi:
        return 10**9
    return max(3, math.ceil(math.pi / math.acos(lo / hi) - 1e-12))


#: ``range_directions: auto`` gives away at most this much of the largest range (km), and
#: ``sphere_directions: auto`` at most ``VISIT_LOSS_KM`` of the largest sensor radius: together
#: less than 1 km, so a waypoint within ``ϱ + δ − 1 km`` of the ground station stays visitable.
RANGE_LOSS_KM = 0.1
VISIT_LOSS_KM = 0.85

#: Inscribed factors of :func:`sphere_directions` (exact, by :func:`inscribed_factor`; tabulated
#: because the enumeration takes seconds for 24 and 32; tests/test_linear.py recomputes them).
SPHERE_FACTORS = {
    8: 0.8968088177445295,
    10: 0.9210638920510997,
    12: 0.9463986930531347,
    16: 0.9686310123638459,
    20: 0.9786123667909662,
    24: 0.9836456629125921,
    32: 0.9913966604740118,
}
#: Equatorial direction counts ``sphere_directions: auto`` chooses from.
SPHERE_CHOICES = tuple(SPHERE_FACTORS)


def polygon_for_loss(radius: float, loss: float, step: int = 8, most: int = 1024) -> int:
    """The fewest multiple of ``step`` directions whose inscribed polygon gives away at most
    ``loss`` of ``radius`` (``radius (1 − cos(π/K)) ≤ loss``), at most ``most``."""
    if radius <= loss:
        return step
    need = math.pi / math.acos(1 - loss / radius)
    return min(most, max(step, step * math.ceil(need / step - 1e-12)))


def sphere_for_loss(radius: float, loss: float) -> int:
    """The fewest equatorial directions (of :data:`SPHERE_CHOICES`) whose inscribed polyhedron
    gives away at most ``loss`` of ``radius``; the finest choice when none does."""
    for k in SPHERE_CHOICES:
        if radius * (1 - SPHERE_FACTORS[k]) <= loss:
            return k
    return SPHERE_CHOICES[-1]


@dataclass(frozen=True)
class NormPolytope:
    """A norm linearisation: directions ``d_k`` and the factor ``c`` of ``d_k·x ≤ c·R``."""

    directions: tuple[tuple[float, ...], ...]
    inscribed: bool = True
    known_factor: float | None = None
    """The exact inscribed factor when it is known in advance (tabulated polyhedra)."""

    @classmethod
    def polygon(cls, k: int, inscribed: bool = True) -> NormPolytope:
        """Regular ``k``-gon for the 2-D norm ``‖(x, y)‖``."""
        return cls(polygon_directions(k), inscribed)

    @classmethod
    def polyhedron(cls, k: int, inscribed: bool = True) -> NormPolytope:
        """Polyhedron with ``k`` equatorial directions for the 3-D norm ``‖(x, y, z)‖``."""
        return cls(sphere_directions(k), inscribed, SPHERE_FACTORS.get(k))

    @property
    def size(self) -> int:
        """Number of directions (rows per norm constraint)."""
        return len(self.directions)

    @property
    def dim(self) -> int:
        return len(self.directions[0])

    @cached_property
    def inner_factor(self) -> float:
        """``cos`` of the covering radius: the inscribed polytope's inradius per unit ``R``."""
        if self.known_factor is not None:
            return self.known_factor
        return inscribed_factor(self.directions)

    @property
    def factor(self) -> float:
        """The ``c`` in ``d_k·x ≤ c·R`` (inscribed: ``inner_factor``; circumscribed: 1)."""
        return self.inner_factor if self.inscribed else 1.0

    @property
    def relative_error(self) -> float:
        """Worst relative error of the approximated norm: ``1 − inner_factor``.

        Inscribed: true norm in ``[c·R, R]`` on the boundary. Circumscribed: in ``[R, R/c]``.
        """
        return 1.0 - self.inner_factor

    def dot(self, k: int, *coords: Any) -> Any:
        """``d_k · x`` for floats or Pyomo expressions (zero components are left out)."""
        terms = [c * x for c, x in zip(self.directions[k], coords, strict=True) if abs(c) > 1e-12]
        return sum(terms[1:], terms[0]) if terms else 0.0

    def approx_norm(self, *coords: float) -> float:
        """The polytope's gauge of ``x``: the smallest ``R`` with ``d_k·x ≤ c·R`` for all k."""
        return max(float(self.dot(k, *coords)) for k in range(self.size)) / self.factor

    def ge_big_m(self, r_max: float, x_max: float) -> float:
        """Big-M for ``d_k·x ≥ c·R − M(1−λ_k)``: vacuous for ``R ≤ r_max`` and ``‖x‖ ≤ x_max``."""
        return self.factor * r_max + x_max
