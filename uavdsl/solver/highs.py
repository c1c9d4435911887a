"""Solve a built model with HiGHS through Pyomo's ``pyomo.contrib.solver`` interface.

The adapter maps the outcome itself rather than trusting one flag: Pyomo reports HiGHS's
solution limit as ``unknown`` and may report a run stopped by a limit as converged. We therefore
decide from (solution present?, termination, gap) as follows:

* a solution, the solver reports convergence and the gap is within the tolerance (relative, or
  HiGHS's absolute 1e-6) → ``optimal``
* a solution otherwise → ``feasible`` (best incumbent kept with its bound and gap)
* no solution and proven infeasible → ``infeasible``
* no solution otherwise (limits) → ``no_solution``; solver failures → ``error``

A returned point is never taken on trust: :func:`max_violation` recomputes the rows, bounds and
integrality from the values loaded into the Pyomo variables, and a point that breaks them by
more than :data:`VIOLATION_TOL` (relative) is reported as ``error`` with the amount.

Under an :class:`InterruptGuard` (the CLI), SIGINT/SIGTERM stop a running HiGHS solve through
its interrupt callback, so the incumbent is kept (``feasible``); anywhere else they raise
:class:`Interrupted`.
"""

from __future__ import annotations

import contextlib
import io
import logging
import os
import signal
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import FrameType, TracebackType
from typing import Any, TextIO

from uavdsl.results.solution import Status

#: HiGHS's default ``mip_abs_gap``: it also stops when the absolute gap falls below this.
HIGHS_ABS_GAP = 1e-6
#: Largest violation of a row, bound or integrality accepted in a returned point, relative to
#: ``max(1, |bound|, largest |coefficient × value| of the row)``; HiGHS itself keeps 1e-6 absolute.
VIOLATION_TOL = 1e-5


class Interrupted(BaseException):
    """SIGINT or SIGTERM arrived (``signum``); the CLI exits with 128 + ``signum``.

    A ``BaseException`` like ``KeyboardInterrupt``, so no ``except Exception`` on the way (in a
    plugin, Pyomo, pydantic) turns it into some other error.
    """

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


class InterruptGuard:
    """Context manager turning SIGINT/SIGTERM into a clean stop.

    While a HiGHS solve runs, a signal only asks HiGHS to stop (``cancelSolve``: its interrupt
    callbacks end the run and keep the incumbent); inside :meth:`deferred` it is only recorded
    (``signum``) for the caller to act on; elsewhere it raises :class:`Interrupted` at once.
    :func:`solve_model` refuses to start a new solve once a signal was recorded, so a starting
    heuristic of many small solves stops at the next one. Handlers are installed only in the
    main thread (Python allows no other); the previous ones are restored on exit.
    """

    def __init__(self) -> None:
        self.signum: int | None = None
        self._highs: Any = None
        self._defer = 0
        self._previous: dict[int, Any] = {}

    def __enter__(self) -> InterruptGuard:
        global _guard
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGINT, signal.SIGTERM):
                self._previous[sig] = signal.signal(sig, self._handle)
        _guard = self
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        global _guard
        _guard = None
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)
        self._previous.clear()

    def _handle(self, signum: int, frame: FrameType | None) -> None:
        if self.signum is None:
            self.signum = signum
        if self._highs is not None:
            self._highs.cancelSolve()
        elif not self._defer:
            raise Interrupted(signum)

    @contextlib.contextmanager
    def deferred(self) -> Iterator[None]:
        """Only record signals inside the block (solving, writing results)."""
        self._defer += 1
        try:
            yield
        finally:
            self._defer -= 1

    def check(self) -> None:
        """Raise :class:`Interrupted` if a signal was recorded."""
        if self.signum is not None:
            raise Interrupted(self.signum)

    def attach(self, highs: Any) -> None:
        """``highs`` (a ``highspy.Highs``) is about to run: a signal stops it."""
        self._highs = highs
        if self.signum is not None:
            highs.cancelSolve()

    def detach(self) -> None:
        self._highs = None


_guard: InterruptGuard | None = None


def active_guard() -> InterruptGuard | None:
    """The :class:`InterruptGuard` in force, if any."""
    return _guard


def _quiet_interrupt(record: logging.LogRecord) -> bool:
    """Pyomo warns about HiGHS's ``kInterrupt`` status, which we asked for."""
    return "kInterrupt" not in record.getMessage()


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


def _highs(persistent: bool = False) -> Any:
    """Pyomo's HiGHS interface, handing HiGHS a starting solution (its ``start`` attribute)
    right before it runs.

    The start must be set after Pyomo's last model update (an update may reset HiGHS's
    solution), hence the hook in ``_solve``; it uses the interface's column map, and is skipped
    if a future Pyomo renames it. ``persistent``: see :func:`reusable_highs`.
    """
    import highspy
    from pyomo.contrib.solver.solvers.highs import Highs

    class StartedHighs(Highs):  # type: ignore[misc]
        start: Sequence[tuple[Any, float]] | None = None

        def _solve(self) -> Any:
            columns = getattr(self, "_pyomo_var_to_solver_var_map", None)
            if self.start and columns:
                by_id = {id(v): x for v, x in self.start}
                sol = highspy.HighsSolution()
                sol.col_value = [by_id.get(vid, 0.0) for vid in sorted(columns, key=columns.get)]
                sol.value_valid = True
                self._solver_model.setSolution(sol)
            guard = active_guard()
            if guard is None:
                return super()._solve()
            # Pyomo sets HandleKeyboardInterrupt, which makes cancelSolve stop the run
            guard.attach(self._solver_model)
            try:
                guard.check()  # a signal before HiGHS started: do not start it
                return super()._solve()
            finally:
                guard.detach()

    logging.getLogger("pyomo.contrib.solver.solvers.highs").addFilter(_quiet_interrupt)
    if not persistent:
        return StartedHighs()
    # fixed variables stay columns (bounds lo = hi): fixing or releasing one changes two bounds
    # instead of rebuilding every row it is in; rows, objective and parameters never change
    opt = StartedHighs(treat_fixed_vars_as_params=False)
    _freeze_updates(opt, keep_vars=True)
    return opt


def _freeze_updates(opt: Any, keep_vars: bool) -> None:
    """Let ``opt``'s next solves skip Pyomo's scan of the model for changes, but for variable
    bounds and fixings where ``keep_vars``."""
    updates = opt.config.auto_updates
    updates.check_for_new_or_removed_constraints = False
    updates.check_for_new_or_removed_vars = False
    updates.check_for_new_or_removed_params = False
    updates.check_for_new_objective = False
    updates.update_constraints = False
    updates.update_vars = keep_vars
    updates.update_parameters = False
    updates.update_named_expressions = False
    updates.update_objective = False


def reusable_highs(model: Any | None = None) -> Any:
    """One HiGHS instance for a series of solves of one model that differ only in which
    variables are fixed, and to what (the starts' attempts): the model is loaded into HiGHS once
    (now, if ``model`` is given; else at the first solve), each later solve changes column
    bounds only. Pass it as ``solver`` to :func:`solve_model`, always with the same model; each
    run has its own options. Not for the main search: with the fixed variables as columns
    HiGHS's root LP can take far longer (docs/performance.md)."""
    opt = _highs(persistent=True)
    if model is not None:
        opt.set_instance(model)
    return opt


def solve_model(
    model: Any,
    settings: SolveSettings,
    log_path: Path | None = None,
    on_progress: Callable[[Progress], None] | None = None,
    start: Sequence[tuple[Any, float]] | None = None,
    solver: Any | None = None,
) -> SolveOutcome:
    """Solve ``model`` in place (values loaded when a solution exists); ``start`` pairs Pyomo
    variables with the values of a feasible solution HiGHS starts from; ``solver`` is one from
    :func:`reusable_highs` (a fresh instance otherwise)."""
    guard = active_guard()
    if guard is not None:
        guard.check()  # interrupted before: start no new solve (e.g. of the starting heuristic)
    opt = _highs() if solver is None else solver
    opt.start = start
    if not opt.available():
        raise RuntimeError("HiGHS (highspy) is not available")
    version = ".".join(map(str, opt.version()))
    import highspy

    # HiGHS keeps the thread pool of the first solve in a process; a later solve with another
    # thread count would be refused, so start from a fresh scheduler every time.
    highspy.Highs.resetGlobalScheduler(True)
    stream = LogStream(log_path, on_progress)
    options: dict[str, Any] = {**settings.options, "random_seed": settings.seed}
    loaded = getattr(opt, "_solver_model", None)
    ran_before = 0.0 if loaded is None else float(loaded.getRunTime())
    if loaded is not None:
        # a reused instance keeps the options of its last run: this run has HiGHS's defaults
        # and exactly the options below, which Pyomo sets on every run. Its run time
        # (``getRunTime``) adds up over runs, but the MIP's time limit counts from this run's
        # start (tested), so the limit is passed as it is.
        loaded.resetOptions()
    t0 = time.perf_counter()
    limit = settings.time_limit
    try:
        with guard.deferred() if guard is not None else contextlib.nullcontext():
            if loaded is None:
                # load now rather than inside Pyomo's solve, outside HiGHS's clock, so that the
                # limit counts the load too (6 s on altitude-range) and a solve ends on time
                opt.set_instance(model)
                if solver is None:  # a fresh instance: the model cannot have changed since
                    _freeze_updates(opt, keep_vars=False)
                if limit is not None:
                    limit = max(1.0, limit - (time.perf_counter() - t0))
            res = opt.solve(
                model,
                tee=[stream],
                time_limit=limit,
                rel_gap=settings.gap,
                threads=settings.threads,
                solver_options=options,
                load_solutions=False,
                raise_exception_on_nonoptimal_result=False,
            )
            outcome = _outcome(opt, model, res, settings, stream, version)
    finally:
        stream.close()
    outcome.seconds = time.perf_counter() - t0
    h = getattr(opt, "_solver_model", None)
    if h is not None:
        outcome.nonzeros = int(h.getNumNz())
        outcome.load_seconds = max(0.0, outcome.seconds - (float(h.getRunTime()) - ran_before))
    if outcome.has_solution:
        first = stream.first_incumbent
        outcome.first_plan_seconds = outcome.seconds if first is None else first - t0
    return outcome


def _float_option(options: dict[str, Any], name: str, default: float) -> float:
    """A numeric HiGHS option as asked for (validated at load time), else HiGHS's default."""
    value = options.get(name, default)
    return (
        float(value) if isinstance(value, int | float) and not isinstance(value, bool) else default
    )


def _outcome(
    opt: Any, model: Any, res: Any, settings: SolveSettings, stream: LogStream, version: str
) -> SolveOutcome:
    """Map Pyomo's results to a :class:`SolveOutcome` (see the module docstring)."""
    from pyomo.contrib.solver.common.results import SolutionStatus, TerminationCondition

    guard = active_guard()
    interrupted = guard is not None and guard.signum is not None
    term = res.termination_condition
    has = res.solution_status in (SolutionStatus.optimal, SolutionStatus.feasible)
    obj = _finite(res.incumbent_objective) if has else None
    bound = _finite(res.objective_bound)
    gap = relative_gap(obj, bound)
    status: Status
    converged = term == TerminationCondition.convergenceCriteriaSatisfied
    termination = "interrupted" if interrupted and not converged else str(term.name)
    if has:
        res.solution_loader.load_vars()
        abs_gap = _float_option(settings.options, "mip_abs_gap", HIGHS_ABS_GAP)
        within = gap is not None and (
            gap <= settings.gap * (1 + 1e-6) + 1e-12
            or abs((bound or 0.0) - (obj or 0.0)) <= abs_gap  # HiGHS's own second criterion
        )
        status = "optimal" if converged and (within or bound is None) else "feasible"
        worst = max_violation(opt, model)
        if worst is not None and worst[0] > VIOLATION_TOL:
            status, obj, gap = "error", None, None
            termination += f"; the returned point violates {worst[1]} by {worst[0]:.3g} (relative)"
    elif term in (
        TerminationCondition.provenInfeasible,
        TerminationCondition.infeasibleOrUnbounded,
    ):
        status = "infeasible"
    elif term == TerminationCondition.error:
        status = "error"
    else:
        status = "no_solution"
    return SolveOutcome(
        status, termination, obj, bound, gap, 0.0, stream.getvalue(), version, interrupted
    )


def max_violation(opt: Any, model: Any) -> tuple[float, str] | None:
    """Largest relative violation of a row, column bound or integrality by the values now in
    the Pyomo variables, with what it is; ``None`` if ``opt`` is not Pyomo's HiGHS interface.

    Uses HiGHS's copy of the unscaled model (rows as Pyomo passed them, fixed variables folded
    in) with the values the caller will report, so a bad solve, a loader bug or a numerically
    broken model all show up. Vectorised: a fraction of a second for 100k rows.
    """
    import highspy
    import numpy as np
    import pyomo.environ as pyo

    h = getattr(opt, "_solver_model", None)
    columns: dict[int, int] | None = getattr(opt, "_pyomo_var_to_solver_var_map", None)
    if h is None or not columns:
        return None
    lp = h.getLp()
    x = np.array(h.getSolution().col_value, dtype=float)
    if len(x) != lp.num_col_:
        x = np.zeros(lp.num_col_)
    names = [""] * lp.num_col_
    for v in model.component_data_objects(pyo.Var):
        j = columns.get(id(v))
        if j is not None:
            names[j] = v.name
            if v.value is not None:
                x[j] = float(v.value)
    a = lp.a_matrix_
    start, index = np.asarray(a.start_), np.asarray(a.index_, dtype=np.int64)
    value = np.asarray(a.value_, dtype=float)
    rowwise = a.format_ == highspy.MatrixFormat.kRowwise
    outer = np.repeat(np.arange(len(start) - 1), np.diff(start))
    rows, cols = (outer, index) if rowwise else (index, outer)
    terms = value * x[cols]
    activity = np.bincount(rows, weights=terms, minlength=lp.num_row_)
    size = np.zeros(lp.num_row_)
    np.maximum.at(size, rows, np.abs(terms))
    candidates: list[tuple[float, str]] = []

    def worst(lo: Any, hi: Any, at: Any, scale: Any, label: Callable[[int], str]) -> None:
        lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
        if len(at) == 0:
            return
        excess = np.maximum(np.maximum(lo - at, at - hi), 0.0)
        bound = np.where(at < lo, np.abs(lo), np.where(at > hi, np.abs(hi), 0.0))
        rel = excess / np.maximum(np.maximum(1.0, np.nan_to_num(bound, posinf=0.0)), scale)
        i = int(np.argmax(rel))
        candidates.append((float(rel[i]), label(i)))

    cons = getattr(opt, "_solver_con_to_pyomo_con_map", {})
    worst(
        lp.row_lower_,
        lp.row_upper_,
        activity,
        size,
        lambda i: f"row {cons[i].name}" if i in cons else f"row {i}",
    )
    worst(lp.col_lower_, lp.col_upper_, x, 0.0, lambda j: f"the bounds of {names[j] or j}")
    integer = np.array(
        [t == highspy.HighsVarType.kInteger for t in lp.integrality_], dtype=bool
    ).nonzero()[0]
    if len(integer):
        off = np.abs(x[integer] - np.round(x[integer]))
        k = int(np.argmax(off))
        candidates.append((float(off[k]), f"the integrality of {names[integer[k]] or integer[k]}"))
    return max(candidates, default=(0.0, "nothing"))


def _finite(x: float | None) -> float | None:
    """Infinite bounds (e.g. of an infeasible model) are reported as ``None`` (JSON has no inf)."""
    import math

    return x if x is not None and math.isfinite(x) else None


def relative_gap(objective: float | None, bound: float | None) -> float | None:
    """``|bound − objective| / |objective|`` (the paper's (31)); ``None`` when undefined."""
    if objective is None or bound is None:
        return None
    import math

    if not (math.isfinite(objective) and math.isfinite(bound)):
        return None
    if abs(objective) < 1e-10:
        return 0.0 if abs(bound - objective) < 1e-10 else None
    return abs(bound - objective) / abs(objective)
