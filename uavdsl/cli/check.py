"""``uavdsl validate``, ``schema`` and ``plugins``: check a mission and describe the language.

Nothing here builds or solves a model: these commands answer "is my file right, and what may
it say".
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer
from rich.table import Table

from uavdsl.cli.support import (
    EXIT_INVALID,
    DisableOpt,
    JsonOpt,
    MissionArg,
    handled,
    load,
    out,
    print_json,
)
from uavdsl.contract.plugin import CORE


@handled
def validate(mission: MissionArg, disable: DisableOpt = None, as_json: JsonOpt = False) -> None:
    """Check a mission file; print every problem as FILE:LINE:COL: yaml.path: message."""
    if as_json:
        _validate_json(mission, disable)
        return
    loaded = load(mission, disable)
    out.print(
        f"{loaded.file}: ok — {len(loaded.uavs)} UAV(s), {len(loaded.spec.waypoints)} waypoint(s), "
        f"plugins: {', '.join(loaded.active)}",
        markup=False,
    )


def _validate_json(mission: Path, disable: list[str] | None) -> None:
    from uavdsl.loading.loader import load_mission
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
        print_json({"ok": False, "problems": found})
        raise typer.Exit(EXIT_INVALID) from None
    print_json(
        {
            "ok": True,
            "mission": loaded.name,
            "uavs": list(loaded.uavs),
            "waypoints": [w.id for w in loaded.spec.waypoints],
            "plugins": list(loaded.active),
            "problems": [problem(p, loaded.file) for p in condense(loaded.warnings)],
        }
    )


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


@handled
def plugins(as_json: JsonOpt = False) -> None:
    """List the registered plugins: YAML section, paper equations, dependencies, replacements."""
    from uavdsl.contract.registry import discover

    reg = discover()
    if as_json:
        print_json(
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
        section = "(always)" if p.name == CORE else (p.name if p.Config else "-")
        if p.default_active and p.name != CORE:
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
