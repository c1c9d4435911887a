"""Rules about the objective that the solver, the loader and the verifier share, each once.

* :func:`relative_gap`: the gap (31), ``|bound − objective| / |objective|``;
* :func:`within_gap`: "optimal within the gap": by it the HiGHS adapter calls a converged
  search ``optimal``, and ``uavdsl verify`` accepts a file's ``optimal``;
* :func:`bounds_sum`: the total of the subordinate terms' ``objective_bounds`` (29)–(30), for
  the loader's weight warning and the lexicographic split of (3).

Plain numbers only (no Pyomo, no mission, no plugin), so every layer can import it.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping

#: Relative slack of "within the gap" on both criteria: a gap recomputed from the numbers of
#: ``solution.json``, or by HiGHS in another order, still counts.
GAP_SLACK = 1e-6
#: Absolute slack on top (a requested gap of 0 still admits rounding noise).
GAP_FLOOR = 1e-12


def relative_gap(objective: float | None, bound: float | None) -> float | None:
    """``|bound − objective| / |objective|`` (the paper's (31)); ``None`` when undefined (either
    missing or not finite, or an objective of 0 with another bound)."""
    if objective is None or bound is None:
        return None
    if not (math.isfinite(objective) and math.isfinite(bound)):
        return None
    if abs(objective) < 1e-10:
        return 0.0 if abs(bound - objective) < 1e-10 else None
    return abs(bound - objective) / abs(objective)


def within_gap(
    objective: float | None, bound: float | None, relative: float, absolute: float
) -> bool:
    """Whether ``bound`` proves ``objective`` optimal within the requested gap: the relative gap
    (31) at most ``relative`` (``solver.gap``, HiGHS's ``mip_rel_gap``) or ``|bound −
    objective|`` at most ``absolute`` (HiGHS's ``mip_abs_gap``, its second stopping criterion),
    each with :data:`GAP_SLACK` and :data:`GAP_FLOOR`. ``False`` when the relative gap is
    undefined (:func:`relative_gap`)."""
    gap = relative_gap(objective, bound)
    if gap is None or objective is None or bound is None:
        return False
    return (
        gap <= relative * (1 + GAP_SLACK) + GAP_FLOOR
        or abs(bound - objective) <= absolute * (1 + GAP_SLACK) + GAP_FLOOR
    )


def bounds_sum(
    bounds: Mapping[str, tuple[float, float]], terms: Iterable[str] | None = None
) -> tuple[float, float] | None:
    """``(P, R)``: the largest total penalty and reward (29)–(30) of the subordinate ``terms``
    (default: every term of ``bounds``), from ``bounds`` (term → (penalty, reward), the
    plugins' ``objective_bounds`` without replaced terms). ``None`` when one of ``terms`` has
    no bounds. Summed exactly (``math.fsum``), so the order of the terms does not matter."""
    chosen = list(bounds) if terms is None else list(terms)
    if any(t not in bounds for t in chosen):
        return None
    return (
        math.fsum(bounds[t][0] for t in chosen),
        math.fsum(bounds[t][1] for t in chosen),
    )
