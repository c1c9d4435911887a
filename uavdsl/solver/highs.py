"""Solve a built model: the solve loop, on any :class:`~uavdsl.solver.backend.SolverBackend`
(HiGHS, :mod:`uavdsl.solver.highs_backend`, unless told otherwise).

The loop maps the outcome itself rather than trusting one flag: Pyomo reports HiGHS's solution
limit as ``unknown`` and may report a run stopped by a limit as converged. We therefore decide
from (solution present?, termination, gap) as follows:

* a solution, the solver reports convergence and the gap is within the tolerance (relative, or
  HiGHS's absolute 1e-6) → ``optimal``
* a solution otherwise → ``feasible`` (best incumbent kept with its bound and gap)
* no solution and proven infeasible → ``infeasible``
* no solution otherwise (limits) → ``no_solution``; solver failures → ``error``

A returned point is never taken on trust: the backend's ``max_violation`` recomputes the rows,
bounds and integrality from the values loaded into the Pyomo variables, and a point that breaks
them by more than :data:`VIOLATION_TOL` (relative) is reported as ``error`` with the amount.

Under an :class:`~uavdsl.solver.interrupts.InterruptGuard` (the CLI), SIGINT/SIGTERM stop a
running solve through the backend's ``interrupt``, so the incumbent is kept (``feasible``);
anywhere else they raise :class:`~uavdsl.solver.interrupts.Interrupted`. The guard, the options
and the log reach the backend in each run's :class:`~uavdsl.solver.backend.RunRequest`.
"""

from __future__ import annotations

import contextlib
import io
import os
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

from uavdsl.results.objective import relative_gap, within_gap
from uavdsl.results.solution import RequestedGap, Status
from uavdsl.solver.backend import RunRequest, RunResult, SolverBackend, Termination
from uavdsl.solver.interrupts import InterruptGuard, current_guard
from uavdsl.solver.selection import new_backend

__all__ = [
    "VIOLATION_TOL",
    "LogStream",
    "Progress",
    "SolveOutcome",
    "SolveSettings",
    "parse_progress",
    "reusable_highs",
    "solve_model",
]

#: Largest violation of a row, bound or integrality accepted in a returned point, relative to
#: ``max(1, |bound|, largest |coefficient × value| of the row)``; HiGHS itself keeps 1e-6 absolute.
VIOLATION_TOL = 1e-5


@dataclass(frozen=True)
class SolveSettings:
    """What the user asked of the solver (YAML ``solver`` section, overridden by CLI flags)."""

    time_limit: float | None = None
    gap: float = 1e-4
    threads: int | None = None
    seed: int = 0
    options: dict[str, Any] = field(default_factory=dict)
    start: str = "routes"
    race: int = 1
    method: str = "auto"
    score_bound: bool = True
    symmetry: bool = False

    def as_dict(self) -> dict[str, Any]:
        return {
            "time_limit": self.time_limit,
            "gap": self.gap,
            "threads": self.threads,
            "seed": self.seed,
            "start": self.start,
            "race": self.race,
            "method": self.method,
            "score_bound": self.score_bound,
            "symmetry": self.symmetry,
            "options": dict(self.options),
        }


@dataclass
class Progress:
    """Latest state parsed from the HiGHS log, for the live display."""

    started: float = field(default_factory=time.monotonic)
    incumbent: float | None = None
    bound: float | None = None
    gap: str | None = None
    nodes: int | None = None
    phase: str = "presolve"
    score_ceiling: float | None = None
    """``S̄`` of the route master, shown beside HiGHS's bound."""

    @property
    def elapsed(self) -> float:
        return time.monotonic() - self.started


@dataclass
class SolveOutcome:
    status: Status
    termination: str
    objective: float | None
    bound: float | None
    gap: float | None
    seconds: float
    log: str
    solver_version: str
    interrupted: bool = False
    """The run was stopped by SIGINT/SIGTERM (see :class:`InterruptGuard`)."""
    start: str | None = None
    """Which starting solution HiGHS got: ``plugin``, ``routes``, ``grounded`` or none."""
    start_seconds: float = 0.0
    """Seconds spent finding it (included in ``seconds``)."""
    nonzeros: int | None = None
    """Nonzeros of the matrix HiGHS solved (the last solve's)."""
    load_seconds: float | None = None
    """Seconds of that solve spent outside HiGHS's run: Pyomo handing the model over."""
    method: str = "direct"
    """``direct`` (one search on (3)) or ``lexicographic`` (:mod:`uavdsl.solver.lexicographic`)."""
    score_proof_seconds: float | None = None
    """Lexicographic: seconds until the highest score was proven (``None``: not proven)."""
    first_plan_seconds: float | None = None
    """Seconds from the start of the solve (its starting heuristic included) to the first
    feasible plan: the start's, else HiGHS's first incumbent; ``None`` without any."""
    score_ceiling: float | None = None
    """``S̄`` of :mod:`uavdsl.solver.score_bound`: no plan scores more (``None``: not computed)."""
    score_ceiling_seconds: float | None = None
    """Seconds the route master took."""

    @property
    def has_solution(self) -> bool:
        return self.status in ("optimal", "feasible")


class LogStream(io.TextIOBase):
    """A text stream that keeps the HiGHS log, copies it to a file and parses progress.

    The file is a live copy for ``tail -f``: it is never opened through a symbolic link, and a
    failure to write it (disk full) is kept in ``error`` instead of breaking the solve; the log
    itself stays complete in memory.
    """

    def __init__(self, path: Path | None, on_progress: Callable[[Progress], None] | None) -> None:
        self.buffer_ = io.StringIO()
        self.file: TextIO | None = None
        self.error: OSError | None = None
        if path:
            flags = os.O_WRONLY | os.O_CREAT | os.O_TRUNC | os.O_NOFOLLOW | os.O_CLOEXEC
            try:
                self.file = os.fdopen(os.open(path, flags, 0o666), "w", encoding="utf-8")
            except OSError as exc:
                self.error = exc
        self.progress = Progress()
        self.first_incumbent: float | None = None
        """``time.perf_counter()`` when the log first showed an incumbent."""
        self.on_progress = on_progress
        self._partial = ""

    def writable(self) -> bool:
        return True

    def write(self, s: str) -> int:
        self.buffer_.write(s)
        if self.file:
            try:
                self.file.write(s)
                self.file.flush()
            except OSError as exc:
                self.error = exc
                self._drop_file()
        self._partial += s
        *lines, self._partial = self._partial.split("\n")
        for line in lines:
            if parse_progress(line, self.progress):
                found = self.progress.incumbent
                if self.first_incumbent is None and found is not None and abs(found) < 1e300:
                    self.first_incumbent = time.perf_counter()
                if self.on_progress:
                    self.on_progress(self.progress)
        return len(s)

    def flush(self) -> None:
        if self.file:
            try:
                self.file.flush()
            except OSError as exc:
                self.error = exc
                self._drop_file()

    def _drop_file(self) -> None:
        file, self.file = self.file, None
        if file is not None:
            with contextlib.suppress(OSError):
                file.close()

    def close(self) -> None:
        self._drop_file()
        super().close()

    def getvalue(self) -> str:
        return self.buffer_.getvalue()


def _number(tok: str) -> float | None:
    try:
        return float(tok)
    except ValueError:
        return None


def parse_progress(line: str, p: Progress) -> bool:
    """Update ``p`` from one HiGHS log line; True when something changed.

    B&B table rows read ``Src Proc. InQueue | Leaves Expl. | BestBound BestSol Gap | ... Time``.
    """
    tokens = line.split()
    if "Solving MIP model with" in line or line.startswith("Presolving"):
        p.phase = "presolve"
        return True
    if len(tokens) < 8 or not tokens[-1].endswith("s") or _number(tokens[-1][:-1]) is None:
        return False
    pct = next((i for i, tok in enumerate(tokens) if tok.endswith("%")), None)
    if pct is None or pct + 3 >= len(tokens) or pct < 3:
        return False
    nodes = _number(tokens[pct - 3])  # "Proc." (explored nodes), with or without a "Src" letter
    p.phase = "branch-and-bound"
    p.bound = _number(tokens[pct + 1])
    p.incumbent = _number(tokens[pct + 2])
    p.gap = tokens[pct + 3]
    p.nodes = int(nodes) if nodes is not None else None
    return True


def reusable_highs(model: Any | None = None) -> SolverBackend:
    """One HiGHS instance for a series of solves of one model that differ only in which
    variables are fixed, and to what (the starts' attempts): the model is loaded into HiGHS once
    (now, if ``model`` is given; else at the first solve), each later solve changes column
    bounds only. Pass it as ``solver`` to :func:`solve_model`, always with the same model; each
    run has its own options. Not for the main search: with the fixed variables as columns
    HiGHS's root LP can take far longer (docs/performance.md)."""
    backend = new_backend(persistent=True)
    if model is not None:
        backend.load(model)
    return backend


def solve_model(
    model: Any,
    settings: SolveSettings,
    log_path: Path | None = None,
    on_progress: Callable[[Progress], None] | None = None,
    start: Sequence[tuple[Any, float]] | None = None,
    solver: SolverBackend | None = None,
    guard: InterruptGuard | None = None,
) -> SolveOutcome:
    """Solve ``model`` in place (values loaded when a solution exists); ``start`` pairs Pyomo
    variables with the values of a feasible solution HiGHS starts from; ``solver`` is one from
    :func:`reusable_highs` (a fresh :func:`~uavdsl.solver.backend.new_backend` otherwise);
    ``guard`` the interrupt guard of this solve (default: the one in force,
    :func:`~uavdsl.solver.interrupts.current_guard`)."""
    if guard is None:
        guard = current_guard()
    if guard is not None:
        guard.check()  # interrupted before: start no new solve (e.g. of the starting heuristic)
    backend = new_backend() if solver is None else solver
    backend.set_start(start)
    if not backend.available():
        raise RuntimeError("HiGHS (highspy) is not available")
    version = backend.version()
    stream = LogStream(log_path, on_progress)
    options: dict[str, Any] = {**settings.options, "random_seed": settings.seed}
    before = backend.stats()
    ran_before = 0.0 if before is None else before.run_seconds
    t0 = time.perf_counter()
    limit = settings.time_limit
    try:
        with guard.deferred() if guard is not None else contextlib.nullcontext():
            if not backend.loaded:
                # load now rather than inside the run, outside the solver's clock, so that the
                # limit counts the load too (6 s on altitude-range) and a solve ends on time
                backend.load(model)
                if limit is not None:
                    limit = max(1.0, limit - (time.perf_counter() - t0))
            request = RunRequest(limit, settings.gap, settings.threads, options, stream, guard)
            result = backend.run(model, request)
            outcome = _outcome(backend, model, result, settings, stream, version, guard)
    finally:
        stream.close()
    outcome.seconds = time.perf_counter() - t0
    after = backend.stats()
    if after is not None:
        outcome.nonzeros = after.nonzeros
        outcome.load_seconds = max(0.0, outcome.seconds - (after.run_seconds - ran_before))
    if outcome.has_solution:
        first = stream.first_incumbent
        outcome.first_plan_seconds = outcome.seconds if first is None else first - t0
    return outcome


def _outcome(
    backend: SolverBackend,
    model: Any,
    result: RunResult,
    settings: SolveSettings,
    stream: LogStream,
    version: str,
    guard: InterruptGuard | None,
) -> SolveOutcome:
    """Map a run's result to a :class:`SolveOutcome` (see the module docstring)."""
    interrupted = guard is not None and guard.signum is not None
    has = result.has_solution
    obj = _finite(result.objective) if has else None
    bound = _finite(result.bound)
    gap = relative_gap(obj, bound)
    status: Status
    converged = result.termination is Termination.CONVERGED
    termination = "interrupted" if interrupted and not converged else result.reason
    if has:
        backend.load_solution(model)
        relative, absolute = RequestedGap.asked(settings.gap, settings.options)
        within = within_gap(obj, bound, relative, absolute)  # HiGHS's two stopping criteria
        status = "optimal" if converged and (within or bound is None) else "feasible"
        worst = backend.max_violation(model)
        if worst is not None and worst[0] > VIOLATION_TOL:
            status, obj, gap = "error", None, None
            termination += f"; the returned point violates {worst[1]} by {worst[0]:.3g} (relative)"
    elif result.termination is Termination.INFEASIBLE:
        status = "infeasible"
    elif result.termination is Termination.ERROR:
        status = "error"
    else:
        status = "no_solution"
    return SolveOutcome(
        status, termination, obj, bound, gap, 0.0, stream.getvalue(), version, interrupted
    )


def _finite(x: float | None) -> float | None:
    """Infinite bounds (e.g. of an infeasible model) are reported as ``None`` (JSON has no inf)."""
    import math

    return x if x is not None and math.isfinite(x) else None
