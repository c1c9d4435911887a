"""The HiGHS adapter: :class:`HighsBackend`, a :class:`~uavdsl.solver.backend.SolverBackend` on
Pyomo's ``pyomo.contrib.solver`` HiGHS interface.

Pyomo offers no public way to hand HiGHS a complete starting solution right before it runs, to
reach the ``highspy.Highs`` it holds, or to map Pyomo variables and constraints to HiGHS's
columns and rows. This module is the only one in uavdsl that uses Pyomo's private attributes
for that (``_solve``, ``_solver_model``, ``_pyomo_var_to_solver_var_map``,
``_solver_con_to_pyomo_con_map``), so a Pyomo release that renames them breaks this file only;
the start is then skipped and :meth:`HighsBackend.max_violation` cannot tell (``None``).
"""

from __future__ import annotations

import contextlib
import functools
import logging
from collections.abc import Callable, Iterator, Sequence
from typing import Any

from uavdsl.solver.backend import RunRequest, RunResult, RunStats, Termination


def _quiet_interrupt(record: logging.LogRecord) -> bool:
    """Pyomo warns about HiGHS's ``kInterrupt`` status, which we asked for."""
    return "kInterrupt" not in record.getMessage()


@functools.cache
def _interface() -> type[Any]:
    """Pyomo's HiGHS interface with a hook around HiGHS's run: after Pyomo's last model update
    (which may reset HiGHS's solution), right before HiGHS starts."""
    from pyomo.contrib.solver.solvers.highs import Highs

    class HookedHighs(Highs):  # type: ignore[misc]
        around_run: Callable[[], contextlib.AbstractContextManager[None]] | None = None

        def _solve(self) -> Any:
            if self.around_run is None:
                return super()._solve()
            with self.around_run():
                return super()._solve()

    logging.getLogger("pyomo.contrib.solver.solvers.highs").addFilter(_quiet_interrupt)
    return HookedHighs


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


def run_result(res: Any) -> RunResult:
    """Pyomo's results of a run as a :class:`RunResult` (no values loaded)."""
    from pyomo.contrib.solver.common.results import SolutionStatus, TerminationCondition

    term = res.termination_condition
    termination = Termination.OTHER
    if term == TerminationCondition.convergenceCriteriaSatisfied:
        termination = Termination.CONVERGED
    elif term in (
        TerminationCondition.provenInfeasible,
        TerminationCondition.infeasibleOrUnbounded,
    ):
        termination = Termination.INFEASIBLE
    elif term == TerminationCondition.error:
        termination = Termination.ERROR
    has = res.solution_status in (SolutionStatus.optimal, SolutionStatus.feasible)
    return RunResult(termination, str(term.name), has, res.incumbent_objective, res.objective_bound)


class HighsBackend:
    """HiGHS through Pyomo. ``persistent``: for a series of solves of one model that differ only
    in which variables are fixed, and to what (the starts' attempts): the model is loaded into
    HiGHS once, each later run changes column bounds only (fixed variables stay columns, lo =
    hi: fixing or releasing one changes two bounds instead of rebuilding every row it is in).
    Not for the main search: with the fixed variables as columns HiGHS's root LP can take far
    longer (docs/performance.md). Otherwise the model is solved as it was when loaded, with
    fixed variables folded into the rows."""

    def __init__(self, persistent: bool = False) -> None:
        self.persistent = persistent
        cls = _interface()
        self._opt: Any = cls(treat_fixed_vars_as_params=False) if persistent else cls()
        if persistent:  # rows, objective and parameters never change
            _freeze_updates(self._opt, keep_vars=True)
        self._start: Sequence[tuple[Any, float]] | None = None
        self._guard: Any = None
        self._results: Any = None

    @property
    def highs(self) -> Any:
        """The ``highspy.Highs`` holding the loaded model (``None`` before :meth:`load`)."""
        return getattr(self._opt, "_solver_model", None)

    def available(self) -> bool:
        return bool(self._opt.available())

    def version(self) -> str:
        return ".".join(map(str, self._opt.version()))

    @property
    def loaded(self) -> bool:
        return self.highs is not None

    def load(self, model: Any) -> None:
        self._opt.set_instance(model)
        if not self.persistent:  # solved once, as loaded: nothing can have changed
            _freeze_updates(self._opt, keep_vars=False)

    def set_start(self, start: Sequence[tuple[Any, float]] | None) -> None:
        self._start = start

    def run(self, model: Any, request: RunRequest) -> RunResult:
        import highspy

        # HiGHS keeps the thread pool of the first solve in a process; a later solve with
        # another thread count would be refused, so start from a fresh scheduler every time.
        highspy.Highs.resetGlobalScheduler(True)
        h = self.highs
        if h is not None:
            # a reused instance keeps the options of its last run: this run has HiGHS's
            # defaults and exactly the request's options, which Pyomo sets on every run. Its
            # run time (``getRunTime``) adds up over runs, but the MIP's time limit counts from
            # this run's start (tested), so the limit is passed as it is.
            h.resetOptions()
        self._guard = request.guard
        # the hook only while running: no cycle keeps a dropped instance (and HiGHS's copy of
        # the model) alive until the garbage collector runs
        self._opt.around_run = self._around_run
        try:
            res = self._opt.solve(
                model,
                tee=[request.log] if request.log is not None else False,
                time_limit=request.time_limit,
                rel_gap=request.rel_gap,
                threads=request.threads,
                solver_options=dict(request.options),
                load_solutions=False,
                raise_exception_on_nonoptimal_result=False,
            )
        finally:
            self._opt.around_run = None
            self._guard = None
        self._results = res
        return run_result(res)

    @contextlib.contextmanager
    def _around_run(self) -> Iterator[None]:
        """Hand HiGHS the start (via the interface's column map; skipped if a future Pyomo
        renames it), then let it run under the request's guard."""
        import highspy

        columns: dict[int, int] | None = getattr(self._opt, "_pyomo_var_to_solver_var_map", None)
        h = self.highs
        if self._start and columns and h is not None:
            by_id = {id(v): x for v, x in self._start}
            sol = highspy.HighsSolution()
            order = sorted(columns, key=columns.__getitem__)
            sol.col_value = [by_id.get(vid, 0.0) for vid in order]
            sol.value_valid = True
            h.setSolution(sol)
        guard = self._guard
        # Pyomo sets HandleKeyboardInterrupt, which makes cancelSolve stop the run
        with guard.running(self) if guard is not None else contextlib.nullcontext():
            yield

    def load_solution(self, model: Any) -> None:
        if self._results is None:
            raise RuntimeError("no run to load a solution from")
        self._results.solution_loader.load_vars()

    def stats(self) -> RunStats | None:
        h = self.highs
        if h is None:
            return None
        return RunStats(int(h.getNumNz()), float(h.getRunTime()))

    def interrupt(self) -> None:
        h = self.highs
        if h is not None:
            h.cancelSolve()

    def max_violation(self, model: Any) -> tuple[float, str] | None:
        """Largest relative violation of a row, column bound or integrality by the values now
        in the Pyomo variables, with what it is; ``None`` before a load (or if Pyomo renamed its
        column map).

        Uses HiGHS's copy of the unscaled model (rows as Pyomo passed them, fixed variables
        folded in) with the values the caller will report, so a bad solve, a loader bug or a
        numerically broken model all show up. Vectorised: a fraction of a second for 100k rows.
        """
        import highspy
        import numpy as np
        import pyomo.environ as pyo

        h = self.highs
        columns: dict[int, int] | None = getattr(self._opt, "_pyomo_var_to_solver_var_map", None)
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

        cons = getattr(self._opt, "_solver_con_to_pyomo_con_map", {})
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
            candidates.append(
                (float(off[k]), f"the integrality of {names[integer[k]] or integer[k]}")
            )
        return max(candidates, default=(0.0, "nothing"))
