"""Plugin mass_dynamics (Sect. 2.2): ceiling, speed/acceleration caps, fuel burn, take-off fuel."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from uavdsl.assembly.builder import build_model
from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.problems import MissionError
from uavdsl.pipeline import Solved, solve_text
from uavdsl.testing import mission_text
from uavdsl.verify import verify_solution
from uavdsl_plugins.mass_dynamics.plugin import phi_acc

#: A Heron TP seeing A, B and C in their windows (the core survey of test_core.py).
SURVEY = mission_text(Path(__file__).parent / "missions" / "survey.yaml")
MASS = "mass_dynamics: {phi_fuel: 0.01, phi_alt1: 0.05, phi_alt2: 0.5}\n"
ABSENT = "mass_dynamics: {phi_fuel: 0, phi_acc: 0, phi_alt2: 1}\n"


def test_eq_4_reproduces_the_papers_phi_acc() -> None:
    assert phi_acc(4000, 2000) == pytest.approx(-0.591, abs=5e-4)  # heron-tp
    assert phi_acc(540, 150) == pytest.approx(-0.554, abs=5e-4)  # rq-5a-hunter
    # it is the least-squares slope of (7): compare with a fine numerical fit
    m, f = 4000.0, 2000.0
    n = 20000
    xs = [f * i / n for i in range(n + 1)]
    num = sum((x / (m + f)) * (math.sqrt(m / (m + x)) - 1) for x in xs)
    den = sum((x / (m + f)) ** 2 for x in xs)
    assert phi_acc(m, f) == pytest.approx(num / den, abs=1e-4)


@pytest.fixture(scope="module")
def heavy() -> Solved:
    solved = solve_text(SURVEY + MASS)
    assert solved.solution.status == "optimal"
    return solved


def _factor(fuel: float) -> float:
    return phi_acc(4000, 2000) * fuel / 6000 + 1


def test_altitude_never_exceeds_the_fuel_dependent_ceiling(heavy: Solved) -> None:
    tr = heavy.solution.uavs[0]
    h, f = 13.716, 2000.0
    for z, g in zip(tr.z, tr.fuel, strict=True):
        ceiling = h * (1 + (1 - 0.5) * (0.05 * f - g) / (f * (1 - 0.05)))
        assert z <= min(h, ceiling) + 1e-6


def test_speed_and_acceleration_respect_the_mass_dependent_caps(heavy: Solved) -> None:
    tr, u, grid = heavy.solution.uavs[0], heavy.mission.uavs["UAV-1"], heavy.mission.grid
    for t in range(len(tr.t)):
        speed = math.hypot(tr.vx[t], tr.vy[t])
        band = tr.band[t // grid.per_coarse]
        if band is not None:  # (2.28) for the band flown
            i = u.band_names.index(band.altitude)
            assert speed <= _factor(tr.fuel[t]) * u.band_max_speeds[i] + 1e-6
        elif tr.airborne[t // grid.per_coarse]:  # take-off / landing phase: share of v̄
            assert speed <= _factor(tr.fuel[t]) * u.max_speed + 1e-6
        if t < len(tr.t) - 1:  # (2.29)
            assert math.hypot(tr.ax[t], tr.ay[t]) <= _factor(tr.fuel[t]) * u.max_acceleration + 1e-6


def test_takes_off_with_less_than_a_full_tank_and_burns_by_2_20(heavy: Solved) -> None:
    tr, u, grid = heavy.solution.uavs[0], heavy.mission.uavs["UAV-1"], heavy.mission.grid
    assert tr.fuel[0] < 0.2 * u.fuel_capacity  # (2.19) dropped: it carries what it needs
    assert min(tr.fuel) >= -1e-6
    for t in range(len(tr.t) - 1):
        k = t // grid.per_coarse
        if not tr.airborne[k]:
            assert tr.fuel[t + 1] == pytest.approx(tr.fuel[t], abs=1e-6)  # (2.20iii)-(iv)
            continue
        band = tr.band[k]
        eta = 0.0
        if band is not None:
            eta = u.fuel_flow[u.band_names.index(band.altitude)][
                u.throttle_names.index(band.throttle)
            ]
        burn = grid.dt_fine * (u.climb_fuel * tr.climb[t] + eta + 0.01 * tr.fuel[t])
        assert tr.fuel[t + 1] == pytest.approx(tr.fuel[t] - burn, abs=1e-6)  # (2.20i)-(ii)
    term = heavy.solution.objective_terms["mass_dynamics.objective.takeoff_fuel"]
    assert term == pytest.approx(-tr.fuel[0] / (10 * 2000), rel=1e-6)  # (3')
    assert "core.objective.fuel" not in heavy.solution.objective_terms


def test_absence_of_mass_dependencies_builds_no_caps_or_ceiling() -> None:
    """The paper's comparison runs: φ^fuel = 0, φ^acc = 0, φ^{alt,2} = 1."""
    mission = load_mission_text(SURVEY + ABSENT)
    built = build_model(mission)
    md = built.model.mass_dynamics
    assert len(md.ceiling) == 0
    assert not hasattr(md, "speed_cap_band1") and not hasattr(md, "acceleration_cap")
    assert len(md.fuel_balance_i) > 0
    solved = solve_text(SURVEY + ABSENT)
    tr = solved.solution.uavs[0]
    assert solved.solution.status == "optimal"
    assert tr.fuel[0] < 2000  # take-off fuel stays free
    assert max(tr.z) > 0.5 * 13.716  # no fuel-dependent ceiling


def test_mass_parameters_are_checked() -> None:
    with pytest.raises(MissionError) as exc:
        load_mission_text(SURVEY + "mass_dynamics: {phi_alt1: 1.0, phi_fuel: {uavs: {NOPE: 1}}}\n")
    messages = [p.message for p in exc.value.problems]
    assert any("φ^alt,1" in m for m in messages)
    assert any("NOPE" in m for m in messages)


def test_mass_dynamics_activates_flight_dynamics() -> None:
    mission = load_mission_text(SURVEY + MASS)
    assert mission.active.index("flight_dynamics") < mission.active.index("mass_dynamics")


def test_verifier_replays_the_mass_model(heavy: Solved) -> None:

    report = verify_solution(heavy.solution, heavy.mission)
    assert report.ok, "\n".join(report.lines())
    assert report.checks["mass"] > 0 and report.checks["fuel"] > 0
    sol = heavy.solution.model_copy(deep=True)
    tr = sol.uavs[0]
    t = next(i for i in range(len(tr.t)) if tr.airborne[i // 3] and tr.z[i] > 1)
    tr.fuel[t] += 5.0  # breaks (2.20i)
    tr.z[t] = 13.7  # above the (2.27) ceiling at that fuel
    bad = verify_solution(sol, heavy.mission)
    assert {v.check for v in bad.violations} >= {"fuel", "mass"}


# A Heron in the air at 10 km that must cover 180 km in 0.8 h (225 km/h on average): faster
# than the cruise band (204 km/h), so only full throttle at the speed its mass allows will do.
DASH = """
name: dash
time: {steps: 8, dt: 0.1, fine_steps: 0}
area: {min: [0, 0, 0], max: [280, 280, 14]}
linearization: {directions: 32}
uavs:
  - {id: UAV-1, type: heron-tp, start: [50, 140, 10], end: [230, 140, 10]}
waypoints: []
operating_range: {range: 300}
"""


def test_full_throttle_flies_at_the_speed_the_mass_allows() -> None:
    """With the default ``band_speeds: mass_limited`` the military band flies at ``f(g) v̄``
    with fuel aboard; the paper's literal (2.22') with (2.28) (``nominal``) needs an empty
    tank for it, so the dash is infeasible there."""
    fast = solve_text(DASH + "mass_dynamics: {}\n")
    assert fast.solution.status == "optimal"
    report = verify_solution(fast.solution)
    assert report.ok, "\n".join(report.lines())
    tr = fast.solution.uavs[0]
    speeds = [math.hypot(vx, vy) for vx, vy in zip(tr.vx, tr.vy, strict=True)]
    assert max(speeds) > 220  # beyond the cruise band's 204 km/h
    assert all(g > 1 for g in tr.fuel[:-1])  # ... with fuel aboard
    for s, g in zip(speeds, tr.fuel, strict=True):
        assert s <= _factor(g) * 232 + 1e-6  # never above the (2.28) cap
    literal = solve_text(DASH + "mass_dynamics: {band_speeds: nominal}\n")
    assert literal.solution.status == "infeasible"
