"""The sequential method of Sect. 3.1: the fewest coarse steps ``T^min`` for an RCP mission.

``T`` runs upward from the lower bound ``⌈2r/(v̄Δt)⌉``; each iteration rebuilds the model for
that horizon and asks HiGHS for any feasible plan, with what is left of the whole budget. The
first feasible ``T`` is ``T^min`` (every smaller one was proven infeasible); an iteration that
exhausts the budget leaves ``T^min`` unknown and ends the walk — or, with ``keep_going``, the
walk goes on to the first feasible ``T`` (``t_best``, an upper bound of ``T^min``; the
construction guarantees one at ``t_construction``).

Each iteration is one ``uavdsl solve`` of the horizon
(:func:`uavdsl.solver.start.solve_with_start`): from ``t_construction`` on the construction is
the start; below it the speed relaxation (:mod:`uavdsl.solver.relaxed`) either proves the
horizon infeasible — far quicker than the full model, which HiGHS rarely settles below
``T^min`` — or hands HiGHS a completed plan.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Literal

from uavdsl.plugin import (
    RELAXATION_PROOF,
    Solution,
    SolveOutcome,
    SolveSettings,
    build_model,
    current_guard,
    extract_solution,
    load_mission,
    solve_with_start,
)
from uavdsl_plugins.rcp import bounds
from uavdsl_plugins.rcp.construct import model_steps
from uavdsl_plugins.rcp.instance import Instance, paper_bounds

#: Horizons tried beyond the larger of the paper's bound and the construction's before giving up.
BEYOND_BOUNDS = 3

IterationStatus = Literal["feasible", "infeasible", "unknown"]


@dataclass
class Iteration:
    """One horizon ``t`` of the search."""

    t: int
    status: IterationStatus
    seconds: float
    proof: str | None = None
    """How infeasibility was shown: ``speed relaxation`` or ``model``."""
    start: str | None = None
    """The starting solution HiGHS got (``plugin``: the construction)."""


@dataclass
class SequentialResult:
    t_min: int | None
    """Proven: every smaller horizon infeasible. ``None`` when an iteration ended at its time
    limit first."""
    t_lower: int
    t_upper: int
    """Proposition 4 (2-D) or 5 (3-D) at ``v̄``."""
    t_construction: int
    """The horizon from which the construction is a feasible warm start in this model."""
    t_corollary2: int | None
    t_best: int | None = None
    """The first horizon with a plan (``= t_min`` when that is proven)."""
    iterations: list[Iteration] = field(default_factory=list)
    solution: Solution | None = field(default=None, repr=False)
    log: str | None = field(default=None, repr=False)

    @property
    def status(self) -> Literal["solved", "feasible", "unknown"]:
        """``solved``: ``T^min`` proven; ``feasible``: a plan at ``t_best``, some smaller
        horizon undecided; ``unknown``: no plan."""
        if self.t_min is not None:
            return "solved"
        return "feasible" if self.t_best is not None else "unknown"

    @property
    def corollary1(self) -> bool | None:
        """``1 ≤ T^min / T_lower ≤ π/2`` (Corollary 1); ``None`` without ``T^min``."""
        return None if self.t_min is None else bounds.corollary1(self.t_min, self.t_lower)

    @property
    def seconds(self) -> float:
        return sum(it.seconds for it in self.iterations)

    @property
    def interval(self) -> tuple[int, int | None]:
        """``[T_proven_infeasible + 1, T_best]``: the horizons proven infeasible are the run of
        infeasible iterations from ``T_lower`` up."""
        lo = self.t_lower - 1
        for it in self.iterations:
            if it.status != "infeasible" or it.t != lo + 1:
                break
            lo = it.t
        return lo + 1, self.t_best

    def as_dict(self) -> dict[str, Any]:
        return {
            "t_min": self.t_min,
            "t_best": self.t_best,
            "status": self.status,
            "interval": list(self.interval),
            "t_lower": self.t_lower,
            "t_upper": self.t_upper,
            "t_construction": self.t_construction,
            "t_corollary2": self.t_corollary2,
            "corollary1": self.corollary1,
            "seconds": round(self.seconds, 3),
            "iterations": [asdict(it) for it in self.iterations],
        }


def _settings(time_limit: float, threads: int | None) -> SolveSettings:
    return SolveSettings(time_limit=time_limit, gap=1.0, threads=threads, start="routes")


def solve_sequential(
    path: Path,
    time_limit: float,
    threads: int | None = None,
    on_iteration: Callable[[Iteration], None] | None = None,
    keep_going: bool = False,
) -> SequentialResult:
    """Search ``T^min`` for the RCP mission in ``path`` within ``time_limit`` seconds of wall
    clock for the whole walk (each iteration gets what is left); the result holds the
    solution of ``t_best`` when one was found."""
    base = load_mission(path)
    inst = Instance.from_mission(base)
    paper = paper_bounds(inst)
    result = SequentialResult(
        None, paper.t_lower, paper.t_upper, model_steps(base).steps, paper.t_corollary2
    )
    last = max(result.t_upper, result.t_construction) + BEYOND_BOUNDS
    deadline = time.perf_counter() + time_limit
    for t in range(result.t_lower, last + 1):
        t0 = time.perf_counter()
        if deadline - t0 <= 0:
            break
        built = build_model(load_mission(path, steps=t))
        settings = _settings(max(1.0, deadline - time.perf_counter()), threads)
        outcome = solve_with_start(built, settings)
        status = _status(outcome)
        proof = None
        if status == "infeasible":
            relaxed = outcome.termination.endswith(RELAXATION_PROOF)
            proof = "speed relaxation" if relaxed else "model"
        it = Iteration(t, status, time.perf_counter() - t0, proof, outcome.start)
        if status == "feasible":
            result.t_best = t
            if all(i.status == "infeasible" for i in result.iterations):
                result.t_min = t
            result.solution = extract_solution(built, outcome, settings)
            result.log = outcome.log
        it.seconds = round(it.seconds, 3)
        result.iterations.append(it)
        if on_iteration is not None:
            on_iteration(it)
        if it.status == "feasible" or (it.status == "unknown" and not keep_going):
            break
        guard = current_guard()
        if guard is not None and guard.signum is not None:
            break  # SIGINT/SIGTERM: the caller keeps what was found
    return result


def _status(outcome: SolveOutcome) -> IterationStatus:
    if outcome.has_solution:
        return "feasible"
    if outcome.status == "infeasible":
        return "infeasible"
    return "unknown"
