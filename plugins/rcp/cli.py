"""``uavdsl rcp``: generate, bound, solve and benchmark Random Circle Problems (Sect. 3, 4.3).

Registered through the ``uavdsl.commands`` entry-point group, like any third-party command.
"""

from __future__ import annotations

import json
import math
import signal
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from uavdsl.plugin import (
    EXIT_FEASIBLE,
    EXIT_INVALID,
    EXIT_NO_SOLUTION,
    EXIT_OK,
    available_cores,
    err,
    handled,
    out,
)

if TYPE_CHECKING:
    from uavdsl.plugin import LoadedMission

app = typer.Typer(
    name="rcp",
    help="Random Circle Problems (Sect. 3): generate instances, print the paper's bounds, "
    "search T^min with the sequential method, run the benchmark.",
    no_args_is_help=True,
    add_completion=False,
)

Dim = Annotated[int, typer.Option("--dim", help="2 (Sect. 3.1) or 3 (Sect. 3.2).")]


def _check_dim(dim: int) -> None:
    if dim not in (2, 3):
        err.print(f"error: --dim must be 2 or 3, got {dim}")
        raise typer.Exit(EXIT_INVALID)


@app.command()
@handled
def generate(
    uavs: Annotated[int, typer.Option("--uavs", help="Fleet size N.")],
    output: Annotated[Path, typer.Option("-o", "--output", help="Mission file to write.")],
    seed: Annotated[int, typer.Option("--seed", help="Instance seed (same file everywhere).")] = 1,
    dim: Dim = 2,
    even: Annotated[bool, typer.Option("--even", help="Evenly spaced start angles.")] = False,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
) -> None:
    """Write an RCP mission: N heron-tp on a circle, each bound for the opposite point."""
    from uavdsl.plugin import check_new_file, with_modeline, write_text_atomic
    from uavdsl_plugins.rcp.generate import GenerateError, RcpFamily
    from uavdsl_plugins.rcp.generate import generate as make

    _check_dim(dim)
    if uavs < 1 or seed < 0:
        err.print("error: --uavs must be >= 1 and --seed >= 0")
        raise typer.Exit(EXIT_INVALID)
    check_new_file(output, force)
    try:
        text = make(RcpFamily(uavs=uavs, seed=seed, dim=dim, even=even))
    except GenerateError as exc:
        err.print(f"error: {exc}", markup=False)
        raise typer.Exit(EXIT_INVALID) from None
    write_text_atomic(output, with_modeline(text))  # the editor finds the installed schema
    out.print(f"wrote {output}", markup=False)


@app.command()
@handled
def bounds(
    mission: Annotated[Path, typer.Argument(help="RCP mission file.", show_default=False)],
    as_json: Annotated[bool, typer.Option("--json", help="Print JSON.")] = False,
) -> None:
    """The paper's bounds without solving: T_lower, Proposition 4 (2-D) / 5 (3-D), Corollary 2
    (evenly spaced fleets), and the horizon from which the construction is a warm start."""
    from uavdsl_plugins.rcp.construct import model_steps
    from uavdsl_plugins.rcp.instance import Instance, paper_bounds

    loaded = _rcp_mission(mission)
    inst = Instance.from_mission(loaded)
    b = paper_bounds(inst)
    sizing = model_steps(loaded)
    data = {
        "t_lower": b.t_lower,
        "t_upper": b.t_upper,
        "t_corollary2": b.t_corollary2,
        "t_construction": sizing.steps,
        "t_prime": b.t_prime,
        "r_ub": round(b.r_ub, 6),
        "layers": None if b.layers is None else list(b.layers),
    }
    if as_json:
        out.print(json.dumps(data), markup=False, soft_wrap=True)
        return
    for key, value in data.items():
        line = f"{key:15s} {value!s:8s} {_explain(key, inst, sizing.speed)}"
        out.print(line, markup=False, soft_wrap=True)


def _explain(key: str, inst: Any, held: float) -> str:
    """What a number of ``uavdsl rcp bounds`` means, with the instance's values."""
    r, v, dt = inst.radius, inst.fastest, inst.dt
    prop = "Proposition 4" if inst.dim == 2 else "Proposition 5"
    texts = {
        "t_lower": f"T_lower = ⌈2r/(v̄Δt)⌉: the diameter 2r = {2 * r:g} km at the top speed "
        f"v̄ = {v:g} km/h in steps of Δt = {dt:g} h; no plan is shorter",
        "t_upper": f"{prop} at v̄ = {inst.slowest:g} km/h: straight in until a pair comes within "
        "‖ε‖, half a circle at r_ub, straight out (a plan in the paper's model)",
        "t_corollary2": "Corollary 2, for evenly spaced fleets only"
        + (" (this one is not)" if not inst.evenly_spaced() else ""),
        "t_construction": f"the same construction at the speed this model holds in every "
        f"direction, cos(π/K) f(g) v̄ = {held:.1f} km/h: the first plan of `uavdsl rcp solve`",
        "t_prime": "t': the last step of the straight flight in before a pair would come within "
        "‖ε‖ (17)–(18)",
        "r_ub": "r_ub = ‖C − r(t')‖ (km): the radius of the construction's half circle",
        "layers": "Proposition 5: the altitude layer of each UAV"
        if inst.dim == 3
        else "2-D: one layer",
    }
    return texts[key]


def _rcp_mission(path: Path) -> LoadedMission:
    from uavdsl.plugin import load_mission

    loaded = load_mission(path)
    if "rcp" not in loaded.active:
        err.print(f"error: {path}: no rcp section, not a Random Circle Problem", markup=False)
        raise typer.Exit(EXIT_INVALID)
    return loaded


#: The file beside the plan that records the search: interval, attempts, bounds.
SEARCH_FILE = "rcp-search.json"


@app.command()
@handled
def solve(
    mission: Annotated[Path, typer.Argument(help="RCP mission file.", show_default=False)],
    output: Annotated[Path, typer.Option("-o", "--output", help="Folder for the best plan.")],
    time_limit: Annotated[
        float,
        typer.Option("--time-limit", help="Seconds of wall clock for the whole search."),
    ] = 300.0,
    method: Annotated[
        str,
        typer.Option(
            "--method",
            help="search: from both sides (construction, speed relaxation, arrival MIP); "
            "sequential: the paper's walk up from T_lower.",
        ),
    ] = "search",
    threads: Annotated[
        int | None,
        typer.Option("--threads", help="HiGHS threads (default: HiGHS's).", show_default=False),
    ] = None,
    keep_going: Annotated[
        bool,
        typer.Option(
            "--keep-going",
            help="sequential: after an undecided T go on to the first feasible one.",
        ),
    ] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print the result as JSON.")] = False,
    force: Annotated[bool, typer.Option("--force", help="Overwrite existing outputs.")] = False,
) -> None:
    """T^min within --time-limit: writes the best plan found and the proven interval
    [T_proven_infeasible + 1, T_best] (rcp-search.json) into the folder on every exit that has
    a plan. Exit 0: T^min proven; 3: a plan, the interval still open; 5: no plan."""
    from uavdsl.plugin import InterruptGuard, OutputFolder
    from uavdsl_plugins.rcp.search import Attempt, SearchResult, search
    from uavdsl_plugins.rcp.sequential import Iteration, solve_sequential

    cores = available_cores()
    if not 0 < time_limit < math.inf or (threads is not None and not 1 <= threads <= cores):
        err.print(
            f"error: --time-limit must be a finite number > 0 and --threads within 1..{cores} "
            "(the cores here)"
        )
        raise typer.Exit(EXIT_INVALID)
    if method not in ("search", "sequential"):
        err.print(f"error: --method must be search or sequential, got {method!r}", markup=False)
        raise typer.Exit(EXIT_INVALID)
    _rcp_mission(mission)

    def show(it: Attempt | Iteration) -> None:
        if as_json:
            return
        if isinstance(it, Attempt):
            what = {"plan": f"plan arriving at {it.arrival}", "infeasible": "infeasible"}
            done = what.get(it.outcome, "undecided")
            err.print(
                f"T = {it.t} ({it.side}, {it.how}): {done} in {it.seconds:.1f} s", markup=False
            )
            return
        how = f" ({it.proof})" if it.proof else ""
        start = f", start {it.start}" if it.start else ""
        err.print(f"T = {it.t}: {it.status}{how} in {it.seconds:.1f} s{start}", markup=False)

    # inside deferred() a signal stops HiGHS (keeping its plan) and ends the search
    with (
        InterruptGuard() as guard,
        OutputFolder(output, force, extra=(SEARCH_FILE,)) as target,
        guard.deferred(),
    ):
        result: SearchResult | Any
        if method == "search":
            result = search(mission, time_limit, threads, show)
        else:
            result = solve_sequential(mission, time_limit, threads, show, keep_going)
        data = result.as_dict()
        if result.solution is not None:
            target.stage()
            target.write(result.solution, result.log)
            target.write_file(SEARCH_FILE, json.dumps(data, indent=1) + "\n")
            target.commit()
    if as_json:
        out.print(json.dumps(data), markup=False, soft_wrap=True)
    else:
        lo, hi = data["interval"]
        found = f"T^min = {result.t_min}" if result.t_min is not None else "T^min unknown"
        if result.t_min is None and hi is not None:
            found += f", in [{lo}, {hi}]: a plan arriving at {hi}"
        elif hi is None:
            found += f", at least {lo}"
        out.print(
            f"{found} (T_lower {result.t_lower}, Proposition bound {result.t_upper}, "
            f"construction {result.t_construction}) in {result.seconds:.1f} s"
            + (f"; plan in {output}" if result.solution is not None else ""),
            markup=False,
        )
    if guard.signum is not None:
        kept = f"kept the plan of T = {result.t_best} in {output}" if result.solution else "no plan"
        err.print(f"interrupted by {signal.Signals(guard.signum).name}: {kept}", markup=False)
        raise typer.Exit(128 + guard.signum)
    if result.corollary1 is False:
        err.print("warning: T^min outside Corollary 1's [T_lower, π/2 T_lower]", markup=False)
    codes = {"solved": EXIT_OK, "feasible": EXIT_FEASIBLE, "unknown": EXIT_NO_SOLUTION}
    raise typer.Exit(codes[result.status])


@app.command()
@handled
def bench(
    output: Annotated[Path, typer.Option("-o", "--output", help="Folder for CSV and figures.")],
    uavs: Annotated[str, typer.Option("--uavs", help="Fleet sizes, e.g. 2:8 or 2,4,6.")] = "2:5",
    instances: Annotated[int, typer.Option("--instances", help="Seeds 1..K per size.")] = 5,
    dim: Dim = 2,
    time_limit: Annotated[
        float, typer.Option("--time-limit", help="Seconds of wall clock per instance.")
    ] = 300.0,
    method: Annotated[
        str, typer.Option("--method", help="search (default) or sequential, as rcp solve.")
    ] = "search",
    workers: Annotated[
        int | None, typer.Option("--workers", help="Processes (default: one per core).")
    ] = None,
    dask: Annotated[
        str | None,
        typer.Option("--dask", help="Address of a dask.distributed scheduler to spread over."),
    ] = None,
) -> None:
    """Generate instances per fleet size, search T^min on each in parallel (one HiGHS thread
    each), write rcp-bench.csv and figures like the paper's Fig. 12, 13 and 15. Resumes: rows
    of an earlier run in the folder with the same --dim, --time-limit and --method are kept."""
    from uavdsl_plugins.rcp.bench import figures, run_bench, summary

    _check_dim(dim)
    sizes = _sizes(uavs)
    cores = available_cores()
    if dask is None and workers is not None and not 1 <= workers <= cores:
        err.print(f"error: --workers must be within 1..{cores} (the cores here)")
        raise typer.Exit(EXIT_INVALID)
    if instances < 1 or not 0 < time_limit < math.inf or (workers is not None and workers < 1):
        err.print("error: --instances must be >= 1, --time-limit finite and > 0 and --workers >= 1")
        raise typer.Exit(EXIT_INVALID)
    if method not in ("search", "sequential"):
        err.print(f"error: --method must be search or sequential, got {method!r}", markup=False)
        raise typer.Exit(EXIT_INVALID)

    def show(row: dict[str, object]) -> None:
        err.print(
            f"N = {row['uavs']} seed {row['seed']}: {row['status']} T^min {row['t_min']} "
            f"in [{row['interval_low']}, {row['t_best']}] in {row['seconds']} s "
            f"{row['error'] or ''}",
            markup=False,
        )

    rows = run_bench(sizes, instances, dim, time_limit, output, workers, show, method, dask)
    for path in figures(rows, output, dim):
        out.print(f"wrote {path}", markup=False)
    out.print(f"wrote {output / 'rcp-bench.csv'}", markup=False)
    for t in summary(rows):
        med = "-" if t["median_seconds"] is None else f"{t['median_seconds']:.1f}"
        out.print(
            f"N = {t['uavs']:2d}: solved {t['solved']}/{t['instances']}, median {med} s, "
            f"median T^min {t['t_min_median']}, median best plan {t['t_best_median']}, "
            f"median bound {t['t_upper_median']}",
            markup=False,
        )


@app.command()
@handled
def plot(
    solution: Annotated[
        Path,
        typer.Argument(help="solution.json of an RCP plan, or its folder.", show_default=False),
    ],
    at: Annotated[
        str, typer.Option("--at", help="Coarse steps to draw, e.g. 10,20,30 (the paper's Fig. 14).")
    ],
    output: Annotated[
        Path | None,
        typer.Option(
            "-o",
            "--output",
            help="PNG file (default: snapshots.png next to the solution).",
            show_default=False,
        ),
    ] = None,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
) -> None:
    """Snapshots of the fleet at chosen steps: positions, tracks so far and each UAV's safety
    square (side ε: two squares overlap exactly when the pair conflicts)."""
    from uavdsl.plugin import check_new_file, load_mission_data, read_solution, write_bytes_atomic
    from uavdsl_plugins.rcp.snapshots import snapshot_png

    sol = read_solution(solution)
    target = output or (solution if solution.is_dir() else solution.parent) / "snapshots.png"
    if target.suffix.lower() != ".png":
        err.print(f"error: {target}: the snapshots are written as .png", markup=False)
        raise typer.Exit(EXIT_INVALID)
    try:
        steps = [int(x) for x in at.split(",") if x.strip()]
    except ValueError:
        steps = []
    horizon = sol.time_grid.steps
    if not steps or not all(0 <= k <= horizon for k in steps):
        err.print(
            f"error: --at {at!r}: give coarse steps within 0..{horizon}, e.g. 10,20,30",
            markup=False,
        )
        raise typer.Exit(EXIT_INVALID)
    mission = load_mission_data(sol.mission, f"{solution} (the plan's mission)")
    if "rcp" not in mission.active:
        err.print(f"error: {solution}: not the plan of a Random Circle Problem", markup=False)
        raise typer.Exit(EXIT_INVALID)
    check_new_file(target, force)
    write_bytes_atomic(target, snapshot_png(sol, mission, steps))
    out.print(f"wrote {target}", markup=False)


def _sizes(spec: str) -> list[int]:
    try:
        if ":" in spec:
            lo, hi = (int(x) for x in spec.split(":", 1))
            sizes = list(range(lo, hi + 1))
        else:
            sizes = [int(x) for x in spec.split(",")]
    except ValueError:
        sizes = []
    if not sizes or min(sizes) < 1:
        err.print(f"error: --uavs {spec!r}: give N, LO:HI or N1,N2,... with N >= 1")
        raise typer.Exit(EXIT_INVALID)
    return sizes
