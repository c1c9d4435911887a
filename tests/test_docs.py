"""Generated docs: docs/equations.md and docs/mission-reference.md stay in sync with the code."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path
from typing import Any

import pyomo.environ as pyo
import pytest

from uavdsl.contract.plugin import Plugin, family
from uavdsl.contract.registry import Registry, discover
from uavdsl.docsgen import (
    SECT2_EQUATIONS,
    equation_labels,
    equation_rows,
    md,
    member_rows,
    render_pages,
)
from uavdsl.mission.base import Section
from uavdsl.schema import mission_schema
from uavdsl.testing import Invoke

DOCS = Path(__file__).resolve().parents[1] / "docs"
PAGES = ("equations.md", "mission-reference.md")


@pytest.fixture(scope="module")
def pages() -> dict[str, str]:
    return render_pages()


# --- (a) the checked-in pages are current -----------------------------------------------------


@pytest.mark.parametrize("name", PAGES)
def test_checked_in_page_is_current(pages: dict[str, str], name: str) -> None:
    path = DOCS / name
    assert path.exists(), f"docs/{name} is missing: run `uavdsl docs`"
    assert path.read_text(encoding="utf-8") == pages[name], (
        f"docs/{name} is stale: run `uavdsl docs`"
    )


def test_render_is_deterministic(pages: dict[str, str]) -> None:
    assert render_pages() == pages


# --- (b) every plugin member is on the equation page ------------------------------------------


def test_every_member_is_listed() -> None:
    text = (DOCS / "equations.md").read_text(encoding="utf-8")
    reg = discover()
    missing = [
        m.full_name(p.name)
        for p in reg
        for m in p.members
        if f"`{m.full_name(p.name)}`" not in text
    ]
    assert not missing, f"members missing from docs/equations.md (run `uavdsl docs`): {missing}"
    for p in reg:
        if p.members:  # a plugin without families and terms has nothing to map
            assert f"| `{p.name}` |" in text, f"plugin {p.name} has no row"


def test_component_names_come_from_the_build(pages: dict[str, str]) -> None:
    text = pages["equations.md"]
    for name in ("m.core.fuel_balance", "m.core.objective_fuel", "m.airspaces.sides", "m.core.x"):
        assert f"`{name}`" in text
    row = next(line for line in text.splitlines() if "| `core.speed_definition` |" in line)
    for comp in ("speed_definition_le", "speed_definition_ge", "speed_definition_edge"):
        assert f"`m.core.{comp}`: (2.22)" in row


def test_every_sect2_equation_has_a_status(pages: dict[str, str]) -> None:
    text = pages["equations.md"]
    sect2 = text.split("## Equations of Sect. 2", 1)[1]
    for e in SECT2_EQUATIONS:
        assert f"\n| {e.label} | {e.section} |" in sect2, e.label
    status = {
        line.split(" | ")[0].lstrip("| "): line.rsplit(" | ", 1)[1].rstrip(" |")
        for line in sect2.splitlines()
        if line.startswith("| (")
    }
    assert status["(2.15')"] == "`airspaces.sides`, `airspaces.arc_sides`"
    assert status["(2.15)"].startswith("superseded by (2.15')")
    assert status["(2.17)"] == "`collision.safety`"
    assert status["(1)"].startswith("`uavdsl.timegrid.TimeGrid.floor`")
    assert status["(4)"].startswith("`uavdsl_plugins.mass_dynamics.plugin.phi_acc`")
    assert status["(8)"].startswith("`uavdsl_plugins.operating_range.plugin.range_fit`")
    planned = [label for label, st in status.items() if st == "planned"]
    assert planned == [], f"Sect. 2 equations without an implementation: {planned}"


def test_sect2_constant_covers_the_paper() -> None:
    labels = [e.label for e in SECT2_EQUATIONS]
    assert len(labels) == len(set(labels))
    expected = [
        "(1)", *(f"(2.{i})" for i in range(1, 24)), "(3)", "(2.4')", "(2.8')", "(2.8'')",
        "(2.9')", "(2.21')", "(2.22')", "(2.24)", "(2.25)", "(2.26)", "(2.27)", "(2.28)",
        "(2.29)", "(4)", "(2.20i)", "(2.20ii)", "(2.20iii)", "(2.20iv)", "(3')", "(2.3')", "(8)",
        "(11)", "(2.15')", "(2.16')", "(2.5')", "(12)", "(13)",
        *(f"(2.{i})" for i in range(30, 35)),
    ]  # fmt: skip
    assert set(expected) <= set(labels), set(expected) - set(labels)


# --- (c) every top-level key is on the reference page -----------------------------------------


def test_every_top_level_key_has_a_section() -> None:
    text = (DOCS / "mission-reference.md").read_text(encoding="utf-8")
    keys = list(mission_schema()["properties"])
    missing = [k for k in keys if f"\n## `{k}`" not in text]
    assert not missing, f"top-level keys missing from docs/mission-reference.md: {missing}"
    positions = [text.index(f"\n## `{k}`") for k in keys]
    plugins = {p.name for p in discover()} - {"core"}
    core_keys = [k for k in keys if k not in plugins]
    assert positions[: len(core_keys)] == sorted(positions[: len(core_keys)]), "schema order"
    assert max(positions[: len(core_keys)]) < min(
        text.index(f"\n## `{k}`") for k in keys if k in plugins
    ), "core sections come before plugin sections"


def test_reference_links_resolve_and_types_render_once(pages: dict[str, str]) -> None:
    text = pages["mission-reference.md"]
    anchors = re.findall(r'<a id="([^"]+)"></a>', text)
    assert len(anchors) == len(set(anchors)), "an anchor (type) is rendered twice"
    links = set(re.findall(r"\]\(#([^)]+)\)", text))
    assert links <= set(anchors), f"dangling links: {links - set(anchors)}"
    types = [a for a in anchors if a.startswith("type-")]
    assert len(types) == len(mission_schema().get("definitions", {})), (
        "every definitions type exactly once"
    )
    assert text.startswith("# Mission language reference")
    assert "# yaml-language-server: $schema=../schemas/mission.schema.json" in text
    assert "## Types" in text


def test_reference_units_and_defaults(pages: dict[str, str]) -> None:
    text = pages["mission-reference.md"]
    row = next(line for line in text.splitlines() if line.startswith("| `dt` |"))
    assert 'h (number or string with unit, e.g. "6 min")' in row
    row = next(line for line in text.splitlines() if line.startswith("| `fine_steps` |"))
    assert "integer (≥ 0, ≤ 50)" in row and "| `0` |" in row
    row = next(line for line in text.splitlines() if line.startswith("| `acceleration_mass` |"))
    assert "one of `gross` \\| `empty`" in row
    row = next(line for line in text.splitlines() if line.startswith("| `range` |"))
    assert "`185.0`" in row and "km (" in row


# --- (d) the CLI check ------------------------------------------------------------------------


def test_cli_docs_check_passes(invoke: Invoke) -> None:
    result = invoke("docs", "--check", "-o", str(DOCS))
    assert result.exit_code == 0, result.output


def test_cli_docs_check_fails_on_a_stale_page(tmp_path: Path, invoke: Invoke) -> None:
    for name in PAGES:
        shutil.copy(DOCS / name, tmp_path / name)
    page = tmp_path / "equations.md"
    page.write_text(page.read_text(encoding="utf-8") + "edited\n", encoding="utf-8")
    result = invoke("docs", "--check", "-o", str(tmp_path))
    assert result.exit_code == 2
    result = invoke("docs", "-o", str(tmp_path))
    assert result.exit_code == 2 and "--force" in result.output  # never over an edit
    assert page.read_text(encoding="utf-8").endswith("edited\n")
    result = invoke("docs", "-o", str(tmp_path), "--force")
    assert result.exit_code == 0
    result = invoke("docs", "--check", "-o", str(tmp_path))
    assert result.exit_code == 0, result.output


def test_cli_schema_never_overwrites_a_changed_file_without_force(
    tmp_path: Path, invoke: Invoke
) -> None:
    assert invoke("schema", "-o", str(tmp_path)).exit_code == 0
    again = invoke("schema", "-o", str(tmp_path))
    assert again.exit_code == 0 and "unchanged" in again.output
    mine = tmp_path / "mission.schema.json"
    mine.write_text("{}\n")
    refused = invoke("schema", "-o", str(tmp_path))
    assert refused.exit_code == 2 and mine.read_text() == "{}\n"
    forced = invoke("schema", "-o", str(tmp_path), "--force")
    assert forced.exit_code == 0 and json.loads(mine.read_text())["$schema"].endswith(
        "draft-07/schema#"
    )


# --- helpers ------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "labels"),
    [
        ("(2.8), (2.29)", ["(2.8)", "(2.29)"]),
        ("(2.20i)–(2.20iv)", ["(2.20i)", "(2.20ii)", "(2.20iii)", "(2.20iv)"]),
        ("(2.27)–(2.29)", ["(2.27)", "(2.28)", "(2.29)"]),
        ("(2.15')–(2.16')", ["(2.15')", "(2.16')"]),
        ("(2.5)/(2.5')", ["(2.5)", "(2.5')"]),
        ("(3) / (3')", ["(3)", "(3')"]),
        ("(2.8′′)", ["(2.8'')"]),
        ("(4)-(6)", ["(4)", "(5)", "(6)"]),
        ("(2.8)–(2.9')", ["(2.8)", "(2.9')"]),
        ("", []),
    ],
)
def test_equation_labels(text: str, labels: list[str]) -> None:
    assert equation_labels(text) == labels


def test_md_escapes_table_cells() -> None:
    assert md("a | b") == "a \\| b"
    assert md("``x | y``") == "``x \\| y``"
    assert md("θ*cos\nnext   line") == "θ\\*cos next line"
    assert md(":mod:`uavdsl.linear`") == "`uavdsl.linear`"


# --- third-party plugins: replacements and sections that need settings -------------------------


class _MassConfig(Section):
    """Fuel-dependent fuel balance (test plugin)."""


class _MassPlugin(Plugin):
    name = "test_mass"
    Config = _MassConfig
    summary = "test plugin"

    @family("(2.20i)–(2.20iv)", replaces="core.fuel_balance")
    def fuel_balance_mass(self, ctx: Any, m: Any, cfg: Any) -> None:
        """Fuel balance that depends on the fuel on board."""
        core = ctx.block("core")
        m.fuel_balance_mass = pyo.Constraint(
            list(ctx.uavs),
            rule=lambda _m, u: core.fuel[u, 1] <= core.fuel[u, 0],
            doc="(2.20i) test",
        )


class _NeedsConfig(Section):
    """A section with a required key (test plugin)."""

    level: float


class _NeedsPlugin(Plugin):
    name = "test_needs"
    Config = _NeedsConfig

    @family("(2.27)")
    def cap(self, ctx: Any, m: Any, cfg: Any) -> None:
        """Never built in the sample."""


def test_replaced_members_and_unbuildable_sections() -> None:
    full = discover()  # only the base plugins, so the fakes are the only replacers
    reg = Registry()
    for name in ("core", "operating_range", "airspaces"):
        reg.add(type(full[name]), full.origins[name])
    reg.add(_MassPlugin, "test")
    reg.add(_NeedsPlugin, "test")
    table = member_rows(reg)
    rows = {r.full_name: r for r in table.rows}
    balance = rows["core.fuel_balance"]
    assert balance.replaced_by == ["replaced by test_mass: (2.20i)–(2.20iv) fuel_balance_mass"]
    assert [c.name for c in balance.components] == ["m.core.fuel_balance"]  # from a second build
    assert [c.name for c in rows["test_mass.fuel_balance_mass"].components] == [
        "m.test_mass.fuel_balance_mass"
    ]
    assert rows["test_needs.cap"].components == []
    assert rows["test_needs.cap"].note == "plugin not active in the sample mission"
    assert "test_mass: {}" in table.sample and "test_needs" not in table.sample

    sect2, _ = equation_rows(table.rows)
    status = {e.label: e.status for e in sect2}
    assert status["(2.20iii)"] == "`test_mass.fuel_balance_mass`"
    assert status["(2.27)"] == "`test_needs.cap` (plugin not active in the sample mission)"
    assert status["(2.20)"] == "`core.fuel_balance` (replaced when `test_mass` is active)"

    pages = render_pages(reg)
    assert "replaced by test_mass: (2.20i)–(2.20iv) fuel_balance_mass" in pages["equations.md"]
    reference = pages["mission-reference.md"]
    assert "\n## `test_needs` (plugin)" in reference
    assert "`test_needs: {}`" not in reference  # its section needs `level`
    assert "`test_mass: {}` uses the defaults" in reference


def test_code_quoted_in_the_plugin_guide_is_the_examples_code() -> None:
    """Every block after ``<!-- quote: path -->`` in docs/plugin-guide.md appears in that file,
    line by line (indentation and blank lines aside): the walk-throughs cannot drift from the
    tested example packages."""
    root = Path(__file__).resolve().parents[1]
    guide = (root / "docs" / "plugin-guide.md").read_text(encoding="utf-8")
    quotes = re.findall(r"<!-- quote: (\S+) -->\n```\w*\n(.*?)\n```", guide, re.S)
    assert len(quotes) >= 10
    for path, block in quotes:
        source = [line.strip() for line in (root / path).read_text(encoding="utf-8").splitlines()]
        source = [line for line in source if line]
        lines = [line.strip() for line in block.splitlines() if line.strip()]
        start = next((i for i, line in enumerate(source) if line == lines[0]), None)
        assert start is not None, f"{path}: {lines[0]!r} not found"
        assert source[start : start + len(lines)] == lines, f"{path}: quote differs"
