"""The CLI at a terminal and in a pipe: ``uavdsl plugins`` fits the width it is given (a
table, or one block per plugin when the table does not fit), is plain text in a pipe and JSON
with ``--json``; ``--help`` shows no ``<bool>`` after a flag (issue 19)."""

from __future__ import annotations

import io
import json
import re
from importlib import metadata

import pytest
import typer
from rich.cells import cell_len
from rich.console import Console

import uavdsl.cli.check as check
from uavdsl.cli import add_command_groups, app
from uavdsl.cli.support import EXIT_OK
from uavdsl.contract.plugin import CORE
from uavdsl.contract.registry import discover
from uavdsl.testing import Invoke

BOX = re.compile("[\u2500-\u257f]")
"""Box-drawing characters (rich's table borders)."""

LABELS = ("YAML section", "equations", "requires", "replaces", "origin")


def expected() -> dict[str, dict[str, str]]:
    """What ``uavdsl plugins`` says of each plugin, whitespace collapsed."""
    reg = discover()
    out: dict[str, dict[str, str]] = {}
    for p in reg:
        section = "(always)" if p.name == CORE else (p.name if p.Config else "-")
        if p.default_active and p.name != CORE:
            section += " (default on)"
        replaces = " ".join(f"{t} → {what}" for t, what in p.replacements().items())
        out[p.name] = {
            "YAML section": section,
            "equations": ", ".join(dict.fromkeys(p.equations)),
            "requires": ", ".join(p.requires) or "-",
            "replaces": replaces or "-",
            "origin": reg.origins[p.name].removeprefix("entry point "),
        }
    return out


def records(text: str) -> dict[str, dict[str, str]]:
    """The blocks of the narrow listing: the plugin's name, then ``  label  value`` lines
    and their continuations (or the value under its label), values whitespace-collapsed."""
    found: dict[str, dict[str, str]] = {}
    for block in text.strip("\n").split("\n\n"):
        name, *lines = block.split("\n")
        fields: dict[str, list[str]] = {}
        label = ""
        for line in lines:
            head = next((x for x in LABELS if line.startswith(f"  {x}")), None)
            if head is not None:
                label = head
                fields[label] = [line[2 + len(head) :]]
            else:
                fields[label].append(line)
        found[name] = {k: " ".join(" ".join(v).split()) for k, v in fields.items()}
    return found


def check_lines(text: str, width: int) -> None:
    lines = text.splitlines()
    assert lines
    for line in lines:
        assert cell_len(line) <= width, (width, line)
        assert line == line.rstrip(), line  # no trailing blanks


@pytest.mark.parametrize("columns", [30, 60, 80, 100])
def test_piped_narrow_is_one_plain_block_per_plugin(
    invoke: Invoke, monkeypatch: pytest.MonkeyPatch, columns: int
) -> None:
    """Into a pipe (CliRunner's output is no terminal) within ``COLUMNS``: no box drawing, no
    colour codes, every value whole (wrapped, never cut)."""
    monkeypatch.setenv("COLUMNS", str(columns))
    result = invoke("plugins")
    assert result.exit_code == EXIT_OK, result.output
    text = result.stdout
    assert not BOX.search(text)
    assert "\x1b" not in text
    check_lines(text, columns)
    if columns >= 80:  # the values wrap between words
        assert records(text) == expected()
    else:  # a word longer than the line is broken, nothing is lost
        assert squeezed(records(text)) == squeezed(expected())


def squeezed(listing: dict[str, dict[str, str]]) -> dict[str, dict[str, str]]:
    return {n: {k: "".join(v.split()) for k, v in f.items()} for n, f in listing.items()}


def test_piped_without_columns_is_80_wide(invoke: Invoke, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("COLUMNS", raising=False)
    result = invoke("plugins")
    assert result.exit_code == EXIT_OK
    check_lines(result.stdout, 80)
    assert records(result.stdout) == expected()


@pytest.mark.parametrize("columns", [200, 320])
def test_piped_wide_is_a_plain_table(
    invoke: Invoke, monkeypatch: pytest.MonkeyPatch, columns: int
) -> None:
    """Wide enough, a table aligned with spaces: the header row, then each plugin's name at
    the start of its first line, in full."""
    monkeypatch.setenv("COLUMNS", str(columns))
    text = invoke("plugins").stdout
    assert not BOX.search(text)
    check_lines(text, columns)
    lines = text.splitlines()
    assert lines[0].split() == ["plugin", "YAML", "section", *LABELS[1:]]
    names = [line.split()[0] for line in lines[1:] if not line.startswith(" ")]
    assert names == list(expected())
    words = text.split()
    for name, fields in expected().items():  # the origin whole, or broken after its ':'
        module, _, cls = fields["origin"].rpartition(":")
        assert fields["origin"] in words or {f"{module}:", cls} <= set(words), name
    if columns == 320:  # room for every origin on its plugin's line
        for name, fields in expected().items():
            (row,) = [line for line in lines if line.startswith(f"{name} ")]
            assert row.endswith(f" {fields['origin']}")


def terminal(monkeypatch: pytest.MonkeyPatch, width: int) -> io.StringIO:
    """A terminal of ``width`` columns for ``uavdsl plugins`` to print on."""
    buffer = io.StringIO()
    console = Console(file=buffer, width=width, force_terminal=True, color_system=None)
    monkeypatch.setattr(check, "out", console)
    return buffer


@pytest.mark.parametrize("width", [40, 60, 80, 100, 120, 140, 160, 200, 300])
def test_terminal_listing_fits_the_width(
    invoke: Invoke, monkeypatch: pytest.MonkeyPatch, width: int
) -> None:
    """At every width every line fits and each plugin's name is there in full, heading its
    block or its table row; at 80 columns not the two columns of old (plugin and origin with
    the other columns squeezed to nothing), but every field with its value."""
    buffer = terminal(monkeypatch, width)
    assert invoke("plugins").exit_code == EXIT_OK
    text = buffer.getvalue()
    for line in text.splitlines():
        assert cell_len(line) <= width, (width, line)
    starts = [line.split()[0] for line in text.splitlines() if line and not line[0].isspace()]
    for name in expected():
        assert name in starts, (width, name)
    if width <= 120:
        assert not BOX.search(text)
        assert squeezed(records(text)) == squeezed(expected())
        if width >= 80:
            assert records(text) == expected()
    else:
        assert "uavdsl plugins" in text  # the table's title


def test_terminal_width_from_columns(monkeypatch: pytest.MonkeyPatch, invoke: Invoke) -> None:
    """rich takes a terminal's width from ``COLUMNS`` when it is set: the listing follows."""
    monkeypatch.setenv("COLUMNS", "80")
    buffer = io.StringIO()
    monkeypatch.setattr(check, "out", Console(file=buffer, force_terminal=True))
    assert invoke("plugins").exit_code == EXIT_OK
    assert max(cell_len(line) for line in buffer.getvalue().splitlines()) <= 80


def test_wrapping_drops_nothing() -> None:
    text = "core.acceleration_limits → (2.9') acceleration_limits\nslot, (3) b = b̄ = b⁻"
    for width in range(1, 40):
        lines = check.wrap_cell(text, width)
        assert all(cell_len(line) <= width for line in lines)
        assert "".join("".join(lines).split()) == "".join(text.split())


def test_json(invoke: Invoke) -> None:
    result = invoke("plugins", "--json")
    assert result.exit_code == EXIT_OK
    listed = {p["name"]: p for p in json.loads(result.stdout)}
    reg = discover()
    assert list(listed) == [p.name for p in reg]
    version = metadata.version("uavdsl")
    for p in reg:
        entry = listed[p.name]
        assert entry["version"] == version  # the built-in plugins ship with uavdsl
        assert entry["distribution"] == "uavdsl"
        assert entry["section"] == (p.name if p.Config else None)
        assert entry["equations"] == list(dict.fromkeys(p.equations))
        assert [f["name"] for f in entry["families"]] == [m.full_name(p.name) for m in p.members]
        assert entry["origin"] == reg.origins[p.name]
    core = {f["name"]: f for f in listed[CORE]["families"]}
    assert core["core.fuel_balance"]["equations"] == "(2.20)"
    assert core["core.fuel_balance"]["kind"] == "family"
    assert core["core.visit_airborne"]["cut"] is True
    assert listed[CORE]["always_active"] is True
    assert listed["operating_range"]["default_active"] is True
    mass = {f["name"]: f for f in listed["mass_dynamics"]["families"]}
    assert any("core.fuel_balance" in f["replaces"] for f in mass.values())
    assert listed["mass_dynamics"]["requires"] == ["flight_dynamics"]


# --- --help ------------------------------------------------------------------------------------


def _command_paths() -> list[tuple[str, ...]]:
    add_command_groups(app)
    root = typer.main.get_command(app)
    paths: list[tuple[str, ...]] = [()]

    def walk(group: object, prefix: tuple[str, ...]) -> None:
        for name, sub in getattr(group, "commands", {}).items():
            paths.append((*prefix, name))
            walk(sub, (*prefix, name))

    walk(root, ())
    return paths


def test_no_help_shows_a_bool_placeholder(invoke: Invoke) -> None:
    """A flag takes no value: ``--force``, not ``--force <bool>`` (typer's rich help)."""
    paths = _command_paths()
    assert ("solve",) in paths
    for path in paths:
        result = invoke(*path, "--help")
        assert result.exit_code == EXIT_OK, path
        assert "<bool>" not in result.output, path
        assert "BOOLEAN" not in result.output, path
    solve = invoke("solve", "--help").output
    assert re.search(r"--force\s+Overwrite", solve)  # the flag and straight its help
    assert "<int>" in solve  # options that take a value keep their placeholder


def test_threads_and_seed_have_help(invoke: Invoke) -> None:
    text = " ".join(invoke("solve", "--help", "--").output.split())
    assert re.search(r"--threads <int> HiGHS threads", text), text
    assert re.search(r"--seed <int> HiGHS random seed", text), text
