"""What the steps of an airspace import share: a zone as read, the failure, the warnings.

:mod:`.readers` reads a file into zones (:class:`RawZone`), :mod:`.imports` turns them into
prisms; both refuse a file with an :class:`ImportFailure` and collect its warnings in
:class:`Notes`. This module imports neither of them: it is where both reach these types
without a cycle.
"""

from __future__ import annotations

from dataclasses import dataclass, field

#: Detailed warnings of one kind per file; the rest are counted.
MAX_DETAILED = 10

LatLon = tuple[float, float]


class ImportFailure(ValueError):
    """A file that cannot be imported; the message names the file and, if known, its line."""


@dataclass(frozen=True)
class RawZone:
    """A zone as read: one WGS84 polygon (outer boundary, then holes) and altitudes (z, km)."""

    name: str
    rings: list[list[LatLon]]
    """``(lat, lon)`` rings, checked to be WGS84; the first is the outer boundary."""
    floor: float
    ceiling: float
    """``math.inf`` for ``UNL``: the top of the mission area, whatever it is."""
    where: str
    """``file:line`` or ``file: feature 3``, for messages."""
    limits: tuple[str, str] = ("", "")
    """Floor and ceiling as written, for messages."""


@dataclass
class Notes:
    """Warnings collected while importing one file, detailed up to :data:`MAX_DETAILED` per
    kind and counted beyond."""

    label: str
    lines: list[str] = field(default_factory=list)
    counts: dict[str, int] = field(default_factory=dict)
    outside: list[str] = field(default_factory=list)

    def add(self, kind: str, message: str) -> None:
        self.counts[kind] = self.counts.get(kind, 0) + 1
        if self.counts[kind] <= MAX_DETAILED:
            self.lines.append(message)

    def done(self) -> tuple[str, ...]:
        out = list(self.lines)
        for kind, n in self.counts.items():
            if n > MAX_DETAILED:
                out.append(f"{self.label}: {n - MAX_DETAILED} more zone(s) {kind}")
        if self.outside:
            shown = ", ".join(self.outside[:MAX_DETAILED])
            more = len(self.outside) - MAX_DETAILED
            out.append(
                f"{self.label}: {len(self.outside)} zone(s) lie outside the mission area and "
                f"are left out: {shown}{f' and {more} more' if more > 0 else ''}"
            )
        return tuple(out)
