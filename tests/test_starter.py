"""What a new user meets first: --version, init, examples, --json reports, and a wheel that
carries its schemas and examples."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from uavdsl import __version__
from uavdsl.loading.loader import load_mission
from uavdsl.testing import Invoke

ROOT = Path(__file__).resolve().parents[1]


def test_version(invoke: Invoke) -> None:
    result = invoke("--version")
    assert result.exit_code == 0 and result.output.strip() == f"uavdsl {__version__}"


def test_init_writes_a_mission_that_validates_with_a_working_modeline(
    tmp_path: Path, invoke: Invoke
) -> None:
    result = invoke("init", "survey", "-o", str(tmp_path))
    assert result.exit_code == 0, result.output
    path = tmp_path / "survey.yaml"
    mission = load_mission(path)
    assert mission.name == "survey" and len(mission.spec.waypoints) == 3
    assert mission.spec.origin is not None
    first = path.read_text().splitlines()[0]
    assert first.startswith("# yaml-language-server: $schema=file://")
    schema = Path(first.split("file://", 1)[1])
    assert json.loads(schema.read_text())["$id"].endswith("/mission.schema.json")
    again = invoke("init", "survey", "-o", str(tmp_path))
    assert again.exit_code == 2 and "--force" in again.output
    bad = invoke("init", "no spaces", "-o", str(tmp_path))
    assert bad.exit_code == 2 and not (tmp_path / "no spaces.yaml").exists()


def test_the_starter_explains_visits_altitudes_and_the_objective_knobs(
    tmp_path: Path, invoke: Invoke
) -> None:
    """Issue 19: the comments say what a visit means (sensor radius, slant range), how a survey
    asks for an altitude band and a dwell, what altitudes are measured from, and which knobs set
    the objective's preferences; the commented knobs are real keys (uncommented, it validates)."""
    assert invoke("init", "survey", "-o", str(tmp_path)).exit_code == 0
    text = (tmp_path / "survey.yaml").read_text(encoding="utf-8")
    for words in ("sensor_radius", "slant range", "visit_altitude", "dwell", "AMSL", "AGL",
                  "M_alt", "M_fuel", "M_vel", "M_air", "derives the mission box"):  # fmt: skip
        assert words in text, words
    assert "\narea:" not in text  # derived from the positions
    knobs = next(ln for ln in text.splitlines() if ln.startswith("# objective:"))
    survey = "#   visit_altitude: "
    band = next(ln for ln in text.splitlines() if ln.startswith(survey)).split("#")[1]
    dwell = next(ln for ln in text.splitlines() if ln.startswith("#   dwell:")).split("#")[1]
    edited = text.replace(knobs, knobs[2:]).replace(
        "  - {id: site-c, position: {lat: 47.260, lon: 7.890}, window: [0.5, 1.1]}",
        "  - id: site-c\n    position: {lat: 47.260, lon: 7.890}\n"
        f"    {band.strip()}\n    {dwell.strip()}",
    )
    (tmp_path / "edited.yaml").write_text(edited, encoding="utf-8")
    mission = load_mission(tmp_path / "edited.yaml")
    assert mission.spec.objective.M_alt == 1.0e3
    site = mission.spec.waypoints[2]
    assert site.visit_altitude is not None and site.dwell is not None


@pytest.mark.slow
def test_the_starter_mission_solves_to_optimality_and_exports_a_plan(
    tmp_path: Path, invoke: Invoke
) -> None:
    assert invoke("init", "starter", "-o", str(tmp_path)).exit_code == 0
    result = invoke(
        "solve", str(tmp_path / "starter.yaml"), "-o", str(tmp_path / "out"), "--json",
        "--export", "qgc",
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    summary = json.loads(result.stdout)
    assert summary["status"] == "optimal"
    assert len(summary["uavs"][0]["visits"]) == 3
    solution = json.loads((tmp_path / "out" / "solution.json").read_text())
    uav, per = solution["uavs"][0], solution["time_grid"]["fine_steps"] + 1
    band = load_mission(tmp_path / "starter.yaml").spec.waypoints[1]
    assert band.id == "site-b" and band.visit_altitude is not None
    (visit,) = [v for v in uav["visits"] if v["waypoint"] == "site-b"]
    ground = band.position[2]  # 1000-3000 m above the site, recomputed from the plan
    assert 1.0 - 1e-6 <= uav["z"][visit["step"] * per] - ground <= 3.0 + 1e-6
    assert visit["distance"] <= 4.0 + 1e-6
    plan = json.loads((tmp_path / "out" / "starter.plan").read_text())
    assert plan["fileType"] == "Plan" and plan["mission"]["items"]


def test_examples_lists_and_copies_every_shipped_mission(tmp_path: Path, invoke: Invoke) -> None:
    listed = invoke("examples", "--json")
    assert listed.exit_code == 0
    names = {e["name"] for e in json.loads(listed.stdout)}
    assert names == {p.stem for p in (ROOT / "missions").glob("*.yaml")}
    copied = invoke("examples", "--copy", "quickstart", "-o", str(tmp_path))
    assert copied.exit_code == 0, copied.output
    text = (tmp_path / "quickstart.yaml").read_text()
    assert text.splitlines()[0].startswith("# yaml-language-server: $schema=file://")
    assert (
        text.split("\n", 1)[1]
        == (ROOT / "missions" / "quickstart.yaml").read_text().split("\n", 1)[1]
    )
    assert load_mission(tmp_path / "quickstart.yaml").name == "quickstart"
    assert invoke("examples", "--copy", "quickstart", "-o", str(tmp_path)).exit_code == 2
    missing = invoke("examples", "--copy", "nope", "-o", str(tmp_path))
    assert missing.exit_code == 2 and "uavdsl examples" in missing.output


def test_json_reports_are_json(tmp_path: Path, invoke: Invoke) -> None:
    quick = str(ROOT / "missions" / "quickstart.yaml")
    ok = json.loads(invoke("validate", quick, "--json").stdout)
    assert ok["ok"] is True and ok["waypoints"] == ["harbour", "bridge", "lighthouse"]
    broken = tmp_path / "b.yaml"
    broken.write_text(
        (ROOT / "missions" / "quickstart.yaml").read_text().replace("steps: 12", "steps: 0")
    )
    bad = invoke("validate", str(broken), "--json")
    assert bad.exit_code == 2
    (problem,) = json.loads(bad.stdout)["problems"]
    assert problem["path"] == "time.steps" and problem["line"] == 16
    plugins = json.loads(invoke("plugins", "--json").stdout)
    assert {"core", "airspaces", "wind"} <= {p["name"] for p in plugins}
    built = json.loads(invoke("build", quick, "--stats", "--json").stdout)
    assert built["rows"] > 0 and sum(f["rows"] for f in built["families"]) == built["rows"]
    derived = json.loads(invoke("derive", quick, "--json").stdout)
    assert "UAV-1" in derived


@pytest.mark.slow
def test_the_wheel_carries_schemas_and_examples_and_works_outside_the_repo(tmp_path: Path) -> None:
    wheel_dir = tmp_path / "wheel"
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(wheel_dir), str(ROOT)],
        check=True,
        capture_output=True,
    )
    (wheel,) = wheel_dir.glob("uavdsl-*.whl")
    site = tmp_path / "site"
    with zipfile.ZipFile(wheel) as z:
        names = set(z.namelist())
        z.extractall(site)
    assert "uavdsl/schemas/mission.schema.json" in names
    assert {f"uavdsl/missions/{p.name}" for p in (ROOT / "missions").glob("*.yaml")} <= names
    shipped = (site / "uavdsl" / "schemas" / "mission.schema.json").read_text()
    assert shipped == (ROOT / "schemas" / "mission.schema.json").read_text()
    work = tmp_path / "work"
    work.mkdir()
    env = {**os.environ, "PYTHONPATH": str(site)}
    cli = [sys.executable, "-c", "from uavdsl.cli import main; main()"]
    subprocess.run([*cli, "init", "field"], cwd=work, env=env, check=True, capture_output=True)
    first = (work / "field.yaml").read_text().splitlines()[0]
    assert str(site) in first  # the modeline points into the installed package
    done = subprocess.run(
        [*cli, "validate", "field.yaml"], cwd=work, env=env, capture_output=True, text=True
    )
    assert done.returncode == 0, done.stderr
