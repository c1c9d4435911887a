"""A valid upper bound on the score of (3)/(3'), from a route master built for bounding.

The full MIP's LP relaxation spreads fractional visits over waypoints no flight can join, and
HiGHS's tree search closes that slowly (docs/performance.md). This module bounds the score
outside the big MIP: the team-orienteering MIP of :func:`uavdsl.solver.route_mip.best_routes`
over exactly the full model's visit binaries (the core's pruned index: windows, reach boxes,
range), with leg times that every plan the full model can fly respects:

* between visits of ``a`` at step ``k₁`` and ``b`` at ``k₂`` a UAV covers at least the distance
  between the two sensor balls, at most at its envelope's ground speed (airspeed plus the
  strongest wind), so ``k₂ − k₁ ≥ gap(a, b)`` (:mod:`uavdsl.assembly.visit_gaps`, the same
  bound as the clique rows);
* balls that touch may be visited at one step;
* each waypoint at most once over the fleet (2.14).

Every plan of the full model maps to a route of the master with the same score, so the
master's optimum — and HiGHS's dual bound of it, when the master is not solved to the end —
bounds the full model's score. The solve reports ``min(HiGHS's bound, S̄ + R)`` with ``R`` the
most the subordinate terms can add (:func:`objective_bound`). Where the start flies ``S̄``, the
score is proven and the search runs with ``score = S̄``, optimising the subordinate terms only.

The master can be weaker than the full model (it knows nothing of climbs, bands, airspaces or
fuel); ``tests/test_score_bound.py`` checks it against solved plans and against random flyable
plans of the leg bound.
"""

from __future__ import annotations

import contextlib
import math
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any

import pyomo.environ as pyo

from uavdsl.assembly.builder import BuiltModel
from uavdsl.assembly.visit_gaps import pair_gaps
from uavdsl.results.objective import relative_gap
from uavdsl.solver.highs import Progress, SolveOutcome
from uavdsl.solver.lexicographic import score_split, subordinate_spread
from uavdsl.solver.route_mip import RoutePlan, best_routes

#: Share of a score quantum a dual bound may fall short of the next multiple and still count
#: as reaching it (HiGHS's tolerances are ~1e-6; erring high only weakens the bound).
QUANTUM_SLACK = 1e-3


@dataclass(frozen=True)
class ScoreBound:
    """What the route master proved about the score."""

    score: float
    """``S̄``: no plan of the full model scores more (rounded down to the score quantum)."""
    plan: RoutePlan
    """The master's best routes (a plan to try to fly; its score may be below ``S̄`` when the
    master ran out of time)."""
    seconds: float


def leg_steps(built: BuiltModel) -> dict[str, dict[tuple[str, str], int]]:
    """Per UAV and ordered pair of its visitable waypoints the fewest coarse steps from a
    visit of the first to a visit of the second (0: their sensor balls touch)."""
    ctx = built.ctx
    wps = {w.id: (i, w) for i, w in enumerate(ctx.mission.spec.waypoints)}
    out: dict[str, dict[tuple[str, str], int]] = {}
    for uid, p in ctx.uavs.items():
        ids = sorted({w for u, w, _ in ctx.index.visits if u == uid})
        gaps = pair_gaps(
            {w: (wps[w][1].position[0], wps[w][1].position[1]) for w in ids},
            {w: ctx.mission.sensor_radius(wps[w][0], p) for w in ids},
            ctx.envelopes[uid].max_ground_speed,
            ctx.grid.dt,
        )
        out[uid] = {(a, b): gaps.get((min(a, b), max(a, b)), 0) for a in ids for b in ids if a != b}
    return out


def applies(built: BuiltModel) -> bool:
    """The master bounds this model's score: it has the core's score term and visits, and no
    plugin replaced how a visit is made or counted (the core's ``visit_members``: such a
    plugin may let a UAV score where the master's leg bound does not hold)."""
    core = built.core
    if core.score_term not in built.objective_terms or not built.ctx.index.visits:
        return False
    return not any(name in built.plugins.replaced for name in core.visit_members)


def score_quantum(built: BuiltModel) -> float | None:
    """The largest ``q`` every waypoint score is a multiple of (``None``: fractional scores)."""
    scores = [w.score for w in built.mission.spec.waypoints]
    if not scores or any(abs(s - round(s)) > 1e-9 for s in scores):
        return None
    return float(math.gcd(*(round(s) for s in scores))) or None


def score_bound(built: BuiltModel, time_limit: float) -> ScoreBound | None:
    """Solve the route master within ``time_limit``; ``None`` when it does not apply or HiGHS
    returns nothing."""
    if not applies(built):
        return None
    t0 = time.perf_counter()
    ctx = built.ctx
    steps: dict[tuple[str, str], list[int]] = {}
    for u, w, k in ctx.index.visits:
        steps.setdefault((u, w), []).append(k)
    scores = {w.id: w.score for w in ctx.mission.spec.waypoints}
    plan = best_routes(
        list(ctx.uavs),
        steps,
        leg_steps(built),
        {uid: ctx.grid.steps for uid in ctx.uavs},
        scores,
        time_limit,
        gap=0.0,
    )
    if plan is None:
        return None
    bound = plan.bound
    q = score_quantum(built)
    if q is not None:
        # an integral score cannot exceed the largest multiple below the bound; the slack keeps
        # a dual bound that HiGHS's tolerances put just below a multiple (10.99999) at it
        bound = math.floor(bound / q + QUANTUM_SLACK) * q
    return ScoreBound(max(plan.score, bound), plan, time.perf_counter() - t0)


def objective_bound(built: BuiltModel, score: float) -> float | None:
    """``S̄ + R``: an upper bound on objective (3)/(3') when the score is at most ``score``;
    ``R`` sums the upper ends of every other term's ``objective_bounds`` (``None`` when a term
    has none)."""
    spread = subordinate_spread(built)
    return None if spread is None else score + spread[1]


#: Share of the time limit the route master may take (it usually needs 1–10 s), and its cap.
BOUND_SHARE = 0.1
BOUND_SECONDS = 30.0


def bound_budget(time_limit: float | None) -> float:
    """Seconds for the route master under a solve's time limit."""
    if time_limit is None:
        return BOUND_SECONDS
    return max(1.0, min(BOUND_SECONDS, BOUND_SHARE * time_limit))


def start_score(built: BuiltModel, start: list[tuple[Any, float]] | None) -> float | None:
    """The score of a starting solution (``None`` without one)."""
    if start is None:
        return None
    scores = {w.id: w.score for w in built.mission.spec.waypoints}
    visits = {id(v): key for key, v in built.core.d.items()}
    return sum(scores[visits[id(v)][1]] for v, x in start if id(v) in visits and x > 0.5)


@contextlib.contextmanager
def score_rows(built: BuiltModel, bound: ScoreBound | None, flown: float | None) -> Iterator[bool]:
    """While the search runs: ``score = S̄`` where a plan already flies ``S̄`` and (3) is
    lexicographic (no plan of a lower score can then be optimal, see
    :mod:`uavdsl.solver.lexicographic`). Yields whether the score is fixed.

    A mere ``score ≤ S̄`` is left out: on two-types-airspace (S̄ = 8, 7 flown) it took HiGHS
    from 54 s to 95 s to the same optimum, and on the Sect. 4.1.1 family it moved nothing;
    the bound it would give is reported by :func:`clamp` anyway."""
    fixed = (
        bound is not None
        and flown is not None
        and flown >= bound.score - 1e-6
        and score_split(built) is not None
    )
    if bound is None or not fixed:
        yield False
        return
    model = built.model
    model.score_bound = pyo.Constraint(
        expr=built.objective_terms[built.core.score_term] == bound.score,
        doc="score fixed at the route master's bound, which a plan flies (score_bound.py)",
    )
    try:
        yield True
    finally:
        model.del_component("score_bound")


def clamp(outcome: SolveOutcome, built: BuiltModel, bound: ScoreBound, wanted_gap: float) -> None:
    """Record ``S̄``; report ``min(HiGHS's bound, S̄ + R)``, its gap, and ``optimal`` when that
    closes the user's gap (not for an infeasible model or an error)."""
    outcome.score_ceiling = bound.score
    outcome.score_ceiling_seconds = bound.seconds
    cap = objective_bound(built, bound.score)
    if cap is None or outcome.status in ("infeasible", "error"):  # no plan: no bound to report
        return
    if outcome.bound is None or cap < outcome.bound:
        outcome.bound = cap
        outcome.gap = relative_gap(outcome.objective, cap)
        if (
            outcome.status == "feasible"
            and outcome.gap is not None
            and outcome.gap <= wanted_gap * (1 + 1e-6) + 1e-12
        ):
            outcome.status = "optimal"
            outcome.termination += "; optimal by the score bound"


def progress_with(
    on_progress: Callable[[Progress], None] | None, built: BuiltModel, bound: ScoreBound | None
) -> Callable[[Progress], None] | None:
    """The progress callback with ``S̄`` shown and HiGHS's bound capped at ``S̄ + R``."""
    if on_progress is None or bound is None:
        return on_progress
    cap = objective_bound(built, bound.score)
    report = on_progress

    def show(p: Progress) -> None:
        p.score_ceiling = bound.score
        if cap is not None and (p.bound is None or cap < p.bound):
            p.bound = cap
        report(p)

    return show
