"""Tests of ``uavdsl solve``: output files, flags, overwrite rules, exit codes and statuses.

The small mission (tests/data/cli/small.yaml) is solved once per module through
``typer.testing.CliRunner`` and every file it writes is checked against the others (JSON schema,
CSV = JSON, summary = JSON, log = JSON). The console script is run once as a subprocess (flags
over the YAML ``solver`` section, live progress on stderr). The status mapping of
:mod:`uavdsl.solver.highs` is unit-tested on a fake backend and with real HiGHS log lines.
"""

from __future__ import annotations

import csv
import datetime as dt
import json
import math
import os
import re
import shutil
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import jsonschema
import pytest
import yaml
from pyomo.contrib.solver.common.results import SolutionStatus, TerminationCondition
from typer.testing import Result

import uavdsl
from uavdsl.cli.support import (
    EXIT_FEASIBLE,
    EXIT_INFEASIBLE,
    EXIT_INVALID,
    EXIT_NO_SOLUTION,
    EXIT_OK,
    STATUS_EXIT,
)
from uavdsl.loading.loader import load_mission
from uavdsl.pipeline import settings_for
from uavdsl.schema import solution_schema
from uavdsl.solver.backend import RunResult, Termination
from uavdsl.solver.fake import FakeBackend
from uavdsl.solver.highs import (
    LogStream,
    Progress,
    SolveOutcome,
    SolveSettings,
    parse_progress,
    relative_gap,
    solve_model,
)
from uavdsl.solver.highs_backend import run_result
from uavdsl.solver.selection import use_backend
from uavdsl.testing import invoke

DATA = Path(__file__).parent / "data" / "cli"
OUTPUT_FILES = {"solution.json", "trajectory.csv", "solver.log"}
CSV_HEADER = [
    "uav", "t_h", "x_km", "y_km", "z_km", "vx_kmh", "vy_kmh", "speed_kmh", "climb_kmh",
    "descent_kmh", "ax_kmh2", "ay_kmh2", "fuel_kg", "airborne", "altitude_band", "throttle_band",
]  # fmt: skip
#: CSV column → key of the UAV in solution.json (fine-step series).
CSV_SERIES = {
    "t_h": "t", "x_km": "x", "y_km": "y", "z_km": "z", "vx_kmh": "vx", "vy_kmh": "vy",
    "speed_kmh": "speed", "climb_kmh": "climb", "descent_kmh": "descent", "ax_kmh2": "ax",
    "ay_kmh2": "ay", "fuel_kg": "fuel",
}  # fmt: skip
#: Waypoints of small.yaml: id → (position, window).
SMALL_WAYPOINTS = {
    "harbour": ((60.0, 30.0, 0.0), (0.2, 0.5)),
    "bridge": ((50.0, 70.0, 0.0), (0.3, 0.7)),
}
HERON_SENSOR_RADIUS = 10.0  # km, uavdsl/fleet/heron-tp.yaml
SUMMARY_RE = re.compile(
    r"objective (?P<objective>\S+)  bound (?P<bound>\S+)  gap (?P<gap>\S+)  "
    r"build (?P<build>\S+) s  solve (?P<solve>\S+) s"
)


# --- helpers ---------------------------------------------------------------------------------


def mission_file(directory: Path, source: str, filename: str | None = None, **changes: Any) -> Path:
    """Copy ``tests/data/cli/<source>`` into ``directory``, with top-level keys replaced
    (``None`` deletes a key)."""
    directory.mkdir(parents=True, exist_ok=True)
    target = directory / (filename or source)
    if not changes:
        shutil.copyfile(DATA / source, target)
        return target
    data = yaml.safe_load((DATA / source).read_text(encoding="utf-8"))
    for key, value in changes.items():
        if value is None:
            data.pop(key, None)
        else:
            data[key] = value
    target.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return target


def read_json(folder: Path) -> dict[str, Any]:
    return json.loads((folder / "solution.json").read_text(encoding="utf-8"))


def snapshot(folder: Path) -> dict[str, tuple[bytes, int]]:
    """Content and mtime (ns) of every output file."""
    return {f: ((folder / f).read_bytes(), (folder / f).stat().st_mtime_ns) for f in OUTPUT_FILES}


def table_cells(output: str, first: str) -> list[str]:
    """Cells of the rich table row whose first cell is ``first``."""
    for line in output.splitlines():
        cells = [c.strip() for c in line.split("│")[1:-1]]
        if cells and cells[0] == first:
            return cells
    raise AssertionError(f"no table row {first!r} in:\n{output}")


def summary_numbers(output: str) -> dict[str, str]:
    match = SUMMARY_RE.search(output)
    assert match, f"no summary line in:\n{output}"
    return match.groupdict()


def assert_consistent(result: Result, folder: Path) -> dict[str, Any]:
    """Exit code = the status's, files complete and schema-valid; returns solution.json."""
    assert {p.name for p in folder.iterdir()} == OUTPUT_FILES, result.output
    sol = read_json(folder)
    jsonschema.Draft202012Validator(solution_schema()).validate(sol)
    assert result.exit_code == STATUS_EXIT[sol["status"]], result.output
    assert f"{sol['mission_name']}: {sol['status']}" in result.stdout
    if sol["status"] in ("optimal", "feasible"):
        assert sol["objective"] == pytest.approx(sum(sol["objective_terms"].values()), abs=1e-6)
        assert sol["gap"] == pytest.approx(relative_gap(sol["objective"], sol["bound"]), abs=1e-12)
        assert sol["uavs"], "a solution without trajectories"
    else:
        assert sol["objective"] is None
        assert sol["gap"] is None
        assert sol["objective_terms"] == {}
        assert sol["uavs"] == []
        assert (folder / "trajectory.csv").read_text().splitlines() == [",".join(CSV_HEADER)]
    return sol


@dataclass
class Run:
    result: Result
    folder: Path
    mission: Path
    sol: dict[str, Any] = field(default_factory=dict)


@pytest.fixture(scope="module")
def small(tmp_path_factory: pytest.TempPathFactory) -> Run:
    base = tmp_path_factory.mktemp("cli-small")
    mission = mission_file(base, "small.yaml")
    folder = base / "out"
    result = invoke("solve", mission, "-o", folder, "--quiet")
    assert result.exit_code == EXIT_OK, result.output
    return Run(result, folder, mission, read_json(folder))


# --- 1. a successful solve -------------------------------------------------------------------


def test_solve_writes_exactly_the_three_files(small: Run) -> None:
    assert {p.name for p in small.folder.iterdir()} == OUTPUT_FILES
    assert small.result.stderr == ""  # --quiet: no progress, no warnings for this mission


def test_solution_json_validates_against_the_schema(small: Run) -> None:
    jsonschema.Draft202012Validator(solution_schema()).validate(small.sol)
    assert small.sol["format"] == "uavdsl-solution"
    assert small.sol["uavdsl_version"] == uavdsl.__version__
    assert dt.datetime.fromisoformat(small.sol["created"]).tzinfo is not None


def test_status_gap_and_objective(small: Run) -> None:
    sol = small.sol
    assert sol["status"] == "optimal"
    assert sol["termination"] == "convergenceCriteriaSatisfied"
    assert sol["gap"] is not None
    assert 0 <= sol["gap"] <= 1e-4
    assert sol["gap"] <= sol["solver"]["gap"] * (1 + 1e-6) + 1e-12
    assert sol["gap"] == pytest.approx(abs(sol["bound"] - sol["objective"]) / abs(sol["objective"]))
    assert sol["bound"] >= sol["objective"] - 1e-9  # maximisation: the bound is an upper bound
    assert set(sol["objective_terms"]) >= {"core.objective.score", "core.objective.fuel"}
    assert sol["objective"] == pytest.approx(sum(sol["objective_terms"].values()), abs=1e-6)
    assert sol["objective_terms"]["core.objective.score"] == pytest.approx(2.0)  # both, score 1
    # the subordinate terms of (3) are small against one waypoint's score
    assert 1.9 < sol["objective"] < 2.2


def test_visits_both_waypoints_in_their_windows(small: Run) -> None:
    sol = small.sol
    (uav,) = sol["uavs"]
    assert uav["id"] == "UAV-1"
    assert uav["type"] == "heron-tp"
    visits = uav["visits"]
    assert sorted(v["waypoint"] for v in visits) == sorted(SMALL_WAYPOINTS)
    assert [v["step"] for v in visits] == sorted(v["step"] for v in visits)  # time order
    per = sol["time_grid"]["fine_steps"] + 1
    for v in visits:
        position, (opens, closes) = SMALL_WAYPOINTS[v["waypoint"]]
        assert v["time"] == pytest.approx(sol["time_grid"]["coarse_t"][v["step"]])
        assert opens - 1e-9 <= v["time"] <= closes + 1e-9
        t = v["step"] * per
        at = (uav["x"][t], uav["y"][t], uav["z"][t])
        assert v["distance"] == pytest.approx(math.dist(at, position), abs=1e-6)
        assert v["distance"] <= HERON_SENSOR_RADIUS + 1e-6
        assert v["score"] == 1.0
        assert uav["airborne"][v["step"]] == 1
    assert uav["airborne"][0] == 0 and uav["airborne"][-1] == 0  # takes off and lands


def test_mission_and_time_grid_are_recorded(small: Run) -> None:
    sol = small.sol
    assert sol["mission_name"] == "cli-small"
    assert sol["mission"]["name"] == "cli-small"
    assert [w["id"] for w in sol["mission"]["waypoints"]] == list(SMALL_WAYPOINTS)
    grid = sol["time_grid"]
    assert (grid["steps"], grid["dt"], grid["fine_steps"]) == (8, 0.1, 1)
    assert grid["dt_fine"] == pytest.approx(0.05)
    assert len(grid["t"]) == 8 * 2 + 1
    assert len(grid["coarse_t"]) == 9
    (uav,) = sol["uavs"]
    for key in CSV_SERIES.values():
        assert len(uav[key]) == len(grid["t"]), key
    assert len(uav["airborne"]) == len(uav["band"]) == len(grid["coarse_t"])


def test_solver_section_of_the_yaml_is_used_without_flags(small: Run) -> None:
    import highspy

    solver = dict(small.sol["solver"])
    log = (small.folder / "solver.log").read_text(encoding="utf-8")
    assert solver.pop("start_used") == "routes"  # the start that HiGHS got
    assert 0 < solver.pop("start_seconds") < 60
    assert 0 < solver.pop("first_plan_seconds") <= small.sol["solve_seconds"]
    assert solver.pop("method_used") == "direct"  # auto
    score_proof = solver.pop("score_proof_seconds")
    assert score_proof is None or 0 < score_proof <= small.sol["solve_seconds"]
    visited = sum(1 for u in small.sol["uavs"] for _ in u["visits"])
    assert solver.pop("score_ceiling") >= visited  # every score 1 here
    assert 0 <= solver.pop("score_ceiling_seconds") <= small.sol["solve_seconds"]
    assert solver == {
        "name": "highs",
        "version": highspy.Highs().version(),
        "time_limit": 60.0,
        "gap": 5e-5,
        "threads": None,
        "seed": 3,
        "start": "routes",
        "race": 1,
        "method": "auto",
        "score_bound": True,
        "symmetry": False,
        "formulation": "strong",
        "options": {},
    }
    assert "(tolerance: 0.005%)" in log  # the YAML gap reached HiGHS


def test_trajectory_csv_equals_the_json(small: Run) -> None:
    sol = small.sol
    with (small.folder / "trajectory.csv").open(encoding="utf-8", newline="") as fh:
        rows = list(csv.reader(fh))
    assert rows[0] == CSV_HEADER
    grid = sol["time_grid"]
    assert len(rows) - 1 == len(sol["uavs"]) * len(grid["t"])
    per = grid["fine_steps"] + 1
    body = iter(rows[1:])
    for uav in sol["uavs"]:
        for t in range(len(grid["t"])):
            row = dict(zip(CSV_HEADER, next(body), strict=True))
            assert row["uav"] == uav["id"]
            for column, key in CSV_SERIES.items():
                assert float(row[column]) == uav[key][t], (column, t)
            k = t // per
            assert int(row["airborne"]) == uav["airborne"][k]
            band = uav["band"][k]
            assert row["altitude_band"] == (band["altitude"] if band else "")
            assert row["throttle_band"] == (band["throttle"] if band else "")
            if uav["airborne"][k]:
                assert band is not None


def test_solver_log_is_the_highs_log(small: Run) -> None:
    log = (small.folder / "solver.log").read_text(encoding="utf-8")
    assert log.strip()
    # "Running HiGHS x.y.z" opens only the first solve's log in a process; later logs name
    # HiGHS only in the legend of the B&B table
    assert "HiGHS" in log
    assert "Solving report" in log
    primal = re.findall(r"Primal bound\s+(\S+)", log)
    assert primal  # the last search is the one reported (lexicographic: phase 2)
    assert float(primal[-1]) == pytest.approx(small.sol["objective"], rel=1e-8)
    assert "solving cli-small" not in log  # the live display does not end up in the log
    assert "Running HiGHS" not in small.result.output  # …and the log not on the terminal


def test_summary_table(small: Run) -> None:
    sol, out = small.sol, small.result.stdout
    assert "cli-small: optimal" in out
    (uav,) = sol["uavs"]
    cells = table_cells(out, "UAV-1")
    expected_visits = ", ".join(f"{v['waypoint']}@{v['time']:g}h" for v in uav["visits"])
    assert cells[1] == expected_visits
    assert "harbour@" in cells[1] and "bridge@" in cells[1]
    assert float(cells[2]) == pytest.approx(sum(uav["airborne"]) * 0.1, abs=0.005)
    assert float(cells[3]) == pytest.approx(uav["fuel"][0] - uav["fuel"][-1], abs=0.05)
    assert float(cells[3]) > 0
    nums = summary_numbers(out)
    assert float(nums["objective"]) == pytest.approx(sol["objective"], rel=1e-5)
    assert float(nums["bound"]) == pytest.approx(sol["bound"], rel=1e-5)
    assert float(nums["gap"]) == pytest.approx(sol["gap"], rel=1e-2, abs=1e-12)
    assert float(nums["build"]) == pytest.approx(sol["build_seconds"], abs=0.0051)
    assert float(nums["solve"]) == pytest.approx(sol["solve_seconds"], abs=0.0051)
    assert sol["build_seconds"] > 0 and sol["solve_seconds"] > 0
    assert f"outputs in {small.folder}" in out


def test_verify_accepts_the_solution(small: Run) -> None:
    result = invoke("verify", small.folder)
    assert result.exit_code == EXIT_OK, result.output


def test_output_files_follow_the_umask_like_the_log(small: Run) -> None:
    log_mode = (small.folder / "solver.log").stat().st_mode & 0o777
    modes = {f: (small.folder / f).stat().st_mode & 0o777 for f in OUTPUT_FILES}
    assert modes == {f: log_mode for f in OUTPUT_FILES}


def test_solve_with_progress_display_in_process(tmp_path: Path) -> None:
    mission = mission_file(tmp_path, "tiny.yaml")
    result = invoke("solve", mission, "-o", tmp_path / "out")
    assert result.exit_code == EXIT_OK, result.output


# --- 2. flags win over the YAML solver section (real console script) ------------------------


@pytest.fixture(scope="module")
def console_run(
    tmp_path_factory: pytest.TempPathFactory,
) -> tuple[subprocess.CompletedProcess[str], Path]:
    base = tmp_path_factory.mktemp("cli-console")
    yaml_solver = {"time_limit": "1 min", "gap": 5e-5, "threads": 2, "seed": 3}
    mission = mission_file(base, "small.yaml", solver=yaml_solver)
    exe = shutil.which("uavdsl", path=str(Path(sys.executable).parent)) or shutil.which("uavdsl")
    assert exe, "console script uavdsl not installed"
    env = {k: v for k, v in os.environ.items() if k != "UAVDSL_DEBUG"}
    folder = base / "out"
    flags = ["--time-limit", "30", "--gap", "0.01", "--threads", "1", "--seed", "7"]
    proc = subprocess.run(
        [exe, "solve", str(mission), "-o", str(folder), *flags],
        capture_output=True,
        text=True,
        cwd=base,
        env=env,
        timeout=120,
        check=False,
    )
    return proc, folder


def test_console_script_solves(console_run: tuple[subprocess.CompletedProcess[str], Path]) -> None:
    proc, folder = console_run
    assert proc.returncode == EXIT_OK, proc.stdout + proc.stderr
    assert {p.name for p in folder.iterdir()} == OUTPUT_FILES
    sol = read_json(folder)
    jsonschema.Draft202012Validator(solution_schema()).validate(sol)
    assert sol["status"] == "optimal"
    assert sol["gap"] <= 0.01 * (1 + 1e-6)
    assert "cli-small: optimal" in proc.stdout
    assert f"outputs in {folder}" in proc.stdout
    assert table_cells(proc.stdout, "UAV-1")[1].count("@") == 2
    # live progress goes to stderr (one line per incumbent when not a terminal), the HiGHS log
    # only to solver.log
    progress = [ln for ln in proc.stderr.splitlines() if ln.startswith("solving cli-small:")]
    assert progress, proc.stderr
    assert any("branch-and-bound" in ln for ln in progress)
    assert "Running HiGHS" not in proc.stdout + proc.stderr


def test_flags_win_over_the_yaml_solver_section(
    console_run: tuple[subprocess.CompletedProcess[str], Path],
) -> None:
    proc, folder = console_run
    assert proc.returncode == EXIT_OK, proc.stdout + proc.stderr
    solver = read_json(folder)["solver"]
    assert solver["time_limit"] == 30.0
    assert solver["gap"] == 0.01
    assert solver["threads"] == 1
    assert solver["seed"] == 7
    log = (folder / "solver.log").read_text(encoding="utf-8")
    assert "(tolerance: 1%)" in log
    assert re.search(r"using up to 1 workers? across 1 threads?", log), log[:2000]


def test_settings_for_prefers_flags_including_zero(tmp_path: Path) -> None:
    loaded = load_mission(mission_file(tmp_path, "small.yaml"))
    yaml_only = settings_for(loaded)
    assert (yaml_only.time_limit, yaml_only.gap, yaml_only.threads, yaml_only.seed) == (
        60.0,
        5e-5,
        None,
        3,
    )
    flags = settings_for(loaded, time_limit=2.5, gap=0.0, threads=1, seed=0)
    assert (flags.time_limit, flags.gap, flags.threads, flags.seed) == (2.5, 0.0, 1, 0)


def test_threads_can_change_between_solves_in_one_process(tmp_path: Path) -> None:
    import highspy

    mission = mission_file(tmp_path, "tiny.yaml")
    try:
        codes = [
            invoke("solve", mission, "-o", tmp_path / f"t{n}", "-q", "--threads", str(n)).exit_code
            for n in (1, 2)
        ]
    finally:
        highspy.Highs.resetGlobalScheduler(True)  # later solves start from a clean scheduler
    assert codes == [EXIT_OK, EXIT_OK]


# --- 3. outputs are never overwritten --------------------------------------------------------


def test_second_solve_into_the_same_folder_is_refused(small: Run) -> None:
    before = snapshot(small.folder)
    result = invoke("solve", small.mission, "-o", small.folder, "-q")
    assert result.exit_code == EXIT_INVALID, result.output
    assert "already holds" in result.stderr
    assert "--force" in result.stderr
    assert str(small.folder) in result.stderr
    assert snapshot(small.folder) == before
    assert {p.name for p in small.folder.iterdir()} == OUTPUT_FILES


def test_force_overwrites(small: Run, tmp_path: Path) -> None:
    folder = tmp_path / "copy"
    shutil.copytree(small.folder, folder)
    tiny = mission_file(tmp_path, "tiny.yaml")
    assert invoke("solve", tiny, "-o", folder, "-q").exit_code == EXIT_INVALID
    assert read_json(folder)["mission_name"] == "cli-small"
    result = invoke("solve", tiny, "-o", folder, "-q", "--force")
    assert result.exit_code == EXIT_OK, result.output
    assert {p.name for p in folder.iterdir()} == OUTPUT_FILES  # no temporary files left
    assert read_json(folder)["mission_name"] == "cli-tiny"
    assert read_json(folder)["time_grid"]["steps"] == 4
    sol = assert_consistent(result, folder)
    assert sol["status"] == "optimal"
    log = (folder / "solver.log").read_text(encoding="utf-8")
    # rewritten, not appended: one report per search (lexicographic: two phases)
    assert log.count("Solving report") == 1 + log.count("===== phase 2")
    # the tiny mission's model, and the row fixing the score where the start flies its bound
    solver = sol["solver"]
    fixed = solver["score_proof_seconds"] == solver["start_seconds"]
    assert f"MIP has {sol['model_size']['rows'] + fixed} rows" in log


def test_default_folder_is_named_after_the_mission(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    mission = mission_file(tmp_path / "missions", "tiny.yaml", filename="some-file.yaml")
    first = tmp_path / "cli-tiny"

    result = invoke("solve", mission, "-q")
    assert result.exit_code == EXIT_OK, result.output
    assert {p.name for p in tmp_path.iterdir()} == {"missions", "cli-tiny"}
    assert {p.name for p in first.iterdir()} == OUTPUT_FILES
    assert f"outputs in {first}" in result.stdout
    before = snapshot(first)

    result = invoke("solve", mission, "-q")
    assert result.exit_code == EXIT_OK, result.output
    second = tmp_path / "cli-tiny-2"
    assert {p.name for p in second.iterdir()} == OUTPUT_FILES
    assert f"outputs in {second}" in result.stdout
    assert snapshot(first) == before

    assert invoke("solve", mission, "-q").exit_code == EXIT_OK
    assert {p.name for p in tmp_path.iterdir()} == {
        "missions",
        "cli-tiny",
        "cli-tiny-2",
        "cli-tiny-3",
    }
    assert snapshot(first) == before
    assert read_json(tmp_path / "cli-tiny-3")["mission_name"] == "cli-tiny"


# --- 4. exit codes and statuses --------------------------------------------------------------


def test_wall_mission_is_valid_and_builds(tmp_path: Path) -> None:
    mission = mission_file(tmp_path, "wall.yaml")
    assert invoke("validate", mission).exit_code == EXIT_OK
    result = invoke("build", mission)
    assert result.exit_code == EXIT_OK, result.output
    assert "cli-wall:" in result.stdout


def test_infeasible_mission_exits_4(tmp_path: Path) -> None:
    mission = mission_file(tmp_path, "wall.yaml")
    result = invoke("solve", mission, "-o", tmp_path / "out", "-q")
    assert result.exit_code == EXIT_INFEASIBLE, result.output
    sol = assert_consistent(result, tmp_path / "out")
    assert sol["status"] == "infeasible"
    assert sol["termination"] in ("provenInfeasible", "infeasibleOrUnbounded")
    assert sol["bound"] is None
    assert summary_numbers(result.stdout)["objective"] == "-"
    assert "Infeasible" in (tmp_path / "out" / "solver.log").read_text(encoding="utf-8")


def test_without_the_wall_the_same_mission_is_feasible(tmp_path: Path) -> None:
    mission = mission_file(tmp_path, "wall.yaml", name="cli-nowall", airspaces=None)
    result = invoke("solve", mission, "-o", tmp_path / "out", "-q")
    assert result.exit_code == EXIT_OK, result.output
    sol = assert_consistent(result, tmp_path / "out")
    (uav,) = sol["uavs"]
    assert (uav["x"][-1], uav["y"][-1], uav["z"][-1]) == pytest.approx((180.0, 20.0, 0.0))


def test_solution_limit_gives_feasible_exit_3(tmp_path: Path) -> None:
    """HiGHS stops at its first incumbent: a solution, optimality not proven."""
    solver = {"gap": 1e-4, "options": {"mip_max_improving_sols": 1}}
    mission = mission_file(tmp_path, "small.yaml", name="cli-first", solver=solver)
    result = invoke("solve", mission, "-o", tmp_path / "out", "-q")
    sol = assert_consistent(result, tmp_path / "out")
    assert sol["status"] == "feasible"
    assert result.exit_code == EXIT_FEASIBLE
    assert sol["solver"]["options"] == {"mip_max_improving_sols": 1}
    assert sol["bound"] is not None and sol["gap"] is not None
    assert sol["gap"] > sol["solver"]["gap"]
    assert sol["bound"] > sol["objective"]
    assert "Solution limit reached" in (tmp_path / "out" / "solver.log").read_text()


@pytest.mark.slow
def test_short_time_limit_gives_feasible_or_no_solution(tmp_path: Path) -> None:
    mission = mission_file(tmp_path, "big.yaml")
    folder = tmp_path / "out"
    result = invoke("solve", mission, "-o", folder, "-q", "--time-limit", "0.5")
    sol = assert_consistent(result, folder)
    assert sol["solver"]["time_limit"] == 0.5
    assert sol["termination"] == "maxTimeLimit"
    assert sol["status"] in ("feasible", "no_solution")
    assert sol["model_size"]["binaries"] > 1000
    if sol["status"] == "feasible":
        assert result.exit_code == EXIT_FEASIBLE
        # the start's incumbent may come before HiGHS has any bound: then there is no gap
        assert (sol["bound"] is None) == (sol["gap"] is None)
        if sol["gap"] is not None:
            assert sol["gap"] > sol["solver"]["gap"]
    else:
        assert result.exit_code == EXIT_NO_SOLUTION
        assert sol["uavs"] == []
        assert summary_numbers(result.stdout)["objective"] == "-"


def _no_new_entries(directory: Path, before: set[str]) -> None:
    assert {p.name for p in directory.iterdir()} == before


def test_invalid_mission_exits_2_without_output(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    uavs = [{"id": "UAV-1", "type": "heron-tp", "start": [20, 20, 0], "colour": "red"}]
    mission = mission_file(tmp_path, "tiny.yaml", filename="bad.yaml", uavs=uavs)
    before = {p.name for p in tmp_path.iterdir()}
    for args in (["-q"], ["-o", str(tmp_path / "out"), "-q"]):
        result = invoke("solve", mission, *args)
        assert result.exit_code == EXIT_INVALID, result.output
        assert re.search(r"bad\.yaml:\d+:\d+: uavs\[0\]\.colour: unknown key", result.stderr)
        assert "bad.yaml: 1 error" in result.stderr
        _no_new_entries(tmp_path, before)


def test_missing_mission_file_exits_2(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    result = invoke("solve", tmp_path / "nope.yaml", "-q")
    assert result.exit_code == EXIT_INVALID
    assert "no such file" in result.stderr
    _no_new_entries(tmp_path, set())


@pytest.mark.parametrize("flag", ["--time-limit", "--gap"])
def test_negative_limits_exit_2_without_output(tmp_path: Path, flag: str) -> None:
    mission = mission_file(tmp_path, "tiny.yaml")
    result = invoke("solve", mission, "-o", tmp_path / "out", "-q", flag, "-1")
    assert result.exit_code == EXIT_INVALID, result.output
    assert f"{flag} must be" in result.stderr
    assert not (tmp_path / "out").exists()


def test_output_path_that_is_a_file_exits_2(tmp_path: Path) -> None:
    mission = mission_file(tmp_path, "tiny.yaml")
    target = tmp_path / "taken"
    target.write_text("keep me")
    result = invoke("solve", mission, "-o", target, "-q")
    assert result.exit_code == EXIT_INVALID
    assert "is not a folder" in result.stderr
    assert target.read_text() == "keep me"


@pytest.mark.parametrize("flag", ["--seed", "--threads"])
def test_negative_seed_or_threads_exit_2_without_output(tmp_path: Path, flag: str) -> None:
    mission = mission_file(tmp_path, "tiny.yaml")
    result = invoke("solve", mission, "-o", tmp_path / "out", "-q", flag, "-3")
    assert result.exit_code == EXIT_INVALID, result.output
    assert not (tmp_path / "out").exists()


def test_build_error_exits_2(tmp_path: Path) -> None:
    """A wall too thick to get round: validation passes, the build rejects it clearly."""
    zones = [{"id": "wall", "box": {"min": [60, -10, -1], "max": [140, 210, 20]}}]
    mission = mission_file(tmp_path, "wall.yaml", name="cli-thick", airspaces={"zones": zones})
    assert invoke("validate", mission).exit_code == EXIT_OK
    result = invoke("solve", mission, "-o", tmp_path / "out", "-q")
    assert result.exit_code == EXIT_INVALID, result.output
    assert "cannot keep out of airspace wall" in result.stderr
    assert not (tmp_path / "out" / "solution.json").exists()


def test_build_error_leaves_no_output_folder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    zones = [{"id": "wall", "box": {"min": [60, -10, -1], "max": [140, 210, 20]}}]
    mission = mission_file(tmp_path, "wall.yaml", name="cli-thick", airspaces={"zones": zones})
    result = invoke("solve", mission, "-q")
    assert result.exit_code == EXIT_INVALID, result.output
    assert not (tmp_path / "cli-thick").exists()


# --- status mapping of the solve loop, on a fake backend --------------------------------------

T, S = TerminationCondition, SolutionStatus


@dataclass
class PyomoResults:
    """What the HiGHS adapter reads of Pyomo's results (:func:`run_result`)."""

    termination_condition: TerminationCondition
    solution_status: SolutionStatus
    incumbent_objective: float | None
    objective_bound: float | None


def fake_solve(
    result: RunResult, settings: SolveSettings | None = None, **kwargs: Any
) -> tuple[SolveOutcome, FakeBackend]:
    """:func:`solve_model` of a stand-in model on a fake backend, as every solve gets one."""
    fake = FakeBackend(result, kwargs.pop("log", ""))
    with use_backend(lambda persistent: fake):
        outcome = solve_model(object(), settings or SolveSettings(), **kwargs)
    return outcome, fake


@pytest.mark.parametrize(
    ("term", "sol", "obj", "bound", "status"),
    [
        (T.convergenceCriteriaSatisfied, S.optimal, 10.0, 10.0005, "optimal"),
        (T.convergenceCriteriaSatisfied, S.optimal, 10.0, None, "optimal"),
        (T.convergenceCriteriaSatisfied, S.feasible, 10.0, 10.1, "feasible"),
        (T.maxTimeLimit, S.feasible, 10.0, 12.0, "feasible"),
        (T.iterationLimit, S.feasible, 0.0754, 2.075, "feasible"),
        (T.unknown, S.feasible, 3.0, 4.0, "feasible"),
        (T.provenInfeasible, S.noSolution, None, None, "infeasible"),
        (T.infeasibleOrUnbounded, S.noSolution, None, None, "infeasible"),
        (T.maxTimeLimit, S.noSolution, None, 15.2, "no_solution"),
        (T.interrupted, S.noSolution, None, None, "no_solution"),
        (T.error, S.noSolution, None, None, "error"),
    ],
)
def test_status_mapping(
    term: TerminationCondition,
    sol: SolutionStatus,
    obj: float | None,
    bound: float | None,
    status: str,
) -> None:
    """Pyomo's results as the HiGHS adapter reads them, then the loop's mapping."""
    outcome, fake = fake_solve(run_result(PyomoResults(term, sol, obj, bound)))
    assert outcome.status == status
    assert STATUS_EXIT[outcome.status] in range(7)
    assert outcome.termination == term.name
    assert outcome.bound == bound
    assert outcome.solver_version == "9.8.7"
    assert outcome.has_solution == (status in ("optimal", "feasible"))
    assert fake.solutions_loaded == (1 if outcome.has_solution else 0)
    assert fake.loads == 1
    if outcome.has_solution:
        assert outcome.objective == obj
        assert outcome.gap == relative_gap(obj, bound)
    else:
        assert outcome.objective is None
        assert outcome.gap is None


def test_a_point_that_breaks_the_rows_is_an_error() -> None:
    model = object()
    converged = RunResult(Termination.CONVERGED, "convergenceCriteriaSatisfied", True, 2.0, 2.0)
    fake = FakeBackend(converged)
    fake.violation = (0.5, "row core.speed[1]")
    outcome = solve_model(model, SolveSettings(), solver=fake)
    assert outcome.status == "error"
    assert outcome.termination == (
        "convergenceCriteriaSatisfied; the returned point violates row core.speed[1] by 0.5 "
        "(relative)"
    )
    assert outcome.objective is None and outcome.gap is None
    fake.violation = (5e-6, "row core.speed[1]")  # within VIOLATION_TOL
    assert solve_model(model, SolveSettings(), solver=fake).status == "optimal"
    assert fake.loads == 1  # a backend given keeps its model loaded


def test_settings_reach_the_solver_and_the_log_is_kept(tmp_path: Path) -> None:
    settings = SolveSettings(
        time_limit=12.5, gap=0.02, threads=1, seed=9, options={"mip_heuristic_effort": 0.3}
    )
    log = LOG_LINES["presolve"] + "\n" + LOG_LINES["first"] + "\n" + LOG_LINES["heuristic"] + "\n"
    seen: list[tuple[str, float | None]] = []
    outcome, fake = fake_solve(
        RunResult(Termination.CONVERGED, "convergenceCriteriaSatisfied", True, 2.0, 2.01),
        settings,
        log_path=tmp_path / "solver.log",
        on_progress=lambda p: seen.append((p.phase, p.incumbent)),
        log=log,
    )
    [request] = fake.requests
    assert request.time_limit is not None
    assert 0 < request.time_limit <= 12.5  # less the time the load took
    assert request.rel_gap == 0.02
    assert request.threads == 1
    assert request.options == {"random_seed": 9, "mip_heuristic_effort": 0.3}
    assert request.guard is None  # no InterruptGuard in force
    assert outcome.status == "optimal"  # gap 0.005 within the requested 0.02
    assert outcome.gap == pytest.approx(0.005)
    assert outcome.log == log
    assert (tmp_path / "solver.log").read_text(encoding="utf-8") == log
    assert seen == [
        ("presolve", None),
        ("branch-and-bound", -math.inf),
        ("branch-and-bound", 0.0754639804),
    ]


# Real HiGHS 1.16 log lines (from a solver.log of tests/data/cli/small.yaml).
LOG_LINES = {
    "presolve": "Solving MIP model with:",
    "first": "         0       0         0   0.00%   4.094377647     -inf                 inf"
    "        0      0      0         0     0.1s",
    "heuristic": " R       0       0         0   0.00%   2.075021332     0.0754639804    2649.68%"
    "      341     27      7       512     0.2s",
    "sub_mip": " L       0       0         0   0.00%   2.071916172     2.065925983        0.29%"
    "     1390     84      7       951     0.9s",
    "last": "         1       0         1 100.00%   2.071546415     2.07152784         0.00%"
    "      460     37      8      3118     1.3s",
}
NOT_PROGRESS = [
    "        Nodes      |    B&B Tree     |            Objective Bounds              |"
    "  Dynamic Constraints |       Work      ",
    "Src  Proc. InQueue |  Leaves   Expl. | BestBound       BestSol              Gap |"
    "   Cuts   InLp Confl. | LpIters     Time",
    "919 rows, 421 cols, 5795 nonzeros 0s",
    "Presolve reductions: rows 761(-158); columns 259(-162); nonzeros 3916(-1879) ",
    "Model after restart has 523 rows, 243 cols (168 bin., 0 int., 0 impl., 75 cont., "
    "0 dom.fix.), and 2656 nonzeros",
    "6.1% inactive integer columns, restarting",
    "  Gap               0.000897% (tolerance: 0.01%)",
    "  Timing            1.35",
    "MIP has 919 rows; 421 cols; 5795 nonzeros; 237 integer variables (211 binary)",
    "",
]


@pytest.mark.parametrize("line", NOT_PROGRESS)
def test_parse_progress_ignores_other_lines(line: str) -> None:
    p = Progress(phase="branch-and-bound", incumbent=1.0, bound=2.0, gap="50%", nodes=3)
    assert parse_progress(line, p) is False
    assert (p.phase, p.incumbent, p.bound, p.gap, p.nodes) == (
        "branch-and-bound",
        1.0,
        2.0,
        "50%",
        3,
    )


def test_parse_progress_on_highs_lines() -> None:
    p = Progress(phase="branch-and-bound")
    assert parse_progress(LOG_LINES["presolve"], p) is True
    assert p.phase == "presolve"
    assert parse_progress("Presolving model", p) is True
    assert p.phase == "presolve"

    assert parse_progress(LOG_LINES["first"], p) is True
    assert (p.phase, p.bound, p.incumbent, p.gap, p.nodes) == (
        "branch-and-bound",
        4.094377647,
        -math.inf,
        "inf",
        0,
    )
    assert parse_progress(LOG_LINES["heuristic"], p) is True  # with a source letter
    assert (p.bound, p.incumbent, p.gap, p.nodes) == (2.075021332, 0.0754639804, "2649.68%", 0)
    assert parse_progress(LOG_LINES["sub_mip"], p) is True
    assert (p.bound, p.incumbent, p.gap) == (2.071916172, 2.065925983, "0.29%")
    assert parse_progress(LOG_LINES["last"], p) is True  # 100.00% explored, one node
    assert (p.bound, p.incumbent, p.gap, p.nodes) == (2.071546415, 2.07152784, "0.00%", 1)


def test_parse_progress_on_the_log_of_a_real_solve(small: Run) -> None:
    """The last B&B row of solver.log is the final incumbent and bound of solution.json."""
    p = Progress()
    updates = 0
    for line in (small.folder / "solver.log").read_text(encoding="utf-8").splitlines():
        updates += parse_progress(line, p)
    assert updates >= 3
    assert p.phase == "branch-and-bound"
    assert p.nodes is not None and p.nodes >= 0
    assert p.incumbent == pytest.approx(small.sol["objective"], rel=1e-8)
    assert p.bound == pytest.approx(small.sol["bound"], rel=1e-8)
    assert p.gap is not None and p.gap.endswith("%")
    assert float(p.gap[:-1]) / 100 <= small.sol["solver"]["gap"] + 5e-5  # printed to 0.01 %


def test_log_stream_splits_chunks_into_lines(tmp_path: Path) -> None:
    seen: list[float | None] = []
    stream = LogStream(tmp_path / "solver.log", lambda p: seen.append(p.bound))
    text = "\n".join(
        [LOG_LINES["first"], NOT_PROGRESS[2], LOG_LINES["heuristic"], LOG_LINES["last"]]
    )
    for i in range(0, len(text), 7):  # chunks that cut lines anywhere
        stream.write(text[i : i + 7])
    assert seen == [4.094377647, 2.075021332]  # the last line has no newline yet
    stream.write("\n")
    assert seen == [4.094377647, 2.075021332, 2.071546415]
    assert stream.getvalue() == text + "\n"
    assert (tmp_path / "solver.log").read_text(encoding="utf-8") == text + "\n"  # flushed live
    stream.close()
    assert (tmp_path / "solver.log").read_text(encoding="utf-8") == text + "\n"


@pytest.mark.parametrize(
    ("objective", "bound", "gap"),
    [
        (10.0, 10.5, 0.05),
        (10.0, 9.5, 0.05),
        (-10.0, -9.5, 0.05),
        (2.0, 2.0, 0.0),
        (0.0, 0.0, 0.0),
        (0.0, 1e-12, 0.0),
        (0.0, 1.0, None),
        (1e-11, 1.0, None),
        (None, 1.0, None),
        (1.0, None, None),
        (None, None, None),
        (1.0, math.inf, None),
        (1.0, -math.inf, None),
        (math.nan, 1.0, None),
    ],
)
def test_relative_gap(objective: float | None, bound: float | None, gap: float | None) -> None:
    got = relative_gap(objective, bound)
    if gap is None:
        assert got is None
    else:
        assert got == pytest.approx(gap, abs=1e-15)


def test_solve_settings_as_dict() -> None:
    s = SolveSettings(time_limit=5.0, gap=0.001, threads=2, seed=4, options={"a": 1})
    d = s.as_dict()
    assert d == {
        "time_limit": 5.0,
        "gap": 0.001,
        "threads": 2,
        "seed": 4,
        "start": "routes",
        "race": 1,
        "method": "auto",
        "score_bound": True,
        "symmetry": False,
        "options": {"a": 1},
    }
    d["options"]["b"] = 2
    assert s.options == {"a": 1}  # a copy


def test_time_limit_is_the_budget_to_the_written_result() -> None:
    from uavdsl.pipeline import MIN_SOLVE_SECONDS, within_budget

    asked = SolveSettings(time_limit=60.0)
    budget, note = within_budget(asked, used=10.0)
    assert budget.time_limit == pytest.approx(60.0 - 10.0 - 3.0)  # 5 % kept for writing
    assert note is None and asked.time_limit == 60.0
    budget, note = within_budget(SolveSettings(time_limit=600.0), used=100.0)
    assert budget.time_limit == pytest.approx(600.0 - 100.0 - 5.0)  # at most 5 s kept
    budget, note = within_budget(SolveSettings(time_limit=10.0), used=12.0)
    assert budget.time_limit == MIN_SOLVE_SECONDS
    assert note is not None and "12.0 s of the 10 s time limit" in note
    assert within_budget(SolveSettings(), used=99.0) == (SolveSettings(), None)
