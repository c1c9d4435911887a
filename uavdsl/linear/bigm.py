"""Big-M constants derived from boxes that bound the variables.

A disjunctive row ``c·x ≥ rhs − M(1 − f)`` is vacuous when ``f = 0`` iff
``M ≥ rhs − min_{x ∈ box} c·x``. Using the reachable box of the UAV at that time step instead of
a global constant keeps the LP relaxation tight.
"""

from __future__ import annotations

from collections.abc import Sequence


def box_min_dot(c: Sequence[float], lo: Sequence[float], hi: Sequence[float]) -> float:
    """``min c·x`` over the box ``lo ≤ x ≤ hi``."""
    return sum(ci * (l if ci >= 0 else h) for ci, l, h in zip(c, lo, hi, strict=True))


def box_max_dot(c: Sequence[float], lo: Sequence[float], hi: Sequence[float]) -> float:
    """``max c·x`` over the box ``lo ≤ x ≤ hi``."""
    return sum(ci * (h if ci >= 0 else l) for ci, l, h in zip(c, lo, hi, strict=True))
