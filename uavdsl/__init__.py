"""uavdsl: mission and flight planning of inhomogeneous UAV fleets by mixed-integer optimisation.

Implements Schmidt & Fügenschuh, "A two-time-level model for mission and flight planning of an
inhomogeneous fleet of unmanned aerial vehicles", Comput. Optim. Appl. (2023).

The notebook API (docs/notebook.md)::

    import uavdsl
    m = uavdsl.load("missions/quickstart.yaml")   # LoadedMission; warnings via `warnings`
    s = uavdsl.solve(m, time_limit=60)            # Solution; no files, no progress display
    s.to_dataframe(); s.visits; s.to_xarray()     # pandas / xarray: uavdsl[notebook]
    fig = uavdsl.plot(s)                          # matplotlib Figure: uavdsl[plot]

``import uavdsl`` stays cheap: Pyomo, HiGHS, pandas and matplotlib are imported by the functions
that need them.
"""

from __future__ import annotations

import dataclasses
import warnings
from collections.abc import Mapping
from os import PathLike
from pathlib import Path
from typing import TYPE_CHECKING, Any

from uavdsl.mission.problems import MissionError, Problem, format_path
from uavdsl.version import __version__

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from uavdsl.mission.loaded import LoadedMission
    from uavdsl.results.solution import Solution

__all__ = ["MissionError", "MissionWarning", "__version__", "load", "plot", "solve"]

MissionSource = str | PathLike[str] | Mapping[str, Any]
"""A mission file's path, or the mission as data (e.g. ``yaml.safe_load`` of a file)."""


class MissionWarning(UserWarning):
    """A finding that does not stop the mission (``uavdsl validate`` prints it as a warning);
    ``problem`` is the :class:`~uavdsl.mission.problems.Problem` with its YAML path."""

    def __init__(self, message: str, problem: Problem | None = None) -> None:
        super().__init__(message)
        self.problem = problem


def load(source: MissionSource) -> LoadedMission:
    """Load and validate a mission from a YAML file's path or from a dict of mission data.

    Every problem at once raises :class:`MissionError`, as ``uavdsl validate`` reports them;
    each warning is issued as a :class:`MissionWarning` (``FILE:LINE:COL: path: message``), so
    ``warnings.catch_warnings`` and ``-W error`` apply. Data is checked as a file would be,
    including the solver settings against this machine and the model-size guard.
    """
    from uavdsl.loading.loader import load_mission

    if isinstance(source, Mapping):
        mission = _load_data(dict(source))
    else:  # a path: str or os.PathLike
        mission = load_mission(Path(source))
    for problem in mission.warnings:
        warnings.warn(MissionWarning(_located(problem, mission.file), problem), stacklevel=2)
    return mission


def _load_data(data: dict[str, Any]) -> LoadedMission:
    """:func:`load_mission_data` skips what only matters to solve here (it is meant for a
    solution's embedded mission); a mission given to be solved gets those checks as well."""
    from uavdsl.contract.resolved import plugins_of
    from uavdsl.loading.loader import load_mission_data
    from uavdsl.loading.size import size_problems
    from uavdsl.loading.solver_options import solver_problems

    mission = load_mission_data(data, file="<dict>")
    found = solver_problems(mission.spec.solver)
    if not any(p.is_error for p in found):
        found += size_problems(mission, plugins_of(mission))
    errors = [p for p in found if p.is_error]
    if errors:
        raise MissionError(mission.file, errors)
    return dataclasses.replace(mission, warnings=[*mission.warnings, *found])


def _located(problem: Problem, file: str) -> str:
    """``FILE:LINE:COL: path: message`` (the category already says it is a warning)."""
    where = file if problem.line is None else f"{file}:{problem.line}:{problem.column or 1}"
    return f"{where}: {format_path(problem.path)}: {problem.message}"


def solve(
    mission: LoadedMission | MissionSource,
    time_limit: float | None = 60.0,
    gap: float | None = None,
    threads: int | None = None,
    seed: int | None = None,
    start: str | None = None,
) -> Solution:
    """Build and solve a mission with HiGHS and return the :class:`Solution`; nothing is
    written and nothing shown (``uavdsl solve`` without files).

    ``mission`` is a :class:`LoadedMission` from :func:`load` (or what :func:`load` takes).
    The arguments win over the mission's ``solver`` section; ``None`` keeps the section's value
    (``time_limit=None``: the section's limit, unlimited without one). ``start`` is ``routes``,
    ``grounded`` or ``none``. Look at ``solution.status`` (``optimal``, ``feasible``, …)."""
    from uavdsl.machine import available_cores
    from uavdsl.mission.loaded import LoadedMission
    from uavdsl.pipeline import settings_for, solve_loaded

    loaded = mission if isinstance(mission, LoadedMission) else load(mission)
    cores = available_cores()
    for name, value, ok, rule in (
        ("time_limit", time_limit, time_limit is None or time_limit > 0, "> 0"),
        ("gap", gap, gap is None or gap >= 0, ">= 0"),
        ("threads", threads, threads is None or 1 <= threads <= cores, f"in 1..{cores} here"),
        ("seed", seed, seed is None or 0 <= seed < 2**31, "in 0..2**31-1"),
        ("start", start, start in (None, "routes", "grounded", "none"), "routes/grounded/none"),
    ):
        if not ok:
            raise ValueError(f"{name} must be {rule}, got {value!r}")
    settings = settings_for(loaded, time_limit, gap, threads, seed, start)
    return solve_loaded(loaded, settings).solution


def plot(solution: Solution, ax: Any = None) -> Figure:
    """The solution's plot as a matplotlib ``Figure`` (as ``uavdsl plot`` draws it, with every
    active plugin's layers); with ``ax`` only the top view, drawn into that ``Axes``.

    The figure is not registered with pyplot: no backend is chosen or changed and no file is
    written; it shows as a notebook cell's value, and ``fig.savefig(...)`` writes it."""
    try:
        import matplotlib  # noqa: F401
    except ImportError as exc:
        raise ImportError("uavdsl.plot() needs matplotlib: pip install 'uavdsl[plot]'") from exc
    from uavdsl.drawing.figure import solution_figure

    return solution_figure(solution, ax)
