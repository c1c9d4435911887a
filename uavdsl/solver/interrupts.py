"""SIGINT/SIGTERM as a clean stop: :class:`InterruptGuard` and :class:`Interrupted`.

The guard is context, not module state: ``with InterruptGuard() as guard:`` installs the signal
handlers for the block's lifetime and makes ``guard`` the one in force for the code run inside
it (:func:`current_guard`, a :class:`~contextvars.ContextVar`; a nested guard shadows the outer
one until it exits). A solve takes its guard explicitly
(:func:`uavdsl.solver.highs.solve_model`'s ``guard``) or the one in force, and hands it to its
backend (:class:`uavdsl.solver.backend.RunRequest`), which runs the solver inside
:meth:`InterruptGuard.running`.
"""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator
from contextvars import ContextVar, Token
from types import FrameType, TracebackType
from typing import Any, Protocol


class Interrupted(BaseException):
    """SIGINT or SIGTERM arrived (``signum``); the CLI exits with 128 + ``signum``.

    A ``BaseException`` like ``KeyboardInterrupt``, so no ``except Exception`` on the way (in a
    plugin, Pyomo, pydantic) turns it into some other error.
    """

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


class Stoppable(Protocol):
    """A running solve that a signal handler may ask to stop."""

    def interrupt(self) -> None:
        """Ask the run to stop at its next check, keeping its incumbent; safe to call from a
        signal handler (it only sets a flag)."""


_current: ContextVar[InterruptGuard | None] = ContextVar("uavdsl_interrupt_guard", default=None)


def current_guard() -> InterruptGuard | None:
    """The :class:`InterruptGuard` in force in this context (the innermost entered), if any."""
    return _current.get()


class InterruptGuard:
    """Context manager turning SIGINT/SIGTERM into a clean stop.

    While a solver runs inside :meth:`running`, a signal only asks it to stop
    (:meth:`Stoppable.interrupt`: HiGHS's interrupt callback ends the run and keeps the
    incumbent); inside :meth:`deferred` it is only recorded (``signum``) for the caller to act
    on; elsewhere it raises :class:`Interrupted` at once. A solve refuses to start once a signal
    was recorded, so a starting heuristic of many small solves stops at the next one. Handlers
    are installed only in the main thread (Python allows no other); the previous ones are
    restored on exit.
    """

    def __init__(self) -> None:
        self.signum: int | None = None
        """The first signal recorded (``None``: none yet)."""
        self._signalled = threading.Event()
        self._running: Stoppable | None = None
        self._defer = 0
        self._previous: dict[int, Any] = {}
        self._token: Token[InterruptGuard | None] | None = None

    def __enter__(self) -> InterruptGuard:
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGINT, signal.SIGTERM):
                self._previous[sig] = signal.signal(sig, self._handle)
        self._token = _current.set(self)
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if self._token is not None:
            _current.reset(self._token)
            self._token = None
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)
        self._previous.clear()

    def _handle(self, signum: int, frame: FrameType | None) -> None:
        if self.signum is None:
            self.signum = signum
        self._signalled.set()
        running = self._running
        if running is not None:
            running.interrupt()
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

    def wait(self, timeout: float | None = None) -> bool:
        """Block until a signal was recorded (``True``) or ``timeout`` seconds passed."""
        return self._signalled.wait(timeout)

    def attach(self, solver: Stoppable) -> None:
        """``solver`` is about to run: a signal stops it (at once if one was recorded)."""
        self._running = solver
        if self.signum is not None:
            solver.interrupt()

    def detach(self) -> None:
        self._running = None

    @contextlib.contextmanager
    def running(self, solver: Stoppable) -> Iterator[None]:
        """``solver`` runs inside the block: a signal asks it to stop instead of raising. A
        signal recorded before raises :class:`Interrupted` here: the run does not start."""
        self.attach(solver)
        try:
            self.check()
            yield
        finally:
            self.detach()
