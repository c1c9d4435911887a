"""The Random Circle Problem (Sect. 3, 4.3): generator, bounds, warm start, sequential method.

Every plan is replayed here from its own coordinates, independently of the verifier: each pair
of UAVs keeps its safety box (per-axis distances) at every step while both are airborne, and
every UAV ends at the point opposite its start.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

from uavdsl.loading.loader import load_mission, load_mission_text
from uavdsl.mission.problems import MissionError
from uavdsl.pipeline import solve_file
from uavdsl.results.solution import Solution
from uavdsl.solver.highs import SolveSettings
from uavdsl.testing import invoke
from uavdsl.verify import verify_solution
from uavdsl_plugins.rcp import bounds
from uavdsl_plugins.rcp.construct import model_steps
from uavdsl_plugins.rcp.generate import GenerateError, RcpFamily, generate, starts
from uavdsl_plugins.rcp.sequential import Iteration, SequentialResult, solve_sequential

EPS = (9.26, 9.26, 1.0)
CENTER = (140.0, 140.0)


def cli(*args: object) -> tuple[int, str]:
    """``uavdsl ARGS`` in-process (the rcp group mounted, as the console script mounts it)."""
    result = invoke(*args)
    return result.exit_code, result.output


def write(tmp_path: Path, family: RcpFamily, steps: int | None = None) -> Path:
    text = generate(family)
    if steps is not None:
        text = text.replace(f"steps: {_steps(text)} ", f"steps: {steps} ")
    path = tmp_path / f"{family.name}.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def _steps(text: str) -> int:
    line = next(x for x in text.splitlines() if x.strip().startswith("steps:"))
    return int(line.split(":")[1].split("#")[0])


def replay_separation(sol: Solution, eps: tuple[float, float, float] = EPS) -> list[str]:
    """Every pair and coarse step with both airborne where no axis keeps ``ε``."""
    bad = []
    per = sol.time_grid.fine_steps + 1
    for i, a in enumerate(sol.uavs):
        for b in sol.uavs[i + 1 :]:
            for t in range(len(a.t)):
                k = t // per
                if not (a.airborne[k] and b.airborne[k]):
                    continue
                d = (abs(a.x[t] - b.x[t]), abs(a.y[t] - b.y[t]), abs(a.z[t] - b.z[t]))
                if all(d[ax] < eps[ax] - 1e-6 for ax in range(3)):
                    bad.append(f"{a.id}/{b.id} t={t} {d}")
    return bad


def end_errors(sol: Solution, path: Path) -> list[float]:
    """Distance of every UAV's last position from 2C − R⁰ (recomputed from the mission file)."""
    mission = load_mission(path)
    out = []
    for u in sol.uavs:
        s = mission.uavs[u.id].start
        end = (2 * CENTER[0] - s[0], 2 * CENTER[1] - s[1], s[2])
        out.append(math.dist((u.x[-1], u.y[-1], u.z[-1]), end))
    return out


# --- bounds -----------------------------------------------------------------------------------


def test_lower_bound_is_39_steps() -> None:
    assert bounds.t_lower(90, 232, 0.02) == 39


@pytest.mark.parametrize(("n", "expected"), [(2, 41), (4, 42), (8, 44), (14, 47)])
def test_corollary2_through_the_cli(tmp_path: Path, n: int, expected: int) -> None:
    path = tmp_path / "even.yaml"
    code, _ = cli("rcp", "generate", "--uavs", n, "--even", "-o", path)
    assert code == 0
    code, text = cli("rcp", "bounds", path, "--json")
    assert code == 0
    data = json.loads(text)
    assert data["t_lower"] == 39
    assert data["t_corollary2"] == expected
    assert bounds.corollary2(n, 90, EPS[:2], 232, 0.02) == expected
    # the simulated Proposition 4 is never below Corollary 2's closed form minus a step
    assert expected - 1 <= data["t_upper"] <= expected + 1


def test_proposition5_fits_two_layers() -> None:
    """⌊(10.972 − 9)/1⌋ + 1 = 2 layers (the paper's n^l = 1 is off by one)."""
    assert bounds.layer_count(9.0, 10.972, 1.0) == 2
    assert bounds.layer_count(9.0, 9.5, 1.0) == 1


def test_random_fleet_has_no_corollary2(tmp_path: Path) -> None:
    path = write(tmp_path, RcpFamily(uavs=5, seed=3))
    code, text = cli("rcp", "bounds", path, "--json")
    data = json.loads(text)
    assert code == 0 and data["t_corollary2"] is None
    assert data["t_lower"] <= data["t_upper"] <= data["t_construction"]


# --- generator --------------------------------------------------------------------------------


def test_generator_is_deterministic_per_seed() -> None:
    a = generate(RcpFamily(uavs=6, seed=11))
    assert a == generate(RcpFamily(uavs=6, seed=11))
    assert a != generate(RcpFamily(uavs=6, seed=12))


@pytest.mark.parametrize("n", [2, 9, 16, 30])
def test_generator_keeps_the_safety_box(n: int) -> None:
    for seed in range(5):
        pts = starts(RcpFamily(uavs=n, seed=seed))
        assert len(pts) == n
        for p in pts:
            assert math.dist(p, CENTER) == pytest.approx(90, abs=1e-5)
        for i, p in enumerate(pts):
            for q in pts[:i]:
                assert abs(p[0] - q[0]) >= EPS[0] or abs(p[1] - q[1]) >= EPS[1]


def test_generated_mission_loads_with_opposite_end_points() -> None:
    mission = load_mission_text(generate(RcpFamily(uavs=4, seed=2, dim=3)))
    for u in mission.uavs.values():
        assert u.end[0] == pytest.approx(2 * CENTER[0] - u.start[0], abs=1e-6)
        assert u.end[1] == pytest.approx(2 * CENTER[1] - u.start[1], abs=1e-6)
        assert u.start[2] == 10
    assert mission.configs["rcp"].altitude == (9, 10.972)
    assert mission.grid.dt == 0.02 and mission.grid.fine_steps == 0


def test_crowded_even_ring_is_refused() -> None:
    with pytest.raises(GenerateError, match="do not fit"):
        starts(RcpFamily(uavs=70, seed=1, even=True))


def test_existing_file_is_not_overwritten(tmp_path: Path) -> None:
    path = tmp_path / "m.yaml"
    path.write_text("mine", encoding="utf-8")
    code, _ = cli("rcp", "generate", "--uavs", 2, "-o", path)
    assert code == 2 and path.read_text(encoding="utf-8") == "mine"


# --- validation -------------------------------------------------------------------------------


def test_condition_15_states_the_largest_step() -> None:
    text = generate(RcpFamily(uavs=2, seed=1)).replace("dt: 0.02 ", "dt: 0.05 ")
    with pytest.raises(MissionError) as info:
        load_mission_text(text)
    message = str([p.message for p in info.value.problems])
    assert "condition (15)" in message
    assert f"{9.26 / 232:.6g}" in message


def test_rcp_solve_refuses_a_mission_without_rcp(tmp_path: Path) -> None:
    code, text = cli("rcp", "solve", "missions/quickstart.yaml", "-o", tmp_path / "o")
    assert code == 2 and "not a Random Circle Problem" in text


# --- warm start and plans ---------------------------------------------------------------------


def _warm(tmp_path: Path, family: RcpFamily) -> tuple[Path, Solution]:
    path = write(tmp_path, family)
    solved = solve_file(path, SolveSettings(time_limit=120, gap=1.0))
    return path, solved.solution


@pytest.fixture(scope="module")
def warm_n3(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Solution]:
    """RcpFamily(uavs=3, seed=1) solved from the construction, once for the module."""
    return _warm(tmp_path_factory.mktemp("rcp-n3"), RcpFamily(uavs=3, seed=1))


SHIPPED = Path(__file__).resolve().parents[1] / "missions" / "rcp-2d-n4-s3.yaml"


def test_shipped_mission_is_the_generators() -> None:
    assert SHIPPED.read_text(encoding="utf-8") == generate(RcpFamily(uavs=4, seed=3))


@pytest.mark.parametrize("family", ["shipped", "n3"])
def test_construction_is_a_feasible_warm_start_2d(
    family: str, request: pytest.FixtureRequest
) -> None:
    """The shipped mission and RcpFamily(3, 1) solve at their horizons from the construction
    (the shipped one in ~10 s)."""
    if family == "shipped":
        path = SHIPPED
        sol = solve_file(path, SolveSettings(time_limit=120, gap=1.0)).solution
    else:
        path, sol = request.getfixturevalue("warm_n3")
    assert sol.status in ("optimal", "feasible")
    assert sol.solver["start_used"] == "plugin"
    assert sol.time_grid.steps == model_steps(load_mission(path)).steps
    assert replay_separation(sol) == []
    assert max(end_errors(sol, path)) < 1e-4
    assert verify_solution(sol).ok


@pytest.mark.slow
def test_construction_is_a_feasible_warm_start_3d(tmp_path: Path) -> None:
    path, sol = _warm(tmp_path, RcpFamily(uavs=4, seed=5, dim=3))
    assert sol.status in ("optimal", "feasible")
    assert sol.solver["start_used"] == "plugin"
    assert replay_separation(sol) == []
    assert max(end_errors(sol, path)) < 1e-4
    assert all(9 - 1e-6 <= z <= 10.972 + 1e-6 for u in sol.uavs for z in u.z)
    assert verify_solution(sol).ok


def test_construction_needs_its_steps(tmp_path: Path) -> None:
    """One step short of the construction's horizon there is no warm start to offer."""
    from uavdsl.assembly.builder import build_model
    from uavdsl_plugins.rcp.construct import fixings

    family = RcpFamily(uavs=3, seed=1)
    need = model_steps(load_mission(write(tmp_path, family))).steps
    built = build_model(load_mission(write(tmp_path, family, steps=need - 1)))
    assert fixings(built.ctx, []) == []


def test_verifier_catches_a_collision_and_a_restart(warm_n3: tuple[Path, Solution]) -> None:
    _, sol = warm_n3
    data = sol.model_dump()
    a, b = data["uavs"][0], data["uavs"][1]
    t = len(a["t"]) // 2
    b["x"][t], b["y"][t] = a["x"][t] + 1.0, a["y"][t] + 1.0
    report = verify_solution(Solution.model_validate(data))
    assert not report.ok
    assert any(v.check.startswith("collision") for v in report.violations)
    data = sol.model_dump()
    data["uavs"][0]["airborne"][-1] = 0
    data["uavs"][0]["airborne"][-2] = 1
    data["uavs"][0]["airborne"][-3] = 0
    report = verify_solution(Solution.model_validate(data))
    assert any(v.check == "rcp_stop" for v in report.violations)


# --- sequential method ------------------------------------------------------------------------


EVEN2 = RcpFamily(uavs=2, seed=1, even=True)


@dataclass
class CliRun:
    path: Path
    out: Path
    code: int
    data: dict[str, Any]


@pytest.fixture(scope="module")
def even2_cli(tmp_path_factory: pytest.TempPathFactory) -> CliRun:
    """``uavdsl rcp solve EVEN2 --method sequential --json --keep-going``, once for the module:
    the CLI test reads its files, the sequential method's test its result (the CLI prints what
    the method found)."""
    folder = tmp_path_factory.mktemp("rcp-even2")
    path, out = write(folder, EVEN2), folder / "plan"
    code, text = cli(
        "rcp", "solve", path, "-o", out, "--time-limit", 240, "--json", "--keep-going",
        "--method", "sequential",
    )  # fmt: skip
    return CliRun(path, out, code, json.loads(text.splitlines()[-1]))


def _from_cli(run: CliRun) -> SequentialResult:
    """The sequential method's result as ``uavdsl rcp solve --json`` printed it."""
    d = run.data
    res = SequentialResult(d["t_min"], d["t_lower"], d["t_upper"], d["t_construction"], None)
    res.t_best = d["t_best"]
    res.iterations = [Iteration(**it) for it in d["iterations"]]
    res.solution = Solution.model_validate_json((run.out / "solution.json").read_text("utf-8"))
    assert res.corollary1 == d["corollary1"] and res.status == d["status"]
    return res


@pytest.mark.slow
@pytest.mark.parametrize(
    "family",
    [
        EVEN2,  # through the CLI (even2_cli): the same walk, 240 s in all
        # seed 3: T_min = T_lower + 1 in ~35 s (seed 1 needs ~120 s, most of it to prove
        # T = 40 infeasible; seed 2 leaves two horizons undecided at 240 s)
        RcpFamily(uavs=3, seed=3),
        RcpFamily(uavs=2, seed=4, dim=3),
    ],
    ids=lambda f: f.name,
)
def test_sequential_method_finds_t_min(
    tmp_path: Path, family: RcpFamily, request: pytest.FixtureRequest
) -> None:
    if family is EVEN2:
        run: CliRun = request.getfixturevalue("even2_cli")
        path, res = run.path, _from_cli(run)
    else:
        path = write(tmp_path, family)
        res = solve_sequential(path, time_limit=240, keep_going=True)
    assert res.t_best is not None and res.solution is not None
    assert res.t_lower <= res.t_best <= max(res.t_upper, res.t_construction)
    assert res.iterations[0].t == res.t_lower
    assert [it.t for it in res.iterations] == list(range(res.t_lower, res.t_best + 1))
    assert all(it.status == "infeasible" for it in res.iterations[:-1]) == (res.t_min is not None)
    if res.t_min is not None:
        assert res.corollary1
        assert res.t_min <= res.t_upper  # within [T_lower, Proposition 4/5]
    sol = res.solution
    assert sol.time_grid.steps == res.t_best
    assert replay_separation(sol) == []
    assert max(end_errors(sol, path)) < 1e-4
    assert verify_solution(sol).ok


@pytest.mark.slow
def test_rcp_solve_cli_writes_the_plan(even2_cli: CliRun) -> None:
    data, out = even2_cli.data, even2_cli.out
    assert even2_cli.code in (0, 3)
    assert set(data) >= {"t_min", "t_lower", "t_upper", "iterations", "interval"}
    assert data["interval"][1] == data["t_best"]
    assert json.loads((out / "rcp-search.json").read_text(encoding="utf-8")) == data
    sol = Solution.model_validate_json((out / "solution.json").read_text(encoding="utf-8"))
    assert sol.time_grid.steps == data["t_best"]
    assert (out / "trajectory.csv").exists()


# --- hostile input ----------------------------------------------------------------------------


def test_absurd_fleet_is_refused_at_once() -> None:
    with pytest.raises(GenerateError, match="at most 61"):
        starts(RcpFamily(uavs=100_000, seed=1))


def test_threads_and_workers_beyond_the_cores_are_refused(tmp_path: Path) -> None:
    code, text = cli("rcp", "solve", SHIPPED, "-o", tmp_path / "o", "--threads", 10_000)
    assert code == 2 and "--threads" in text
    for absurd in ("nan", "inf", "-1", "0"):  # a budget that never ends is a hang
        code, text = cli("rcp", "solve", SHIPPED, "-o", tmp_path / "o", "--time-limit", absurd)
        assert code == 2 and "--time-limit" in text, absurd
        code, text = cli("rcp", "bench", "-o", tmp_path / "b", "--time-limit", absurd)
        assert code == 2 and "--time-limit" in text, absurd
    code, text = cli("rcp", "bench", "-o", tmp_path / "b", "--workers", 10_000)
    assert code == 2 and "--workers" in text
    assert not (tmp_path / "o").exists() and not (tmp_path / "b").exists()


@pytest.mark.slow
def test_sigterm_ends_the_walk_without_a_half_written_folder(tmp_path: Path) -> None:
    """``--method sequential``: SIGTERM while HiGHS searches T = 40 (after T = 39 was settled:
    the walk has begun, no plan yet) ends it with 143 and leaves neither the output folder nor
    a staging one.

    The signal waits for the child's own report of T = 39 on stderr, not for a clock."""
    import signal
    import subprocess
    import sys

    path = write(tmp_path, RcpFamily(uavs=3, seed=1))
    out = tmp_path / "plan"
    proc = subprocess.Popen(
        [
            str(Path(sys.executable).parent / "uavdsl"),
            "rcp",
            "solve",
            str(path),
            "-o",
            str(out),
            "--method",
            "sequential",
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert proc.stderr is not None
    seen: list[str] = []
    try:
        for line in proc.stderr:  # one line per settled horizon: "T = 39: infeasible (...) in ..."
            seen.append(line)
            if line.startswith("T = "):
                break
        assert seen and seen[-1].startswith("T = 39: infeasible"), "".join(seen)
        proc.send_signal(signal.SIGTERM)  # T = 40 takes HiGHS far longer than T = 39 did
        err = "".join(seen) + proc.stderr.read()  # to the end of the output: the child exited
        proc.wait(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 143
    assert "interrupted by SIGTERM" in err
    assert not out.exists()
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []
