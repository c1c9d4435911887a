"""Inputs that used to overflow, hang, crash or silently give nonsense are refused at validation:
absurd magnitudes, models too large to build, thread counts beyond the machine, HiGHS options
HiGHS would refuse, ids that collide in LP/MPS names, FIFOs and devices as mission files.

Every refusal is a located problem, ``FILE:LINE:COL: yaml.path: message``, and exit code 2.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import textwrap
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml
from typer.testing import Result

from uavdsl.assembly.builder import build_model
from uavdsl.loading import solver_options
from uavdsl.loading.loader import load_mission, load_mission_data, load_mission_text
from uavdsl.loading.size import estimate_size
from uavdsl.mission.problems import MissionError
from uavdsl.pipeline import solve_file
from uavdsl.solver.export import ExportTargetError, UniqueLabeler, write_model
from uavdsl.solver.extract import model_size
from uavdsl.testing import invoke, mission_text

ROOT = Path(__file__).resolve().parents[1]
DATA = Path(__file__).parent / "data"
COLLIDING = DATA / "hardening" / "colliding-ids.yaml"

MISSIONS = Path(__file__).parent / "missions"
BASE = mission_text(MISSIONS / "one-heron.yaml")
_LINE = re.compile(r"^(?P<file>.+?):(?P<line>\d+):(?P<col>\d+): (?P<path>\S+): (?P<msg>.*)$")


def at(text: str, needle: str, nth: int = 0) -> tuple[int, int]:
    """1-based line and column of the ``nth`` occurrence of ``needle`` in ``text``."""
    index = -1
    for _ in range(nth + 1):
        index = text.index(needle, index + 1)
    line = text.count("\n", 0, index) + 1
    return line, index - (text.rfind("\n", 0, index) + 1) + 1


def problems(result: Result, file: Path) -> list[tuple[int, int, str, str]]:
    found = []
    for text in result.output.splitlines():
        m = _LINE.match(text)
        if m:
            assert m["file"] == str(file), text
            found.append((int(m["line"]), int(m["col"]), m["path"], m["msg"]))
    return found


def refused(tmp_path: Path, text: str, *args: str) -> list[tuple[int, int, str, str]]:
    """Validate ``text``: exit 2 and the located problems."""
    path = tmp_path / "mission.yaml"
    path.write_text(text, encoding="utf-8")
    result = invoke("validate", path, *args)
    assert result.exit_code == 2, result.output
    return problems(result, path)


def expect(tmp_path: Path, text: str, needle: str, path: str, message: str, nth: int = 0) -> None:
    """Exactly one error, at the ``nth`` ``needle`` of ``text``, with this path and message."""
    line, col = at(text, needle, nth)
    assert refused(tmp_path, text) == [(line, col, path, message)]


# --- 1. plausible magnitudes --------------------------------------------------------------------


def _uav(extra: str) -> str:
    return BASE.replace("start: [20, 20, 0]}", f"start: [20, 20, 0], overrides: {{{extra}}}}}")


@pytest.mark.parametrize(
    ("text", "needle", "path", "message"),
    [
        pytest.param(
            _uav("static_thrust: 1e15"),
            "static_thrust",
            "uavs[0].overrides.static_thrust",
            "must be at most 1e+07 kgf; got 1e+15",
            id="thrust",
        ),
        pytest.param(
            _uav("max_speed: 1e19"),
            "max_speed",
            "uavs[0].overrides.max_speed",
            "must be at most 1e+04 km/h; got 1e+19",
            id="speed",
        ),
        pytest.param(
            _uav("fuel_capacity: 1e300"),
            "fuel_capacity",
            "uavs[0].overrides.fuel_capacity",
            "must be at most 1e+07 kg; got 1e+300",
            id="fuel",
        ),
        pytest.param(
            _uav("max_acceleration: 1e30"),
            "max_acceleration",
            "uavs[0].overrides.max_acceleration",
            "must be at most 1e+07 km/h^2; got 1e+30",
            id="acceleration",
        ),
        pytest.param(
            _uav("max_speed: '1e300 m/s'"),
            "max_speed",
            "uavs[0].overrides.max_speed",
            "must be at most 1e+04 km/h; got '1e300 m/s' = 3.6e+300 km/h",
            id="unit-string",
        ),
        pytest.param(
            BASE.replace("dt: 0.1", "dt: 1e300"),
            "dt",
            "time.dt",
            "must be at most 1e+04 h; got 1e+300",
            id="dt",
        ),
        pytest.param(
            BASE.replace("dt: 0.1", "dt: 1e-300"),
            "dt",
            "time.dt",
            "must be 0 or at least 1e-06 h in magnitude; got 1e-300",
            id="dt-tiny",
        ),
        pytest.param(
            BASE.replace("[60, 30, 0]", "[1e300, 30, 0]"),
            "1e300",
            "waypoints[0].position[0]",
            "must be at most 1e+05 km; got 1e+300",
            id="position",
        ),
        pytest.param(
            BASE.replace("[20, 20, 0]", "[-1e300, 20, 0]"),
            "-1e300",
            "uavs[0].start[0]",
            "must be at least -1e+05 km; got -1e+300",
            id="negative-position",
        ),
        pytest.param(
            BASE.replace("[0.2, 0.6]}", "[0.2, 0.6], radius: 1e300}"),
            "radius",
            "waypoints[0].radius",
            "must be at most 1e+05 km; got 1e+300",
            id="radius",
        ),
        pytest.param(
            BASE + "wind: {uniform: [1e300, 0]}\n",
            "1e300",
            "wind.uniform[0]",
            "must be at most 1e+04 km/h; got 1e+300",
            id="plugin-wind",
        ),
        pytest.param(
            BASE + "airspaces: {zones: [{id: Z, box: {min: [90, 0, 0], max: [99, 9, 5]},"
            " velocity: [1e300, 0, 0]}]}\n",
            "1e300",
            "airspaces.zones[0].velocity[0]",
            "must be at most 1e+04 km/h; got 1e+300",
            id="plugin-airspace",
        ),
        pytest.param(
            BASE + "solver: {time_limit: 1e300}\n",
            "time_limit",
            "solver.time_limit",
            "must be at most 3.6e+07 s; got 1e+300",
            id="time-limit",
        ),
    ],
)
def test_absurd_magnitudes(tmp_path: Path, text: str, needle: str, path: str, message: str) -> None:
    expect(tmp_path, text, needle, path, message)


def test_horizon_stays_bounded(tmp_path: Path) -> None:
    text = BASE.replace("steps: 10, dt: 0.1", "steps: 2000, dt: 6")
    expect(
        tmp_path, text, "time", "time", "the horizon steps × dt = 1.2e+04 h must be at most 1e+04 h"
    )


def test_acceleration_from_thrust_and_mass_stays_bounded(tmp_path: Path) -> None:
    """Each value is plausible; eq. (28) divides them into 6.35e11 km/h²."""
    text = _uav("static_thrust: 1e7, empty_mass: 1, fuel_capacity: 1")
    expect(
        tmp_path,
        text,
        "overrides",
        "uavs[0].overrides",
        "eq. (28) gives max_acceleration 6.35e+11 km/h² from static_thrust 1e+07 kgf and mass 2 kg;"
        " it must be at most 1e+07 km/h²",
    )


@pytest.mark.parametrize(
    ("text", "needle", "path", "message"),
    [
        pytest.param(
            BASE.replace("[0.2, 0.6]}", "[0.2, 0.6], score: 1e300}"),
            "score",
            "waypoints[0].score",
            "must be <= 1e+06; got 1e+300",
            id="score",
        ),
        pytest.param(
            BASE + "objective: {M_air: 1e-300}\n",
            "M_air",
            "objective.M_air",
            "must be >= 1e-06; got 1e-300",
            id="weight-tiny",
        ),
        pytest.param(
            BASE + "objective: {M_vel: 1e300}\n",
            "M_vel",
            "objective.M_vel",
            "must be <= 1e+12; got 1e+300",
            id="weight-huge",
        ),
        pytest.param(
            BASE + "solver: {seed: 100000000000}\n",
            "seed",
            "solver.seed",
            "must be <= 2147483647; got 100000000000",
            id="seed",
        ),
    ],
)
def test_objective_numbers_in_range(
    tmp_path: Path, text: str, needle: str, path: str, message: str
) -> None:
    expect(tmp_path, text, needle, path, message)


def test_the_largest_plausible_values_are_accepted(tmp_path: Path) -> None:
    text = BASE.replace("[200, 200, 14]", "[1e5, 1e5, 14]") + textwrap.dedent(
        """\
        objective: {M_air: 1e-6, M_vel: 1e12}
        operating_range: {range: 1e5}
        solver: {seed: 2147483647}
        """
    )
    path = tmp_path / "mission.yaml"
    path.write_text(text.replace("[0.2, 0.6]}", "[0.2, 0.6], score: 1e6}"), encoding="utf-8")
    result = invoke("validate", path)
    assert result.exit_code == 0, result.output


# --- 2. the size guard --------------------------------------------------------------------------


def monster(extra: str = "") -> str:
    """2000 × 50 steps, 50 UAVs, 500 waypoints: a 30 kB file, a model of about 5e9 rows."""
    uavs = "".join(
        f"  - {{id: U{i}, type: heron-tp, start: [{50 + 4 * i}, {250 - 4 * i}, 0]}}\n"
        for i in range(50)
    )
    waypoints = "".join(
        f"  - {{id: W{i}, position: [{10 + (37 * i) % 280}, {10 + (91 * i) % 280}, 0]}}\n"
        for i in range(500)
    )
    return (
        "name: monster\ntime: {steps: 2000, dt: 0.005, fine_steps: 50}\n"
        "area: {min: [0, 0, 0], max: [300, 300, 14]}\n"
        f"uavs:\n{uavs}waypoints:\n{waypoints}{extra}"
    )


def _calls(fn: Callable[[], object], limit: int = 50_000_000) -> tuple[int, MissionError | None]:
    """How many function calls and returns (Python and C) ``fn()`` makes, and the
    ``MissionError`` it ended with: a measure of its work that the machine's speed does not
    change (run it once before, so that first-use caches are not counted). Past ``limit`` it
    stops with an ``AssertionError`` rather than run on."""
    count = 0
    refused = None
    previous = sys.getprofile()

    def profile(frame: Any, event: str, arg: Any) -> None:
        nonlocal count
        count += 1
        if count > limit:
            raise AssertionError(f"more than {limit} calls")

    sys.setprofile(profile)
    try:
        fn()
    except MissionError as exc:
        refused = exc
    finally:
        sys.setprofile(previous)
    return count, refused


def test_monster_is_refused_fast(tmp_path: Path) -> None:
    """Work, not seconds: the estimate does no per-step work (the same calls for 2000 × 50
    steps as for 20 × 1), and refusing the monster takes a few million calls where its model
    would have 5e9 rows."""
    text = monster()
    unguarded = load_mission_text(monster("solver: {max_model: {memory: null}}\n"))
    est = estimate_size(unguarded, unguarded.plugins)
    assert est.rows > 1e9 and est.memory_gb > 1e4
    small_grid = ("steps: 2000, dt: 0.005, fine_steps: 50", "steps: 20, dt: 0.5, fine_steps: 1")
    small = load_mission_text(monster("solver: {max_model: {memory: null}}\n").replace(*small_grid))
    big_calls, _ = _calls(lambda: estimate_size(unguarded, unguarded.plugins))
    assert big_calls == _calls(lambda: estimate_size(small, small.plugins))[0]
    _, exc = _calls(lambda: load_mission_text(text, "m.yaml"), limit=20_000_000)
    assert exc is not None, "the monster loaded"
    (problem,) = [p for p in exc.problems if p.is_error]
    assert problem.path == ("solver", "max_model")
    assert re.fullmatch(
        r"the model would have about \S+e\+09 rows, \S+e\+08 columns and \S+e\+07 binaries, "
        r"needing about \S+e\+04 GB of memory, more than the limit of memory 4 GB; make the "
        r"mission smaller \(time.steps, time.fine_steps, UAVs, waypoints and their windows\) or "
        r"raise solver.max_model",
        problem.message,
    ), problem.message
    for command in ("validate", "build"):
        path = tmp_path / "monster.yaml"
        path.write_text(text, encoding="utf-8")
        result = invoke(command, path)
        assert result.exit_code == 2, result.output
        errors = [f[:3] for f in problems(result, path) if not f[3].startswith("warning: ")]
        assert errors == [(1, 1, "solver.max_model")]
        assert "rows" not in result.stdout  # nothing was built


def test_limits_are_configurable(tmp_path: Path) -> None:
    text = BASE + "solver:\n  max_model: {rows: 500, binaries: 100, memory: 16 GB}\n"
    found = refused(tmp_path, text)
    assert len(found) == 1
    line, col, path, message = found[0]
    assert (line, col, path) == (*at(text, "max_model"), "solver.max_model")
    assert message.startswith("the model would have about ")
    assert "more than the limit of rows 500, binaries 100; " in message
    mem = BASE + "solver:\n  max_model: {memory: 1 MB}\n"
    assert "more than the limit of memory 1 MB" in refused(tmp_path, mem)[0][3]
    bad = BASE + "solver:\n  max_model: {memory: 4 GBs}\n"
    expect(
        tmp_path,
        bad,
        "memory",
        "solver.max_model.memory",
        "cannot read '4 GBs' as a memory size; write e.g. '4 GB' or '512 MB' "
        "(units: B, KB, MB, GB, TB, KiB, MiB, GiB, TiB)",
    )


SHIPPED = sorted(
    [
        *(ROOT / "missions").glob("*.yaml"),
        *MISSIONS.glob("*.yaml"),
        *(p for p in DATA.glob("**/*.yaml") if "hostile" not in p.parts),  # refused on purpose
    ],
    key=lambda p: str(p),
)


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_shipped_mission_passes_the_guards(path: Path) -> None:
    load_mission(path)


@pytest.mark.parametrize(
    "path",
    [DATA / "cli" / "tiny.yaml", DATA / "cli" / "wall.yaml", ROOT / "missions" / "quickstart.yaml"],
    ids=lambda p: p.name,
)
def test_estimate_is_within_a_factor_of_two(path: Path) -> None:
    mission = load_mission(path)
    est = estimate_size(mission, mission.plugins)
    built = model_size(build_model(mission))
    for key in ("rows", "columns", "binaries"):
        assert 0.5 <= getattr(est, key) / built[key] <= 2.0, (key, getattr(est, key), built[key])
    assert 0.1 < est.memory_gb < 0.5


def test_verifying_a_solution_skips_the_machine_checks() -> None:
    """A solved mission is verified anywhere: the guard, the cores and HiGHS are not asked."""
    data = yaml.safe_load(BASE)
    data["solver"] = {"threads": 10**6, "max_model": {"rows": 1}, "options": {"nosuch": 1}}
    assert load_mission_data(data).spec.solver.threads == 10**6
    with pytest.raises(MissionError):
        load_mission_text(yaml.safe_dump(data))


# --- 3. threads ---------------------------------------------------------------------------------


def test_available_cores_is_the_affinity_mask() -> None:
    expected = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    assert solver_options.available_cores() == expected


def test_threads_beyond_the_cores(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(solver_options, "available_cores", lambda: 3)
    text = BASE + "solver:\n  threads: 100000\n  options: {threads: 4}\n"
    assert refused(tmp_path, text) == [
        (
            *at(text, "threads"),
            "solver.threads",
            "must be at most 3 (the CPU cores available on this machine); got 100000",
        ),
        (
            *at(text, "threads", 1),
            "solver.options.threads",
            "'threads' is set by uavdsl from solver.threads; give solver.threads instead (so "
            "that solution.json records the value used, at most 3 here)",
        ),
    ]
    ok = tmp_path / "ok.yaml"
    ok.write_text(BASE + "solver: {threads: 3}\n", encoding="utf-8")
    assert invoke("validate", ok).exit_code == 0


# --- 4. HiGHS options ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("option", "message"),
    [
        pytest.param(
            "mip_heuristic_efort: 0.2",
            "unknown HiGHS option 'mip_heuristic_efort'; did you mean 'mip_heuristic_effort'?",
            id="misspelt",
        ),
        pytest.param("zzz: 1", "unknown HiGHS option 'zzz'", id="unknown"),
        pytest.param(
            "mip_rel_gapp: 0.1",
            "unknown HiGHS option 'mip_rel_gapp'; did you mean solver.gap?",
            id="misspelt-reserved",
        ),
        pytest.param(
            "mip_heuristic_effort: 5",
            "HiGHS option 'mip_heuristic_effort' must lie in [0, 1]; got 5",
            id="range",
        ),
        pytest.param(
            "mip_max_nodes: -3",
            "HiGHS option 'mip_max_nodes' must lie in [0, 2147483647]; got -3",
            id="int-range",
        ),
        pytest.param(
            "mip_max_nodes: 1.5",
            "HiGHS option 'mip_max_nodes' takes a whole number; got 1.5",
            id="int-type",
        ),
        pytest.param(
            "output_flag: 1", "HiGHS option 'output_flag' takes true or false; got 1", id="bool"
        ),
        pytest.param(
            "mip_rel_gap: 0.1",
            "'mip_rel_gap' is set by uavdsl from solver.gap; give solver.gap instead (so that "
            "solution.json records the value used)",
            id="reserved-gap",
        ),
        pytest.param(
            "random_seed: 3",
            "'random_seed' is set by uavdsl from solver.seed; give solver.seed instead (so that "
            "solution.json records the value used)",
            id="reserved-seed",
        ),
        pytest.param(
            "time_limit: 3",
            "'time_limit' is set by uavdsl from solver.time_limit; give solver.time_limit instead "
            "(so that solution.json records the value used)",
            id="reserved-time",
        ),
        pytest.param(
            "presolve: maybe",
            'HiGHS refuses \'maybe\' for option \'presolve\' (Presolve: "off", "choose" or "on")',
            id="string-value",
        ),
        pytest.param(
            "presolve: 3", "HiGHS option 'presolve' takes a string; got 3", id="string-type"
        ),
    ],
)
def test_highs_options_are_checked(tmp_path: Path, option: str, message: str) -> None:
    text = BASE + f"solver:\n  options:\n    {option}\n"
    expect(tmp_path, text, option.split(":")[0], f"solver.options.{option.split(':')[0]}", message)


def test_good_highs_options_pass_without_side_effects(tmp_path: Path) -> None:
    log = tmp_path / "highs.log"
    text = BASE + textwrap.dedent(
        f"""\
        solver:
          options:
            mip_heuristic_effort: 0.2
            presolve: "off"
            mip_max_nodes: 1000
            mip_feasibility_tolerance: 1.0e-7
            output_flag: true
            log_file: {log}
        """
    )
    path = tmp_path / "mission.yaml"
    path.write_text(text, encoding="utf-8")
    proc = subprocess.run(
        [str(Path(sys.executable).with_name("uavdsl")), "validate", str(path)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith(f"{path}: ok")
    assert "HiGHS" not in proc.stdout + proc.stderr  # no banner from the scratch instance
    assert not log.exists()  # HiGHS opens log_file when it is set: validation must not


# --- 5. export ----------------------------------------------------------------------------------


def test_colliding_ids_export_with_unique_readable_names(tmp_path: Path) -> None:
    built = build_model(load_mission(COLLIDING))
    for fmt in ("lp", "mps"):
        write_model(built, tmp_path / f"m.{fmt}", fmt)
    text = (tmp_path / "m.lp").read_text(encoding="utf-8")
    for name in ("core.d(A,B_C,", "core.d(A_B,C,", "core.d(A,W~1,", "core.d(A,W_1,"):
        assert name in text, name
    assert "core_x(A_B_0)" in text and "c_e_core_fuel_balance(A_0)_" in text  # Pyomo's form
    labeler = UniqueLabeler(built.model)
    import pyomo.environ as pyo

    labels = [
        labeler(obj)
        for kind in (pyo.Var, pyo.Constraint, pyo.Objective)
        for obj in built.model.component_data_objects(kind)
    ]
    assert len(set(labels)) == len(labels)
    assert not [x for x in labels if not re.fullmatch(r"[A-Za-z][A-Za-z0-9_(),.~]*", x)]


def _standalone(path: Path) -> tuple[str, float, int]:
    import highspy

    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    assert h.readModel(str(path)) == highspy.HighsStatus.kOk
    h.setOptionValue("mip_rel_gap", 1e-6)
    assert h.run() == highspy.HighsStatus.kOk
    lp = h.getLp()
    assert len(set(lp.col_names_)) == lp.num_col_ and len(set(lp.row_names_)) == lp.num_row_
    status = h.modelStatusToString(h.getModelStatus())
    return status, h.getInfo().objective_function_value, lp.num_row_


@pytest.mark.slow
def test_colliding_ids_export_solves_like_uavdsl(tmp_path: Path) -> None:
    solved = solve_file(COLLIDING)
    assert solved.solution.status == "optimal"
    for fmt in ("lp", "mps"):
        target = tmp_path / f"model.{fmt}"
        result = invoke("export", COLLIDING, "--format", fmt, "-o", target)
        assert result.exit_code == 0, result.output
        status, objective, rows = _standalone(target)
        assert status == "Optimal"
        assert rows == solved.solution.model_size["rows"]
        assert objective == pytest.approx(solved.solution.objective, rel=1e-5)


def test_failed_export_leaves_no_partial_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    built = build_model(load_mission(DATA / "cli" / "tiny.yaml"))
    model_type: Any = type(built.model)

    def half_then_fail(self: Any, filename: str, **kwargs: Any) -> None:
        Path(filename).write_text("\\ half an LP file\nmax\n", encoding="utf-8")
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(model_type, "write", half_then_fail)
    target = tmp_path / "model.lp"
    with pytest.raises(OSError, match="No space left"):
        write_model(built, target, "lp")
    assert list(tmp_path.iterdir()) == []
    target.write_text("previous export\n", encoding="utf-8")
    with pytest.raises(OSError):
        write_model(built, target, "lp")
    assert [p.name for p in tmp_path.iterdir()] == ["model.lp"]
    assert target.read_text(encoding="utf-8") == "previous export\n"
    monkeypatch.undo()
    write_model(built, target, "lp")
    assert target.read_text(encoding="utf-8").count("\nend") == 1


def test_export_refuses_a_symlink(tmp_path: Path) -> None:
    built = build_model(load_mission(DATA / "cli" / "tiny.yaml"))
    victim = tmp_path / "victim.txt"
    victim.write_text("keep me\n", encoding="utf-8")
    for name, points_to in (("link.lp", victim), ("dangling.lp", tmp_path / "nowhere")):
        link = tmp_path / name
        link.symlink_to(points_to)
        with pytest.raises(ExportTargetError) as exc:
            write_model(built, link, "lp")
        assert str(exc.value) == f"{link} is a symbolic link; refusing to write through it"
        assert link.is_symlink()
    assert victim.read_text(encoding="utf-8") == "keep me\n"
    assert not (tmp_path / "nowhere").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["dangling.lp", "link.lp", "victim.txt"]


# --- 6. FIFOs and devices -----------------------------------------------------------------------


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs named pipes")
def test_fifo_is_refused_without_blocking(tmp_path: Path) -> None:
    fifo = tmp_path / "mission.yaml"
    os.mkfifo(fifo)
    proc = subprocess.run(  # a subprocess: reading a FIFO would block the test run for ever
        [str(Path(sys.executable).with_name("uavdsl")), "validate", str(fifo)],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 2
    assert proc.stderr.splitlines() == [
        f"{fifo}: <root>: is a named pipe (FIFO), not a mission file; give a regular YAML file",
        f"{fifo}: 1 error",
    ]


@pytest.mark.skipif(not Path("/dev/zero").exists(), reason="needs /dev/zero")
def test_device_is_refused() -> None:
    """Refused by its kind, before a byte is read (read, it would be "larger than")."""
    result = invoke("validate", "/dev/zero")
    assert result.exit_code == 2
    assert result.stderr.splitlines() == [
        "/dev/zero: <root>: is a character device, not a mission file; give a regular YAML file",
        "/dev/zero: 1 error",
    ]


def test_regular_files_through_symlinks_still_load(tmp_path: Path) -> None:
    target = tmp_path / "real.yaml"
    target.write_text(BASE, encoding="utf-8")
    link = tmp_path / "link.yaml"
    link.symlink_to(target)
    assert json.dumps(load_mission(link).normalised())  # a link to a regular file is fine
