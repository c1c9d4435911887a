"""``trajectory.csv`` against ``solution.json``: the table a solve hands out must say what the
solution says.

A plotting tool or a ground station reads the table, not the JSON; a row dropped, repeated or
edited there would fly a plan nobody verified. The expected header, rows and text come from the
table's one definition (:mod:`uavdsl.results.table`), which the writer uses too, never from a
copy of it, so the check cannot drift from what ``uavdsl solve`` writes. The file is read only
through :func:`uavdsl.safe_read.read_text_limited` (regular files, bounded relative to the
solution): a FIFO or a device named ``trajectory.csv`` is an error, never a hang.
"""

from __future__ import annotations

import bisect
import csv
import io
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from uavdsl.results.files import read_bounded_text, read_solution
from uavdsl.results.report import CSV_ABS_TOL, CSV_REL_TOL, VerifyReport, Violation
from uavdsl.results.table import (
    misfit,
    plugin_columns,
    series_grid,
    trajectory_csv,
    trajectory_header,
    trajectory_rows,
)
from uavdsl.verify.engine import verify_solution

if TYPE_CHECKING:
    from uavdsl.contract.registry import Registry
    from uavdsl.mission.loaded import LoadedMission
    from uavdsl.results.solution import Solution

#: The check's name in the report.
CHECK = "trajectory.csv"
#: Slack of the size cap beyond twice the bytes the writer produces (a re-saved table may
#: quote or use CRLF; anything far larger is not this solution's table).
CAP_SLACK = 64 * 2**10


def verify_result(
    path: Path,
    mission: LoadedMission | None = None,
    registry: Registry | None = None,
    max_bytes: int | None = None,
) -> VerifyReport:
    """``uavdsl verify PATH``: the solution (``PATH/solution.json`` or the file ``PATH``), then
    the ``trajectory.csv`` beside it when ``PATH`` is a result folder or its ``solution.json``.

    Raises :class:`~uavdsl.results.files.SolutionReadError` when either file cannot be read
    (before any replay, so an unreadable table costs no verification time)."""
    sol = read_solution(path, max_bytes)
    table = trajectory_beside(path)
    unfit = None if table is None else misfit(sol)
    text = None if table is None or unfit is not None else read_trajectory(table, sol)
    report = verify_solution(sol, mission, registry)
    if text is not None:
        check_trajectory(text, sol, report)
    elif unfit is not None:
        report.skipped[CHECK] = f"not compared: {unfit}"
    elif path.is_dir():
        report.skipped[CHECK] = "the folder holds none"
    return report


def trajectory_beside(path: Path) -> Path | None:
    """The ``trajectory.csv`` that belongs to the solution at ``path``: in the folder ``path``,
    or beside a file named ``solution.json``; ``None`` when there is none (a link counts, even a
    dangling one: it names a table that should be there)."""
    if path.is_dir():
        folder = path
    elif path.name == "solution.json":
        folder = path.parent
    else:
        return None
    table = folder / "trajectory.csv"
    return table if os.path.lexists(table) else None


def size_cap(solution: Solution) -> int:
    """Most bytes the table of ``solution`` may have: twice what the writer makes, plus slack."""
    return 2 * len(trajectory_csv(solution).encode("utf-8")) + CAP_SLACK


def read_trajectory(path: Path, solution: Solution) -> str:
    """The text of ``path``, bounded by :func:`size_cap`; an unreadable, special or oversized
    file is a :class:`~uavdsl.results.files.SolutionReadError` (the CLI: a message, exit 2)."""
    return read_bounded_text(path, size_cap(solution), "the trajectory table of this solution")


def check_trajectory(text: str, solution: Solution, report: VerifyReport) -> None:
    """Compare the table ``text`` with the one the writer makes of ``solution`` (which must
    fit, :func:`misfit`); add the rows checked and every mismatch to ``report``."""
    expected = [(r.uav, r.step, r.cells) for r in trajectory_rows(solution)]
    report.checks[CHECK] = report.checks.get(CHECK, 0) + len(expected)
    if text == trajectory_csv(solution):
        return  # byte for byte what the writer makes: nothing to diagnose
    report.violations += _Comparison(solution, expected).run(text)


# --- the comparison --------------------------------------------------------------------------


Key = tuple[str, int | str]
"""A row's identity: (UAV id, fine step); ``(uav, "line N")`` for a time on no fine step."""


@dataclass
class _Mismatch:
    """The worst difference in one UAV's column, and how many rows differ."""

    rows: int = 0
    worst: float = -1.0
    step: int = 0
    message: str = ""


@dataclass
class _Comparison:
    solution: Solution
    expected: list[tuple[str, int, list[Any]]]
    header: list[str] = field(init=False)
    times: dict[str, list[float]] = field(init=False)
    steps: dict[str, tuple[dict[float, int], list[tuple[float, int]]]] = field(init=False)
    """Per UAV: time → fine step (first of equal times), and (time, step) sorted by time."""
    out: list[Violation] = field(default_factory=list)
    differ: dict[tuple[str, str], _Mismatch] = field(default_factory=dict)
    skipped: set[str] = field(default_factory=set)
    """Columns not compared: coarse plugin series a writer before issue 18 left empty."""

    def __post_init__(self) -> None:
        self.header = trajectory_header(self.solution)
        self.times = {u.id: u.t for u in self.solution.uavs}
        self.steps = {}
        for uav, t in self.times.items():
            exact: dict[float, int] = {}
            for step, hours in enumerate(t):
                exact.setdefault(hours, step)
            finite = sorted((h, step) for h, step in exact.items() if math.isfinite(h))
            self.steps.setdefault(uav, (exact, finite))

    # --- findings --------------------------------------------------------------------------
    def hours(self, uav: str, step: int) -> float | None:
        t = self.times.get(uav, [])
        return t[step] if 0 <= step < len(t) and math.isfinite(t[step]) else None

    def fail(self, uav: str | None, hours: float | None, msg: str, excess: float) -> None:
        amount = excess if math.isfinite(excess) else 1.0
        self.out.append(Violation(CHECK, uav, hours, msg, max(amount, 0.0)))

    # --- the steps -------------------------------------------------------------------------
    def run(self, text: str) -> list[Violation]:
        try:
            rows = list(csv.reader(io.StringIO(text, newline="")))
        except csv.Error as exc:
            self.fail(None, None, f"not a table the writer makes: {exc}", 1.0)
            return self.out
        if not rows or rows[0] != self.header:
            self.header_mismatch(rows[0] if rows else [])
            return self.out
        body = rows[1:]
        if len(body) != len(self.expected):
            n, m = len(body), len(self.expected)
            msg = f"{n} data rows, solution.json gives {m} (one per UAV and fine step)"
            self.fail(None, None, msg, abs(n - m))
        self.skipped = _left_empty(self.solution, self.header, body)
        want: list[Key] = [(uav, step) for uav, step, _ in self.expected]
        have = [self.key(row, i) for i, row in enumerate(body, start=2)]
        known = set(want)
        i0 = j0 = 0
        for i, j in [*_align(want, have), (len(want), len(have))]:
            # between two rows in step: pair what is left on both sides, the rest is missing
            # from the table or extra in it
            n = min(i - i0, j - j0)
            for a, b in zip(range(i0, i0 + n), range(j0, j0 + n), strict=True):
                self.compare(self.expected[a], body[b], b + 2)
            if i > i0 + n:
                self.missing(i0 + n, i)
            if j > j0 + n:
                self.extra(have[j0 + n : j], known)
            if i < len(want):
                self.compare(self.expected[i], body[j], j + 2)
            i0, j0 = i + 1, j + 1
        for (uav, _column), d in self.differ.items():
            of = len(self.times.get(uav, ()))
            msg = f"{d.message} (differs on {d.rows} of {of} rows of {uav})"
            self.fail(uav, self.hours(uav, d.step), msg, d.worst)
        return self.out

    def header_mismatch(self, header: Sequence[str]) -> None:
        """One violation naming what is missing, extra or out of order; rows are not compared
        (a column's meaning is its name)."""
        missing = [c for c in self.header if c not in header]
        extra = [c for c in header if c not in self.header]
        parts = [f"missing {', '.join(missing)}"] if missing else []
        parts += [f"not written by uavdsl: {', '.join(extra)}"] if extra else []
        if not parts:
            parts = ["the columns are out of order"]
        msg = f"header differs from the writer's ({'; '.join(parts)})"
        self.fail(None, None, msg, max(len(missing) + len(extra), 1))

    def key(self, row: list[str], line: int) -> Key:
        """The row's (UAV, fine step), from its ``uav`` and ``t_h`` cells: the step whose time
        the cell gives (exactly, or within the printing tolerance)."""
        uav = row[0] if row else ""
        try:
            hours = float(row[1])
        except (IndexError, ValueError):
            return (uav, f"line {line}")
        exact, ordered = self.steps.get(uav, ({}, []))
        step = exact.get(hours)
        if step is None and ordered and math.isfinite(hours):
            i = bisect.bisect_left(ordered, (hours, -1))
            near = [ordered[j] for j in (i - 1, i) if 0 <= j < len(ordered)]
            step = next((s for t, s in near if _close(hours, t)), None)
        return (uav, f"line {line}") if step is None else (uav, step)

    def missing(self, i1: int, i2: int) -> None:
        """Rows of solution.json absent from the table, one violation per UAV and block."""
        by_uav: dict[str, list[int]] = {}
        for uav, step, _ in self.expected[i1:i2]:
            by_uav.setdefault(uav, []).append(step)
        for uav, steps in by_uav.items():
            first, last = self.hours(uav, steps[0]), self.hours(uav, steps[-1])
            span = "" if len(steps) == 1 or last is None else f" to t={last:.3f} h"
            n = len(steps)
            msg = f"{n} row{'s' if n != 1 else ''} of solution.json missing{span}"
            self.fail(uav, first, msg, n)

    def extra(self, keys: list[Key], known: set[Key]) -> None:
        """Rows the table has beyond solution.json's: repeats of a row, or rows of nothing."""
        for uav, step in keys:
            if (uav, step) in known and isinstance(step, int):
                self.fail(uav, self.hours(uav, step), "row repeated", 1.0)
            else:
                where = step if isinstance(step, str) else f"fine step {step}"
                self.fail(uav or None, None, f"{where}: a row solution.json does not have", 1.0)

    def compare(self, want: tuple[str, int, list[Any]], row: list[str], line: int) -> None:
        uav, step, cells = want
        if len(row) != len(cells):
            msg = f"line {line} has {len(row)} cells, the header {len(cells)}"
            self.fail(uav, self.hours(uav, step), msg, abs(len(row) - len(cells)))
            return
        for column, value, cell in zip(self.header, cells, row, strict=True):
            if column in self.skipped:
                continue
            off = _difference(value, cell)
            if off is None:
                continue
            d = self.differ.setdefault((uav, column), _Mismatch())
            d.rows += 1
            if off > d.worst:
                d.worst, d.step = off, step
                d.message = f"{column} is {_clip(cell)}, solution.json gives {_shown(value)}"


def _left_empty(solution: Solution, header: list[str], body: list[list[str]]) -> set[str]:
    """Coarse plugin series (``wind.zone_<id>``) whose column is empty on every row: the layout
    of tables written before issue 18, which left them out. They hold nothing to compare, and
    the plugin's own checks read the series from ``solution.json``; any other blank is still a
    difference."""
    steps = solution.time_grid.steps
    coarse = {
        name
        for name in plugin_columns(solution)
        if all(
            series_grid(len(u.series[name]), len(u.t), steps) == "coarse"
            for u in solution.uavs
            if name in u.series
        )
    }
    return {
        column
        for i, column in enumerate(header)
        if column in coarse and all(i < len(row) and row[i] == "" for row in body)
    }


def _align(want: Sequence[Key], have: Sequence[Key]) -> list[tuple[int, int]]:
    """Index pairs ``(i, j)`` of a longest common subsequence of ``want`` (distinct keys) and
    ``have``: the longest increasing run of ``have``'s positions in ``want`` (patience sorting),
    O(n log n) whatever a hostile table repeats."""
    where = {key: i for i, key in enumerate(want)}
    values: list[int] = []  # values[l]: smallest last position of an increasing run of l + 1
    ends: list[int] = []  # ends[l]: the j of that run's last row
    before = [-1] * len(have)
    for j, key in enumerate(have):
        i = where.get(key)
        if i is None:
            continue
        pos = bisect.bisect_left(values, i)
        if pos == len(values):
            values.append(i)
            ends.append(j)
        else:
            values[pos], ends[pos] = i, j
        before[j] = ends[pos - 1] if pos else -1
    pairs: list[tuple[int, int]] = []
    j = ends[-1] if ends else -1
    while j >= 0:
        pairs.append((where[have[j]], j))
        j = before[j]
    return pairs[::-1]


def _close(a: float, b: float) -> bool:
    return abs(a - b) <= CSV_ABS_TOL + CSV_REL_TOL * max(abs(a), abs(b))


def _shown(value: Any) -> str:
    """A value of solution.json as the message shows it (numbers in full, text quoted)."""
    if isinstance(value, int | float) and not isinstance(value, bool):
        return repr(value)
    return _clip("" if value is None else str(value))


def _clip(text: str, limit: int = 40) -> str:
    """A cell in a message: quoted, and short (a hostile cell may be huge)."""
    return repr(text if len(text) <= limit else text[:limit] + "…")


def _difference(value: Any, cell: str) -> float | None:
    """How far the cell lies from the value the writer printed there (``None``: it matches).
    Numbers compare within the printing tolerance, anything else as the text ``csv`` writes."""
    if isinstance(value, int | float) and not isinstance(value, bool):
        try:
            parsed = float(cell)
        except ValueError:
            return 1.0
        if not math.isfinite(value):
            return None if str(value) == cell.strip() else 1.0
        if not math.isfinite(parsed):
            return 1.0
        return None if _close(parsed, float(value)) else abs(parsed - float(value))
    text = "" if value is None else str(value)
    return None if cell == text else 1.0
