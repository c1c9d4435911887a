"""Command line: validate, schema, build, export, solve, verify, plot, derive, docs, plugins.

This package holds the typer ``app`` and its entry point; the commands live one group per
module (``check``, ``build``, ``solve``, ``plots``, ``project``, ``bench``), what they share in
:mod:`uavdsl.cli.support`, and installed command groups (``uavdsl rcp``) are mounted by
:func:`add_command_groups`.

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

import os
import sys
from collections.abc import Callable
from typing import Annotated, Any

import typer

from uavdsl.cli import bench, build, check, plots, project, solve
from uavdsl.cli.support import EXIT_INTERNAL, EXIT_OK, err, out

__all__ = ["COMMANDS_GROUP", "add_command_groups", "app", "main"]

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
        from uavdsl.version import __version__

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


_COMMANDS: tuple[tuple[str | None, Callable[..., Any]], ...] = (
    (None, check.validate),
    (None, check.schema),
    (None, check.plugins),
    (None, build.build),
    (None, build.export),
    (None, build.derive),
    (None, solve.solve),
    (None, solve.verify),
    (None, plots.plot),
    (None, project.init),
    (None, project.examples),
    ("export-plan", plots.export_plan),
    (None, project.docs),
    (None, bench.generate),
    (None, bench.bench),
)
"""Every built-in command, in the order ``uavdsl --help`` lists them (a name only where it is
not the function's). One table here rather than a decorator per module: the help order mixes
the groups, and the modules need not import the app that imports them."""

for _name, _command in _COMMANDS:
    app.command(_name)(_command)


COMMANDS_GROUP = "uavdsl.commands"
"""Entry-point group of command groups (name → ``typer.Typer``): ``uavdsl rcp`` comes from
``rcp = "uavdsl_plugins.rcp.cli:app"``; a third-party package adds its own the same way."""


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
