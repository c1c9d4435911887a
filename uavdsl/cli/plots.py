"""``uavdsl plot`` and ``export-plan``: turn a solution into figures and ground-station files.

``solve --plot`` and ``solve --export`` reuse :func:`check_plot_target`, :func:`write_plot`,
:func:`export_format` and :func:`write_exports`, so both paths check and write alike.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer

from uavdsl.cli.support import EXIT_INVALID, JsonOpt, err, handled, out, print_json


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
    basemap: Annotated[
        bool,
        typer.Option(
            "--basemap",
            help="OpenStreetMap tiles under the map (a mission with an origin; .png, .pdf or "
            ".svg): needs the basemap extra (contextily) and network access to the tile server.",
        ),
    ] = False,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
) -> None:
    """Plot the mission like the paper's Figs. 7-11: map, 3-D view, time windows, altitude,
    speed and fuel, with every active plugin's layers."""
    from uavdsl.results.files import check_new_file, read_solution

    target = output or (solution if solution.is_dir() else solution.parent) / "plot.png"
    check_plot_target(target, basemap)
    sol = read_solution(solution)
    if basemap and not sol.mission.get("origin"):
        err.print(
            f"error: {solution}: --basemap needs a geographic mission (`origin: {{lat, lon, "
            "alt}`); this one is in km only",
            markup=False,
            soft_wrap=True,
        )
        raise typer.Exit(EXIT_INVALID)
    check_new_file(target, force)
    write_plot(sol, target, basemap)


def check_plot_target(target: Path, basemap: bool = False) -> None:
    """The suffix is one we write, and its extra is installed (with ``basemap``, contextily
    too, and a figure it can lie under): said before any work is done."""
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
    if not basemap:
        return
    if suffix == ".html":
        err.print(
            f"error: {target}: --basemap draws tiles under the .png, .pdf or .svg figure; the "
            ".html figure has none",
            markup=False,
            soft_wrap=True,
        )
        raise typer.Exit(EXIT_INVALID)
    if importlib.util.find_spec("contextily") is None:
        err.print(
            "error: --basemap needs contextily: pip install 'uavdsl[basemap]'",
            markup=False,
            soft_wrap=True,
        )
        raise typer.Exit(EXIT_INVALID)


def write_plot(sol: Any, target: Path, basemap: bool = False) -> None:
    from uavdsl.drawing.figure import BasemapError, plot_solution
    from uavdsl.results.files import cannot_write

    try:
        written = plot_solution(sol, target, basemap=basemap)
    except OSError as exc:
        raise cannot_write(target, exc) from None
    except BasemapError as exc:
        err.print(f"error: {exc}", markup=False, soft_wrap=True)
        raise typer.Exit(EXIT_INVALID) from None
    out.print(f"wrote {written}", markup=False)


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

    formats = [export_format(f) for f in fmt]
    if output is not None and len(formats) > 1:
        err.print("error: -o names one file; give one --format with it, or none for defaults")
        raise typer.Exit(EXIT_INVALID)
    sol = read_solution(solution)
    folder = solution if solution.is_dir() else solution.parent
    written = write_exports(sol, formats, folder, output, force, quiet=as_json)
    if as_json:
        print_json({"written": [str(p) for p in written]})


def export_format(name: str) -> Any:
    from uavdsl.exports.formats import FORMATS

    if name not in FORMATS:
        err.print(
            f"error: unknown --format {name!r}; choose one of {', '.join(FORMATS)}", markup=False
        )
        raise typer.Exit(EXIT_INVALID)
    return FORMATS[name]


def write_exports(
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
    if any(f.name in ("qgc", "wpl") for f in formats):
        _warn_kinematics(plan)
    return written


def _warn_kinematics(plan: Any) -> None:
    """The fixed-wing kinematic check of the exported missions, as warnings (the files stay)."""
    from uavdsl.exports.kinematics import track_findings

    for track in plan.tracks:
        findings = track_findings(plan, track)
        if not findings:
            continue
        err.print(
            f"warning: {track.uav}: an autopilot cannot fly the exported mission as planned "
            f"({len(findings)} finding{'s' if len(findings) != 1 else ''} of the fixed-wing "
            "kinematic check, docs/geography.md):",
            markup=False,
            soft_wrap=True,
        )
        shown: dict[str, int] = {}
        for f in findings:
            shown[f.criterion] = shown.get(f.criterion, 0) + 1
            if shown[f.criterion] <= 5:
                err.print(f"  {f}", markup=False, soft_wrap=True)
        for criterion, count in shown.items():
            if count > 5:
                err.print(f"  … and {count - 5} more {criterion} findings", markup=False)
