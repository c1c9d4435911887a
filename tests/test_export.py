"""Tests of ``uavdsl export`` (LP/MPS), ``uavdsl build --stats`` and ``uavdsl plugins``.

The key test solves the exported MPS and LP files with standalone HiGHS (``highspy``) and
compares the optimum with what ``uavdsl solve`` reports for the same mission: an exporter that
drops the objective sense (uavdsl maximises), a row or a coefficient changes the optimum.

"""

from __future__ import annotations

import json
import logging
import re
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest
import yaml
from typer.testing import CliRunner, Result

from uavdsl.assembly.builder import build_model
from uavdsl.assembly.stats import family_stats
from uavdsl.cli import app
from uavdsl.cli.support import EXIT_INVALID, EXIT_OK
from uavdsl.contract.registry import discover
from uavdsl.loading.loader import load_mission
from uavdsl.testing import invoke

DATA = Path(__file__).parent / "data" / "cli"

#: Every constraint family of the core plugin (paper (2.1)-(2.23)); extra_caps is an empty slot.
CORE_FAMILIES = {
    "start", "end", "altitude_limits", "motion_horizontal", "velocity_update", "motion_vertical",
    "speed_limits", "acceleration_limits", "airborne_definition", "landing_once", "takeoff_once",
    "visit_distance", "visit_once", "visit_airborne", "fuel_start", "fuel_balance",
    "band_choice", "speed_definition", "altitude_bands", "visit_conflicts", "glide_slope",
}  # fmt: skip
SIZE_RE = re.compile(r"(?P<rows>\d+) rows, (?P<columns>\d+) columns, (?P<binaries>\d+) binaries")


def copy_mission(directory: Path, source: str, **changes: Any) -> Path:
    directory.mkdir(parents=True, exist_ok=True)
    target = directory / source
    if changes:
        data = yaml.safe_load((DATA / source).read_text(encoding="utf-8"))
        data.update(changes)
        target.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    else:
        shutil.copyfile(DATA / source, target)
    return target


def table_rows(output: str, title: str) -> list[list[str]]:
    """Rows of the rich table titled ``title``; wrapped cells are joined with a space."""
    lines = output.splitlines()
    start = next(i for i, ln in enumerate(lines) if ln.strip() == title)
    rows: list[list[str]] = []
    for line in lines[start + 1 :]:
        if line.startswith("└"):
            break
        if not line.startswith("│"):
            continue
        cells = [c.strip() for c in line.split("│")[1:-1]]
        if cells[0] or not rows:
            rows.append(cells)
        else:  # continuation of a wrapped row
            rows[-1] = [f"{a} {b}".strip() for a, b in zip(rows[-1], cells, strict=True)]
    return rows


@dataclass
class Standalone:
    status: str
    sense: str
    objective: float
    bound: float
    rows: int
    columns: int
    binaries: int
    values: dict[str, float]


def solve_standalone(path: Path) -> Standalone:
    """Read ``path`` into a fresh ``highspy.Highs`` and solve it to a 1e-6 gap."""
    import highspy

    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    assert h.readModel(str(path)) == highspy.HighsStatus.kOk
    h.setOptionValue("mip_rel_gap", 1e-6)
    h.setOptionValue("random_seed", 0)
    assert h.run() == highspy.HighsStatus.kOk
    lp = h.getLp()
    info = h.getInfo()
    integrality = [int(x) for x in lp.integrality_]
    values = dict(zip(lp.col_names_, h.getSolution().col_value, strict=True))
    return Standalone(
        status=h.modelStatusToString(h.getModelStatus()),
        sense="max" if lp.sense_ == highspy.ObjSense.kMaximize else "min",
        objective=info.objective_function_value,
        bound=info.mip_dual_bound,
        rows=lp.num_row_,
        columns=lp.num_col_,
        binaries=sum(1 for x in integrality if x == 1),
        values=values,
    )


@dataclass
class Exported:
    mission: Path
    solution: dict[str, Any]
    mps: Path
    lp: Path
    mps_result: Result
    lp_result: Result


@pytest.fixture(scope="module")
def exported(tmp_path_factory: pytest.TempPathFactory) -> Exported:
    base = tmp_path_factory.mktemp("cli-export")
    mission = copy_mission(base, "small.yaml")
    solved = invoke("solve", mission, "-o", base / "solved", "-q")
    assert solved.exit_code == EXIT_OK, solved.output
    solution = json.loads((base / "solved" / "solution.json").read_text(encoding="utf-8"))
    mps, lp = base / "model.mps", base / "model.lp"
    mps_result = invoke("export", mission, "--format", "mps", "-o", mps)
    lp_result = invoke("export", mission, "--format", "lp", "-o", lp)
    return Exported(mission, solution, mps, lp, mps_result, lp_result)


# --- files, messages, overwrite --------------------------------------------------------------


@pytest.mark.parametrize("fmt", ["mps", "lp"])
def test_export_writes_the_file(exported: Exported, fmt: str) -> None:
    result, path = (
        (exported.mps_result, exported.mps) if fmt == "mps" else (exported.lp_result, exported.lp)
    )
    assert result.exit_code == EXIT_OK, result.output
    assert f"wrote {path} ({fmt}, maximise)" in result.stdout
    assert path.is_file()
    assert path.stat().st_size > 10_000


def test_mps_declares_maximisation(exported: Exported) -> None:
    lines = exported.mps.read_text(encoding="utf-8").splitlines()
    i = next(i for i, ln in enumerate(lines) if ln.split()[:1] == ["OBJSENSE"])
    sense = lines[i].split()[1:] or lines[i + 1].split()  # free MPS: same or next line
    assert sense[0] in ("MAX", "MAXIMIZE")
    assert lines.index("ROWS") > i
    assert f"NAME {exported.solution['mission_name']}" in lines


def test_lp_declares_maximisation(exported: Exported) -> None:
    text = exported.lp.read_text(encoding="utf-8")
    first = [ln.strip() for ln in text.splitlines() if ln.strip() and not ln.startswith("\\")]
    assert first[0].lower() in ("max", "maximize", "maximise", "maximum")
    assert first[1].startswith("objective")
    assert "cli-small" in text.splitlines()[0]  # model name in the header comment
    for section in ("bounds", "binary", "end"):
        assert re.search(rf"^{section}\s*$", text, re.M), section


@pytest.mark.parametrize("fmt", ["mps", "lp"])
def test_export_refuses_to_overwrite(tmp_path: Path, fmt: str) -> None:
    mission = copy_mission(tmp_path, "tiny.yaml")
    target = tmp_path / f"model.{fmt}"
    target.write_text("sentinel\n")
    before = target.stat().st_mtime_ns
    result = invoke("export", mission, "--format", fmt, "-o", target)
    assert result.exit_code == EXIT_INVALID, result.output
    assert f"{target} exists; pass --force" in result.stderr
    assert target.read_text() == "sentinel\n"
    assert target.stat().st_mtime_ns == before

    result = invoke("export", mission, "--format", fmt, "-o", target, "--force")
    assert result.exit_code == EXIT_OK, result.output
    text = target.read_text(encoding="utf-8")
    assert "sentinel" not in text
    assert "cli-tiny" in text
    assert ("OBJSENSE" in text) == (fmt == "mps")


def test_export_creates_missing_folders(tmp_path: Path) -> None:
    mission = copy_mission(tmp_path, "tiny.yaml")
    target = tmp_path / "a" / "b" / "model.mps"
    assert invoke("export", mission, "--format", "mps", "-o", target).exit_code == EXIT_OK
    assert target.is_file()


def test_export_of_an_invalid_mission_exits_2(tmp_path: Path) -> None:
    mission = copy_mission(tmp_path, "tiny.yaml", time={"steps": 0, "dt": 0.1, "fine_steps": 1})
    target = tmp_path / "model.lp"
    result = invoke("export", mission, "-o", target)
    assert result.exit_code == EXIT_INVALID, result.output
    assert "time.steps" in result.stderr
    assert not target.exists()


def test_export_rejects_an_unknown_format(tmp_path: Path) -> None:
    mission = copy_mission(tmp_path, "tiny.yaml")
    result = invoke("export", mission, "--format", "gms", "-o", tmp_path / "m.gms")
    assert result.exit_code == EXIT_INVALID
    assert not (tmp_path / "m.gms").exists()


@pytest.mark.parametrize("fmt", ["mps", "lp"])
def test_export_logs_no_warning(tmp_path: Path, fmt: str, caplog: pytest.LogCaptureFixture) -> None:
    """Pyomo warns "Filename 'model.lp' likely does not match specified file format (lp)" when
    given format='lp' instead of ProblemFormat.cpxlp. Under pytest Pyomo's own handler is
    muted (the root logger has one), so the warning shows up in caplog, not in the output."""
    mission = copy_mission(tmp_path, "tiny.yaml")
    target = tmp_path / f"model.{fmt}"
    with caplog.at_level(logging.WARNING):
        result = invoke("export", mission, "--format", fmt, "-o", target)
    assert result.exit_code == EXIT_OK, result.output
    assert result.output == f"wrote {target} ({fmt}, maximise)\n"
    assert [r.getMessage() for r in caplog.records if r.levelno >= logging.WARNING] == []


# --- readable names --------------------------------------------------------------------------


def row_names(path: Path) -> list[str]:
    """Constraint names of an MPS file (ROWS section) or an LP file (``name:`` lines)."""
    lines = path.read_text(encoding="utf-8").splitlines()
    if path.suffix == ".mps":
        start, end = lines.index("ROWS"), lines.index("COLUMNS")
        return [ln.split()[1] for ln in lines[start + 1 : end] if ln.split()[0] != "N"]
    return [ln[:-1] for ln in lines if re.fullmatch(r"[cr]_[elu]_\S+:", ln)]


@pytest.mark.parametrize("fmt", ["mps", "lp"])
def test_names_are_symbolic(exported: Exported, fmt: str) -> None:
    """Every row is named after its Pyomo component and index, e.g.
    ``c_e_core_fuel_balance(UAV_1_0)_``, and each family has exactly its rows in the file."""
    path = exported.mps if fmt == "mps" else exported.lp
    names = row_names(path)
    assert len(names) == exported.solution["model_size"]["rows"]
    assert len(set(names)) == len(names)
    assert "c_e_core_fuel_balance(UAV_1_0)_" in names
    built = build_model(load_mission(exported.mission))
    families = family_stats(built)
    assert {f.family for f in families if f.plugin == "core" and f.rows} == CORE_FAMILIES
    matched = 0
    for f in families:
        components = [c for c in f.components.split(", ") if c]
        alternatives = "|".join(components) or "$^"
        pattern = re.compile(rf"c_[elu]_{f.plugin}_({alternatives})\([^()]+\)_")
        count = sum(1 for n in names if pattern.fullmatch(n))
        assert count == f.rows, (f.plugin, f.family)
        matched += count
    assert matched == len(names)  # every row belongs to a family
    text = path.read_text(encoding="utf-8")
    assert "core_x(UAV_1_0)" in text
    assert "core_d(UAV_1_harbour_" in text and "core_d(UAV_1_bridge_" in text
    assert not re.search(r"\b[xc]\d+\b", text)  # no anonymous x1 / c1 names


# --- THE KEY TEST: standalone HiGHS on the exported files ------------------------------------


@pytest.fixture(scope="module")
def standalone(exported: Exported) -> dict[str, Standalone]:
    return {"mps": solve_standalone(exported.mps), "lp": solve_standalone(exported.lp)}


@pytest.mark.parametrize("fmt", ["mps", "lp"])
def test_standalone_highs_reads_the_same_model(
    exported: Exported, standalone: dict[str, Standalone], fmt: str
) -> None:
    got, size = standalone[fmt], exported.solution["model_size"]
    assert got.sense == "max"  # OBJSENSE / "max" honoured by HiGHS
    assert got.rows == size["rows"]
    assert got.binaries == size["binaries"]
    # Pyomo's LP writer adds the column ONE_VAR_CONSTANT (fixed to 1) for constant terms
    extra = {"ONE_VAR_CONSTANT"} if fmt == "lp" else set()
    assert set(got.values) >= extra
    assert got.columns == size["columns"] + len(extra)


@pytest.mark.parametrize("fmt", ["mps", "lp"])
def test_standalone_highs_finds_the_same_optimum(
    exported: Exported, standalone: dict[str, Standalone], fmt: str
) -> None:
    sol, got = exported.solution, standalone[fmt]
    assert sol["status"] == "optimal"
    assert got.status == "Optimal"
    obj, bound, gap = sol["objective"], sol["bound"], sol["solver"]["gap"]
    eps = 1e-7 * abs(obj)
    # both are maximisations: each incumbent lies below the other's proven upper bound
    assert got.objective <= bound + eps
    assert obj <= got.bound + eps
    assert got.bound >= got.objective - eps
    # and the two optima agree within uavdsl's MIP gap
    assert got.objective == pytest.approx(obj, rel=gap * (1 + 1e-6) + 1e-9)
    assert got.objective == pytest.approx(sum(sol["objective_terms"].values()), rel=gap + 1e-6)


@pytest.mark.parametrize("fmt", ["mps", "lp"])
def test_standalone_solution_visits_both_waypoints(
    standalone: dict[str, Standalone], fmt: str
) -> None:
    visits: dict[str, float] = {}
    for name, value in standalone[fmt].values.items():
        m = re.fullmatch(r"core_d\(UAV_1_(\w+?)_\d+\)", name)
        if m:
            visits[m.group(1)] = visits.get(m.group(1), 0.0) + value
    assert visits == pytest.approx({"harbour": 1.0, "bridge": 1.0}, abs=1e-6)


# --- uavdsl build --stats --------------------------------------------------------------------


@pytest.fixture(scope="module")
def wall_stats(tmp_path_factory: pytest.TempPathFactory) -> Result:
    """The wall mission uses all three built-in plugins with rows in every family."""
    mission = copy_mission(tmp_path_factory.mktemp("cli-stats"), "wall.yaml")
    result = invoke("build", mission, "--stats")
    assert result.exit_code == EXIT_OK, result.output
    return result


def test_build_stats_lists_every_family_with_rows(wall_stats: Result) -> None:
    rows = table_rows(wall_stats.stdout, "constraint families")
    built = [c for c in rows if c[6] == "built" and c[3] != "0"]  # (2.3') has no rows here
    assert any(c[1] == "range_altitude" and c[3] == "0" for c in rows)  # mode constant
    families = {
        (c[0], c[1]): c for c in built if not c[1].startswith("objective.") and c[2] != "slot"
    }
    # one waypoint: no pair of visits can conflict
    assert {f for p, f in families if p == "core"} == CORE_FAMILIES - {"visit_conflicts"}
    assert {f for p, f in families if p == "airspaces"} == {"sides", "arc_sides", "outside"}
    assert {f for p, f in families if p == "operating_range"} == {"range_limit"}
    for (plugin, family), cells in families.items():
        assert int(cells[3]) > 0, (plugin, family)  # rows
        assert int(cells[4]) >= int(cells[3]), (plugin, family)  # nonzeros
        assert cells[6] == "built"
        # the paper's equation, or a row of ours that docs/model.md derives
        label = (
            r"\(\d+\.\d+'?\)(-\(\d+\.\d+'?\))?( valid inequality)?|[a-z ]+ \(ours, docs/model\.md\)"
        )
        assert re.fullmatch(label, cells[2]), cells[2]
    assert families[("core", "fuel_balance")][2] == "(2.20)"
    assert families[("core", "speed_definition")][2] == "(2.22)"
    assert families[("airspaces", "sides")][2] == "(2.15')"
    assert families[("operating_range", "range_limit")][2] == "(2.3)"
    objectives = {c[1] for c in rows if c[1].startswith("objective.")}
    assert objectives == {
        f"objective.{n}" for n in ("score", "airtime", "fuel", "altitude", "speed")
    }


def test_build_stats_rows_add_up_to_the_model(wall_stats: Result) -> None:
    size = SIZE_RE.search(wall_stats.stdout)
    assert size, wall_stats.stdout
    rows = table_rows(wall_stats.stdout, "constraint families")
    assert sum(int(c[3]) for c in rows if c[3].isdigit()) == int(size["rows"])
    variables = table_rows(wall_stats.stdout, "variables")
    assert sum(int(c[2]) for c in variables) == int(size["columns"])
    assert sum(int(c[3]) for c in variables) == int(size["binaries"])
    names = {(c[0], c[1]) for c in variables}
    assert {("core", v) for v in ("x", "y", "z", "fuel", "b", "s", "d")} <= names
    assert ("airspaces", "side") in names


def test_build_size_matches_the_solution_and_the_export(
    exported: Exported, standalone: dict[str, Standalone]
) -> None:
    result = invoke("build", exported.mission)
    assert result.exit_code == EXIT_OK, result.output
    size = SIZE_RE.search(result.stdout)
    assert size, result.stdout
    assert {k: int(v) for k, v in size.groupdict().items()} == exported.solution["model_size"]
    assert standalone["mps"].rows == int(size["rows"])
    assert re.search(r"built in \d+\.\d\d s \(derive ", result.stdout)


# --- uavdsl plugins --------------------------------------------------------------------------


def test_plugins_lists_the_builtin_plugins_with_their_equations() -> None:
    """``uavdsl plugins --json`` (the listing's layout: tests/test_cli_terminal.py)."""
    result = invoke("plugins", "--json")
    assert result.exit_code == EXIT_OK, result.output
    rows = {p["name"]: p for p in json.loads(result.stdout)}
    assert set(rows) >= {"core", "operating_range", "airspaces"}
    reg = discover()
    for p in reg:
        if p.name not in ("core", "operating_range", "airspaces"):
            continue
        equations = rows[p.name]["equations"]
        for eq in dict.fromkeys(p.equations):
            assert eq in equations, (p.name, eq)
    core = rows["core"]["equations"]
    for eq in ("(2.1)", "(2.13)", "(2.20)", "(2.22)", "(2.23)", "(3)"):
        assert eq in core, eq
    assert rows["airspaces"]["equations"] == ["(2.15')", "(2.16')"]
    assert rows["operating_range"]["equations"] == ["(2.3)", "(2.3')"]
    assert rows["core"]["always_active"] is True
    assert rows["operating_range"]["section"] == "operating_range"
    assert rows["operating_range"]["default_active"] is True
    assert rows["airspaces"]["section"] == "airspaces"
    assert rows["airspaces"]["default_active"] is False
    for name in ("core", "operating_range", "airspaces"):
        assert rows[name]["requires"] == []
        assert rows[name]["origin"].startswith(f"entry point uavdsl_plugins.{name}:")


def test_rounding_noise_never_becomes_a_coefficient(tmp_path: Path) -> None:
    """Winds given as {speed, from_deg} at 270° and 180° have a cos 90° = 6e-17 component; it is
    0 in the model, not a coefficient of 1e-15 in the LP file."""
    mission = tmp_path / "w.yaml"
    mission.write_text(
        "name: noise\ntime: {steps: 6, dt: 0.1, fine_steps: 1}\n"
        "area: {min: [0, 0, 0], max: [200, 200, 14]}\n"
        "uavs:\n  - {id: U, type: heron-tp, start: [20, 20, 0]}\n"
        "waypoints:\n  - {id: A, position: [60, 20, 0]}\n"
        "wind:\n  uniform: {speed: 50, from_deg: 270}\n"
        "  zones:\n    - {id: z, box: {min: [0, 0, 0], max: [100, 100, 5]}, "
        "wind: {speed: 30, from_deg: 180}}\n",
        encoding="utf-8",
    )
    out = tmp_path / "w.lp"
    result = CliRunner().invoke(app, ["export", str(mission), "-o", str(out)])
    assert result.exit_code == 0, result.output
    coefficients = [float(c) for c in re.findall(r"[-+]\s?([0-9.]+e-[0-9]+)\s", out.read_text())]
    assert coefficients  # the objective's small weights are written in this form
    assert min(coefficients) > 1e-9
