"""The seam between the solve loop and a MIP solver: :class:`SolverBackend`.

:func:`uavdsl.solver.highs.solve_model` (time limits, status mapping, checks of the returned
point, the live log) talks to a solver only through this protocol. The HiGHS adapter is
:class:`uavdsl.solver.highs_backend.HighsBackend`, the one place that knows Pyomo's HiGHS
interface (private attributes included); :class:`uavdsl.solver.fake.FakeBackend` stands in for
it in tests.

One run of a backend: :meth:`~SolverBackend.load` the model (once; the loop times it against
the limit), :meth:`~SolverBackend.set_start`, :meth:`~SolverBackend.run` with a
:class:`RunRequest` (limits, options, the log sink and the interrupt guard: the run's context,
never module state), read the :class:`RunResult`, :meth:`~SolverBackend.load_solution` into the
model's variables, :meth:`~SolverBackend.max_violation` of that point,
:meth:`~SolverBackend.stats`. :meth:`~SolverBackend.interrupt` may come from a signal handler
at any time during :meth:`~SolverBackend.run`.

Which backend a solve gets when the caller names none: :mod:`uavdsl.solver.selection`.
"""

from __future__ import annotations

import enum
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

from uavdsl.solver.interrupts import InterruptGuard


class Termination(enum.Enum):
    """Why a run ended, as far as the solve loop cares."""

    CONVERGED = "converged"
    """The solver reports its stopping criteria (gap) met."""
    INFEASIBLE = "infeasible"
    """Proven infeasible (or infeasible or unbounded)."""
    ERROR = "error"
    """The solver failed."""
    OTHER = "other"
    """Anything else: a limit, an interrupt, unknown."""


class LogSink(Protocol):
    """Where a run writes the solver's log as it comes (e.g. a ``LogStream``)."""

    def write(self, s: str, /) -> int: ...

    def flush(self) -> None: ...


@dataclass(frozen=True)
class RunRequest:
    """What one run is asked to do, and its context."""

    time_limit: float | None = None
    """Seconds of this run (``None``: no limit)."""
    rel_gap: float = 1e-4
    threads: int | None = None
    options: Mapping[str, Any] = field(default_factory=dict)
    """Solver options of this run, exactly: none of an earlier run carries over."""
    log: LogSink | None = None
    guard: InterruptGuard | None = None
    """The run happens inside ``guard.running(backend)``: a signal stops it, keeping its
    incumbent, and one recorded before keeps it from starting (:class:`Interrupted`)."""


@dataclass(frozen=True)
class RunResult:
    termination: Termination
    reason: str
    """The solver's own name for how the run ended (reported as the termination), e.g.
    ``convergenceCriteriaSatisfied`` or ``maxTimeLimit``."""
    has_solution: bool
    """A feasible point is there to :meth:`SolverBackend.load_solution`."""
    objective: float | None = None
    """Of that point."""
    bound: float | None = None
    """The dual bound (may be infinite)."""


@dataclass(frozen=True)
class RunStats:
    nonzeros: int
    """Of the matrix the solver holds."""
    run_seconds: float
    """Seconds the solver ran, summed over this instance's runs."""


class SolverBackend(Protocol):
    """One solver instance for one model (see the module docstring for a run's order)."""

    def available(self) -> bool: ...

    def version(self) -> str:
        """E.g. ``1.16.1``."""
        ...

    @property
    def loaded(self) -> bool:
        """The model was handed to the solver (:meth:`load`)."""
        ...

    def load(self, model: Any) -> None:
        """Hand ``model`` (a Pyomo model) to the solver. A backend from
        ``new_backend(persistent=False)`` solves it as it is now; a persistent one follows later
        changes of variable bounds and fixings (no other changes)."""
        ...

    def set_start(self, start: Sequence[tuple[Any, float]] | None) -> None:
        """Pairs of Pyomo variables and the values of a feasible solution the next runs start
        from (``None``: none); variables not named start at 0."""
        ...

    def run(self, model: Any, request: RunRequest) -> RunResult:
        """Solve the loaded ``model`` as ``request`` asks; the solver's log goes to
        ``request.log``. Values are not loaded into the model (:meth:`load_solution`)."""
        ...

    def load_solution(self, model: Any) -> None:
        """Load the last run's point into ``model``'s variables."""
        ...

    def max_violation(self, model: Any) -> tuple[float, str] | None:
        """Largest relative violation of a row, bound or integrality of the solver's copy of
        the model by the values now in ``model``'s variables, with what it is; ``None`` when
        the backend cannot tell."""
        ...

    def stats(self) -> RunStats | None:
        """``None`` before :meth:`load`."""
        ...

    def interrupt(self) -> None:
        """Ask a running :meth:`run` to stop soon, keeping its incumbent (signal-safe)."""
        ...
