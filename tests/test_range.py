"""The operating range: the fit (8) of the altitude-dependent range (2.3') and its behaviour.

The behavioural tests fly one Heron TP from its ground station to a waypoint beyond the paper's
constant range ϱ_u = 185 km and back: with (2.3') it gets there by flying high enough, with the
constant (2.3) it never does. Every check recomputes the true Euclidean distances.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from uavdsl.assembly.builder import build_model
from uavdsl.derive import derived_parameters
from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.loaded import LoadedMission
from uavdsl.mission.problems import MissionError, Problem
from uavdsl.pipeline import Solved, solve_loaded
from uavdsl.verify import verify_solution
from uavdsl_plugins.operating_range.plugin import RangeState, altitude_range, range_fit

PAPER_C, PAPER_E, PAPER_A = 15.0, 6371.0, 0.005

FAR = """
name: far
time: {steps: 22, dt: 0.1, fine_steps: 0}
area: {min: [0, 0, 0], max: [300, 100, TOP]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [10, 50, 0]}
waypoints:
  - {id: far, position: [225, 50, 0]}
"""
GROUND = (10.0, 50.0)
WAYPOINT_DISTANCE = 215.0  # km from the ground station, beyond ϱ_u = 185 km + δ = 10 km


def far(section: str = "", top: float = 14) -> str:
    return FAR.replace("TOP", f"{top:g}") + section


def problems(text: str) -> list[Problem]:
    """Errors of a mission that fails to load, else its warnings."""
    try:
        return list(load_mission_text(text).warnings)
    except MissionError as exc:
        return exc.problems


def messages(text: str, path: tuple[str | int, ...]) -> list[str]:
    return [p.message for p in problems(text) if p.path == path]


# --- eq. (8) -----------------------------------------------------------------------------------


def test_range_fit_gives_the_papers_coefficients() -> None:
    rho_alt, rho_init = range_fit(PAPER_C, PAPER_E)
    assert rho_alt == pytest.approx(23.30, abs=0.01)
    assert rho_init == pytest.approx(116.61, abs=0.01)


@pytest.mark.parametrize(("C", "E"), [(PAPER_C, PAPER_E), (5.0, PAPER_E), (50.0, 100.0)])
def test_range_fit_minimises_the_least_squares_error_10(C: float, E: float) -> None:
    """(8) is the minimiser of (10): compare with a discrete fit on a dense midpoint grid."""
    n = 100_000
    z = (np.arange(n) + 0.5) * C / n  # midpoints: the √ singularity at 0 is integrable
    slope, intercept = np.polyfit(z, np.sqrt(2 * E * z - z * z), 1)
    rho_alt, rho_init = range_fit(C, E)
    assert rho_alt == pytest.approx(slope, abs=1e-3)
    assert rho_init == pytest.approx(intercept, abs=1e-3)

    def error(a: float, b: float) -> float:  # (10) by the midpoint rule
        return float(np.sum((np.sqrt(2 * E * z - z * z) - (a * z + b)) ** 2) * C / n)

    best = error(rho_alt, rho_init)
    for da, db in ((0.01, 0), (-0.01, 0), (0, 0.01), (0, -0.01)):
        assert error(rho_alt + da, rho_init + db) > best


def test_altitude_range_adds_the_antenna_horizon_of_9() -> None:
    rho_alt, rho_init = range_fit(PAPER_C, PAPER_E)
    antenna = math.sqrt(2 * PAPER_A * PAPER_E - PAPER_A**2)  # ≈ 7.98 km
    assert altitude_range(0.0, PAPER_A, rho_alt, rho_init, PAPER_E) == pytest.approx(
        rho_init + antenna
    )
    assert altitude_range(10.0, 0.0, rho_alt, rho_init, PAPER_E) == pytest.approx(
        10 * rho_alt + rho_init
    )
    assert rho_init + antenna == pytest.approx(124.59, abs=0.01)


# --- check() and derive ------------------------------------------------------------------------


def test_fit_ceiling_below_the_service_ceiling_is_an_error() -> None:
    text = far("operating_range: {mode: altitude, C: 10 km}\n")
    assert messages(text, ("operating_range", "C")) == [
        "C = 10 km lies below the service ceiling 13.716 km of UAV UAV-1; "
        "the fit (8) must cover every altitude flown"
    ]
    # with both coefficients given, (8) and therefore C is not used
    text = far("operating_range: {mode: altitude, C: 10, rho_alt: 20, rho_init: 100}\n")
    assert load_mission_text(text).config("operating_range").C == 10


def test_start_beyond_the_ground_range_is_an_error_in_altitude_mode() -> None:
    ground_station = ", ground_station: [10, 50, 0]}"
    text = far("operating_range: {mode: altitude}\n").replace(
        "start: [10, 50, 0]}", "start: [150, 50, 0]" + ground_station
    )
    (msg,) = messages(text, ("uavs", 0, "start"))
    assert msg.startswith("start lies 140.0 km from the ground station")
    assert "range 124.594 km at altitude 0 km" in msg
    # the constant range 185 km admits it, and so does (2.3') for a start at 3 km altitude
    assert not messages(text.replace("{mode: altitude}", "{}"), ("uavs", 0, "start"))
    assert not messages(text.replace("[150, 50, 0]", "[150, 50, 3]"), ("uavs", 0, "start"))


def test_antenna_table_references_and_unused_fields_are_reported() -> None:
    text = far("operating_range: {mode: altitude, antenna_height: {uavs: {NOPE: 0.01}}}\n")
    assert messages(text, ("operating_range", "antenna_height", "uavs", "NOPE")) == [
        "no uav 'NOPE' in this mission"
    ]
    assert messages(far("operating_range: {C: 20}\n"), ("operating_range", "C")) == [
        "C is not used in mode constant"
    ]
    text = far("operating_range: {mode: altitude, range: 150}\n")
    assert messages(text, ("operating_range", "range")) == ["range is not used in mode altitude"]


def test_derive_reports_the_coefficients_and_confines_the_envelope() -> None:
    text = far("operating_range: {mode: altitude, antenna_height: {uavs: {UAV-1: 0.02 km}}}\n")
    mission = load_mission_text(text.replace("300, 100", "1000, 1000"))
    got = derived_parameters(mission)["UAV-1"]["operating_range"]
    rho_alt, rho_init = range_fit(PAPER_C, PAPER_E)
    assert got["rho_alt"] == pytest.approx(rho_alt)
    assert got["rho_init"] == pytest.approx(rho_init)
    assert got["rho_init_tilde"] == pytest.approx(rho_init + math.sqrt(2 * 0.02 * PAPER_E - 4e-4))
    top = mission.uavs["UAV-1"].max_altitude
    assert got["range_at_top"] == pytest.approx(rho_alt * top + got["rho_init_tilde"])
    built = build_model(mission)
    env = built.ctx.envelopes["UAV-1"]
    assert env.hi[0] == pytest.approx(GROUND[0] + got["range_at_top"])
    assert env.hi[1] == pytest.approx(GROUND[1] + got["range_at_top"])


@pytest.mark.parametrize(
    ("section", "built", "unused"),
    [("", "range_limit", "range_altitude"), ("{mode: altitude}", "range_altitude", "range_limit")],
)
def test_one_range_family_is_built_per_mode(section: str, built: str, unused: str) -> None:
    model = build_model(load_mission_text(far(f"operating_range: {section}\n" if section else "")))
    records = {r.member.name: r for r in model.records if r.plugin == "operating_range"}
    assert records[built].replaced_by is None and records[built].components == [built]
    assert records[unused].components == []  # the other mode's family builds nothing
    assert not hasattr(model.ctx.block("operating_range"), unused)


def test_rows_are_pruned_only_where_they_cannot_bind() -> None:
    """A dropped row holds in the whole reach box even at the box's lowest altitude."""
    model = build_model(load_mission_text(far("operating_range: {mode: altitude}\n")))
    ctx = model.ctx
    poly, kept = (
        ctx.state_of("operating_range", RangeState).polygon,
        set(ctx.block("operating_range").range_altitude),
    )
    rho_alt, rho_init = range_fit(PAPER_C, PAPER_E)
    tilde = altitude_range(0.0, PAPER_A, rho_alt, rho_init, PAPER_E)
    assert kept
    for t, (lo, hi) in enumerate(ctx.reach["UAV-1"]):
        for e, (dx, dy) in enumerate(poly.directions):
            worst = max(
                dx * (x - GROUND[0]) + dy * (y - GROUND[1])
                for x in (lo[0], hi[0])
                for y in (lo[1], hi[1])
            )
            if ("UAV-1", t, e) not in kept:
                assert worst <= poly.factor * (rho_alt * lo[2] + tilde) + 1e-9


# --- behaviour: a waypoint beyond 185 km ---------------------------------------------------------


@pytest.fixture(scope="module")
def high() -> Solved:
    solved = solve_loaded(load_mission_text(far("operating_range: {mode: altitude}\n")))
    assert solved.solution.status == "optimal"
    return solved


def _horizontal(solved: Solved, t: int) -> float:
    tr = solved.solution.uavs[0]
    return math.hypot(tr.x[t] - GROUND[0], tr.y[t] - GROUND[1])


def test_altitude_range_reaches_the_far_waypoint_by_flying_high(high: Solved) -> None:
    rho_alt, rho_init = range_fit(PAPER_C, PAPER_E)
    tr, grid = high.solution.uavs[0], high.mission.grid
    assert high.solution.visited() == {"far": "UAV-1"}
    (visit,) = tr.visits
    t = grid.fine_of(visit.step)
    assert _horizontal(high, t) > 185.0 + 1e-6  # beyond the constant range
    assert visit.distance <= 10.0 + 1e-6  # true 3-D distance to the waypoint
    assert tr.z[t] >= (_horizontal(high, t) - (rho_init + 7.98)) / rho_alt > 2.0
    for s in range(grid.n_fine + 1):  # the true (2.3') at every fine step
        bound = altitude_range(tr.z[s], PAPER_A, rho_alt, rho_init, PAPER_E)
        assert _horizontal(high, s) <= bound + 1e-6
    report = verify_solution(high.solution, high.mission)
    assert report.ok, report.lines()
    assert report.checks["range"] == grid.n_fine + 1


def test_verify_replays_the_bound_of_the_mode(high: Solved) -> None:
    """The same trajectory breaks the constant range (2.3) where it flies beyond 185 km."""
    constant = load_mission_text(far())
    report = verify_solution(high.solution, constant)
    beyond = [t for t in range(high.mission.grid.n_fine + 1) if _horizontal(high, t) > 185.0]
    assert len(report.of("range")) == len(beyond) > 0
    worst = max(_horizontal(high, t) for t in beyond) - 185.0
    assert max(v.excess for v in report.of("range")) == pytest.approx(worst, abs=1e-6)


def _solve(mission: LoadedMission) -> Solved:
    solved = solve_loaded(mission)
    assert solved.solution.status == "optimal"
    return solved


def test_the_constant_range_never_reaches_the_far_waypoint() -> None:
    mission = load_mission_text(far())
    assert [w.message for w in mission.warnings] == [
        "waypoint far lies beyond the range of every UAV"
    ]
    solved = _solve(mission)
    assert solved.solution.visited() == {}
    assert max(_horizontal(solved, t) for t in range(mission.grid.n_fine + 1)) <= 185.0 + 1e-6
    assert verify_solution(solved.solution, mission).ok


def test_altitude_range_below_3_km_does_not_cover_the_far_waypoint() -> None:
    """Capped at 3 km the range is ϱ^alt·3 + ϱ̃^init ≈ 194.5 km: too short, so not visited."""
    mission = load_mission_text(far("operating_range: {mode: altitude}\n", top=3))
    assert [w.message for w in mission.warnings] == [
        "waypoint far lies beyond the range of every UAV"
    ]
    assert _solve(mission).solution.visited() == {}
