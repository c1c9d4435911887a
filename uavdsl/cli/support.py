"""What every command module shares, and what a third-party command group may import.

A command group mounted through the ``uavdsl.commands`` entry points (``uavdsl rcp``) reports
through the same consoles, exit codes and :func:`handled` decorator as the built-in commands, so
its failures read and exit the same way. Kept small and cheap to import: everything heavy is
imported inside the functions.
"""

from __future__ import annotations

import contextlib
import functools
import json
import os
import signal
import sys
from collections.abc import Callable
from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, TypeVar

import typer
from rich.console import Console

from uavdsl.machine import available_cores

if TYPE_CHECKING:
    from uavdsl.mission.loaded import LoadedMission

__all__ = [
    "EXIT_FEASIBLE",
    "EXIT_INFEASIBLE",
    "EXIT_INTERNAL",
    "EXIT_INVALID",
    "EXIT_NO_SOLUTION",
    "EXIT_OK",
    "EXIT_SOLVER_ERROR",
    "STATUS_EXIT",
    "DisableOpt",
    "Formulation",
    "FormulationOpt",
    "JsonOpt",
    "MissionArg",
    "available_cores",
    "err",
    "handled",
    "load",
    "out",
    "print_json",
]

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


def _flags_without_placeholder() -> None:
    """Show no value placeholder after a flag in ``--help``, for every command of the process.

    typer (0.29) renders the rich help's type column with ``TyperOption.display_type_rich``
    for every option, so a flag that takes no value (``--json``, ``--force``, ``--help``) reads
    ``--json <bool>``; click's own help and typer's plain help skip the type of a flag or a
    counter. This makes the rich help do the same: the one place, so built-in and installed
    command groups all get it. Options that take a value keep their placeholder."""
    from typer.core import TyperOption

    shown = getattr(TyperOption, "display_type_rich", None)
    if shown is None or getattr(shown, "flags_plain", False):
        return  # a typer without the hook (its help has no placeholders to hide), or done

    def display_type_rich(self: TyperOption, ctx: Any) -> str | None:
        if self.is_flag or self.count:
            return None
        placeholder: str | None = shown(self, ctx)
        return placeholder

    display_type_rich.flags_plain = True  # type: ignore[attr-defined]
    TyperOption.display_type_rich = display_type_rich  # type: ignore[method-assign]


_flags_without_placeholder()

_F = TypeVar("_F", bound=Callable[..., Any])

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


def print_json(data: Any) -> None:
    """A machine-readable report: one JSON document on stdout, nothing else there."""
    sys.stdout.write(json.dumps(data, indent=1, allow_nan=False, default=str) + "\n")


def handled(fn: _F) -> _F:
    """Turn every expected failure into a message and an exit code; never show a traceback."""

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        from uavdsl.contract.plugin import BuildError, PluginCrash, PluginError
        from uavdsl.exports.plan import ExportError
        from uavdsl.mission.problems import MissionError, condense
        from uavdsl.results.files import FilesError
        from uavdsl.safe_read import UnreadableFile
        from uavdsl.solver.interrupts import Interrupted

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


def load(
    path: Path, disable: list[str] | None, formulation: Formulation | None = None
) -> LoadedMission:
    """Load a mission for a command; its warnings go to stderr, its errors raise."""
    from uavdsl.loading.loader import load_mission
    from uavdsl.mission.problems import condense

    mission = load_mission(
        path, disabled=disable or (), formulation=formulation.value if formulation else None
    )
    for w in condense(mission.warnings):
        err.print(w.format(mission.file), markup=False, soft_wrap=True)
    return mission
