"""Starting solutions for HiGHS.

On paper-sized missions HiGHS's own heuristics may find no feasible point for minutes: its
dives head for the many-waypoint region of the LP bound, where the speed equalities and band
choices rarely fit. Every mission whose UAVs start and end at the same place on the ground has
a trivial solution: nobody takes off. Handing it to HiGHS gives an incumbent from the first
second (so a time limit always returns a valid plan) and a reference for its improvement
heuristics (RINS, local branching).
"""

from __future__ import annotations

from typing import Any

import pyomo.environ as pyo

from uavdsl.solve.highs import SolveSettings, solve_model


def grounded_start(model: Any, time_limit: float = 30.0) -> list[tuple[Any, float]] | None:
    """A feasible solution with every UAV on the ground all the time, or ``None``.

    Fixes every free airborne binary ``core.b`` to 0 and solves what is left (presolve does
    most of it), then unfixes them. ``None`` when grounding is infeasible (e.g. a UAV must
    reach a distant end point) or takes longer than ``time_limit``.
    """
    free = [v for v in model.core.b.values() if not v.fixed]
    for v in free:
        v.fix(0)
    try:
        outcome = solve_model(model, SolveSettings(time_limit=time_limit, gap=1.0))
    finally:
        for v in free:
            v.unfix()
    if not outcome.has_solution:
        return None
    return [
        (v, float(v.value)) for v in model.component_data_objects(pyo.Var) if v.value is not None
    ]
