"""Formulation snapshots: the LP rows of every constraint family in tiny missions, compared with
the checked-in text under ``tests/snapshots/<mission>/<member>.lp`` (like Calliope's LP
baselines), so that any change of the formulation is a visible diff in review.

The manifest is generated from the registry: for each mission of ``tests/snapshots/missions/``,
every member of every plugin active in it that is built and has rows (objective terms: terms),
plus one file per plugin with the variables it declares. The models are only built, never
solved. An intended change is committed by regenerating the files (``make snapshots``) and
reviewing their diff.
"""

from __future__ import annotations

import difflib
import functools
from pathlib import Path

import pyomo.environ as pyo
import pytest

from uavdsl import snapshot
from uavdsl.assembly.builder import BuiltModel, build_model
from uavdsl.contract.registry import Registry, builtin_registry
from uavdsl.loading.loader import load_mission

ROOT = Path(__file__).parent / "snapshots"
REPO = Path(__file__).parent.parent
REGENERATE = "make snapshots   (or: .venv/bin/python -m uavdsl.snapshot tests/snapshots)"
DIFF_LINES = 40
BUILD = "<build>"
"""Manifest entry of a mission that does not build (the test then fails with the error)."""


@functools.cache
def _registry() -> Registry:
    return builtin_registry()


@functools.cache
def _built(stem: str) -> BuiltModel | str:
    """The built mission ``stem``, or why it could not be built (collection must not crash)."""
    try:
        registry = _registry()
        return build_model(load_mission(ROOT / "missions" / f"{stem}.yaml", registry))
    except Exception as exc:
        return f"{type(exc).__name__}: {exc}"


@functools.cache
def _expected(stem: str) -> dict[str, str] | str:
    """File name → text the model of ``stem`` renders now (or the build error)."""
    built = _built(stem)
    if isinstance(built, str):
        return built
    out: dict[str, str] = {}
    for plugin in built.plugins:  # the active plugins, in build order
        for member in plugin.members:
            full = member.full_name(plugin.name)
            rec = next(r for r in built.records if r.full_name == full)
            if snapshot.has_rows(built, rec):
                out[snapshot.member_file(full)] = snapshot.family_rows(built, full)
        declared = snapshot.plugin_variables(built, plugin.name)
        if declared:
            out[snapshot.member_file(plugin.name)] = declared
    return out


def _missions() -> list[str]:
    return [p.stem for p in snapshot.missions_in(ROOT)]


def _manifest() -> list[tuple[str, str]]:
    pairs: list[tuple[str, str]] = []
    for stem in _missions():
        expected = _expected(stem)
        names = [BUILD] if isinstance(expected, str) else sorted(expected)
        pairs += [(stem, name) for name in names]
    return pairs


def _rel(path: Path) -> str:
    return str(path.relative_to(REPO)) if path.is_relative_to(REPO) else str(path)


MANIFEST = _manifest()


def test_there_are_snapshot_missions() -> None:
    assert len(_missions()) >= 10, "tests/snapshots/missions/*.yaml went missing"


@pytest.mark.parametrize(("mission", "name"), MANIFEST, ids=[f"{m}/{n}" for m, n in MANIFEST])
def test_snapshot(mission: str, name: str) -> None:
    expected = _expected(mission)
    if isinstance(expected, str):
        pytest.fail(f"snapshot mission {mission} does not build: {expected}")
    path = ROOT / mission / name
    if not path.is_file():
        pytest.fail(f"no snapshot {_rel(path)} for this member; regenerate: {REGENERATE}")
    old, new = path.read_text(encoding="utf-8"), expected[name]
    if old != new:
        diff = list(
            difflib.unified_diff(
                old.splitlines(),
                new.splitlines(),
                f"{_rel(path)} (checked in)",
                f"{mission}: {name} (built now)",
                lineterm="",
                n=1,
            )
        )
        shown = "\n".join(diff[:DIFF_LINES])
        more = f"\n... ({len(diff) - DIFF_LINES} more diff lines)" if len(diff) > DIFF_LINES else ""
        pytest.fail(
            f"the formulation changed: {_rel(path)} differs from the model\n{shown}{more}\n"
            f"If the change is intended, regenerate and review the diff: {REGENERATE}",
            pytrace=False,
        )


def test_no_stale_snapshot_files() -> None:
    """Every checked-in file is still produced: a renamed or removed member leaves none behind."""
    missions = set(_missions())
    wanted = set(MANIFEST)
    stale = [
        _rel(path)
        for path in sorted(ROOT.glob(f"*/*{snapshot.SUFFIX}"))
        if path.parent.name in missions and (path.parent.name, path.name) not in wanted
    ]
    orphans = [
        _rel(folder)
        for folder in sorted(ROOT.iterdir())
        if folder.is_dir() and folder.name != "missions" and folder.name not in missions
    ]
    assert not stale, f"snapshots no member produces any more: {stale}; regenerate: {REGENERATE}"
    assert not orphans, f"snapshot folders without a mission in tests/snapshots/missions: {orphans}"


def test_every_builtin_family_has_a_snapshot() -> None:
    """A new family of a built-in plugin needs rows in some snapshot mission (add or extend a
    mission in tests/snapshots/missions/, then regenerate)."""
    covered = {
        name.removesuffix(snapshot.SUFFIX)
        for mission, name in MANIFEST
        if (ROOT / mission / name).is_file()
    }
    families = [member.full_name(p.name) for p in builtin_registry() for member in p.members]
    missing = [f for f in families if f not in covered]
    assert not missing, (
        f"families of built-in plugins without rows in any snapshot mission: {missing}; "
        f"give them a mission in tests/snapshots/missions/ and run {REGENERATE}"
    )


def test_snapshot_missions_are_named_like_their_files() -> None:
    for stem in _missions():
        built = _built(stem)
        if not isinstance(built, str):
            assert built.mission.name == stem


# --- the renderer --------------------------------------------------------------------------


def _toy() -> pyo.ConcreteModel:
    m = pyo.ConcreteModel()
    m.x = pyo.Var(["a", "b"], bounds=(0, 10))
    m.y = pyo.Var(range(12), domain=pyo.Binary)
    m.y[3].fix(1)
    return m


def test_row_text_substitutes_fixed_variables_and_moves_constants() -> None:
    m = _toy()
    m.c = pyo.Constraint(expr=m.x["b"] + 2 * m.y[3] + 1 >= m.x["a"] / 3)
    # Pyomo's normal form of `lhs >= rhs` between expressions: rhs - lhs <= 0
    assert snapshot.row_text(m.c) == "c: +0.333333333 x[a] -1 x[b] <= 3"
    m.r = pyo.Constraint(expr=pyo.inequality(-1, m.y[10] - m.y[2] + 0.5, 2))
    assert snapshot.row_text(m.r) == "r: -1.5 <= -1 y[2] +1 y[10] <= 1.5"
    m.e = pyo.Constraint(expr=m.x["a"] == 2 * m.y[3])
    assert snapshot.row_text(m.e) == "e: +1 x[a] == 2"
    m.g = pyo.Constraint(expr=m.x["a"] >= 1e-12 - 1e-12)
    assert snapshot.row_text(m.g) == "g: +1 x[a] >= 0"


def test_numbers_have_nine_significant_digits_and_no_negative_zero() -> None:
    assert snapshot.format_number(1 / 3) == "0.333333333"
    assert snapshot.format_number(-0.0) == "0"
    assert snapshot.format_number(0.0012500000000000002) == "0.00125"
    assert snapshot.format_number(26478.912345678) == "26478.9123"
    assert snapshot.format_number(float("-inf")) == "-inf"


def test_variables_and_names() -> None:
    m = _toy()
    assert snapshot.variable_text(m.x["a"]) == "x[a]: continuous [0, 10]"
    assert snapshot.variable_text(m.y[0]) == "y[0]: binary"
    assert snapshot.variable_text(m.y[3]) == "y[3]: fixed 1 (binary)"
    names = ["y[U,10]", "y[U,2]", "x[U,1]", "y[U-1,2]"]
    assert sorted(names, key=snapshot.natural_key) == ["x[U,1]", "y[U,2]", "y[U,10]", "y[U-1,2]"]


def test_family_rows_of_a_replaced_or_unknown_member() -> None:
    built = _built("flight-dynamics")
    assert not isinstance(built, str), built
    text = snapshot.family_rows(built, "core.speed_limits")
    assert "\\ not built: replaced by flight_dynamics" in text
    with pytest.raises(KeyError, match="no member"):
        snapshot.family_rows(built, "core.no_such_family")


def test_regeneration_writes_checks_and_prunes(tmp_path: Path) -> None:
    (tmp_path / "missions").mkdir()
    source = (ROOT / "missions" / "core.yaml").read_text(encoding="utf-8")
    (tmp_path / "missions" / "core.yaml").write_text(source, encoding="utf-8")
    assert snapshot.main([str(tmp_path)]) == 0
    files = sorted(p.name for p in (tmp_path / "core").iterdir())
    assert files == sorted(n for m, n in MANIFEST if m == "core")
    assert snapshot.check_snapshots(tmp_path).clean
    (tmp_path / "core" / "core.start.lp").write_text("changed\n", encoding="utf-8")
    (tmp_path / "core" / "core.gone.lp").write_text("old\n", encoding="utf-8")
    assert snapshot.main([str(tmp_path), "--check"]) == 1
    report = snapshot.write_snapshots(tmp_path)
    assert [p.name for p in report.written] == ["core.start.lp"]
    assert [p.name for p in report.removed] == ["core.gone.lp"]
    assert snapshot.check_snapshots(tmp_path).clean
