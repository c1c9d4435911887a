"""``uavdsl generate`` and ``bench``: the paper's instance family and the benchmark runner.

``generate`` writes one instance of the Sect. 4.1.1 family; ``bench`` solves many missions with
many settings (docs/performance.md).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from uavdsl.cli.support import EXIT_INVALID, available_cores, err, handled, out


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
