"""Helpers for testing plugins (pytest-friendly, no fixtures needed).

::

    from uavdsl.testing import build, rows, solve, tiny_mission

    def test_reserve_rows():
        built = build(tiny_mission("fuel_reserve: {share: 0.1}"), plugins=[FuelReserve])
        assert rows(built, "fuel_reserve.reserve") == [
            "fuel_reserve.reserve[UAV-1]: +1 core.fuel[UAV-1,16] >= 200",
        ]

    def test_reserve_holds():
        solved = solve(tiny_mission("fuel_reserve: {share: 0.1}"), plugins=[FuelReserve])
        assert solved.solution.uavs[0].fuel[-1] >= 200 - 1e-6
        assert solved.report.ok

A plugin class passed in ``plugins`` is registered next to the installed ones (as if its
package were installed), so a test needs no packaging.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from uavdsl.contract.plugin import Plugin
from uavdsl.contract.registry import Registry, discover
from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.loaded import LoadedMission

#: A one-UAV mission small enough to solve in a second: a Heron TP on the ground at (20, 20),
#: one waypoint 30 km east, 8 coarse steps of 6 min, one fine step each.
TINY = """\
name: tiny
time: {steps: 8, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [100, 100, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}
waypoints:
  - {id: W1, position: [50, 20, 0]}
"""


def tiny_mission(*sections: str, base: str = TINY) -> str:
    """YAML text of :data:`TINY` (or ``base``) with extra top-level sections appended, e.g.
    ``tiny_mission("fuel_reserve: {share: 0.1}")``."""
    return base + "".join(s if s.endswith("\n") else s + "\n" for s in sections)


def registry(plugins: Sequence[type[Plugin]] = ()) -> Registry:
    """The installed plugins plus ``plugins`` (validated against the contract as they register)."""
    return discover(extra=plugins)


def load(text: str, plugins: Sequence[type[Plugin]] = ()) -> LoadedMission:
    """Load mission YAML text with ``plugins`` registered (raises ``MissionError``)."""
    return load_mission_text(text, registry=registry(plugins))


def build(mission: str | LoadedMission, plugins: Sequence[type[Plugin]] = ()) -> Any:
    """Build the model (a ``BuiltModel``) of mission text (loaded with ``plugins`` registered)
    or of a loaded mission (which carries the plugins it was loaded with)."""
    from uavdsl.assembly.builder import build_model

    loaded = load(mission, plugins) if isinstance(mission, str) else mission
    return build_model(loaded)


def rows(built: Any, member: str) -> list[str]:
    """The rows of one family (full name, e.g. ``"core.fuel_balance"``) as stable text lines,
    ``name: +c var ... <= rhs`` (:func:`uavdsl.snapshot.family_rows`, without its header)."""
    from uavdsl.snapshot import family_rows

    return [
        line
        for line in family_rows(built, member).splitlines()
        if line and not line.startswith("\\")
    ]


@dataclass
class Solved:
    """A solve for a test: the mission, the built model, the solution and its verification."""

    mission: LoadedMission
    built: Any
    solution: Any
    report: Any


def solve(
    mission: str | LoadedMission,
    plugins: Sequence[type[Plugin]] = (),
    time_limit: float = 60.0,
    verify: bool = True,
) -> Solved:
    """Build, solve with HiGHS and (by default) verify; nothing is written to disk."""
    from uavdsl.pipeline import settings_for, solve_loaded
    from uavdsl.verify import verify_solution

    loaded = load(mission, plugins) if isinstance(mission, str) else mission
    solved = solve_loaded(loaded, settings_for(loaded, time_limit=time_limit))
    report = verify_solution(solved.solution, loaded) if verify else None
    return Solved(loaded, solved.built, solved.solution, report)


__all__ = ["TINY", "Solved", "build", "load", "registry", "rows", "solve", "tiny_mission"]
