"""Solve a built model with HiGHS through Pyomo's ``pyomo.contrib.solver`` interface.

The adapter maps the outcome itself rather than trusting one flag: Pyomo reports HiGHS's
solution limit as ``unknown`` and may report a run stopped by a limit as converged. We therefore
decide from (solution present?, termination, gap) as follows:

* a solution, the solver reports convergence and the gap is within the tolerance (relative, or
  HiGHS's absolute 1e-6) → ``optimal``
* a solution otherwise → ``feasible`` (best incumbent kept with its bound and gap)
* no solution and proven infeasible → ``infeasible``
* no solution otherwise (limits) → ``no_solution``; solver failures → ``error``
"""

from __future__ import annotations

import io
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

from uavdsl.results.solution import Status

#: HiGHS's default ``mip_abs_gap``: it also stops when the absolute gap falls below this.
HIGHS_ABS_GAP = 1e-6


@dataclass(frozen=True)
class SolveSettings:
    """What the user asked of the solver (YAML ``solver`` section, overridden by CLI flags)."""

    time_limit: float | None = None
    gap: float = 1e-4
    threads: int | None = None
    seed: int = 0
    options: dict[str, Any] = field(default_factory=dict)
    start: str = "routes"

    def as_dict(self) -> dict[str, Any]:
        return {
            "time_limit": self.time_limit,
            "gap": self.gap,
            "threads": self.threads,
            "seed": self.seed,
            "start": self.start,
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

    @property
    def has_solution(self) -> bool:
        return self.status in ("optimal", "feasible")


class LogStream(io.TextIOBase):
    """A text stream that keeps the HiGHS log, copies it to a file and parses progress."""

    def __init__(self, path: Path | None, on_progress: Callable[[Progress], None] | None) -> None:
        self.buffer_ = io.StringIO()
        self.file: TextIO | None = path.open("w", encoding="utf-8") if path else None
        self.progress = Progress()
        self.on_progress = on_progress
        self._partial = ""

    def writable(self) -> bool:
        return True

    def write(self, s: str) -> int:
        self.buffer_.write(s)
        if self.file:
            self.file.write(s)
            self.file.flush()
        self._partial += s
        *lines, self._partial = self._partial.split("\n")
        for line in lines:
            if parse_progress(line, self.progress) and self.on_progress:
                self.on_progress(self.progress)
        return len(s)

    def flush(self) -> None:
        if self.file:
            self.file.flush()

    def close(self) -> None:
        if self.file:
            self.file.close()
            self.file = None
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


def _highs(start: Sequence[tuple[Any, float]] | None) -> Any:
    """Pyomo's HiGHS interface, handing HiGHS a starting solution right before it runs.

    The start must be set after Pyomo's last model update (an update may reset HiGHS's
    solution), hence the hook in ``_solve``; it uses the interface's column map, and is skipped
    if a future Pyomo renames it.
    """
    import highspy
    from pyomo.contrib.solver.solvers.highs import Highs

    class StartedHighs(Highs):  # type: ignore[misc]
        def _solve(self) -> Any:
            columns = getattr(self, "_pyomo_var_to_solver_var_map", None)
            if start and columns:
                by_id = {id(v): x for v, x in start}
                sol = highspy.HighsSolution()
                sol.col_value = [by_id.get(vid, 0.0) for vid in sorted(columns, key=columns.get)]
                sol.value_valid = True
                self._solver_model.setSolution(sol)
            return super()._solve()

    return StartedHighs()


def solve_model(
    model: Any,
    settings: SolveSettings,
    log_path: Path | None = None,
    on_progress: Callable[[Progress], None] | None = None,
    start: Sequence[tuple[Any, float]] | None = None,
) -> SolveOutcome:
    """Solve ``model`` in place (values loaded when a solution exists); ``start`` pairs Pyomo
    variables with the values of a feasible solution HiGHS starts from."""
    from pyomo.contrib.solver.common.results import SolutionStatus, TerminationCondition

    opt = _highs(start)
    if not opt.available():
        raise RuntimeError("HiGHS (highspy) is not available")
    version = ".".join(map(str, opt.version()))
    import highspy

    # HiGHS keeps the thread pool of the first solve in a process; a later solve with another
    # thread count would be refused, so start from a fresh scheduler every time.
    highspy.Highs.resetGlobalScheduler(True)
    stream = LogStream(log_path, on_progress)
    options: dict[str, Any] = {**settings.options, "random_seed": settings.seed}
    t0 = time.perf_counter()
    try:
        res = opt.solve(
            model,
            tee=[stream],
            time_limit=settings.time_limit,
            rel_gap=settings.gap,
            threads=settings.threads,
            solver_options=options,
            load_solutions=False,
            raise_exception_on_nonoptimal_result=False,
        )
    except BaseException:
        stream.close()
        raise
    finally:
        seconds = time.perf_counter() - t0
    term = res.termination_condition
    has = res.solution_status in (SolutionStatus.optimal, SolutionStatus.feasible)
    obj = _finite(res.incumbent_objective) if has else None
    bound = _finite(res.objective_bound)
    gap = relative_gap(obj, bound)
    status: Status
    if has:
        res.solution_loader.load_vars()
        converged = term == TerminationCondition.convergenceCriteriaSatisfied
        within = gap is not None and (
            gap <= settings.gap * (1 + 1e-6) + 1e-12
            or abs((bound or 0.0) - (obj or 0.0)) <= HIGHS_ABS_GAP  # HiGHS's own second criterion
        )
        status = "optimal" if converged and (within or bound is None) else "feasible"
    elif term in (
        TerminationCondition.provenInfeasible,
        TerminationCondition.infeasibleOrUnbounded,
    ):
        status = "infeasible"
    elif term == TerminationCondition.error:
        status = "error"
    else:
        status = "no_solution"
    log = stream.getvalue()
    stream.close()
    return SolveOutcome(status, str(term.name), obj, bound, gap, seconds, log, version)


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
