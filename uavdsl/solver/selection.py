"""Which backend a solve gets when the caller names none: HiGHS, unless a :func:`use_backend`
block says otherwise (tests: a fake, or an instrumented HiGHS). Apart from the protocol
(:mod:`.backend`) because choosing names the HiGHS adapter, which implements the protocol."""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator
from contextvars import ContextVar

from uavdsl.solver.backend import SolverBackend
from uavdsl.solver.highs_backend import HighsBackend

BackendFactory = Callable[[bool], SolverBackend]
"""``factory(persistent)``: a new backend (see :meth:`SolverBackend.load` for ``persistent``)."""

_factory: ContextVar[BackendFactory | None] = ContextVar("uavdsl_solver_backend", default=None)


def new_backend(persistent: bool = False) -> SolverBackend:
    """A new backend from the :func:`use_backend` in force, else HiGHS."""
    factory = _factory.get()
    if factory is not None:
        return factory(persistent)
    return HighsBackend(persistent)


@contextlib.contextmanager
def use_backend(factory: BackendFactory) -> Iterator[None]:
    """Every solve inside the block that is given no backend gets one from ``factory``."""
    token = _factory.set(factory)
    try:
        yield
    finally:
        _factory.reset(token)
