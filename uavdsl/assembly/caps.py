"""Norm caps: ``‖(x, y)‖ ≤ bound`` with the inscribed speed polygon, for any pair of variables."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from uavdsl.contract.build import BuildContext


def norm_cap(
    ctx: BuildContext,
    block: Any,
    name: str,
    vector: tuple[Any, Any],
    index: list[tuple[str, int]],
    cap: Callable[[str, int], Any],
    doc: str,
) -> None:
    """``‖(x, y)[u, t]‖ ≤ cap(u, t)`` on ``index`` with the inscribed polygon (``ctx.polygon``):
    component ``name`` in ``block``, indexed ``[u, t, direction]``; the true norm never exceeds
    the cap. Every speed and acceleration limit uses it (the core's slots too)."""
    import pyomo.environ as pyo

    poly = ctx.polygon
    xv, yv = vector
    block.add_component(
        name,
        pyo.Constraint(
            [(u, t, e) for u, t in index for e in range(poly.size)],
            rule=lambda _m, u, t, e: poly.dot(e, xv[u, t], yv[u, t]) <= poly.factor * cap(u, t),
            doc=doc,
        ),
    )
