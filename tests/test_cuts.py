"""The valid inequalities of the strong formulation never cut a flyable plan.

Plans here are visit sequences that satisfy the travel-time bound between every pair of
visits (what any flyable plan satisfies); no conflict clique may hold two of its visits. End to
end, strong and paper formulation reach the same optimum on a mission whose waypoints lie
within each other's sensor range. The exact route plan of the start obeys the planner's own
notion of a flyable plan.
"""

from __future__ import annotations

import math
import random

import pytest

from uavdsl.loading.loader import load_mission_text
from uavdsl.pipeline import settings_for, solve_loaded
from uavdsl.solver.route_mip import plan_routes_exact
from uavdsl.solver.routes import PlanningUav, feasible, plan_routes
from uavdsl_plugins.core.conflicts import conflict_cliques, pair_gaps

SPEED, DT, RADIUS = 200.0, 0.1, 10.0


def _instance(rng: random.Random, n: int, steps: int) -> tuple[list[str], dict, list]:
    ids = [f"WP-{i + 1}" for i in range(n)]  # "WP-1" < "WP-10" < "WP-2": id order ≠ number
    # clustered, so that many pairs may be visited at one step (gap 0)
    positions = {w: (rng.uniform(0, 60), rng.uniform(0, 60)) for w in ids}
    gaps = pair_gaps(positions, dict.fromkeys(ids, RADIUS), SPEED, DT)
    visits = [(w, k) for w in ids for k in range(1, steps) if rng.random() < 0.6]
    return ids, gaps, visits


def _gap(gaps: dict, a: str, b: str) -> int:
    return gaps.get((min(a, b), max(a, b)), 0)


def _random_plan(rng: random.Random, gaps: dict, visits: list) -> list[tuple[str, int]]:
    """A random plan: each visit respects the travel bound to every earlier one."""
    plan: list[tuple[str, int]] = []
    for w, k in sorted(visits, key=lambda _: rng.random()):
        if any(w == v for v, _ in plan):
            continue
        if all(abs(k - kk) >= _gap(gaps, w, v) for v, kk in plan):
            plan.append((w, k))
    return sorted(plan, key=lambda x: (x[1], x[0]))


@pytest.mark.parametrize("seed", range(40))
def test_conflict_cliques_hold_at_most_one_visit_of_a_plan(seed: int) -> None:
    rng = random.Random(seed)
    _, gaps, visits = _instance(rng, 12, 14)
    rows = conflict_cliques(visits, gaps, max_window=99)  # every window: the strongest rows
    assert rows, "clustered waypoints still have far pairs"
    for _ in range(20):
        plan = set(_random_plan(rng, gaps, visits))
        assert all(sum(v in plan for v in row) <= 1 for row in rows)


def test_gaps_count_the_steps_a_hop_needs() -> None:
    positions = {"A": (0.0, 0.0), "B": (100.0, 0.0), "C": (15.0, 0.0)}
    gaps = pair_gaps(positions, dict.fromkeys(positions, RADIUS), SPEED, DT)
    assert gaps == {("A", "B"): math.ceil(80 / 20), ("B", "C"): math.ceil(65 / 20)}  # A, C: 0
    visits = [("A", 1), ("B", 3), ("B", 5), ("C", 2)]
    rows = conflict_cliques(visits, gaps, max_window=99)
    assert sorted(map(sorted, rows)) == [[("A", 1), ("B", 3)], [("B", 3), ("B", 5), ("C", 2)]]
    # by default only windows of two steps: A@1 and B@3 lie in none together
    assert sorted(map(sorted, conflict_cliques(visits, gaps))) == [[("B", 3), ("C", 2)]]


@pytest.mark.parametrize("seed", range(15))
def test_exact_route_plan_is_a_plan_and_beats_greedy(seed: int) -> None:
    rng = random.Random(seed)
    uavs = [PlanningUav(f"U{i}", (50.0, 50.0), (50.0, 50.0), 180.0, 1, 23, ()) for i in range(2)]
    positions = {f"W{i}": (rng.uniform(0, 100), rng.uniform(0, 100)) for i in range(9)}
    scores = {w: float(rng.randint(1, 3)) for w in positions}
    windows = {w: sorted(rng.sample(range(1, 24), 2)) for w in positions}
    steps = {(u.id, w): list(range(lo, hi + 1)) for u in uavs for w, (lo, hi) in windows.items()}
    exact = plan_routes_exact(uavs, positions, scores, steps, 0.1, 20.0)
    greedy = plan_routes(uavs, positions, scores, steps, 0.1)
    assert exact is not None
    seen: list[str] = []
    for u, route in zip(uavs, exact, strict=True):
        assert feasible(u, route.stops, positions, 0.1), route
        assert all(s.step in steps[(u.id, s.waypoint)] for s in route.stops)
        seen += [s.waypoint for s in route.stops]
    assert len(seen) == len(set(seen))  # every waypoint at most once

    def total(rs: list) -> float:
        return sum(scores[s.waypoint] for r in rs for s in r.stops)

    assert total(exact) >= total(greedy) - 1e-9


CLOSE = """
name: close-waypoints
time: {steps: 10, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [150, 150, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}
waypoints:   # WP-1 and WP-11 within one sensor radius; WP-2 far; id order WP-1 < WP-11 < WP-2
  - {id: WP-11, position: [62, 40, 0], window: [0.3, 0.4]}
  - {id: WP-1, position: [66, 43, 0], window: [0.4, 0.5]}
  - {id: WP-2, position: [45, 85, 0], window: [0.5, 0.8]}
  - {id: WP-3, position: [100, 60, 0], window: [0.2, 0.6]}
"""


@pytest.mark.slow
def test_strong_and_paper_formulation_reach_the_same_optimum() -> None:
    objectives = {}
    for formulation in ("strong", "paper"):
        mission = load_mission_text(CLOSE + f"formulation: {formulation}\n")
        solved = solve_loaded(mission, settings_for(mission, time_limit=120))
        assert solved.solution.status == "optimal", formulation
        objectives[formulation] = solved.solution.objective
        if formulation == "strong":
            assert {"WP-11", "WP-1"} <= set(solved.solution.visited())
    assert objectives["strong"] == pytest.approx(objectives["paper"], rel=2e-4)
