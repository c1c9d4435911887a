"""The Sect. 4.2 analogues in missions/: full-size ones build and return a verified plan when
the search is cut short, the reduced ones solve to optimality and show what their feature
does."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import pytest

from uavdsl.assembly.builder import build_model
from uavdsl.loading.loader import load_mission, load_mission_text
from uavdsl.pipeline import Solved, settings_for, solve_loaded
from uavdsl.solver.extract import model_size
from uavdsl.verify import verify_solution
from uavdsl_plugins.operating_range.plugin import range_fit

MISSIONS = Path(__file__).resolve().parents[1] / "missions"
FULL = ["wind-zones", "mass-dynamics", "mass-absent", "altitude-range"]


def _solve(name: str, **limits: float) -> Solved:
    mission = load_mission(MISSIONS / f"{name}.yaml")
    return solve_loaded(mission, settings_for(mission, **limits))  # type: ignore[arg-type]


def _cut_short(name: str) -> Solved:
    """The full-size mission under :data:`SHORT_LIMIT`, HiGHS's search ended at the root node:
    the plan is the starting one (the route plan, or the grounded one where the route
    heuristic found none within its share of the limit), as far as the root improves it."""
    mission = load_mission(MISSIONS / f"{name}.yaml")
    settings = settings_for(mission, time_limit=SHORT_LIMIT)
    settings = dataclasses.replace(settings, options={**settings.options, "mip_max_nodes": 0})
    return solve_loaded(mission, settings)


def _verified(solved: Solved) -> None:
    report = verify_solution(solved.solution, solved.mission)
    assert report.ok, "\n".join(report.lines())


@pytest.mark.parametrize("name", FULL)
def test_full_size_missions_validate_and_build(name: str) -> None:
    mission = load_mission(MISSIONS / f"{name}.yaml")
    built = build_model(mission)
    size = model_size(built)
    assert size["binaries"] > 1000 and size["rows"] > 5000  # paper-sized, not a toy
    # (and no monster: it passed the loader's size guard, solver.max_model)


#: The short limit: the route start gets half of it; on an idle 2-core machine it flies plans
#: with visits on all four missions within that, on a loaded one it may fall back to the grounded
#: plan, so the visits are not asserted (the benchmark measures them: docs/performance.md).
SHORT_LIMIT = 25.0


@pytest.mark.slow
@pytest.mark.parametrize("name", FULL)
def test_full_size_missions_return_a_verified_plan_when_cut_short(name: str) -> None:
    """Whatever the machine's speed, a search cut short returns a plan (the grounded start is
    the safety net) and the incumbent passes the replay, which recomputes everything from the
    mission. HiGHS is stopped by work (no node beyond the root), not by the clock, so what is
    asserted holds on any machine."""
    solved = _cut_short(name)
    sol = solved.solution
    assert sol.status in ("feasible", "optimal")
    assert sol.solver["start_used"] in ("routes", "grounded")
    assert sol.solver["time_limit"] == SHORT_LIMIT
    _verified(solved)


# --- wind (Sect. 4.2.1) -------------------------------------------------------------------------


@pytest.fixture(scope="module")
def windy() -> Solved:
    solved = _solve("wind-zones-small")
    assert solved.solution.status == "optimal"
    return solved


def test_wind_zones_small_is_optimal_and_verified(windy: Solved) -> None:
    assert windy.solution.status == "optimal"
    _verified(windy)
    for tr in windy.solution.uavs:  # airborne, every UAV is in some zone: Table 9 covers all
        drift = [
            math.hypot(a, b)
            for a, b in zip(tr.series["wind.drift_x"], tr.series["wind.drift_y"], strict=True)
        ]
        assert max(drift) >= 100 - 1e-6


def test_tailwinds_save_fuel_against_calm_air(windy: Solved) -> None:
    text = (MISSIONS / "wind-zones-small.yaml").read_text().split("\nwind:", 1)[0]
    calm = solve_loaded(load_mission_text(text)).solution
    assert calm.status == "optimal"
    burned = {u.id: u.fuel[0] - u.fuel[-1] for u in windy.solution.uavs}
    burned_calm = {u.id: u.fuel[0] - u.fuel[-1] for u in calm.uavs}
    assert sorted(windy.solution.visited()) == sorted(calm.visited())
    assert burned["UAV-1"] < burned_calm["UAV-1"]


# --- range (Sect. 4.2.2) ------------------------------------------------------------------------


def test_altitude_range_small_sends_each_uav_where_its_altitude_reaches() -> None:
    solved = _solve("altitude-range-small")
    sol = solved.solution
    assert sol.status == "optimal"
    assert sol.visited() == {"WP-1": "UAV-1", "WP-2": "UAV-2"}
    _verified(solved)
    rho_alt, rho_init = range_fit(15, 6371)
    rho0 = rho_init + math.sqrt(2 * 0.005 * 6371 - 0.005**2)
    heron = sol.uav("UAV-1")
    visit = heron.visits[0]
    t = visit.step * (sol.time_grid.fine_steps + 1)
    reach = math.dist((heron.x[t], heron.y[t]), (20, 50))
    assert reach > 185  # beyond the constant range (2.3)
    assert reach <= rho_alt * heron.z[t] + rho0 + 1e-6  # covered at the altitude flown
    for x, y, z in zip(heron.x, heron.y, heron.z, strict=True):
        assert math.dist((x, y), (20, 50)) <= rho_alt * z + rho0 + 1e-6


# --- mass (Sect. 4.2.3) -------------------------------------------------------------------------


def test_mass_dependencies_cost_against_their_absence() -> None:
    heavy = _solve("mass-dynamics-small")
    light = _solve("mass-absent-small")
    assert heavy.solution.status == light.solution.status == "optimal"
    _verified(heavy)
    _verified(light)
    assert heavy.solution.objective is not None and light.solution.objective is not None
    # the absence run drops restrictions only: its optimum can be no worse
    assert light.solution.objective >= heavy.solution.objective - 2e-4 * abs(
        heavy.solution.objective
    )
    h, l = heavy.solution.uav("UAV-1"), light.solution.uav("UAV-1")
    assert sum(h.airborne) >= sum(l.airborne)  # slowed by (2.28), the Heron needs longer
    for tr in (h, l):
        assert tr.fuel[0] < 2000  # (2.19) dropped in both
