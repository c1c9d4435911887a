"""Command line: validate, schema, build, export, solve, verify, plot, derive, docs, plugins.

Exit codes (also in ``uavdsl --help`` and docs/cli.md):

====  =====================================================================
0     success; for ``solve``: proven optimal within the gap
1     internal error (a bug: please report it)
2     invalid input or an I/O problem (mission, flags, refused overwrite, a locked or
      unwritable folder, a full disk, an unreadable solution, a closed stdout)
3     ``solve``: feasible solution, optimality not proven (limit reached)
4     ``solve``: the model is infeasible
5     ``solve``: no solution found within the limits
6     ``solve``: the solver failed; ``verify``: the solution violates the physics
130   interrupted by SIGINT (``solve`` keeps the best plan found, if any)
143   interrupted by SIGTERM (likewise)
====  =====================================================================
"""

from __future__ import annotations

import contextlib
import functools
import json
import os
import signal
import sys
import time
from collections.abc import Callable
from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, TypeVar

import typer
from rich.console import Console
from rich.table import Table

if TYPE_CHECKING:  # the commands import lazily: `uavdsl --help` stays fast
    from uavdsl.assembly.builder import BuiltModel
    from uavdsl.results.files import OutputFolder
    from uavdsl.results.solution import Solution
    from uavdsl.solver.highs import InterruptGuard, SolveSettings

EXIT_OK = 0
EXIT_INTERNAL = 1
EXIT_INVALID = 2
EXIT_FEASIBLE = 3
EXIT_INFEASIBLE = 4
EXIT_NO_SOLUTION = 5
EXIT_SOLVER_ERROR = 6
STATUS_EXIT = {
    "optimal": EXIT_OK,
    "feasible": EXIT_FEASIBLE,
    "infeasible": EXIT_INFEASIBLE,
    "no_solution": EXIT_NO_SOLUTION,
    "error": EXIT_SOLVER_ERROR,
}

app = typer.Typer(
    name="uavdsl",
    help="Mission and flight planning for inhomogeneous UAV fleets (Schmidt & Fügenschuh 2023).\n\n"
    "Exit codes: 0 ok/optimal, 1 internal error, 2 invalid input or I/O problem, 3 feasible (not "
    "proven optimal), 4 infeasible, 5 no solution within limits, 6 solver failure / verification "
    "failed, 130/143 interrupted by SIGINT/SIGTERM.",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    add_completion=True,  # --install-completion / --show-completion for bash, zsh, fish, pwsh
)


def _version(value: bool) -> None:
    if value:
        from uavdsl import __version__

        out.print(f"uavdsl {__version__}", markup=False)
        raise typer.Exit(EXIT_OK)


@app.callback()
def _main(
    version: Annotated[
        bool,
        typer.Option(
            "--version", callback=_version, is_eager=True, help="Print the version and exit."
        ),
    ] = False,
) -> None:
    """Mission and flight planning for inhomogeneous UAV fleets (Schmidt & Fügenschuh 2023)."""


def _silence(stream: Any) -> None:
    """Point ``stream``'s descriptor at /dev/null, so the interpreter's final flush into a
    closed pipe is quiet."""
    with contextlib.suppress(AttributeError, OSError, ValueError):
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, stream.fileno())
        os.close(devnull)


class _Console(Console):
    def on_broken_pipe(self) -> None:
        """The reader went away (``uavdsl plugins | head -1``): stop, exit 2 (rich exits 1)."""
        self.quiet = True
        _silence(self.file)
        raise typer.Exit(EXIT_INVALID)


def _console(stderr: bool) -> Console:
    """Wide tables when piped (rich would default to 80 columns)."""
    probe = Console(stderr=stderr)
    return _Console(
        stderr=stderr, highlight=False, emoji=False, width=None if probe.is_terminal else 160
    )


out = _console(stderr=False)
err = _console(stderr=True)

F = TypeVar("F", bound=Callable[..., Any])

MissionArg = Annotated[Path, typer.Argument(help="Mission YAML file.", show_default=False)]


class Formulation(StrEnum):
    strong = "strong"
    paper = "paper"


FormulationOpt = Annotated[
    Formulation | None,
    typer.Option(
        "--formulation",
        help="strong (pruned by reach, valid inequalities, a start) or paper (the paper's "
        "model as stated, no start); default: the mission's `formulation`.",
        show_default=False,
    ),
]


DisableOpt = Annotated[
    list[str] | None,
    typer.Option("--disable", help="Turn off a plugin (repeatable).", show_default=False),
]


JsonOpt = Annotated[
    bool, typer.Option("--json", help="Print the report as JSON on stdout (for scripts).")
]


def _print_json(data: Any) -> None:
    """A machine-readable report: one JSON document on stdout, nothing else there."""
    sys.stdout.write(json.dumps(data, indent=1, allow_nan=False, default=str) + "\n")


def handled(fn: F) -> F:
    """Turn every expected failure into a message and an exit code; never show a traceback."""

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        from uavdsl.contract.plugin import BuildError, PluginCrash, PluginError
        from uavdsl.exports.plan import ExportError
        from uavdsl.mission.problems import MissionError, condense
        from uavdsl.results.files import FilesError
        from uavdsl.safe_read import UnreadableFile
        from uavdsl.solver.highs import Interrupted

        try:
            return fn(*args, **kwargs)
        except MissionError as exc:
            for p in condense(exc.problems):
                err.print(p.format(exc.file), markup=False, soft_wrap=True)
            n = sum(p.is_error for p in exc.problems)
            err.print(f"{exc.file}: {n} error{'s' if n != 1 else ''}", markup=False)
            raise typer.Exit(EXIT_INVALID) from None
        except (PluginError, BuildError, FilesError, ExportError, UnreadableFile) as exc:
            err.print(f"error: {exc}", markup=False, soft_wrap=True)
            raise typer.Exit(EXIT_INVALID) from None
        except PluginCrash as exc:
            if os.environ.get("UAVDSL_DEBUG"):
                raise
            err.print(
                f"internal error: {exc}\n(a bug in that plugin; UAVDSL_DEBUG=1 shows it)",
                markup=False,
                soft_wrap=True,
            )
            raise typer.Exit(EXIT_INTERNAL) from None
        except Interrupted as exc:
            err.print(f"interrupted by {exc}: no result written", markup=False)
            raise typer.Exit(128 + exc.signum) from None
        except KeyboardInterrupt:
            err.print("interrupted")
            raise typer.Exit(128 + signal.SIGINT) from None
        except typer.Exit:
            raise
        except BrokenPipeError:
            _silence(sys.stdout)
            raise typer.Exit(EXIT_INVALID) from None
        except OSError as exc:
            where = f"{exc.filename}: " if exc.filename else ""
            err.print(f"error: {where}{os.strerror(exc.errno) if exc.errno else exc}", markup=False)
            raise typer.Exit(EXIT_INVALID) from None
        except Exception as exc:
            if os.environ.get("UAVDSL_DEBUG"):
                raise
            err.print(
                f"internal error: {type(exc).__name__}: {exc}\n"
                "(set UAVDSL_DEBUG=1 for the traceback)",
                markup=False,
                soft_wrap=True,
            )
            raise typer.Exit(EXIT_INTERNAL) from None

    return wrapper  # type: ignore[return-value]


def _load(path: Path, disable: list[str] | None, formulation: Formulation | None = None) -> Any:
    from uavdsl.mission.loader import load_mission
    from uavdsl.mission.problems import condense

    mission = load_mission(
        path, disabled=disable or (), formulation=formulation.value if formulation else None
    )
    for w in condense(mission.warnings):
        err.print(w.format(mission.file), markup=False, soft_wrap=True)
    return mission


# --- validate / schema / plugins -------------------------------------------------------------


@app.command()
@handled
def validate(mission: MissionArg, disable: DisableOpt = None, as_json: JsonOpt = False) -> None:
    """Check a mission file; print every problem as FILE:LINE:COL: yaml.path: message."""
    if as_json:
        _validate_json(mission, disable)
        return
    loaded = _load(mission, disable)
    out.print(
        f"{loaded.file}: ok — {len(loaded.uavs)} UAV(s), {len(loaded.spec.waypoints)} waypoint(s), "
        f"plugins: {', '.join(loaded.active)}",
        markup=False,
    )


def _validate_json(mission: Path, disable: list[str] | None) -> None:
    from uavdsl.mission.loader import load_mission
    from uavdsl.mission.problems import MAX_MESSAGE, MissionError, condense, format_path, shorten

    def problem(p: Any, file: str) -> dict[str, Any]:
        return {
            "severity": "error" if p.is_error else "warning",
            "file": file,
            "line": p.line,
            "column": p.column,
            "path": format_path(p.path),
            "message": shorten(p.message, MAX_MESSAGE),
        }

    try:
        loaded = load_mission(mission, disabled=disable or ())
    except MissionError as exc:
        found = [problem(p, exc.file) for p in condense(exc.problems)]
        _print_json({"ok": False, "problems": found})
        raise typer.Exit(EXIT_INVALID) from None
    _print_json(
        {
            "ok": True,
            "mission": loaded.name,
            "uavs": list(loaded.uavs),
            "waypoints": [w.id for w in loaded.spec.waypoints],
            "plugins": list(loaded.active),
            "problems": [problem(p, loaded.file) for p in condense(loaded.warnings)],
        }
    )


@app.command()
@handled
def schema(
    output: Annotated[
        Path, typer.Option("-o", "--output", help="Folder for the schema files.")
    ] = Path("schemas"),
    force: Annotated[bool, typer.Option("--force", help="Overwrite changed files.")] = False,
) -> None:
    """Write mission.schema.json, solution.schema.json (core plus every registered plugin) and
    bench.schema.json (JSON Schema draft-07, for yaml-language-server)."""
    from uavdsl.schema import write_schemas

    for path, written in write_schemas(output, force=force):
        out.print(f"{'wrote' if written else 'unchanged'} {path}", markup=False)


@app.command()
@handled
def plugins(as_json: JsonOpt = False) -> None:
    """List the registered plugins: YAML section, paper equations, dependencies, replacements."""
    from uavdsl.contract.registry import discover

    reg = discover()
    if as_json:
        _print_json(
            [
                {
                    "name": p.name,
                    "section": p.name if p.Config else None,
                    "default_active": bool(p.default_active),
                    "equations": list(dict.fromkeys(p.equations)),
                    "requires": list(p.requires),
                    "replaces": p.replacements(),
                    "origin": reg.origins[p.name],
                }
                for p in reg
            ]
        )
        return
    table = Table(title="uavdsl plugins")
    for col in ("plugin", "YAML section", "equations", "requires", "replaces", "origin"):
        table.add_column(col, no_wrap=col in ("plugin", "origin"))
    for p in reg:
        section = "(always)" if p.name == "core" else (p.name if p.Config else "-")
        if p.default_active and p.name != "core":
            section += " (default on)"
        changes = [f"{t} → {what}" for t, what in p.replacements().items()]
        table.add_row(
            p.name,
            section,
            ", ".join(dict.fromkeys(p.equations)),
            ", ".join(p.requires) or "-",
            "\n".join(changes) or "-",
            reg.origins[p.name].removeprefix("entry point "),
        )
    out.print(table)


# --- build / export / derive -----------------------------------------------------------------


@app.command()
@handled
def build(
    mission: MissionArg,
    stats: Annotated[
        bool, typer.Option("--stats", help="Rows/columns/binaries/nonzeros per family.")
    ] = False,
    disable: DisableOpt = None,
    formulation: FormulationOpt = None,
    as_json: JsonOpt = False,
) -> None:
    """Build the model and report its size and build time."""
    from dataclasses import asdict

    from uavdsl.assembly.builder import build_model
    from uavdsl.assembly.stats import family_stats, variable_stats
    from uavdsl.results.extract import model_size

    loaded = _load(mission, disable, formulation)
    built = build_model(loaded)
    size = model_size(built)
    if as_json:
        report: dict[str, Any] = {
            "mission": loaded.name,
            **size,
            "build_seconds": built.seconds,
            "phase_seconds": built.phase_seconds,
        }
        if stats:
            report["families"] = [asdict(f) for f in family_stats(built)]
            report["variables"] = [asdict(v) for v in variable_stats(built)]
        _print_json(report)
        return
    out.print(
        f"{loaded.name}: {size['rows']} rows, {size['columns']} columns, "
        f"{size['binaries']} binaries; "
        f"built in {built.seconds:.2f} s "
        f"({', '.join(f'{k} {v:.2f}' for k, v in built.phase_seconds.items())})",
        markup=False,
    )
    if stats:
        _print_stats(built)


def _print_stats(built: Any) -> None:
    from uavdsl.assembly.stats import family_stats, variable_stats

    t = Table(title="constraint families")
    for col in ("plugin", "family", "paper", "rows", "nonzeros", "seconds", "status"):
        t.add_column(col, justify="right" if col in ("rows", "nonzeros", "seconds") else "left")
    for f in family_stats(built):
        t.add_row(
            f.plugin,
            f.family,
            f.equations,
            str(f.rows) if not f.replaced_by else "-",
            str(f.nonzeros) if not f.replaced_by else "-",
            f"{f.seconds:.3f}",
            f"not built ({f.replaced_by})" if f.replaced_by else "built",
        )
    for rec in built.records:
        if rec.member.kind == "objective":
            t.add_row(
                rec.plugin,
                f"objective.{rec.member.name}",
                rec.member.equations,
                "",
                "",
                "",
                f"not built ({rec.replaced_by})" if rec.replaced_by else "built",
            )
    out.print(t)
    v = Table(title="variables")
    for col in ("plugin", "variable", "columns", "binaries", "fixed"):
        v.add_column(col, justify="right" if col in ("columns", "binaries", "fixed") else "left")
    for s in variable_stats(built):
        v.add_row(s.plugin, s.name, str(s.columns), str(s.binaries), str(s.fixed))
    out.print(v)


class StartKind(StrEnum):
    routes = "routes"
    grounded = "grounded"
    none = "none"


class ExportFormat(StrEnum):
    lp = "lp"
    mps = "mps"


@app.command()
@handled
def export(
    mission: MissionArg,
    output: Annotated[
        Path, typer.Option("-o", "--output", help="File to write.", show_default=False)
    ],
    fmt: Annotated[
        ExportFormat | None,
        typer.Option("--format", help="lp or mps (default: from the file suffix, else lp)."),
    ] = None,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
    disable: DisableOpt = None,
    formulation: FormulationOpt = None,
) -> None:
    """Write the model as LP or MPS with readable names (for HiGHS, SCIP, Gurobi, CPLEX)."""
    from uavdsl.assembly.builder import build_model
    from uavdsl.results.files import cannot_write, check_new_file, refuse_symlink
    from uavdsl.solver.export import write_model

    check_new_file(output, force)
    loaded = _load(mission, disable, formulation)
    built = build_model(loaded)
    kind = fmt.value if fmt else ("mps" if output.suffix.lower() == ".mps" else "lp")
    refuse_symlink(output)  # again: the build took a while
    try:
        write_model(built, output, kind)
    except OSError as exc:
        raise cannot_write(output, exc) from None
    out.print(f"wrote {output} ({kind}, maximise)", markup=False)


@app.command()
@handled
def derive(
    mission: MissionArg,
    as_json: JsonOpt = False,
    disable: DisableOpt = None,
) -> None:
    """Print every parameter the model derives per UAV before solving."""
    from uavdsl.derive import derived_parameters

    loaded = _load(mission, disable)
    data = derived_parameters(loaded)
    if as_json:
        _print_json(data)
        return
    for uav, groups in data.items():
        t = Table(title=f"derived parameters of {uav}")
        t.add_column("plugin")
        t.add_column("parameter")
        t.add_column("value", justify="right")
        for plugin, values in groups.items():
            for name, value in values.items():
                t.add_row(plugin, name, f"{value:.6g}" if isinstance(value, float) else str(value))
        out.print(t)


# --- solve / verify / docs -------------------------------------------------------------------


@app.command()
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
    threads: Annotated[int | None, typer.Option("--threads", show_default=False)] = None,
    seed: Annotated[int | None, typer.Option("--seed", show_default=False)] = None,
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
    from uavdsl.solver.highs import InterruptGuard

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
    exports = [_export_format(f) for f in export or []]
    if plot_to is not None:
        _check_plot_target(Path(f"plot.{plot_to.lstrip('.')}"))
    with InterruptGuard() as guard:
        loaded = _load(mission, disable, formulation)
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
            _write_exports(solution, exports, target.target, None, force, quiet=as_json)
        if plot_to is not None and solution.uavs:
            _write_plot(solution, target.target / f"plot.{plot_to.lstrip('.')}")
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
    from uavdsl.results.extract import extract_solution
    from uavdsl.results.files import OutputWriteError
    from uavdsl.solver.highs import Interrupted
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


def available_cores() -> int:
    """Cores this process may run on (its CPU affinity), the upper bound of ``--threads``."""
    if hasattr(os, "sched_getaffinity"):
        return len(os.sched_getaffinity(0)) or 1
    return os.cpu_count() or 1


def _summary(solution: Any, folder: Path | None, as_json: bool = False) -> None:
    if as_json:
        _print_json(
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


@app.command()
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

    loaded = _load(mission, None) if mission else None
    cap = MAX_SOLUTION_BYTES
    if loaded is not None:  # a tighter cap from its grid, fleet and size
        embedded = len(json.dumps(loaded.normalised(), indent=1))
        cap = solution_size_cap(len(loaded.uavs), len(loaded.grid.T_f), embedded)
    report = verify_result(solution, loaded, max_bytes=cap)
    if as_json:
        from dataclasses import asdict

        _print_json(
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


@app.command()
@handled
def plot(
    solution: Annotated[
        Path, typer.Argument(help="solution.json or its folder.", show_default=False)
    ],
    output: Annotated[
        Path | None,
        typer.Option(
            "-o",
            "--output",
            help="PNG, PDF, SVG or HTML (interactive) file, by its suffix (default: plot.png "
            "next to the solution).",
            show_default=False,
        ),
    ] = None,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
) -> None:
    """Plot the mission like the paper's Figs. 7-11: map, 3-D view, time windows, altitude,
    speed and fuel, with every active plugin's layers."""
    from uavdsl.results.files import check_new_file, read_solution

    target = output or (solution if solution.is_dir() else solution.parent) / "plot.png"
    _check_plot_target(target)
    sol = read_solution(solution)
    check_new_file(target, force)
    _write_plot(sol, target)


def _check_plot_target(target: Path) -> None:
    """The suffix is one we write, and its extra is installed: said before any work is done."""
    import importlib.util

    suffix = target.suffix.lower()
    if suffix not in (".png", ".pdf", ".svg", ".html"):
        err.print(
            f"error: {target}: the plot is written as .png, .pdf, .svg or .html", markup=False
        )
        raise typer.Exit(EXIT_INVALID)
    needs, extra = ("plotly", "html") if suffix == ".html" else ("matplotlib", "plot")
    if importlib.util.find_spec(needs) is None:
        err.print(
            f"error: a {suffix} plot needs {needs}: pip install 'uavdsl[{extra}]'", markup=False
        )
        raise typer.Exit(EXIT_INVALID)


def _write_plot(sol: Any, target: Path, basemap: bool = False) -> None:
    from uavdsl.results.files import cannot_write
    from uavdsl.results.plot import BasemapError, plot_solution

    try:
        written = plot_solution(sol, target, basemap=basemap)
    except OSError as exc:
        raise cannot_write(target, exc) from None
    except BasemapError as exc:
        err.print(f"error: {exc}", markup=False)
        raise typer.Exit(EXIT_INVALID) from None
    out.print(f"wrote {written}", markup=False)


def _export_format(name: str) -> Any:
    from uavdsl.exports.formats import FORMATS

    if name not in FORMATS:
        err.print(
            f"error: unknown --format {name!r}; choose one of {', '.join(FORMATS)}", markup=False
        )
        raise typer.Exit(EXIT_INVALID)
    return FORMATS[name]


def _write_exports(
    sol: Any,
    formats: list[Any],
    folder: Path,
    output: Path | None,
    force: bool,
    quiet: bool = False,
) -> list[Path]:
    """Write ``sol`` in every format (into ``folder``, or to ``output`` for a single format)."""
    from uavdsl.exports.formats import default_output, format_notes, write_export
    from uavdsl.exports.plan import geo_plan

    plan = geo_plan(sol)
    written: list[Path] = []
    for fmt in formats:
        target = output or default_output(folder, plan, fmt)
        for note in format_notes(plan, fmt):
            err.print(f"note: {note}", markup=False, soft_wrap=True)
        for path in write_export(plan, fmt, target, force):
            written.append(path)
            if not quiet:
                out.print(f"wrote {path}", markup=False)
    return written


@app.command()
@handled
def init(
    name: Annotated[
        str, typer.Argument(help="Mission name; writes NAME.yaml.", show_default=False)
    ],
    folder: Annotated[Path, typer.Option("-o", "--output", help="Folder to write into.")] = Path(),
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
) -> None:
    """Write a commented starter mission NAME.yaml that validates and solves as it is."""
    from uavdsl.starter import StarterError, write_init

    try:
        path = write_init(name, folder, force)
    except StarterError as exc:
        err.print(f"error: {exc}", markup=False)
        raise typer.Exit(EXIT_INVALID) from None
    out.print(f"wrote {path}; next: uavdsl solve {path}", markup=False)


@app.command()
@handled
def examples(
    copy: Annotated[
        list[str] | None,
        typer.Option(
            "--copy",
            help="Copy this example (repeatable; 'all' for every one).",
            show_default=False,
        ),
    ] = None,
    folder: Annotated[Path, typer.Option("-o", "--output", help="Folder to copy into.")] = Path(),
    force: Annotated[bool, typer.Option("--force", help="Overwrite existing files.")] = False,
    as_json: JsonOpt = False,
) -> None:
    """List the example missions shipped with uavdsl, or copy them out to edit and solve."""
    from uavdsl.starter import StarterError, copy_example, examples, summary

    shipped = examples()
    if not copy:
        if as_json:
            _print_json([{"name": n, "description": summary(t)} for n, t in shipped.items()])
            return
        table = Table(title="uavdsl examples (uavdsl examples --copy NAME)")
        table.add_column("name", no_wrap=True)
        table.add_column("description")
        for n, t in shipped.items():
            table.add_row(n, summary(t))
        out.print(table)
        return
    names = list(shipped) if "all" in copy else copy
    try:
        written = [copy_example(n, folder, force) for n in names]
    except StarterError as exc:
        err.print(f"error: {exc}", markup=False)
        raise typer.Exit(EXIT_INVALID) from None
    for path in written:
        out.print(f"wrote {path}", markup=False)


@app.command("export-plan")
@handled
def export_plan(
    solution: Annotated[
        Path, typer.Argument(help="solution.json or its folder.", show_default=False)
    ],
    fmt: Annotated[
        list[str],
        typer.Option(
            "--format",
            "-f",
            help="qgc, wpl, geojson, kml, czml or netcdf (repeatable).",
            show_default=False,
        ),
    ],
    output: Annotated[
        Path | None,
        typer.Option(
            "-o",
            "--output",
            help="Output file, with one --format (default: <mission><suffix> next to the "
            "solution; per-UAV formats add -<uav> for a fleet).",
            show_default=False,
        ),
    ] = None,
    force: Annotated[bool, typer.Option("--force", help="Overwrite existing files.")] = False,
    as_json: JsonOpt = False,
) -> None:
    """Write a solved plan for ground stations and GIS tools (WGS84 needs the mission's origin)."""
    from uavdsl.results.files import read_solution

    formats = [_export_format(f) for f in fmt]
    if output is not None and len(formats) > 1:
        err.print("error: -o names one file; give one --format with it, or none for defaults")
        raise typer.Exit(EXIT_INVALID)
    sol = read_solution(solution)
    folder = solution if solution.is_dir() else solution.parent
    written = _write_exports(sol, formats, folder, output, force, quiet=as_json)
    if as_json:
        _print_json({"written": [str(p) for p in written]})


@app.command()
@handled
def docs(
    output: Annotated[Path, typer.Option("-o", "--output", help="Docs folder.")] = Path("docs"),
    check: Annotated[
        bool, typer.Option("--check", help="Fail if the pages are stale instead of writing.")
    ] = False,
    force: Annotated[bool, typer.Option("--force", help="Overwrite changed pages.")] = False,
) -> None:
    """Regenerate the equation table and the mission-language reference from the plugins."""
    from uavdsl.docsgen import render_pages
    from uavdsl.results.files import write_generated

    pages = {output / name: text for name, text in render_pages().items()}
    stale = []
    if check:
        for path, text in pages.items():
            if not path.exists() or path.read_text(encoding="utf-8") != text:
                stale.append(str(path))
    else:
        for path, written in write_generated(pages, force):
            out.print(f"{'wrote' if written else 'unchanged'} {path}", markup=False)
    if stale:
        err.print("stale: " + ", ".join(stale) + " (run `uavdsl docs`)")
        raise typer.Exit(EXIT_INVALID)


COMMANDS_GROUP = "uavdsl.commands"
"""Entry-point group of command groups (name → ``typer.Typer``): ``uavdsl rcp`` comes from
``rcp = "uavdsl_plugins.rcp.cli:app"``; a third-party package adds its own the same way."""


# --- generate / bench ----------------------------------------------------------------------


@app.command()
@handled
def generate(
    output: Annotated[
        Path, typer.Option("-o", "--output", help="Mission file to write.", show_default=False)
    ],
    seed: Annotated[int, typer.Option("--seed", help="Instance seed (same file everywhere).")] = 1,
    fine_steps: Annotated[int, typer.Option("--fine-steps", help="n_f (paper: 0..9).")] = 1,
    uavs: Annotated[int, typer.Option("--uavs", help="UAVs at the hub.")] = 1,
    steps: Annotated[int, typer.Option("--steps", help="Coarse steps T of 0.1 h.")] = 40,
    waypoints: Annotated[int, typer.Option("--waypoints")] = 15,
    airspaces: Annotated[int, typer.Option("--airspaces")] = 2,
    types: Annotated[
        str, typer.Option("--types", help="UAV types, comma-separated, cycled over the fleet.")
    ] = "heron-tp",
    model: Annotated[
        str,
        typer.Option(
            "--model",
            help="extended: the paper's Sect. 4 model and objective (3'); basic: (2) and (3).",
        ),
    ] = "extended",
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
) -> None:
    """Write an instance of the paper's Sect. 4.1.1 family (docs/performance.md)."""
    from uavdsl.bench.family import Family, FamilyError, mission_text
    from uavdsl.results.files import check_new_file, write_text_atomic

    family = Family(
        seed, fine_steps, uavs, steps, waypoints, airspaces, tuple(types.split(",")), model
    )
    try:
        text = mission_text(family)
    except FamilyError as exc:
        err.print(f"error: {exc}", markup=False)
        raise typer.Exit(EXIT_INVALID) from None
    check_new_file(output, force)
    write_text_atomic(output, text)
    out.print(f"wrote {output} ({family.name})", markup=False)


@app.command()
@handled
def bench(
    spec: Annotated[Path, typer.Argument(help="Bench spec YAML.", show_default=False)],
    output: Annotated[
        Path, typer.Option("-o", "--output", help="Results folder.", show_default=False)
    ],
    workers: Annotated[
        int | None,
        typer.Option(
            "--workers", help="Runs at once (default: cores / threads per run).", show_default=False
        ),
    ] = None,
    dask: Annotated[
        str | None,
        typer.Option(
            "--dask", help="Address of a dask.distributed scheduler to run on.", show_default=False
        ),
    ] = None,
    resume: Annotated[
        bool, typer.Option("--resume", help="Keep the finished runs, run only the rest.")
    ] = False,
    force: Annotated[bool, typer.Option("--force", help="Discard earlier results.")] = False,
    report_only: Annotated[
        bool, typer.Option("--report-only", help="Only rewrite the summary and figures.")
    ] = False,
    doc: Annotated[
        Path | None,
        typer.Option(
            "--doc",
            help="Also fill this page's bench table (docs/performance.md).",
            show_default=False,
        ),
    ] = None,
) -> None:
    """Run every mission of SPEC with every setting; write results.csv, summary.md, figures.

    Each run is one process (a dask task with --dask); the CSV is rewritten after every run, so
    an interrupted bench keeps what finished (--resume continues it).
    """
    from uavdsl.bench.report import write_report
    from uavdsl.bench.run import run_bench
    from uavdsl.bench.spec import load_spec

    bench_spec, missions = load_spec(spec)
    results = output / "results.csv"
    if report_only:
        if not results.is_file():
            err.print(f"error: {results}: no results to report", markup=False)
            raise typer.Exit(EXIT_INVALID)
    else:
        if results.exists() and not (resume or force):
            err.print(
                f"error: {output} holds earlier results; --resume continues them, "
                "--force starts over",
                markup=False,
            )
            raise typer.Exit(EXIT_INVALID)
        cores = available_cores()
        if workers is not None and not 1 <= workers <= (10_000 if dask else cores):
            err.print(f"error: --workers must be >= 1 and <= {cores} (the cores here)")
            raise typer.Exit(EXIT_INVALID)
        if workers is None and dask is None:
            workers = max(1, cores // bench_spec.threads)
        output.mkdir(parents=True, exist_ok=True)
        if force and results.exists():
            results.unlink()
        failed = 0
        for result in run_bench(bench_spec, missions, output, workers, dask):
            failed += not result.ok
            line = f"{result.key}: " + (
                f"{result.value['status']} objective {result.value['objective']}"
                f" in {result.value['solve_seconds']:.1f} s"
                if result.ok
                else f"error: {result.error}"
            )
            out.print(line, markup=False)
        if failed:
            err.print(f"{failed} run(s) failed; results.csv names them", markup=False)
    summary = write_report(bench_spec, output, doc)
    out.print(summary, markup=False)


def add_command_groups(target: typer.Typer) -> None:
    """Mount every installed command group; one that fails to load is named and skipped."""
    from importlib.metadata import entry_points

    taken = {c.name for c in target.registered_commands} | {
        g.name for g in target.registered_groups
    }
    for ep in sorted(entry_points(group=COMMANDS_GROUP), key=lambda e: e.name):
        if ep.name in taken:
            continue
        try:
            sub = ep.load()
            if not isinstance(sub, typer.Typer):
                raise TypeError(f"{ep.value} is not a typer.Typer")
        except Exception as exc:
            err.print(f"warning: command group {ep.name!r} not loaded: {exc}", markup=False)
            continue
        target.add_typer(sub, name=ep.name)
        taken.add(ep.name)


def main() -> None:
    """Console-script entry point."""
    try:
        add_command_groups(app)
        app()
    except SystemExit:
        raise
    except BaseException as exc:  # pragma: no cover - last line of defence
        if os.environ.get("UAVDSL_DEBUG"):
            raise
        print(f"internal error: {type(exc).__name__}: {exc}", file=sys.stderr)
        sys.exit(EXIT_INTERNAL)


if __name__ == "__main__":  # pragma: no cover
    main()
