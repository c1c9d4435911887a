"""``uavdsl init``, ``examples`` and ``docs``: files to start from, and the generated pages.

They write missions and documentation, never solve: the starting points of a new project.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from uavdsl.cli.support import EXIT_INVALID, JsonOpt, err, handled, out, print_json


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
            print_json([{"name": n, "description": summary(t)} for n, t in shipped.items()])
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
