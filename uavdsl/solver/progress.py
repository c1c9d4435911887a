"""Live solver progress on the terminal (elapsed time, incumbent, bound, gap).

Pyomo captures file descriptors 1 and 2 while HiGHS runs (its log goes to ``solver.log``), so
the display writes to a duplicate of the original stderr descriptor taken before the solve.
If that stream goes away (``uavdsl solve … 2>&1 | head -1``), the display stops and the solve
goes on: progress is never worth a result.
"""

from __future__ import annotations

import contextlib
import os
import sys
import time
from types import TracebackType
from typing import Any

from rich.console import Console
from rich.live import Live
from rich.text import Text

from uavdsl.solver.highs import Progress


class ProgressDisplay:
    """Context manager: a one-line live status on a TTY, a line per new incumbent otherwise."""

    def __init__(self, enabled: bool = True, name: str = "") -> None:
        self.enabled = enabled
        self.name = name
        self._live: Live | None = None
        self._stream: Any = None
        self._last_incumbent: float | None = None
        self._last_print = 0.0
        self._progress: Progress | None = None

    def __enter__(self) -> ProgressDisplay:
        if not self.enabled:
            return self
        try:
            fd = os.dup(sys.stderr.fileno())
            self._stream = os.fdopen(fd, "w", buffering=1, encoding="utf-8")
        except (AttributeError, OSError, ValueError):  # no real stderr (notebook, test runner)
            self._stream = None
            return self
        console = Console(file=self._stream, highlight=False)
        if console.is_terminal:
            self._live = Live(
                self._render(None), console=console, refresh_per_second=4, transient=True
            )
            self._live.start()
        return self

    def _render(self, p: Progress | None) -> Text:
        if p is None:
            return Text(f"solving {self.name} …")
        inc = (
            "-" if p.incumbent is None or abs(p.incumbent) == float("inf") else f"{p.incumbent:.6g}"
        )
        bnd = "-" if p.bound is None or abs(p.bound) == float("inf") else f"{p.bound:.6g}"
        nodes = "" if p.nodes is None else f"  nodes {p.nodes}"
        score = "" if p.score_ceiling is None else f"  score ≤ {p.score_ceiling:g}"
        return Text(
            f"solving {self.name}: {p.elapsed:6.1f} s  {p.phase}  incumbent {inc}  bound {bnd}  "
            f"gap {p.gap or '-'}{nodes}{score}"
        )

    def update(self, p: Progress) -> None:
        if not self.enabled:
            return
        self._progress = p
        if self._live is not None:
            self._live.update(self._render(p))
            return
        now = time.monotonic()
        if p.incumbent != self._last_incumbent or now - self._last_print > 10:
            self._last_incumbent = p.incumbent
            self._last_print = now
            if self._stream is not None:
                try:
                    print(self._render(p).plain, file=self._stream)
                except OSError:  # a closed pipe: no more progress, the solve goes on
                    self._close_stream()

    def _close_stream(self) -> None:
        stream, self._stream = self._stream, None
        if stream is not None:
            with contextlib.suppress(OSError):
                stream.close()

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if self._live is not None:
            with contextlib.suppress(OSError):
                self._live.stop()
        self._close_stream()
