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

A mission is YAML text, a mission file (a :class:`~pathlib.Path`) or a loaded mission;
:func:`variant` derives the text of a variant from a base text or file (exact replacements,
extra sections), so that a test suite can keep its base missions as files::

    HERON = Path(__file__).parent / "missions" / "one-heron.yaml"

    def test_reserve_on_a_longer_horizon():
        text = variant(HERON, "fuel_reserve: {share: 0.1}", replace={"steps: 10": "steps: 16"})
        assert solve(text, plugins=[FuelReserve]).report.ok
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from uavdsl.contract.plugin import Plugin
from uavdsl.contract.registry import Registry, discover
from uavdsl.loading.loader import load_mission, load_mission_text
from uavdsl.mission.loaded import LoadedMission

if TYPE_CHECKING:
    from typer.testing import Result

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

#: What the helpers accept as a mission: YAML text, a mission file or a loaded mission.
MissionLike = str | Path | LoadedMission


def tiny_mission(*sections: str, base: str = TINY) -> str:
    """YAML text of :data:`TINY` (or ``base``) with extra top-level sections appended, e.g.
    ``tiny_mission("fuel_reserve: {share: 0.1}")``."""
    return base + "".join(s if s.endswith("\n") else s + "\n" for s in sections)


def mission_text(mission: str | Path) -> str:
    """The YAML text of a mission file (a :class:`~pathlib.Path`); text is returned as it is."""
    return mission.read_text(encoding="utf-8") if isinstance(mission, Path) else mission


def variant(base: str | Path, *sections: str, replace: Mapping[str, str] | None = None) -> str:
    """The text of ``base`` (YAML text or a mission file) with each key of ``replace``
    replaced by its value, then ``sections`` appended as by :func:`tiny_mission`.

    Every key must occur exactly once in the text (``ValueError`` otherwise), so that a
    variant cannot silently stay the base when the base changes."""
    text = mission_text(base)
    for old, new in (replace or {}).items():
        found = text.count(old)
        if found != 1:
            raise ValueError(f"{old!r} occurs {found} times in the mission, not once")
        text = text.replace(old, new)
    return tiny_mission(*sections, base=text)


def registry(plugins: Sequence[type[Plugin]] = ()) -> Registry:
    """The installed plugins plus ``plugins`` (validated against the contract as they register)."""
    return discover(extra=plugins)


def load(text: str | Path, plugins: Sequence[type[Plugin]] = ()) -> LoadedMission:
    """Load mission YAML text or a mission file (a :class:`~pathlib.Path`) with ``plugins``
    registered (raises ``MissionError``)."""
    if isinstance(text, Path):
        return load_mission(text, registry=registry(plugins))
    return load_mission_text(text, registry=registry(plugins))


def _loaded(mission: MissionLike, plugins: Sequence[type[Plugin]]) -> LoadedMission:
    return mission if isinstance(mission, LoadedMission) else load(mission, plugins)


def build(mission: MissionLike, plugins: Sequence[type[Plugin]] = ()) -> Any:
    """Build the model (a ``BuiltModel``) of mission text or a mission file (loaded with
    ``plugins`` registered) or of a loaded mission (which carries the plugins it was loaded
    with)."""
    from uavdsl.assembly.builder import build_model

    return build_model(_loaded(mission, plugins))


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
    mission: MissionLike,
    plugins: Sequence[type[Plugin]] = (),
    time_limit: float | None = 60.0,
    verify: bool = True,
) -> Solved:
    """Build, solve with HiGHS and (by default) verify; nothing is written to disk.

    ``time_limit=None`` keeps the mission's own ``solver.time_limit`` (none unless it gives
    one): the solve then ends when it is done, not when a clock says so, and gives the same
    plan on a fast and on a loaded machine."""
    from uavdsl.pipeline import settings_for, solve_loaded
    from uavdsl.verify import verify_solution

    loaded = _loaded(mission, plugins)
    solved = solve_loaded(loaded, settings_for(loaded, time_limit=time_limit))
    report = verify_solution(solved.solution, loaded) if verify else None
    return Solved(loaded, solved.built, solved.solution, report)


#: The type of :func:`invoke` (and of the ``invoke`` fixture of uavdsl's own tests).
Invoke = Callable[..., "Result"]

_mounted = False


def invoke(*args: object, check: bool = True) -> Result:
    """Run ``uavdsl ARGS`` in this process, e.g. ``invoke("validate", path)``: the result has
    ``exit_code``, ``output`` (stdout and stderr), ``stdout`` and ``stderr``. Arguments are
    passed as ``str(arg)``; the installed command groups (``uavdsl.commands``, e.g. ``uavdsl
    rcp``) are mounted as the console script mounts them.

    With ``check`` (the default) a crash is an ``AssertionError``: the command must end by
    its exit code, without a traceback or an ``internal error:`` in its output.
    """
    from typer.testing import CliRunner

    from uavdsl.cli import add_command_groups, app

    global _mounted
    if not _mounted:
        add_command_groups(app)
        _mounted = True
    result = CliRunner().invoke(app, [str(a) for a in args])
    if check:
        crashed = result.exception is not None and not isinstance(result.exception, SystemExit)
        if crashed or "Traceback" in result.output or "internal error:" in result.output:
            raise AssertionError(
                f"uavdsl {' '.join(map(str, args))} crashed ({result.exception!r}):\n"
                f"{result.output}"
            ) from result.exception
    return result


__all__ = [
    "TINY",
    "Invoke",
    "MissionLike",
    "Solved",
    "build",
    "invoke",
    "load",
    "mission_text",
    "registry",
    "rows",
    "solve",
    "tiny_mission",
    "variant",
]
