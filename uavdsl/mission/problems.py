"""Diagnostics: one problem per finding, located by YAML path and, where known, line/column."""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from enum import StrEnum

YamlPath = tuple[str | int, ...]

#: Longest message and longest path part a problem prints: a message never echoes kilobytes
#: of the user's input back at them.
MAX_MESSAGE = 1000
MAX_PATH_PART = 60
#: How many problems of one kind are printed before "... and N more".
SHOWN_PER_KIND = 5


class Severity(StrEnum):
    ERROR = "error"
    WARNING = "warning"


@dataclass(frozen=True)
class Problem:
    """A finding about a mission: where (YAML path) and what (message)."""

    path: YamlPath
    message: str
    severity: Severity = Severity.ERROR
    line: int | None = None  # 1-based
    column: int | None = None  # 1-based

    @property
    def is_error(self) -> bool:
        return self.severity is Severity.ERROR

    def format(self, file: str) -> str:
        """``FILE:LINE:COL: yaml.path: message`` (``warning:`` prefix for warnings)."""
        where = file
        if self.line is not None:
            where += f":{self.line}:{self.column or 1}"
        kind = "" if self.is_error else "warning: "
        return f"{where}: {format_path(self.path)}: {kind}{shorten(self.message, MAX_MESSAGE)}"


def format_path(path: Sequence[str | int]) -> str:
    """``('uavs', 0, 'start')`` → ``uavs[0].start``; the empty path is ``<root>``."""
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            name = shorten(str(part), MAX_PATH_PART)
            out += f".{name}" if out else name
    return out or "<root>"


def shorten(text: str, limit: int) -> str:
    """``text``, cut to ``limit`` characters with a note of how long it was."""
    if len(text) <= limit:
        return text
    return f"{text[:limit]}… ({len(text)} characters)"


def quoted(value: object, limit: int = 40) -> str:
    """A user's value quoted for a message (``repr``), shortened when long."""
    try:
        text = str(value)
    except ValueError:  # an int beyond Python's 4300-digit limit for str()
        return "a number of thousands of digits"
    if len(text) <= limit:
        return repr(value) if isinstance(value, str) else text
    head = repr(text[:limit]) if isinstance(value, str) else text[:limit]
    return f"{head}… ({len(text)} characters)"


_VARYING = re.compile(r"'[^']*'|\"[^\"]*\"|\S*\d\S*")


def kind_of(problem: Problem) -> tuple[object, ...]:
    """What makes problems "the same kind": severity, the YAML path with its list indices
    wildcarded, and the message with quoted values and words holding digits wildcarded
    (``U1 and U2 start within ...`` and ``U7 and U9 start within ...`` are one kind)."""
    template = tuple("*" if isinstance(p, int) else p for p in problem.path)
    return (problem.severity, template, _VARYING.sub("#", problem.message[:MAX_MESSAGE]))


def condense(problems: Sequence[Problem], per_kind: int = SHOWN_PER_KIND) -> list[Problem]:
    """``problems`` with at most ``per_kind`` of each kind (:func:`kind_of`), the rest of a kind
    summed up in one problem at its first omitted one's place: a mission that warns about
    every pair of 3000 UAVs prints a few lines, not 142 000."""
    counts: dict[tuple[object, ...], int] = {}
    for p in problems:
        k = kind_of(p)
        counts[k] = counts.get(k, 0) + 1
    shown: dict[tuple[object, ...], int] = {}
    out: list[Problem] = []
    for p in problems:
        k = kind_of(p)
        n = shown.get(k, 0)
        shown[k] = n + 1
        if n < per_kind:
            out.append(p)
        elif n == per_kind:
            rest = counts[k] - per_kind
            noun = "error" if p.is_error else "warning"
            message = f"… and {rest} more {noun}{'s' if rest != 1 else ''} like the ones above"
            out.append(Problem(p.path, message, p.severity, p.line, p.column))
    return out


def error(path: Iterable[str | int], message: str) -> Problem:
    return Problem(tuple(path), message, Severity.ERROR)


def warning(path: Iterable[str | int], message: str) -> Problem:
    return Problem(tuple(path), message, Severity.WARNING)


@dataclass
class MissionError(Exception):
    """Raised when a mission cannot be used; carries every problem found, not just the first."""

    file: str
    problems: list[Problem] = field(default_factory=list)

    def __str__(self) -> str:
        return "\n".join(p.format(self.file) for p in self.problems)
