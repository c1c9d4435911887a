"""Solve objective (3) in two phases: the score first, then the subordinate terms.

The weights of (3)/(3') are chosen ((29)–(30)) so that the subordinate terms never outweigh a
waypoint: the objective is lexicographic. When every score is a multiple of a quantum ``q``
and the subordinate terms can change the objective by less than ``q`` in all, the optimum of
(3) is the best plan among those of the highest score. Phase 1 maximises the score alone — an
objective HiGHS knows to be integral (in units of ``q``), so it prunes every node whose bound
does not reach the incumbent plus ``q`` and proves the score far sooner than the weighted
objective's 1e-4 gap. Phase 2 fixes the score at that value (a valid row: no plan scores more)
and optimises (3) itself from phase 1's plan: a row valid for every plan of that score, which
also keeps the LP from counting the visits phase 1 proved impossible.

Bounds stay valid for (3): after phase 1 alone (time up), ``q ⌊B₁/q⌋`` plus the largest the
subordinate terms can add; after phase 2, its own bound (the model it solved holds every plan
of the highest score).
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
from uavdsl.contract.plugin import call
from uavdsl.contract.registry import replacements
from uavdsl.solver.highs import Progress, SolveOutcome, SolveSettings, relative_gap, solve_model

SCORE_TERM = "core.objective.score"


@dataclass(frozen=True)
class ScoreSplit:
    score: Any
    """The score expression of (3)."""
    quantum: float
    """Every score is a multiple of it."""
    subordinate_max: float
    """The most the other terms can add."""


def score_split(built: BuiltModel) -> ScoreSplit | None:
    """The split of (3) into score and subordinate terms, or ``None`` when (3) is not
    lexicographic (no waypoints, fractional scores, a term without bounds, or subordinate terms
    that can outweigh a score step)."""
    mission, terms = built.mission, built.objective_terms
    if SCORE_TERM not in terms or not mission.spec.waypoints:
        return None
    scores = [w.score for w in mission.spec.waypoints]
    if any(abs(s - round(s)) > 1e-9 for s in scores):
        return None
    quantum = float(math.gcd(*(round(s) for s in scores)))
    replaced = replacements(built.plugins, built.ctx.registry)
    spread: dict[str, tuple[float, float]] = {}
    for p in built.plugins:
        for term, pair in call(p, "objective_bounds", mission, mission.configs[p.name]).items():
            if term not in replaced:
                spread[term] = pair
    others = set(terms) - {SCORE_TERM}
    if not others <= set(spread):
        return None
    total = sum(spread[t][0] + spread[t][1] for t in others)
    if total >= quantum * (1 - 1e-6):
        return None
    return ScoreSplit(terms[SCORE_TERM], quantum, sum(spread[t][1] for t in others))


def solve_prepared(
    built: BuiltModel,
    settings: SolveSettings,
    log_path: Path | None = None,
    on_progress: Callable[[Progress], None] | None = None,
    start: list[tuple[Any, float]] | None = None,
) -> SolveOutcome:
    """One HiGHS search from ``start``, lexicographic where ``settings.method`` allows it."""
    method = settings.method
    if method == "auto":
        method = "direct" if built.mission.spec.formulation == "paper" else "lexicographic"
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
    model.objective.deactivate()
    model.lexicographic_score = pyo.Objective(expr=split.score, sense=pyo.maximize)
    try:
        first = solve_model(
            model,
            dataclasses.replace(
                settings, options={**settings.options, "mip_abs_gap": q * (1 - 1e-4)}
            ),
            log_path,
            on_progress,
            start,
        )
    finally:
        model.del_component("lexicographic_score")
        model.objective.activate()
    first.method = "lexicographic"
    if not first.has_solution:
        if first.bound is not None:
            first.bound = q * math.floor(first.bound / q + 1e-5) + split.subordinate_max
        return first
    score = pyo.value(split.score)
    # a plan of score S + q would keep HiGHS's bound within its tolerances (≪ 1e-5 q) of S + q
    score_bound = q * math.floor((first.bound if first.bound is not None else score) / q + 1e-5)
    proven = score_bound <= score + 1e-6
    plan = [
        (v, float(v.value)) for v in model.component_data_objects(pyo.Var) if v.value is not None
    ]
    left = None if settings.time_limit is None else settings.time_limit - (time.perf_counter() - t0)
    if not proven or (left is not None and left < 1.0) or first.interrupted:
        return _phase_one_only(model, first, score_bound + split.subordinate_max, proven)
    # equality: no plan scores more (phase 1 proved it), and the LP must not pretend otherwise
    model.lexicographic_floor = pyo.Constraint(expr=split.score == round(score / q) * q)
    try:
        second = solve_model(
            model, dataclasses.replace(settings, time_limit=left), log_path, on_progress, plan
        )
    finally:
        model.del_component("lexicographic_floor")
    if not second.has_solution:  # cannot happen (phase 1's plan is feasible): keep phase 1's
        for v, x in plan:
            v.set_value(x, skip_validation=True)
        return _phase_one_only(model, first, score_bound + split.subordinate_max, proven)
    second.log = f"{first.log}\n===== phase 2: score fixed at {score:g}\n{second.log}"
    second.method = "lexicographic"
    second.score_proof_seconds = first.seconds
    second.first_plan_seconds = first.first_plan_seconds
    second.seconds = time.perf_counter() - t0
    return second


def _phase_one_only(model: Any, first: SolveOutcome, bound: float, proven: bool) -> SolveOutcome:
    """Phase 1's plan reported against (3): its value there, the bound for (3)."""
    value = float(pyo.value(model.objective))
    first.objective = value
    first.bound = max(bound, value)
    first.gap = relative_gap(value, first.bound)
    first.status = "feasible"
    first.score_proof_seconds = first.seconds if proven else None
    return first
