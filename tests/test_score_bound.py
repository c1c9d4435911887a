"""The route master's score bound is valid: it never falls below a plan the model can fly.

Three levels: the master MIP against random plans that respect the leg bound (every flyable
plan does, :mod:`uavdsl.assembly.visit_gaps`); solved missions, whose flown visits are checked
against leg bounds recomputed from the mission file and whose optimum the bound must not cut;
and the solve's use of it (the row, the fixed score, the capped bound, off for the paper's
formulation).
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import random
from pathlib import Path

import pytest
import yaml

from uavdsl.assembly.builder import build_model
from uavdsl.assembly.visit_gaps import pair_gaps
from uavdsl.bench.family import Family, mission_text
from uavdsl.loading.loader import load_mission, load_mission_text
from uavdsl.pipeline import settings_for, solve_loaded
from uavdsl.results.solution import Solution
from uavdsl.solver.highs import SolveOutcome
from uavdsl.solver.route_mip import best_routes
from uavdsl.solver.score_bound import clamp, objective_bound, score_bound

MISSIONS = Path(__file__).resolve().parent.parent / "missions"
SPEED, DT, RADIUS = 200.0, 0.1, 10.0
#: Node limit of the end-to-end solves: the tests check validity, not speed.
NODES = {"mip_max_nodes": 200}


def _gap(gaps: dict[tuple[str, str], int], a: str, b: str) -> int:
    return gaps.get((min(a, b), max(a, b)), 0)


def _random_plan(
    rng: random.Random, gaps: dict[tuple[str, str], int], visits: list[tuple[str, int]]
) -> list[tuple[str, int]]:
    """Visits in random order, each kept when it respects the leg bound to every earlier one."""
    plan: list[tuple[str, int]] = []
    for w, k in sorted(visits, key=lambda _: rng.random()):
        if all(w != v and abs(k - kk) >= _gap(gaps, w, v) for v, kk in plan):
            plan.append((w, k))
    return plan


@pytest.mark.parametrize("seed", range(12))
def test_master_optimum_is_at_least_every_plan_of_the_leg_bound(seed: int) -> None:
    rng = random.Random(seed)
    ids = [f"WP-{i + 1}" for i in range(10)]  # "WP-1" < "WP-10" < "WP-2": id order ≠ number
    positions = {w: (rng.uniform(0, 80), rng.uniform(0, 80)) for w in ids}  # many gap-0 pairs
    gaps = pair_gaps(positions, dict.fromkeys(ids, RADIUS), SPEED, DT)
    scores = {w: float(rng.randint(1, 3)) for w in ids}
    visits = [(w, k) for w in ids for k in range(1, 16) if rng.random() < 0.5]
    steps: dict[tuple[str, str], list[int]] = {}
    for w, k in visits:
        steps.setdefault(("U", w), []).append(k)
    legs = {"U": {(a, b): _gap(gaps, a, b) for a in ids for b in ids if a != b}}
    plan = best_routes(["U"], steps, legs, {"U": 16}, scores, 30.0)
    assert plan is not None and plan.proven
    best = max(sum(scores[w] for w, _ in _random_plan(rng, gaps, visits)) for _ in range(300))
    assert plan.score >= best - 1e-9
    stops = plan.routes[0].stops
    assert len({s.waypoint for s in stops}) == len(stops)
    for s in stops:
        assert s.step in steps[("U", s.waypoint)]
    for a, b in itertools.pairwise(stops):
        assert b.step - a.step >= _gap(gaps, a.waypoint, b.waypoint)


def test_master_takes_touching_balls_at_one_step() -> None:
    # three waypoints within one sensor radius, each visitable only at step 3: one step, 3 visits
    positions = {"WP-2": (0.0, 0.0), "WP-10": (5.0, 0.0), "WP-1": (0.0, 5.0)}
    gaps = pair_gaps(positions, dict.fromkeys(positions, RADIUS), SPEED, DT)
    assert gaps == {}
    steps = {("U", w): [3] for w in positions}
    legs = {"U": {(a, b): 0 for a in positions for b in positions if a != b}}
    plan = best_routes(["U"], steps, legs, {"U": 5}, dict.fromkeys(positions, 1.0), 10.0)
    assert plan is not None and plan.score == 3


def _visit_steps(solution: Solution) -> list[tuple[str, str, int]]:
    return [(u.id, v.waypoint, v.step) for u in solution.uavs for v in u.visits]


@pytest.mark.parametrize("name", ["quickstart.yaml", "unreachable-window.yaml"])
def test_bound_holds_on_solved_missions(name: str) -> None:
    mission = load_mission(MISSIONS / name)
    settings = dataclasses.replace(
        settings_for(mission, time_limit=600), options={**NODES}, gap=1e-4
    )
    solved = solve_loaded(mission, settings)
    sol = solved.solution
    assert sol.status in ("optimal", "feasible")
    bound = sol.solver["score_ceiling"]
    assert bound is not None
    flown = sum(w.score for w in mission.spec.waypoints if w.id in set(sol.visited()))
    assert flown <= bound + 1e-9
    assert sol.bound is not None and sol.objective is not None
    assert sol.bound >= sol.objective - 1e-6
    # the flown visits respect the leg bound, recomputed from the mission file alone
    raw = yaml.safe_load((MISSIONS / name).read_text())
    pos = {w["id"]: w["position"][:2] for w in raw["waypoints"]}
    built = solved.built
    for uid, p in built.ctx.uavs.items():
        mine = sorted((k, w) for u, w, k in _visit_steps(sol) if u == uid)
        speed = built.ctx.envelopes[uid].max_ground_speed
        for (k1, a), (k2, b) in itertools.pairwise(mine):
            far = math.dist(pos[a], pos[b]) - 2 * p.sensor_radius
            assert (k2 - k1) * built.ctx.grid.dt * speed >= far - 1e-6, (a, b)


def test_unreachable_waypoint_is_left_out_of_the_bound() -> None:
    built = build_model(load_mission(MISSIONS / "unreachable-window.yaml"))
    bound = score_bound(built, 30.0)
    assert bound is not None
    total = sum(w.score for w in built.mission.spec.waypoints)
    assert bound.score < total  # the ridge closes before the Hunter can get there


def test_score_is_fixed_and_proven_when_the_start_flies_the_bound() -> None:
    mission = load_mission(MISSIONS / "quickstart.yaml")
    settings = dataclasses.replace(settings_for(mission, time_limit=600), options={**NODES})
    sol = solve_loaded(mission, settings).solution
    assert sol.solver["score_ceiling"] == 3
    assert sol.solver["score_proof_seconds"] is not None
    assert sorted(sol.visited()) == ["bridge", "harbour", "lighthouse"]


def test_reported_bound_is_capped_by_the_score_bound() -> None:
    built = build_model(load_mission(MISSIONS / "quickstart.yaml"))
    bound = score_bound(built, 30.0)
    assert bound is not None
    cap = objective_bound(built, bound.score)
    assert cap is not None and bound.score < cap < bound.score + 1
    weak = SolveOutcome("feasible", "timeLimit", cap - 0.5, 10.0, None, 1.0, "", "1.16")
    clamp(weak, built, bound, 1e-4)
    assert weak.bound == pytest.approx(cap)
    assert weak.status == "feasible"  # 0.5 below the cap is no proof
    close = SolveOutcome("feasible", "timeLimit", cap - 1e-7, 10.0, None, 1.0, "", "1.16")
    clamp(close, built, bound, 1e-4)
    assert close.status == "optimal" and close.gap is not None and close.gap < 1e-4


def test_paper_formulation_gets_no_score_bound() -> None:
    text = (MISSIONS / "quickstart.yaml").read_text() + "\nformulation: paper\n"
    mission = load_mission_text(text)
    settings = settings_for(mission, time_limit=600)
    assert settings.score_bound is False
    solved = solve_loaded(mission, dataclasses.replace(settings, options={**NODES}))
    assert solved.solution.solver["score_ceiling"] is None


def test_generated_models() -> None:
    extended = yaml.safe_load(mission_text(Family(2)))
    basic = yaml.safe_load(mission_text(Family(2, model="basic")))
    assert extended["mass_dynamics"] == {"phi_fuel": 0, "phi_alt1": 0.5, "phi_alt2": 1}
    assert extended["operating_range"]["mode"] == "altitude"
    assert "mass_dynamics" not in basic and "operating_range" not in basic
    assert {k: v for k, v in extended.items() if k not in basic} == {
        "mass_dynamics": extended["mass_dynamics"],
        "operating_range": extended["operating_range"],
    }
    assert basic["waypoints"] == extended["waypoints"]  # the same draws
    assert Family(2).name == "toptw-s2-f1-u1-t40"
    assert Family(2, model="basic").name == "toptw-s2-f1-u1-t40-basic"
    plugins = load_mission_text(mission_text(Family(2))).active
    assert {"flight_dynamics", "mass_dynamics", "operating_range"} <= set(plugins)


def test_master_respects_nogoods() -> None:
    # two waypoints 30 km apart, each visitable at steps 2..6: both fit (legs of 1 step)
    positions = {"A": (0.0, 0.0), "B": (30.0, 0.0)}
    gaps = pair_gaps(positions, dict.fromkeys(positions, RADIUS), SPEED, DT)
    legs = {"U": {(a, b): _gap(gaps, a, b) for a in positions for b in positions if a != b}}
    steps = {("U", w): list(range(2, 7)) for w in positions}
    scores = dict.fromkeys(positions, 1.0)
    free = best_routes(["U"], steps, legs, {"U": 8}, scores, 10.0)
    assert free is not None and free.score == 2
    # every pair of visits of A and B cut: one waypoint only
    cuts = [[("U", "A", i), ("U", "B", j)] for i in range(2, 7) for j in range(2, 7)]
    cut = best_routes(["U"], steps, legs, {"U": 8}, scores, 10.0, nogoods=cuts)
    assert cut is not None and cut.score == 1 and cut.proven
    # a no-good naming a visit the master does not have cuts nothing
    stray = best_routes(["U"], steps, legs, {"U": 8}, scores, 10.0, nogoods=[[("U", "A", 99)]])
    assert stray is not None and stray.score == 2
