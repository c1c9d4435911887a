"""Solve objective (3) in two phases: prove the highest score, then optimise at that score.

The weights of (3)/(3') are chosen ((29)–(30)) so that the subordinate terms never outweigh a
waypoint: the objective is lexicographic. When every score is a multiple of a quantum ``q`` and
the subordinate terms stay within ``[−P, R]`` with ``P + R < q``, a plan of score ``S + q``
has objective at least ``S + q − P``. Phase 1 solves (3) itself with HiGHS's absolute gap set
to ``q − P − R``: it stops — and prunes every node — once its bound ``B`` is below the
incumbent plus that, so ``B < S_inc + q − P`` and no plan scores more than the incumbent. (A
pure score objective would prune by whole visits too, but its LPs are degenerate and guide the
search badly: measured slower, e.g. the safe-physics U-turn mission 10 s direct against > 60 s.)
Phase 2 fixes the score at ``S*`` (a valid row: no plan scores more; it also keeps the LP from
counting visits phase 1 proved impossible) and continues on (3) from phase 1's plan.

Bounds stay valid for (3): phase 1's own bound, or phase 2's (its model holds every plan of the
highest score).
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pyomo.environ as pyo

from uavdsl.assembly.builder import BuiltModel
from uavdsl.results.objective import bounds_sum, within_gap
from uavdsl.solver.highs import Progress, SolveOutcome, SolveSettings, solve_model
from uavdsl.solver.interrupts import Interrupted


@dataclass(frozen=True)
class ScoreSplit:
    score: Any
    """The score expression of (3)."""
    quantum: float
    """Every score is a multiple of it."""
    penalty_max: float
    """The most the other terms can take away (``P``)."""
    reward_max: float
    """The most the other terms can add (``R``)."""

    @property
    def spread(self) -> float:
        return self.penalty_max + self.reward_max


def score_split(built: BuiltModel) -> ScoreSplit | None:
    """The split of (3) into score and subordinate terms, or ``None`` when (3) is not
    lexicographic (no waypoints, fractional scores, a term without bounds, or subordinate terms
    that can outweigh a score step)."""
    mission, terms, score_term = built.mission, built.objective_terms, built.core.score_term
    if score_term not in terms or not mission.spec.waypoints:
        return None
    scores = [w.score for w in mission.spec.waypoints]
    if any(abs(s - round(s)) > 1e-9 for s in scores):
        return None
    quantum = float(math.gcd(*(round(s) for s in scores)))
    spread = subordinate_spread(built)
    if spread is None or sum(spread) >= quantum * (1 - 1e-6):
        return None
    return ScoreSplit(terms[score_term], quantum, spread[0], spread[1])


def subordinate_spread(built: BuiltModel) -> tuple[float, float] | None:
    """``(P, R)``: the most the terms of (3) other than the score can take away and add, from
    the plugins' ``objective_bounds``; ``None`` when a term has none."""
    others = set(built.objective_terms) - {built.core.score_term}
    return bounds_sum(built.plugins.objective_bounds, others)


def solve_prepared(
    built: BuiltModel,
    settings: SolveSettings,
    log_path: Path | None = None,
    on_progress: Callable[[Progress], None] | None = None,
    start: list[tuple[Any, float]] | None = None,
) -> SolveOutcome:
    """One HiGHS search from ``start``; two phases where ``settings.method`` is
    ``lexicographic`` and (3) allows it. ``auto`` is ``direct``: on the 8-waypoint benchmark
    the second phase's fresh start (presolve, root cuts) cost 10 s more than it saved
    (docs/performance.md), while the score proof alone pays on the larger missions."""
    method = "direct" if settings.method == "auto" else settings.method  # measured: see below
    split = score_split(built) if method == "lexicographic" else None
    if split is None:
        return solve_model(built.model, settings, log_path, on_progress, start)
    return solve_lexicographic(built, split, settings, log_path, on_progress, start)


def solve_lexicographic(
    built: BuiltModel,
    split: ScoreSplit,
    settings: SolveSettings,
    log_path: Path | None = None,
    on_progress: Callable[[Progress], None] | None = None,
    start: list[tuple[Any, float]] | None = None,
) -> SolveOutcome:
    """Phase 1 (score), then phase 2 (objective (3) at that score); see the module doc."""
    model = built.model
    t0 = time.perf_counter()
    q = split.quantum
    margin = (q - split.spread) * (1 - 1e-3)  # HiGHS's tolerances are far below 1e-3 q
    first = solve_model(
        model,
        dataclasses.replace(settings, options={**settings.options, "mip_abs_gap": margin}),
        log_path,
        on_progress,
        start,
    )
    first.method = "lexicographic"
    if not first.has_solution:
        return first
    score = pyo.value(split.score)
    bound = first.bound if first.bound is not None else math.inf
    proven = bound < score + q - split.penalty_max - 1e-6 * q
    plan = [
        (v, float(v.value)) for v in model.component_data_objects(pyo.Var) if v.value is not None
    ]
    left = None if settings.time_limit is None else settings.time_limit - (time.perf_counter() - t0)
    done = first.gap is not None and first.gap <= settings.gap  # the user's gap: optimal already
    if not proven or done or (left is not None and left < 1.0) or first.interrupted:
        return _phase_one_only(first, proven, settings.gap)
    # equality: no plan scores more (phase 1 proved it), and the LP must not pretend otherwise
    model.lexicographic_floor = pyo.Constraint(expr=split.score == round(score / q) * q)
    try:
        second = solve_model(
            model, dataclasses.replace(settings, time_limit=left), log_path, on_progress, plan
        )
    except Interrupted:  # the signal came between the phases: phase 1's plan is the result
        first.interrupted = True
        return _phase_one_only(first, proven, settings.gap)
    finally:
        model.del_component("lexicographic_floor")
    if not second.has_solution:  # cannot happen (phase 1's plan is feasible): keep phase 1's
        for v, x in plan:
            v.set_value(x, skip_validation=True)
        return _phase_one_only(first, proven, settings.gap)
    second.log = f"{first.log}\n===== phase 2: score fixed at {score:g}\n{second.log}"
    second.method = "lexicographic"
    second.score_proof_seconds = first.seconds
    second.first_plan_seconds = first.first_plan_seconds
    second.seconds = time.perf_counter() - t0
    return second


def _phase_one_only(first: SolveOutcome, proven: bool, gap: float) -> SolveOutcome:
    """Phase 1's result as the result: a plan of (3) with its bound; optimal only within the
    user's gap (phase 1 stops at the score's)."""
    if first.status == "optimal" and not within_gap(first.objective, first.bound, gap, 0.0):
        first.status = "feasible"
    if first.interrupted:
        first.termination = "interrupted"
    first.score_proof_seconds = first.seconds if proven else None
    return first
