"""A race of differently seeded HiGHS searches, one per core (``solver.race``).

HiGHS ≥ 1.15 can run its tree search on several workers (``parallel: on`` with ``threads``),
but on the Sect. 4.1.1 family neither that nor a race moved the bound in 120 s
(docs/performance.md). A race searches the same tree differently: every racer is a process of
its own that rebuilds the model from the normalised mission (deterministically: the same
variable names), starts from the same starting solution and solves with its own
``random_seed``. MIP run times vary a lot with the seed; the race takes the first racer that
settles the model (optimal or infeasible) and stops the rest. When the time limit ends them
all, it keeps the best incumbent and the smallest bound (each racer's bound caps every plan,
so the smallest does too).

SIGINT/SIGTERM reach the racers through the parent: each stops HiGHS and reports its
incumbent, the best of which is kept.
"""

from __future__ import annotations

import contextlib
import dataclasses
import multiprocessing as mp
import os
import queue
import signal
import time
from typing import Any

from uavdsl.results.objective import relative_gap
from uavdsl.solver.highs import SolveOutcome, SolveSettings
from uavdsl.solver.interrupts import current_guard

#: Seconds a racer may take to report after it was asked to stop.
STOP_GRACE = 30.0


def _racer(
    mission: dict[str, Any],
    settings: SolveSettings,
    start: dict[str, float] | None,
    results: Any,
    index: int,
) -> None:
    """One racer: build, solve, report ``(index, outcome, values by name)``."""
    import pyomo.environ as pyo

    from uavdsl.assembly.builder import build_model
    from uavdsl.loading.loader import load_mission_data
    from uavdsl.solver.interrupts import InterruptGuard
    from uavdsl.solver.lexicographic import solve_prepared

    with InterruptGuard():
        built = build_model(load_mission_data(mission))
        pairs = None
        if start is not None:
            pairs = [
                (v, start[v.name])
                for v in built.model.component_data_objects(pyo.Var)
                if v.name in start
            ]
        outcome = solve_prepared(built, settings, start=pairs)
    values = None
    if outcome.has_solution:
        values = {
            v.name: float(v.value)
            for v in built.model.component_data_objects(pyo.Var)
            if v.value is not None
        }
    results.put((index, outcome, values))


def race(
    mission: dict[str, Any],
    model: Any,
    settings: SolveSettings,
    start: list[tuple[Any, float]] | None,
    racers: int,
    build_seconds: float = 0.0,
) -> SolveOutcome:
    """Race ``racers`` seeds (``settings.seed``, ``+1``, …) on ``mission`` (normalised); the
    winner's values are loaded into ``model`` (the parent's build of the same mission). Each
    racer builds the model again first, about ``build_seconds``, taken off its time limit."""
    import pyomo.environ as pyo

    ctx = mp.get_context("forkserver")
    results = ctx.Queue()
    by_name = None if start is None else {v.name: x for v, x in start}
    procs = []
    for i in range(racers):
        limit = settings.time_limit
        if limit is not None:
            limit = max(1.0, limit - build_seconds)
        s = dataclasses.replace(settings, seed=settings.seed + i, threads=1, time_limit=limit)
        p = ctx.Process(target=_racer, args=(mission, s, by_name, results, i), daemon=True)
        p.start()
        procs.append(p)
    guard = current_guard()
    limit = settings.time_limit
    deadline = None if limit is None else time.monotonic() + limit + STOP_GRACE + 60.0
    reports: dict[int, tuple[SolveOutcome, dict[str, float] | None]] = {}
    stopping = False
    try:
        while len(reports) < racers:
            if guard is not None and guard.signum is not None and not stopping:
                _stop(procs, reports)
                stopping = True
                deadline = time.monotonic() + STOP_GRACE
            try:
                i, outcome, values = results.get(timeout=0.2)
            except queue.Empty:
                if all(not p.is_alive() for j, p in enumerate(procs) if j not in reports):
                    break  # a racer died without a report
                if deadline is not None and time.monotonic() > deadline:
                    break
                continue
            reports[i] = (outcome, values)
            if outcome.status in ("optimal", "infeasible") and not stopping:
                _stop(procs, reports)  # settled: the others need not go on
                stopping = True
                deadline = time.monotonic() + STOP_GRACE
    finally:
        for p in procs:
            p.join(timeout=1.0)
            if p.is_alive():
                p.kill()
    out = _merge(model, reports, settings, pyo)
    out.interrupted = guard is not None and guard.signum is not None
    return out


def _stop(procs: list[Any], reports: dict[int, Any]) -> None:
    """Ask the racers still running to stop (each then reports its incumbent)."""
    for j, p in enumerate(procs):
        if j not in reports and p.is_alive() and p.pid is not None:
            with contextlib.suppress(ProcessLookupError):
                os.kill(p.pid, signal.SIGTERM)


def _merge(
    model: Any,
    reports: dict[int, tuple[SolveOutcome, dict[str, float] | None]],
    settings: SolveSettings,
    pyo: Any,
) -> SolveOutcome:
    if not reports:
        return SolveOutcome("error", "no racer reported", None, None, None, 0.0, "", "")
    settled = [o for o, _ in reports.values() if o.status in ("optimal", "infeasible")]
    with_plan = [(o, v) for o, v in reports.values() if v is not None and o.has_solution]
    bounds = [o.bound for o, _ in reports.values() if o.bound is not None]
    if settled:
        best = min(settled, key=lambda o: o.seconds)
        values = next((v for o, v in reports.values() if o is best), None)
    elif with_plan:
        best, values = max(with_plan, key=lambda ov: ov[0].objective or -float("inf"))
    else:
        best, values = next(iter(reports.values()))
    out = dataclasses.replace(best)
    if out.status != "optimal" and bounds and out.objective is not None:
        out.bound = min(bounds)
        out.gap = relative_gap(out.objective, out.bound)
    if values is not None:
        for v in model.component_data_objects(pyo.Var):
            x = values.get(v.name)
            if x is not None:
                v.set_value(x, skip_validation=True)
    out.log = "\n".join(
        f"===== racer {i} (seed {settings.seed + i}): {o.status}, {o.termination}\n{o.log}"
        for i, (o, _) in sorted(reports.items())
    )
    return out
