"""Diagnostics: one problem per finding, located by YAML path and, where known, line/column."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from enum import StrEnum

YamlPath = tuple[str | int, ...]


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
        return f"{where}: {format_path(self.path)}: {kind}{self.message}"


def format_path(path: Sequence[str | int]) -> str:
    """``('uavs', 0, 'start')`` → ``uavs[0].start``; the empty path is ``<root>``."""
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else str(part)
    return out or "<root>"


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
