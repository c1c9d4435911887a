"""The pipeline as functions: load → build → solve → solution, used by the CLI and by tests."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from uavdsl.assembly.builder import BuiltModel, build_model
from uavdsl.contract.registry import Registry
from uavdsl.loading.loader import load_mission, load_mission_text
from uavdsl.mission.loaded import LoadedMission
from uavdsl.results.solution import Solution
from uavdsl.solver.extract import extract_solution
from uavdsl.solver.highs import Progress, SolveOutcome, SolveSettings
from uavdsl.solver.start import solve_with_start


def settings_for(
    mission: LoadedMission,
    time_limit: float | None = None,
    gap: float | None = None,
    threads: int | None = None,
    seed: int | None = None,
    start: str | None = None,
    race: int | None = None,
    method: str | None = None,
) -> SolveSettings:
    """The mission's ``solver`` section with command-line values winning; ``formulation:
    paper`` starts from nothing unless a start is asked for, and gets no score bound and no
    symmetry rows."""
    s = mission.spec.solver
    if start is None and mission.spec.formulation == "paper":
        start = "none"
    return SolveSettings(
        time_limit=time_limit if time_limit is not None else s.time_limit,
        gap=gap if gap is not None else s.gap,
        threads=threads if threads is not None else s.threads,
        seed=seed if seed is not None else s.seed,
        options=dict(s.options),
        start=s.start if start is None else start,
        race=s.race if race is None else race,
        method=s.method if method is None else method,
        score_bound=s.score_bound and mission.spec.formulation != "paper",
        symmetry=s.symmetry and mission.spec.formulation != "paper",
    )


#: Share of a time limit kept for extracting and writing the result, and its cap (seconds).
WRITE_SHARE = 0.05
WRITE_SECONDS = 5.0
#: The least a solve gets when loading and building used up the limit: the start's grounded
#: plan still fits (a written plan beats none).
MIN_SOLVE_SECONDS = 1.0


def within_budget(settings: SolveSettings, used: float) -> tuple[SolveSettings, str | None]:
    """The solve's share of a wall-clock time limit of which loading and building took
    ``used`` seconds: what is left, less the share kept for writing the result; with a note
    when the build left less than :data:`MIN_SOLVE_SECONDS` (the solve then gets that)."""
    if settings.time_limit is None:
        return settings, None
    limit = settings.time_limit
    left = limit - used - min(WRITE_SECONDS, WRITE_SHARE * limit)
    note = None
    if left < MIN_SOLVE_SECONDS:
        note = (
            f"loading and building took {used:.1f} s of the {limit:g} s time limit: the solve "
            f"gets {MIN_SOLVE_SECONDS:g} s, the result comes later than the limit asks"
        )
    return dataclasses.replace(settings, time_limit=max(MIN_SOLVE_SECONDS, left)), note


@dataclass
class Solved:
    mission: LoadedMission
    built: BuiltModel
    outcome: SolveOutcome
    solution: Solution


def solve_loaded(
    mission: LoadedMission,
    settings: SolveSettings | None = None,
    log_path: Path | None = None,
    on_progress: Callable[[Progress], None] | None = None,
) -> Solved:
    built = build_model(mission)
    settings = settings or settings_for(mission)
    outcome = solve_with_start(built, settings, log_path, on_progress)
    return Solved(mission, built, outcome, extract_solution(built, outcome, settings))


def solve_file(
    path: str | Path,
    settings: SolveSettings | None = None,
    disabled: Sequence[str] = (),
    registry: Registry | None = None,
) -> Solved:
    """Load, build and solve a mission file (no files written)."""
    return solve_loaded(load_mission(path, registry, disabled), settings)


def solve_text(
    text: str, settings: SolveSettings | None = None, registry: Registry | None = None
) -> Solved:
    """Load, build and solve mission YAML text (tests)."""
    return solve_loaded(load_mission_text(text, registry=registry), settings)
