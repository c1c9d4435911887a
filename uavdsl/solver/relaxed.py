"""The speed relaxation: the model without the edge disjunction of the speed equality (2.22).

The heading binaries choose the polygon edge the velocity lies on; they are what holds a UAV at
its band speed (no slower than ``R cos(π/K)``) and they are most of the model's binaries — the
LP relaxation lets them take ``1/K`` each, so HiGHS's search over them is slow. Every row that
uses a heading binary is switched off here, leaving ``‖v‖ ≤ R`` (convex) and everything else
(collisions, visits, fuel, airspaces). That model is a relaxation:

* **infeasible there ⇒ infeasible** — often proven in seconds where the full model takes
  hours (the RCP's horizons just below ``T^min``);
* **a plan there ⇒ usually a start**: fix every heading to the edge nearest the relaxed
  velocity and every other binary except the band choices (the core's ``s``) to its relaxed value;
  what is left (speeds along the chosen edges, bands) HiGHS completes in seconds when the
  relaxed plan flew at band speeds, which a tight horizon forces.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

import pyomo.environ as pyo
from pyomo.core.expr.visitor import identify_variables

from uavdsl.assembly.builder import BuiltModel
from uavdsl.solver.highs import SolveOutcome, SolveSettings, solve_model

#: Relaxed velocities slower than this (km/h) give no heading: the completion chooses one.
MIN_HEADING_SPEED = 1.0


@dataclass
class Relaxed:
    status: Literal["infeasible", "feasible", "unknown"]
    outcome: SolveOutcome
    fixings: list[tuple[Any, float]]
    """The binaries to fix for the completion (empty unless ``feasible``)."""


def heading_rows(built: BuiltModel) -> list[Any]:
    """Every active row that contains a free heading binary."""
    model = built.model
    heading = {id(v) for v in built.core.heading.values() if not v.fixed}
    return [
        c
        for c in model.component_data_objects(pyo.Constraint, active=True)
        if any(id(v) in heading for v in identify_variables(c.body, include_fixed=False))
    ]


def solve_relaxed(built: BuiltModel, time_limit: float, threads: int | None = None) -> Relaxed:
    """Solve the speed relaxation (first feasible point); the model is restored afterwards."""
    model = built.model
    rows = heading_rows(built)
    free = [v for v in built.core.heading.values() if not v.fixed]
    for c in rows:
        c.deactivate()
    for v in free:
        v.fix(0)
    try:
        settings = SolveSettings(
            time_limit=time_limit,
            gap=1.0,
            threads=threads,
            options={"mip_max_improving_sols": 1},
        )
        outcome = solve_model(model, settings)
    finally:
        for c in rows:
            c.activate()
        for v in free:
            v.unfix()
    fixings = _fixings(built) if outcome.has_solution else []  # the relaxed values stay loaded
    if outcome.status == "infeasible":
        return Relaxed("infeasible", outcome, [])
    return Relaxed("feasible" if outcome.has_solution else "unknown", outcome, fixings)


def _fixings(built: BuiltModel) -> list[tuple[Any, float]]:
    model, ctx, core = built.model, built.ctx, built.core
    bands = {id(v) for v in core.s.values()}
    heading = {id(v) for v in core.heading.values()}
    out: list[tuple[Any, float]] = []
    for v in model.component_data_objects(pyo.Var):
        if v.fixed or not v.is_binary() or id(v) in bands or id(v) in heading:
            continue
        if v.value is not None:
            out.append((v, float(round(v.value))))
    dirs = ctx.polygon.directions
    edges = {}
    for u, t in ctx.index.fly_t:
        vx, vy = core.vx[u, t].value or 0.0, core.vy[u, t].value or 0.0
        if (vx * vx + vy * vy) ** 0.5 >= MIN_HEADING_SPEED:
            edges[(u, t)] = max(range(len(dirs)), key=lambda e: dirs[e][0] * vx + dirs[e][1] * vy)
    log = ctx.mission.spec.linearization.heading_encoding == "log"
    if log:
        from uavdsl.linear import selector

        width = selector.bits(len(dirs))
        for (u, t, bit), v in core.heading.items():
            if (u, t) in edges and not v.fixed:
                out.append((v, float(selector.gray_code(edges[(u, t)], width)[bit])))
    else:
        for (u, t, e), v in core.heading.items():
            if (u, t) in edges and not v.fixed:
                out.append((v, 1.0 if edges[(u, t)] == e else 0.0))
    return out


def complete(
    built: BuiltModel, fixings: list[tuple[Any, float]], time_limit: float, threads: int | None
) -> SolveOutcome:
    """Fix ``fixings``, solve for the first feasible point, unfix; the values stay loaded."""
    fixed = []
    for var, value in fixings:
        if not var.fixed:
            var.fix(value)
            fixed.append(var)
    try:
        settings = SolveSettings(
            time_limit=time_limit,
            gap=1.0,
            threads=threads,
            options={"mip_max_improving_sols": 1},
        )
        return solve_model(built.model, settings)
    finally:
        for var in fixed:
            var.unfix()
