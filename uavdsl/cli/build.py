"""``uavdsl build``, ``export`` and ``derive``: the model without a solve.

Its size and build time per family, the LP/MPS file for another solver, the parameters derived
per UAV: what to look at when a model is too big or a result surprises.
"""

from __future__ import annotations

from enum import StrEnum
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.table import Table

from uavdsl.cli.support import (
    DisableOpt,
    FormulationOpt,
    JsonOpt,
    MissionArg,
    handled,
    load,
    out,
    print_json,
)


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
    from uavdsl.solver.extract import model_size

    loaded = load(mission, disable, formulation)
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
        print_json(report)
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


class ExportFormat(StrEnum):
    lp = "lp"
    mps = "mps"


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
    loaded = load(mission, disable, formulation)
    built = build_model(loaded)
    kind = fmt.value if fmt else ("mps" if output.suffix.lower() == ".mps" else "lp")
    refuse_symlink(output)  # again: the build took a while
    try:
        write_model(built, output, kind)
    except OSError as exc:
        raise cannot_write(output, exc) from None
    out.print(f"wrote {output} ({kind}, maximise)", markup=False)


@handled
def derive(
    mission: MissionArg,
    as_json: JsonOpt = False,
    disable: DisableOpt = None,
) -> None:
    """Print every parameter the model derives per UAV before solving."""
    from uavdsl.derive import derived_parameters

    loaded = load(mission, disable)
    data = derived_parameters(loaded)
    if as_json:
        print_json(data)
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
