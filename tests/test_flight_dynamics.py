"""Plugin flight_dynamics (Sect. 2.1): take-off below the minimum speed, band-dependent limits."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from uavdsl.assembly.builder import build_model
from uavdsl.assembly.stats import family_stats
from uavdsl.loading.loader import load_mission_text
from uavdsl.pipeline import solve_text
from uavdsl.testing import Solved, mission_text
from uavdsl_plugins.flight_dynamics.plugin import FlightDynamicsConfig, min_speed_steps

#: A Hunter made a slow accelerator (ā = 9000 km/h²) and a waypoint 22 km away.
HUNTER = mission_text(Path(__file__).parent / "missions" / "slow-hunter.yaml")


@pytest.fixture(scope="module")
def slow(slow_hunter_phases: Solved) -> Solved:
    """HUNTER with ``flight_dynamics: {}``, solved once for the run (conftest)."""
    return slow_hunter_phases


def _b_bar(solved: Solved) -> list[int]:
    fd = solved.built.model.flight_dynamics
    return [round(fd.b_bar["H", k].value) for k in solved.mission.grid.K]


def test_without_flight_dynamics_it_cannot_take_off(slow_hunter_grounded: Solved) -> None:
    """ā Δt_f = 9000/60 = 150 km/h < v̲ = 167 km/h: the core model keeps it on the ground."""
    assert "flight_dynamics" not in slow_hunter_grounded.mission.active
    tr = slow_hunter_grounded.solution.uavs[0]
    assert sum(tr.airborne) == 0 and tr.visits == []


def test_takes_off_and_lands_below_minimum_speed_per_fine_step(slow: Solved) -> None:
    u = slow.mission.uavs["H"]
    grid = slow.mission.grid
    assert u.min_speed > u.max_acceleration * grid.dt_fine
    tr = slow.solution.uavs[0]
    assert [v.waypoint for v in tr.visits] == ["W"]
    flags = "".join(map(str, tr.airborne))
    assert flags.strip("0") == "1" * flags.count("1") and flags[0] == flags[-1] == "0"
    speeds = [math.hypot(a, b) for a, b in zip(tr.vx, tr.vy, strict=True)]
    first = tr.airborne.index(1) * grid.per_coarse
    assert speeds[first] < u.min_speed  # it really rolls off below v̲ and accelerates
    assert max(math.hypot(a, b) for a, b in zip(tr.ax, tr.ay, strict=True)) <= 9000 + 1e-6


def test_b_bar_lags_b_by_t_bar_steps(slow: Solved) -> None:
    t_bar = min_speed_steps(slow.mission.uavs["H"], slow.mission.grid, FlightDynamicsConfig())
    assert t_bar == math.ceil(167 / (9000 * 0.1)) == 1
    airborne = slow.solution.uavs[0].airborne
    b_bar = _b_bar(slow)
    first, last = airborne.index(1), len(airborne) - 1 - airborne[::-1].index(1)
    assert all(b_bar[k] == 0 for k in range(first, first + t_bar))  # take-off phase
    assert all(b_bar[k] == 0 for k in range(last - t_bar + 1, last + 1))  # landing phase
    assert all(b_bar[k] == 1 for k in range(first + t_bar, last - t_bar + 1))  # (2.24) forces it
    assert all(b <= a for a, b in zip(airborne, b_bar, strict=True))


def test_minimum_speed_band_speeds_and_band_limits_hold_once_b_bar_is_one(slow: Solved) -> None:
    tr, u, grid = slow.solution.uavs[0], slow.mission.uavs["H"], slow.mission.grid
    cos = math.cos(math.pi / slow.mission.spec.linearization.directions)
    b_bar = _b_bar(slow)
    for t in range(len(tr.t)):
        k = t // grid.per_coarse
        speed = math.hypot(tr.vx[t], tr.vy[t])
        band = tr.band[k]
        if b_bar[k]:
            assert band is not None
            i, j = u.band_names.index(band.altitude), u.throttle_names.index(band.throttle)
            theta = u.band_speeds[i][j]
            assert tr.speed[t] == pytest.approx(theta)  # (2.22'): θ_{u,i,j}
            radius = min(max(theta, u.min_speed / cos), u.band_max_speeds[i])
            assert radius * cos - 1e-6 <= speed <= radius + 1e-6
            assert u.min_speed - 1e-6 <= speed <= u.band_max_speeds[i] + 1e-6  # never stalls
            assert u.band_floors[i] - 1e-6 <= tr.z[t] <= u.band_ceilings[i] + 1e-6  # (2.23)
            if t < len(tr.t) - 1:
                assert tr.descent[t] <= u.descent_rates[i][j] + 1e-6  # (2.25)
        elif tr.airborne[k]:
            assert band is None
            assert speed <= u.min_speed + 1e-6  # (2.8'') without a band: at most v̲
            assert tr.z[t] <= u.band_ceilings[0] + 1e-6  # lowest band
            if t < len(tr.t) - 1:
                assert tr.descent[t] <= max(u.descent_rates[0]) + 1e-6
        if t < len(tr.t) - 1:
            assert tr.climb[t] <= u.initial_climb_rate + 1e-6  # (2.26) with v̄^{z,+,0}


def test_it_replaces_the_core_families_and_says_so() -> None:
    mission = load_mission_text(HUNTER + "flight_dynamics: {}\n")
    built = build_model(mission)
    stats = {f"{f.plugin}.{f.family}": f for f in family_stats(built)}
    for core_family, eq in [
        ("altitude_limits", "(2.4')"),
        ("speed_limits", "(2.8'')"),
        ("acceleration_limits", "(2.9')"),
        ("band_choice", "(2.21')"),
        ("speed_definition", "(2.22')"),
    ]:
        assert stats[f"core.{core_family}"].replaced_by is not None
        assert eq in (stats[f"core.{core_family}"].replaced_by or "")
        assert stats[f"flight_dynamics.{core_family}"].rows > 0
    assert stats["flight_dynamics.min_speed_indicator"].rows > 0
    assert stats["flight_dynamics.descent_limits"].rows > 0


def test_cruise_thrust_lowers_the_acceleration_at_minimum_speed() -> None:
    """(2.9'): ā (b − 0.05 b̄) — with the default 0.95 no airborne step at b̄ = 1 exceeds 0.95 ā."""
    text = HUNTER.replace("max_acceleration: 9000", "max_acceleration: 12000")
    solved = solve_text(text + "flight_dynamics: {}\n")
    tr, grid = solved.solution.uavs[0], solved.mission.grid
    b_bar = _b_bar(solved)
    for t in range(len(tr.t) - 1):
        k = t // grid.per_coarse
        if b_bar[k] and not grid.is_last_fine_of_coarse(t):
            assert math.hypot(tr.ax[t], tr.ay[t]) <= 0.95 * 12000 + 1e-6
