"""The search for ``T^min`` from both sides (issue 20): the prioritised plan, the interval, the
command that always writes its best plan.

The interval is checked against what can be recomputed: every plan is replayed from its own
coordinates (safety boxes, end points) and verified, its latest arrival is the interval's upper
end, and no infeasibility proof of any run — the search or the sequential walk on the same
instance — lies at or above a horizon where some run found a verified plan. Nothing here
depends on how far a search gets in its budget: only on what it claims.
"""

from __future__ import annotations

import json
import math
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from test_rcp import CENTER, EPS, cli, end_errors, replay_separation, write

from uavdsl.loading.loader import load_mission
from uavdsl.results.solution import Solution
from uavdsl.verify import verify_solution
from uavdsl_plugins.rcp import priority
from uavdsl_plugins.rcp.construct import model_steps
from uavdsl_plugins.rcp.generate import RcpFamily
from uavdsl_plugins.rcp.search import SearchResult, search
from uavdsl_plugins.rcp.sequential import solve_sequential

#: Band speeds (km/h) of a heron-tp as the model holds them in every direction: loiter, cruise,
#: military (cos(π/16) θ, the military band held by the fuel aboard).
SPEEDS = [130.0, 196.9, 224.2]


def _plan(tmp_path: Path, family: RcpFamily) -> tuple[Path, list[priority.Candidate], int]:
    path = write(tmp_path, family)
    mission = load_mission(path)
    uavs = list(mission.uavs.values())
    horizon = model_steps(mission).steps
    plan = priority.prioritised(
        [tuple(u.start) for u in uavs],  # type: ignore[misc]
        [tuple(u.end) for u in uavs],  # type: ignore[misc]
        CENTER,
        [SPEEDS] * len(uavs),
        horizon,
        mission.grid.dt,
        EPS,
    )
    assert plan is not None
    return path, plan, horizon


@pytest.mark.parametrize("family", [RcpFamily(uavs=3, seed=5), RcpFamily(uavs=6, seed=2)])
def test_the_prioritised_plan_keeps_every_pair_apart(tmp_path: Path, family: RcpFamily) -> None:
    """Recomputed from the tracks: each pair beyond a face of its safety box at every coarse
    step both fly, each UAV from its start to its end, no step longer than the top speed (the
    model completes the plan; these are what it must be able to)."""
    path, plan, horizon = _plan(tmp_path, family)
    mission = load_mission(path)
    dt = mission.grid.dt
    assert max(c.arrival for c in plan) <= horizon
    for c, u in zip(plan, mission.uavs.values(), strict=True):
        assert math.dist(c.track[0], u.start) < 1e-9
        assert math.dist(c.track[c.arrival], u.end) < 1e-6
        for a, b in zip(c.track[: c.arrival], c.track[1 : c.arrival + 1], strict=True):
            # the schedule spreads a rest below 1 % over the steps; the polygon allows θ
            assert math.dist(a, b) <= max(SPEEDS) / math.cos(math.pi / 16) * dt
    for i, a in enumerate(plan):
        for b in plan[i + 1 :]:
            for k in range(min(a.arrival, b.arrival)):
                d = [abs(a.track[k][ax] - b.track[k][ax]) for ax in range(2)]
                assert d[0] >= EPS[0] or d[1] >= EPS[1], (k, d)


def test_the_prioritised_plan_beats_the_construction(tmp_path: Path) -> None:
    """N = 3, seed 5 (issue 20's instance): the construction needs 52 steps, the plan fewer."""
    _, plan, horizon = _plan(tmp_path, RcpFamily(uavs=3, seed=5))
    assert horizon == 52
    assert max(c.arrival for c in plan) < horizon


def test_every_order_of_a_small_fleet_is_tried() -> None:
    assert len(priority.orders(3)) == 6
    assert sorted(map(tuple, priority.orders(4))) == sorted({tuple(o) for o in priority.orders(4)})
    big = priority.orders(9)
    assert len(big) == len({tuple(o) for o in big}) == min(priority.MAX_ORDERS, 2 * 9)
    assert all(sorted(o) == list(range(9)) for o in big)


def _claims(res: SearchResult) -> tuple[set[int], set[int]]:
    """Horizons a run proved infeasible, and horizons at which it holds a plan."""
    infeasible = set(range(res.t_lower - 1, res.infeasible_up_to + 1))
    plans = {a.arrival for a in res.attempts if a.arrival is not None}
    return infeasible, plans


def _check_plan(res: SearchResult, path: Path) -> None:
    sol = res.solution
    assert sol is not None and res.t_best is not None
    assert replay_separation(sol) == []
    assert max(end_errors(sol, path)) < 1e-4
    assert verify_solution(sol).ok
    # the interval's upper end is the plan's latest arrival, recomputed from its airborne steps
    assert max(sum(u.airborne[:-1]) for u in sol.uavs) == res.t_best
    lo, hi = res.interval
    assert res.t_lower <= lo <= hi
    assert res.t_best <= res.t_construction


@pytest.mark.slow
def test_the_interval_is_valid_and_agrees_with_the_walk(tmp_path: Path) -> None:
    """N = 2 (seed 2): the search and the sequential walk; no proof of either at or above a
    horizon where either has a plan."""
    path = write(tmp_path, RcpFamily(uavs=2, seed=2))
    res = search(path, 60.0, threads=1)
    _check_plan(res, path)
    walk = solve_sequential(path, 60.0, threads=1, keep_going=True)
    walked = {it.t for it in walk.iterations if it.status == "infeasible"}
    found = {it.t for it in walk.iterations if it.status == "feasible"}
    infeasible, plans = _claims(res)
    assert max(infeasible | walked) < min(plans | found)
    if res.t_min is not None and walk.t_min is not None:
        assert res.t_min == walk.t_min


@pytest.mark.slow
def test_a_tiny_budget_still_writes_the_construction(tmp_path: Path) -> None:
    """``--time-limit 1``: the construction runs whatever the budget, its plan and the interval
    are written, exit 3 (a plan, the interval open)."""
    path = write(tmp_path, RcpFamily(uavs=3, seed=5))
    out = tmp_path / "plan"
    code, text = cli("rcp", "solve", path, "-o", out, "--time-limit", 1, "--json")
    assert code == 3, text
    data = json.loads(text.splitlines()[-1])
    assert data["interval"] == [data["t_lower"], data["t_construction"]] == [39, 52]
    assert json.loads((out / "rcp-search.json").read_text(encoding="utf-8")) == data
    sol = Solution.model_validate_json((out / "solution.json").read_text(encoding="utf-8"))
    assert verify_solution(sol).ok and replay_separation(sol) == []
    # the folder holds a result now: a second run needs --force
    code, text = cli("rcp", "solve", path, "-o", out, "--time-limit", 1)
    assert code == 2 and "--force" in text


@pytest.mark.slow
def test_sigterm_keeps_the_best_plan(tmp_path: Path) -> None:
    """SIGTERM after the first plan (the construction's line on stderr, not a clock): exit 143,
    the plan and its interval in the folder, no staging folder left."""
    path = write(tmp_path, RcpFamily(uavs=3, seed=5))
    out = tmp_path / "plan"
    exe = str(Path(sys.executable).parent / "uavdsl")
    proc = subprocess.Popen(
        [exe, "rcp", "solve", str(path), "-o", str(out), "--time-limit", "600"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert proc.stderr is not None
    seen: list[str] = []
    try:
        for line in proc.stderr:
            seen.append(line)
            if line.startswith("T = "):
                break
        assert seen and "(construction, construction): plan arriving at 52" in seen[-1], seen
        proc.send_signal(signal.SIGTERM)
        err = "".join(seen) + proc.stderr.read()
        proc.wait(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 143, err
    assert "interrupted by SIGTERM: kept the plan" in err
    data = json.loads((out / "rcp-search.json").read_text(encoding="utf-8"))
    assert data["t_best"] <= 52 and data["interval"][1] == data["t_best"]
    sol = Solution.model_validate_json((out / "solution.json").read_text(encoding="utf-8"))
    assert verify_solution(sol).ok
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


def test_only_a_run_of_proofs_from_t_lower_raises_the_lower_end(tmp_path: Path) -> None:
    """A plan at ``T`` passes its end points at speed and need not be one at ``T + 1``: a proof
    at ``T`` says nothing about ``T − 1``, so ``lo`` grows only through consecutive proofs."""
    from uavdsl_plugins.rcp.search import Attempt, _Search

    s = _Search(write(tmp_path, RcpFamily(uavs=3, seed=5)), 10.0, 1, None)
    low = s.result.t_lower
    assert s.result.infeasible_up_to == low - 1
    s.record(Attempt(low + 2, "upper", "infeasible", 1.0, "speed relaxation"))
    assert s.result.infeasible_up_to == low - 1  # T_lower and T_lower + 1 still open
    s.record(Attempt(low, "lower", "infeasible", 1.0, "speed relaxation"))
    assert s.result.infeasible_up_to == low
    s.record(Attempt(low + 1, "lower", "infeasible", 1.0, "speed relaxation"))
    assert s.result.infeasible_up_to == low + 2  # the earlier proof joins the run
    assert s.result.interval == (low + 3, None)


def test_a_pairs_mission_is_the_fleets_without_the_others(tmp_path: Path) -> None:
    """The lower side's pair relaxations: the same mission with two of its UAVs (removing UAVs
    only drops collision rows, so a pair infeasible at ``T`` makes the fleet infeasible)."""
    from uavdsl_plugins.rcp.search import _Search

    path = write(tmp_path, RcpFamily(uavs=4, seed=2))
    s = _Search(path, 10.0, 1, None)
    fleet = load_mission(path)
    pair = s.pair_mission(41, ("UAV-2", "UAV-4"))
    assert list(pair.uavs) == ["UAV-2", "UAV-4"] and pair.grid.steps == 41
    for uid in pair.uavs:
        assert pair.uavs[uid].start == fleet.uavs[uid].start
        assert pair.uavs[uid].end == fleet.uavs[uid].end
    assert pair.configs["collision"].safety == fleet.configs["collision"].safety
    assert pair.configs["rcp"] == fleet.configs["rcp"]
