"""``uavdsl validate``, ``schema`` and ``plugins``: check a mission and describe the language.

Nothing here builds or solves a model: these commands answer "is my file right, and what may
it say".
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer
from rich.console import RenderableType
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
    if loaded.area_derived and loaded.spec.origin is not None:
        from uavdsl.mission.geo import LocalFrame

        box = loaded.spec.area
        area = LocalFrame.of(loaded.spec.origin).describe_box(box.min, box.max)
        out.print(f"area derived from the positions: {area} (write `area` to set it)", markup=False)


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
            "area_derived": loaded.area_derived,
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
    """List the registered plugins: YAML section, paper equations, dependencies, replacements.

    On a terminal a table fitted to its width (one block per plugin when the table does not
    fit); into a pipe or a file the same as plain text (no box drawing, no colours, nothing
    cut) no wider than ``COLUMNS`` (80 when unset); ``--json`` for scripts."""
    from uavdsl.contract.registry import discover

    reg = discover()
    if as_json:
        print_json([_plugin_json(p, reg.origins[p.name]) for p in reg])
        return
    rows: list[tuple[str, ...]] = []
    for p in reg:
        section = "(always)" if p.name == CORE else (p.name if p.Config else "-")
        if p.default_active and p.name != CORE:
            section += " (default on)"
        changes = [f"{t} → {what}" for t, what in p.replacements().items()]
        rows.append(
            (
                p.name,
                section,
                ", ".join(dict.fromkeys(p.equations)),
                ", ".join(p.requires) or "-",
                "\n".join(changes) or "-",
                reg.origins[p.name].removeprefix("entry point "),
            )
        )
    if out.is_terminal:
        out.print(plugin_listing(rows, out.width, terminal=True))
    else:
        text = plugin_listing(rows, plain_width(), terminal=False)
        out.print(text, markup=False, highlight=False, soft_wrap=True, end="")


def _plugin_json(plugin: Any, origin: str) -> dict[str, Any]:
    """A plugin as ``uavdsl plugins --json`` lists it."""
    distribution, version = _distribution(origin, type(plugin).__module__)
    return {
        "name": plugin.name,
        "version": version,
        "distribution": distribution,
        "section": plugin.name if plugin.Config else None,
        "always_active": plugin.name == CORE,
        "default_active": bool(plugin.default_active),
        "equations": list(dict.fromkeys(plugin.equations)),
        "families": [
            {
                "name": m.full_name(plugin.name),
                "kind": m.kind,
                "equations": m.equations,
                "cut": m.is_cut,
                "replaces": list(m.replaces),
                "doc": m.doc,
            }
            for m in plugin.members
        ],
        "requires": list(plugin.requires),
        "replaces": plugin.replacements(),
        "origin": origin,
    }


def _distribution(origin: str, module: str) -> tuple[str | None, str | None]:
    """The installed distribution that provides a plugin and its version: the one whose entry
    point registered it, else the one that holds its ``module``; ``None``s for a plugin from
    a source tree."""
    from importlib import metadata

    from uavdsl.contract.registry import GROUP

    value = origin.removeprefix("entry point ")
    for ep in metadata.entry_points(group=GROUP):
        if ep.value == value and ep.dist is not None:
            return ep.dist.name, ep.dist.version
    for name in metadata.packages_distributions().get(module.partition(".")[0], []):
        try:
            return name, metadata.version(name)
        except metadata.PackageNotFoundError:
            continue
    return None, None


PLUGIN_HEADERS = ("plugin", "YAML section", "equations", "requires", "replaces", "origin")
"""The columns of ``uavdsl plugins``; the first (the plugin's name) is never wrapped."""

_MIN_WIDTH = 20
"""The narrowest listing: a ``COLUMNS`` below it is taken as this."""

_FLEX = ("equations", "replaces")
"""The columns of long text; the others wrap only between words (``origin`` after ``:``)."""

_FLEX_MIN = 24
"""A long-text column at least this wide, else one block per plugin instead of a table."""

_BREAKS = "_.:,-/"
"""Where a word too long for its line is broken, by preference."""


def plain_width() -> int:
    """The width of plain output: ``COLUMNS`` when it is a number (at least 20), else 80."""
    import os

    value = os.environ.get("COLUMNS", "").strip()
    return max(int(value), _MIN_WIDTH) if value.isdigit() else 80


def wrap_cell(text: str, width: int) -> list[str]:
    """``text`` in lines of at most ``width`` terminal cells, broken at spaces; a word longer
    than a line after its last ``_ . : , - /`` that fits, else where the line is full. Each
    line of ``text`` starts a new line; nothing is dropped."""
    from rich.cells import cell_len

    width = max(width, 1)
    lines: list[str] = []
    for paragraph in text.split("\n"):
        line = ""
        for word in paragraph.split():
            while word:
                joined = f"{line} {word}" if line else word
                if cell_len(joined) <= width:
                    line, word = joined, ""
                elif line:  # the word starts the next line
                    lines.append(line)
                    line = ""
                else:
                    head = _fitting_head(word, width)
                    lines.append(head)
                    word = word[len(head) :]
        lines.append(line)
    return lines


def _fitting_head(word: str, width: int) -> str:
    """The longest start of ``word`` within ``width`` cells, ending after a break character
    when one lies in its second half."""
    from rich.cells import cell_len

    end = 0
    while end < len(word) and cell_len(word[: end + 1]) <= width:
        end += 1
    end = max(end, 1)  # a character wider than the line still moves on
    cut = max(word.rfind(c, 0, end) for c in _BREAKS) + 1
    return word[:cut] if cut > end // 2 and cut < len(word) else word[:end]


def _origin_parts(origin: str) -> list[str]:
    """``module:Class`` as the two pieces the ``origin`` column may put on two lines."""
    module, colon, name = origin.partition(":")
    return [module + colon, name] if colon and name else [origin]


def column_widths(
    rows: list[tuple[str, ...]], headers: tuple[str, ...], room: int
) -> list[int] | None:
    """Widths of the columns within ``room`` cells in all (the gaps between them not counted),
    or ``None`` when they do not fit.

    A column is never narrower than its header. The plugin's name is never wrapped; the YAML
    section and the requirements wrap only between words, the origin only after its ``:``;
    the equations and the replacements get at least :data:`_FLEX_MIN` cells (or what they
    need). The room left goes first to the short columns and the origin (so that they do not
    wrap), then to the columns that miss the most, in proportion."""
    from rich.cells import cell_len

    def natural(i: int) -> int:
        cells = [headers[i], *(row[i] for row in rows)]
        return max(cell_len(line) for cell in cells for line in cell.split("\n"))

    def longest_word(i: int) -> int:
        if headers[i] == "origin":
            words = [part for row in rows for part in _origin_parts(row[i])]
        else:
            words = [w for row in rows for w in row[i].split()]
        return max([cell_len(headers[i]), *(cell_len(w) for w in words)])

    full = [natural(i) for i in range(len(headers))]
    if sum(full) <= room:
        return full
    least = [
        full[i]
        if i == 0
        else min(full[i], max(_FLEX_MIN, cell_len(h)))
        if h in _FLEX
        else longest_word(i)
        for i, h in enumerate(headers)
    ]
    spare = room - sum(least)
    if spare < 0:
        return None
    widths = list(least)
    for i, h in enumerate(headers):  # the short columns unwrapped when they can be
        if h not in _FLEX and full[i] - widths[i] <= spare:
            spare -= full[i] - widths[i]
            widths[i] = full[i]
    missing = [full[i] - widths[i] for i in range(len(headers))]
    total = sum(missing)
    if total:
        shares = [spare * m // total for m in missing]
        widths = [w + s for w, s in zip(widths, shares, strict=True)]
        spare -= sum(shares)
        for i in sorted(range(len(headers)), key=lambda c: -missing[c]):  # the rounding rest
            if spare and widths[i] < full[i]:
                widths[i] += 1
                spare -= 1
    return widths


def plugin_listing(
    rows: list[tuple[str, ...]],
    width: int,
    terminal: bool,
    headers: tuple[str, ...] = PLUGIN_HEADERS,
) -> RenderableType:
    """The plugins within ``width`` cells: a rich table for a terminal, plain text (lines
    stripped of trailing blanks) otherwise; when the columns cannot fit, one block per plugin
    (its name, then ``header  value`` lines)."""
    from rich import box

    gap = 3 if terminal else 2
    widths = column_widths(rows, headers, width - gap * (len(headers) - 1))
    if widths is None:
        return _records(rows, headers, width, terminal)
    origin = headers.index("origin") if "origin" in headers else -1
    cells = []
    for row in rows:
        cell = []
        for i, (text, w) in enumerate(zip(row, widths, strict=True)):
            if i == origin and cell_width(text) > w:
                text = "\n".join(_origin_parts(text))
            cell.append("\n".join(wrap_cell(text, w)))
        cells.append(cell)
    table = Table(
        title="uavdsl plugins" if terminal else None,
        box=box.SIMPLE_HEAD if terminal else None,
        show_edge=False,
        pad_edge=False,
        header_style="bold" if terminal else "",
        title_style="italic" if terminal else "",
    )
    for header, w in zip(headers, widths, strict=True):
        table.add_column(header, width=w, no_wrap=True, overflow="crop")
    for cell in cells:
        table.add_row(*cell)
    if terminal:
        return table
    return _plain(table, width)


def cell_width(text: str) -> int:
    """The widest line of ``text`` in terminal cells."""
    from rich.cells import cell_len

    return max(cell_len(line) for line in text.split("\n"))


def _records(
    rows: list[tuple[str, ...]], headers: tuple[str, ...], width: int, terminal: bool
) -> RenderableType:
    """One block per row: its first cell as a heading, then ``header  value`` lines indented
    under it with the values wrapped under each other (or below their header when the line is
    too narrow for both), blocks apart by a blank line."""
    from rich.text import Text

    label = max(len(h) for h in headers[1:]) + 2
    inline = width - 2 - label >= 16
    indent = 2 + label if inline else 4
    blocks: list[str] = []
    for row in rows:
        lines = [row[0]]
        for header, value in zip(headers[1:], row[1:], strict=True):
            wrapped = wrap_cell(value, width - indent)
            if inline:
                lines.append(f"  {header:<{label}}{wrapped[0]}".rstrip())
                lines += [" " * indent + w for w in wrapped[1:]]
            else:
                lines.append(f"  {header}")
                lines += [" " * indent + w for w in wrapped]
        blocks.append("\n".join(lines))
    text = "\n\n".join(blocks) + "\n"
    if not terminal:
        return text
    styled = Text(text.removesuffix("\n"))
    start = 0
    for block in blocks:  # the plugins' names in bold
        styled.stylize("bold", start, start + len(block.split("\n", 1)[0]))
        start += len(block) + 2
    return styled


def _plain(table: Table, width: int) -> str:
    """``table`` rendered without colours or control codes, trailing blanks dropped."""
    import io

    from rich.console import Console

    buffer = io.StringIO()
    Console(
        file=buffer, width=width, color_system=None, force_terminal=False, legacy_windows=False
    ).print(table)
    return "".join(line.rstrip() + "\n" for line in buffer.getvalue().splitlines())
