"""A :class:`~uavdsl.solver.backend.SolverBackend` that solves nothing, for tests of the solve
loop: every run returns a given :class:`~uavdsl.solver.backend.RunResult` and writes a given log,
and the backend records what it was asked.

Give it to :func:`uavdsl.solver.highs.solve_model` as ``solver``, or to every solve of a block
with ``use_backend(lambda persistent: fake)`` (:func:`uavdsl.solver.selection.use_backend`).
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Sequence
from typing import Any

from uavdsl.solver.backend import RunRequest, RunResult, RunStats, SolverBackend, Termination

#: A run that proves optimality of objective 1.
OPTIMAL = RunResult(Termination.CONVERGED, "convergenceCriteriaSatisfied", True, 1.0, 1.0)


class FakeBackend:
    def __init__(
        self,
        result: RunResult = OPTIMAL,
        log: str = "",
        version: str = "9.8.7",
        on_run: Callable[[FakeBackend, RunRequest], None] | None = None,
    ) -> None:
        self.result = result
        self.log = log
        """Written to the run's log sink, in one piece."""
        self.on_run = on_run
        """Called during each run, as the solver would run (inside the guard's ``running``)."""
        self._version = version
        self.model: Any = None
        """The model :meth:`load` got."""
        self.loads = 0
        self.start: Sequence[tuple[Any, float]] | None = None
        self.requests: list[RunRequest] = []
        self.solutions_loaded = 0
        self.interrupts = 0
        self.violation: tuple[float, str] | None = (0.0, "nothing")
        """What :meth:`max_violation` reports."""
        self.nonzeros = 0
        self.run_seconds = 0.0
        """Reported by :meth:`stats` as the seconds the solver ran."""

    def available(self) -> bool:
        return True

    def version(self) -> str:
        return self._version

    @property
    def loaded(self) -> bool:
        return self.model is not None

    def load(self, model: Any) -> None:
        self.model = model
        self.loads += 1

    def set_start(self, start: Sequence[tuple[Any, float]] | None) -> None:
        self.start = start

    def run(self, model: Any, request: RunRequest) -> RunResult:
        if model is not self.model:
            raise RuntimeError("the fake backend runs only the model it was loaded with")
        self.requests.append(request)
        guard = request.guard
        with guard.running(self) if guard is not None else contextlib.nullcontext():
            if self.on_run is not None:
                self.on_run(self, request)
            if request.log is not None:
                request.log.write(self.log)
        return self.result

    def load_solution(self, model: Any) -> None:
        self.solutions_loaded += 1

    def max_violation(self, model: Any) -> tuple[float, str] | None:
        return self.violation

    def stats(self) -> RunStats | None:
        return None if self.model is None else RunStats(self.nonzeros, self.run_seconds)

    def interrupt(self) -> None:
        self.interrupts += 1


def _conforms(fake: FakeBackend) -> SolverBackend:
    return fake  # mypy: the fake implements the protocol
