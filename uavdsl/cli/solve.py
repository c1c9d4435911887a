"""``uavdsl solve`` and ``verify``: solve a mission into a result folder, and check one.

The solve's staging, locking and signal handling live here with its summary, so every path
from "HiGHS stopped" to "exit code" is in one place.
"""

from __future__ import annotations

import json
import signal
import time
from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer
from rich.table import Table

from uavdsl.cli.plots import check_plot_target, export_format, write_exports, write_plot
from uavdsl.cli.support import (
    EXIT_INVALID,
    EXIT_OK,
    EXIT_SOLVER_ERROR,
    STATUS_EXIT,
    DisableOpt,
    FormulationOpt,
    JsonOpt,
    MissionArg,
    available_cores,
    err,
    handled,
    load,
    out,
    print_json,
)

if TYPE_CHECKING:  # the commands import lazily: `uavdsl --help` stays fast
    from uavdsl.assembly.builder import BuiltModel
    from uavdsl.results.files import OutputFolder
    from uavdsl.results.solution import Solution
    from uavdsl.solver.highs import SolveSettings
    from uavdsl.solver.interrupts import InterruptGuard


class StartKind(StrEnum):
    routes = "routes"
    grounded = "grounded"
    none = "none"


@handled
def solve(
    mission: MissionArg,
    output: Annotated[
        Path | None,
        typer.Option(
            "-o",
            "--output",
            help="Output folder (default: a new folder named after the mission).",
            show_default=False,
        ),
    ] = None,
    time_limit: Annotated[
        float | None, typer.Option("--time-limit", help="Seconds.", show_default=False)
    ] = None,
    gap: Annotated[
        float | None, typer.Option("--gap", help="Relative MIP gap.", show_default=False)
    ] = None,
    threads: Annotated[
        int | None,
        typer.Option(
            "--threads", help="HiGHS threads, at most the cores here.", show_default=False
        ),
    ] = None,
    seed: Annotated[
        int | None,
        typer.Option("--seed", help="HiGHS random seed (>= 0).", show_default=False),
    ] = None,
    start: Annotated[
        StartKind | None,
        typer.Option("--start", help="Starting solution: routes (default), grounded or none."),
    ] = None,
    race: Annotated[
        int | None,
        typer.Option(
            "--race", help="Differently seeded HiGHS searches, one per core.", show_default=False
        ),
    ] = None,
    export: Annotated[
        list[str] | None,
        typer.Option(
            "--export",
            help="Also write the plan as qgc, wpl, geojson, kml, czml or netcdf (repeatable).",
            show_default=False,
        ),
    ] = None,
    force: Annotated[bool, typer.Option("--force", help="Overwrite existing outputs.")] = False,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="No progress display.")] = False,
    disable: DisableOpt = None,
    formulation: FormulationOpt = None,
    as_json: Annotated[
        bool,
        typer.Option("--json", help="Print the summary as JSON on stdout (implies --quiet)."),
    ] = False,
    plot_to: Annotated[
        str | None,
        typer.Option(
            "--plot",
            help="Also plot the plan into the output folder: png, pdf, svg or html.",
            show_default=False,
        ),
    ] = None,
) -> None:
    """Build and solve with HiGHS; write solution.json, trajectory.csv and solver.log.

    The result is staged in a hidden folder next to the target and moved into place only when
    complete; SIGINT/SIGTERM stop HiGHS and keep its best plan (exit 130/143).
    """
    from uavdsl.assembly.builder import build_model
    from uavdsl.pipeline import settings_for, within_budget
    from uavdsl.results.files import OutputFolder, default_output_dir
    from uavdsl.solver.interrupts import InterruptGuard

    began = time.perf_counter()  # the time limit is the budget from here to the written result
    cores = available_cores()
    for name, value, ok, rule in (
        ("--time-limit", time_limit, time_limit is None or time_limit > 0, "> 0"),
        ("--gap", gap, gap is None or 0 <= gap < 1, ">= 0 and < 1 (a fraction: 0.01 is 1 %)"),
        (
            "--threads",
            threads,
            threads is None or 1 <= threads <= cores,
            f">= 1 and <= {cores} (the cores available here)",
        ),
        ("--seed", seed, seed is None or seed >= 0, ">= 0"),
        (
            "--race",
            race,
            race is None or 1 <= race <= cores,
            f">= 1 and <= {cores} (the cores available here)",
        ),
    ):
        if not ok:
            err.print(f"error: {name} must be {rule}, got {value}")
            raise typer.Exit(EXIT_INVALID)
    exports = [export_format(f) for f in export or []]
    if plot_to is not None:
        check_plot_target(Path(f"plot.{plot_to.lstrip('.')}"))
    with InterruptGuard() as guard:
        loaded = load(mission, disable, formulation)
        if loaded.spec.origin is None and any(f.name != "netcdf" for f in exports):
            err.print(
                "error: --export "
                + ", ".join(f.name for f in exports if f.name != "netcdf")
                + " needs geographic coordinates: the mission has no `origin: {lat, lon, alt}`"
            )
            raise typer.Exit(EXIT_INVALID)
        folder = output if output is not None else default_output_dir(loaded.name)
        # checks and the lock come before solving: never lose a solve to a refused write
        with OutputFolder(folder, force) as target:
            settings = settings_for(
                loaded, time_limit, gap, threads, seed, start.value if start else None, race
            )
            built = build_model(loaded)
            budget, late = within_budget(settings, time.perf_counter() - began)
            if late is not None:
                err.print(f"warning: {late}", markup=False)
            with guard.deferred():  # from here a signal stops HiGHS, never our own writing
                solution = _solve_into(
                    target, built, settings, guard, quiet or as_json, as_json, budget
                )
        if exports and solution.uavs:
            write_exports(solution, exports, target.target, None, force, quiet=as_json)
        if plot_to is not None and solution.uavs:
            write_plot(solution, target.target / f"plot.{plot_to.lstrip('.')}")
    raise typer.Exit(STATUS_EXIT[solution.status])


def _solve_into(
    target: OutputFolder,
    built: BuiltModel,
    settings: SolveSettings,
    guard: InterruptGuard,
    quiet: bool,
    as_json: bool = False,
    budget: SolveSettings | None = None,
) -> Solution:
    """Solve with the live log in the staging folder, write and commit the result, print the
    summary; after SIGINT/SIGTERM keep the incumbent (exit 128 + signal) or write nothing.
    ``budget``: the settings with the time left of the limit (``settings`` as asked are
    recorded)."""
    from uavdsl.results.files import OutputWriteError
    from uavdsl.solver.extract import extract_solution
    from uavdsl.solver.interrupts import Interrupted
    from uavdsl.solver.progress import ProgressDisplay
    from uavdsl.solver.start import solve_with_start

    staging = target.stage()  # only now: a build error leaves no folder behind
    with ProgressDisplay(enabled=not quiet, name=built.mission.name) as display:
        outcome = solve_with_start(
            built, budget or settings, staging / "solver.log", display.update
        )
    if guard.signum is not None and not outcome.has_solution:
        raise Interrupted(guard.signum)  # nothing worth keeping
    solution = extract_solution(built, outcome, settings)
    try:
        target.write(solution, outcome.log)  # the whole log, even if the live copy failed
        target.commit()
    except OutputWriteError as exc:
        _summary(solution, None, as_json)  # the solve is not lost: its numbers are shown
        err.print(f"error: {exc}", markup=False, soft_wrap=True)
        raise typer.Exit(EXIT_INVALID) from None
    _summary(solution, target.target, as_json)
    if guard.signum is not None:
        err.print(
            f"interrupted by {signal.Signals(guard.signum).name}: kept the best plan found "
            f"({solution.status}) in {target.target}",
            markup=False,
        )
        raise typer.Exit(128 + guard.signum)
    return solution


def _summary(solution: Any, folder: Path | None, as_json: bool = False) -> None:
    if as_json:
        print_json(
            {
                "mission": solution.mission_name,
                "status": solution.status,
                "objective": solution.objective,
                "bound": solution.bound,
                "gap": solution.gap,
                "build_seconds": solution.build_seconds,
                "solve_seconds": solution.solve_seconds,
                "output": str(folder) if folder is not None else None,
                "uavs": [
                    {
                        "id": u.id,
                        "visits": [v.model_dump() for v in u.visits],
                        "airborne_hours": sum(u.airborne) * solution.time_grid.dt,
                        "fuel_used_kg": u.fuel[0] - u.fuel[-1],
                    }
                    for u in solution.uavs
                ],
            }
        )
        return
    t = Table(title=f"{solution.mission_name}: {solution.status}")
    t.add_column("UAV")
    t.add_column("visits")
    t.add_column("airborne (h)", justify="right")
    t.add_column("fuel used (kg)", justify="right")
    dt = solution.time_grid.dt
    for u in solution.uavs:
        visits = ", ".join(f"{v.waypoint}@{v.time:g}h" for v in u.visits) or "-"
        t.add_row(u.id, visits, f"{sum(u.airborne) * dt:.2f}", f"{u.fuel[0] - u.fuel[-1]:.1f}")
    out.print(t)

    def fmt(x: float | None, spec: str = ".6g") -> str:
        return "-" if x is None else format(x, spec)

    out.print(
        f"objective {fmt(solution.objective)}  bound {fmt(solution.bound)}  "
        f"gap {fmt(solution.gap, '.2e')}  "
        f"build {solution.build_seconds:.2f} s  solve {solution.solve_seconds:.2f} s\n"
        + (f"outputs in {folder}" if folder is not None else "outputs NOT written"),
        markup=False,
    )


@handled
def verify(
    solution: Annotated[
        Path, typer.Argument(help="solution.json or its folder.", show_default=False)
    ],
    mission: Annotated[
        Path | None,
        typer.Option(
            "--mission",
            help="Check against this mission file instead of the embedded one.",
            show_default=False,
        ),
    ] = None,
    as_json: JsonOpt = False,
) -> None:
    """Replay a solution with true Euclidean norms and physics; list every violation.

    A result folder (or its solution.json) also has its trajectory.csv checked against the
    solution, row by row."""
    from uavdsl.results.files import MAX_SOLUTION_BYTES, solution_size_cap
    from uavdsl.verify import verify_result

    loaded = load(mission, None) if mission else None
    cap = MAX_SOLUTION_BYTES
    if loaded is not None:  # a tighter cap from its grid, fleet and size
        embedded = len(json.dumps(loaded.normalised(), indent=1))
        cap = solution_size_cap(len(loaded.uavs), len(loaded.grid.T_f), embedded)
    report = verify_result(solution, loaded, max_bytes=cap)
    if as_json:
        from dataclasses import asdict

        print_json(
            {
                "ok": report.ok,
                "checks": report.checks,
                "skipped": report.skipped,
                "violations": [asdict(v) for v in report.violations],
            }
        )
        raise typer.Exit(EXIT_OK if report.ok else EXIT_SOLVER_ERROR)
    for line in report.lines():
        out.print(line, markup=False, soft_wrap=True)
    raise typer.Exit(EXIT_OK if report.ok else EXIT_SOLVER_ERROR)
