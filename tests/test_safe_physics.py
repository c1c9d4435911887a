"""Plans a pilot can trust: every linearisation errs on the safe side (issue 6).

Each test fails on the model before the change it guards: the speed polygons that let the true
speed fall below the stall speed, take-off and landing phases at top speed on no fuel, an
``acceleration_reference: empty`` that changed nothing, a negative ``φ^fuel`` that grounded the
fleet, a flown arc cutting an airspace corner, and a range polygon that gave away 7.6 % of the
radio range. (Grounded UAVs drifting with the wind: tests/test_wind.py.)
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TypeVar

import pytest
from pyomo.repn import generate_standard_repn

from uavdsl import testing
from uavdsl.assembly.builder import build_model
from uavdsl.derive import derived_parameters
from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.problems import MissionError, format_path
from uavdsl.pipeline import Solved, settings_for, solve_loaded, solve_text
from uavdsl.testing import variant
from uavdsl.verify import verify_solution

#: A solve of pipeline.solve_* or of uavdsl.testing.solve (the shared ones of conftest).
S = TypeVar("S", Solved, testing.Solved)

HERON_STALL, HERON_TOP = 130.0, 232.0


def _ok(solved: S) -> S:
    report = verify_solution(solved.solution, solved.mission)
    assert report.ok, "\n".join(report.lines())
    return solved


def _speeds(solved: Solved) -> list[tuple[int, float, str | None]]:
    """(coarse step, true airspeed, throttle band) at every airborne fine point."""
    tr, grid = solved.solution.uavs[0], solved.mission.grid
    return [
        (grid.coarse(t), math.hypot(tr.vx[t], tr.vy[t]), b.throttle if b else None)
        for t in grid.T_f
        if tr.airborne[grid.coarse(t)] and (b := tr.band[grid.coarse(t)]) is not None
    ]


def _s_coefficients(built: object, component: object) -> dict[str, float]:
    """Coefficient of each band binary s[u, i, j, k] in one row of a speed equality."""
    repn = generate_standard_repn(component.body)  # type: ignore[attr-defined]
    out: dict[str, float] = {}
    for var, coef in zip(repn.linear_vars, repn.linear_coefs, strict=True):
        if var.parent_component().local_name == "s":
            out[f"{var.index()[1]}/{var.index()[2]}"] = float(coef)
    return out


# --- 2. the true speed stays within [v̲, v̄] ---------------------------------------------------

SPEEDS = """
name: speeds
time: {steps: 12, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [300, 200, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0], end: END}
waypoints:
WAYPOINTS
"""
#: Two sightings 0.5 h apart at the same place: the UAV waits in the air at the slowest band.
LOITER = (
    "[20, 20, 0]",
    "  - {id: A, position: [80, 20, 0], window: [0.3, 0.4]}\n"
    "  - {id: B, position: [85, 25, 0], window: [0.8, 0.9]}",
)
#: 195 km due east (an edge normal of the K = 8 polygon) by 1.0 h: cruise (at most 204 cos(π/8)
#: = 188.5 km/h that way) is too slow, military (214.3 km/h) just fast enough.
DASH = (
    "[230, 20, 0]",
    "  - {id: A, position: [215, 20, 0], window: [1.0, 1.0]}\noperating_range: {range: 400}",
)


def speeds_mission(case: tuple[str, str], extra: str = "") -> str:
    return SPEEDS.replace("END", case[0]).replace("WAYPOINTS", case[1]) + extra


@pytest.mark.parametrize("fd", ["", "flight_dynamics: {}\n"], ids=["core", "flight_dynamics"])
def test_every_band_polygon_keeps_the_true_speed_within_stall_and_top_speed(fd: str) -> None:
    """The speed equality puts v on the boundary of a polygon of radius R per band, so the true
    speed lies in [R cos(π/K), R]. With R = θ the Heron's loiter band (θ = v̲ = 130 km/h) let it
    fly 120 km/h, below its stall speed: now R cos(π/K) ≥ v̲ and R ≤ v̄ for every band."""
    built = build_model(load_mission_text(speeds_mission(LOITER, fd)))
    c = math.cos(math.pi / 8)
    block = built.model.flight_dynamics if fd else built.model.core
    row = next(iter(block.speed_definition_le.values()))  # d_e·v − c Σ R s ≤ 0 (± phase term)
    radii = {band: -coef / c for band, coef in _s_coefficients(built, row).items()}
    assert len(radii) == 12  # 4 altitude × 3 throttle bands
    for band, r in radii.items():
        assert r * c >= HERON_STALL - 1e-9, band
        assert r <= HERON_TOP + 1e-9, band
    assert radii["band-1/loiter"] == pytest.approx(HERON_STALL / c)  # scaled outward
    assert radii["band-1/military"] == pytest.approx(HERON_TOP)  # the fastest: v̄ itself


@pytest.mark.parametrize(
    ("case", "band"), [(LOITER, "loiter"), (DASH, "military")], ids=["slowest", "fastest"]
)
def test_missions_flying_the_slowest_and_the_fastest_band_never_stall(
    case: tuple[str, str], band: str
) -> None:
    """Every airborne fine point's true airspeed lies within [v̲, v̄] (and the verifier
    agrees), on a mission that flies the slowest band and on one that needs the fastest."""
    solved = _ok(solve_text(speeds_mission(case)))
    assert len(solved.solution.uavs[0].visits) == case[1].count("{id:")
    speeds = _speeds(solved)
    assert band in {b for _, _, b in speeds}
    assert all(HERON_STALL - 1e-6 <= s <= HERON_TOP + 1e-6 for _, s, _ in speeds)


# --- 3. take-off and landing phases ----------------------------------------------------------

#: slow-hunter.yaml with flight_dynamics: the Hunter's ā = 9000 km/h² is too low to reach v̲ in
#: one fine step.
PHASES = variant(Path(__file__).parent / "missions" / "slow-hunter.yaml", "flight_dynamics: {}")
HUNTER_STALL = 167.0


def test_take_off_and_landing_phases_are_slow_and_burn_fuel(
    slow_hunter_phases: testing.Solved,
) -> None:
    """ā Δt_f = 150 km/h < v̲ = 167 km/h: the Hunter needs a take-off and a landing phase
    without a band. There it flies at most v̲ (the paper's (2.8'') without a band) and burns the
    phase fuel flow, by default the highest flow of the lowest altitude band (0.44 kg/min):
    before, it could fly 204 km/h there on no fuel at all. (PHASES, solved once: conftest.)"""
    solved = _ok(slow_hunter_phases)
    tr, grid, u = solved.solution.uavs[0], solved.mission.grid, solved.mission.uavs["H"]
    phases = [k for k in grid.K if tr.airborne[k] and tr.band[k] is None]
    assert len(phases) == 2  # t̄ = 1: one step each for take-off and landing
    eta0 = 0.44 * 60
    assert solved.built.ctx.derived["flight_dynamics"]["H"]["phase_fuel_flow_kgh"] == eta0
    for k in phases:
        for t in grid.fine_in(k):
            assert math.hypot(tr.vx[t], tr.vy[t]) <= HUNTER_STALL + 1e-6
            if t < grid.n_fine:
                burn = tr.fuel[t] - tr.fuel[t + 1]
                expected = grid.dt_fine * (eta0 + u.climb_fuel * tr.climb[t])
                assert burn == pytest.approx(expected, abs=1e-6)
    given = PHASES.replace("flight_dynamics: {}", "flight_dynamics: {phase_fuel_flow: 1 kg/min}")
    derived = build_model(load_mission_text(given)).ctx.derived["flight_dynamics"]["H"]
    assert derived["phase_fuel_flow_kgh"] == pytest.approx(60.0)


# --- 4. acceleration_reference: empty ---------------------------------------------------------

UTURN = """
name: u-turn
time: {steps: 4, dt: 0.05, fine_steps: 4}
area: {min: [0, 0, 0], max: [200, 200, 5]}
uavs:
  - {id: H, type: rq-5a-hunter, start: [50, 50, 1], end: [52, 50, 1]}
waypoints:
  - {id: A, position: [61, 50, 1], window: [0.05, 0.05]}
  - {id: B, position: [50, 50, 1], window: [0.1, 0.1]}
mass_dynamics: {acceleration_reference: REF}
operating_range: {range: 500}
"""
#: eq. (28) for the Hunter: 64 kp static thrust, 540 kg empty, 150 kg fuel.
HUNTER_GROSS = 12960 * 9.807 * 64 / 690
HUNTER_EMPTY = 12960 * 9.807 * 64 / 540


def test_acceleration_reference_empty_sets_a_bar_everywhere() -> None:
    """``empty`` makes ā_u eq. (28) with the empty mass for every use of it: the (2.9') rows,
    t̄_u and ``margin: auto`` — before, only the (2.29) cap changed and never bound."""
    gross = build_model(load_mission_text(UTURN.replace("REF", "gross")))
    empty = build_model(load_mission_text(UTURN.replace("REF", "empty")))
    assert gross.mission.uavs["H"].max_acceleration == pytest.approx(HUNTER_GROSS)
    assert empty.mission.uavs["H"].max_acceleration == pytest.approx(HUNTER_EMPTY)

    def b_coefficient(built: object) -> float:
        rows = built.model.flight_dynamics.acceleration_limits  # type: ignore[attr-defined]
        repn = generate_standard_repn(rows["H", 5, 0].body)
        return -sum(
            float(c)
            for v, c in zip(repn.linear_vars, repn.linear_coefs, strict=True)
            if v.parent_component().local_name == "b"
        )

    c = math.cos(math.pi / 8)
    assert b_coefficient(gross) == pytest.approx(c * HUNTER_GROSS)
    assert b_coefficient(empty) == pytest.approx(c * HUNTER_EMPTY)
    assert empty.ctx.derived["mass_dynamics"]["H"]["acceleration_reference_kmh2"] == pytest.approx(
        HUNTER_EMPTY
    )


@pytest.mark.slow
def test_the_lighter_reference_flies_a_u_turn_the_gross_one_cannot() -> None:
    """A Hunter must see A 11 km out at 0.05 h and B back at the start at 0.1 h. With the gross
    ā the turn takes too long (one visit, proven); with ``empty`` both fit — which needs more
    acceleration somewhere than any gross cap allows, so the solution's peak acceleration
    exceeds them."""
    peaks, visits = {}, {}
    for ref in ("gross", "empty"):
        mission = load_mission_text(UTURN.replace("REF", ref))
        solved = _ok(solve_loaded(mission, settings_for(mission, time_limit=120)))
        assert solved.solution.status == "optimal"
        tr = solved.solution.uavs[0]
        visits[ref] = sorted(v.waypoint for v in tr.visits)
        peaks[ref] = max(math.hypot(a, b) for a, b in zip(tr.ax, tr.ay, strict=True))
    assert len(visits["gross"]) == 1 and visits["empty"] == ["A", "B"]
    assert peaks["gross"] <= 0.95 * HUNTER_GROSS * (1 + 1e-6)  # (2.9') at cruise thrust
    assert peaks["empty"] > 0.95 * HUNTER_GROSS * 1.05


# --- 5. φ^fuel < 0 ----------------------------------------------------------------------------


def test_negative_phi_fuel_is_rejected_with_its_path() -> None:
    text = UTURN.replace("{acceleration_reference: REF}", "{phi_fuel: -0.1}")
    with pytest.raises(MissionError) as err:
        load_mission_text(text)
    (problem,) = [p for p in err.value.problems if p.is_error]
    assert format_path(problem.path) == "mass_dynamics.phi_fuel"
    assert "must be >= 0" in problem.message


# --- 6. the flown arc does not cut an airspace corner -----------------------------------------

CORNER = """
name: corner
time: {steps: 10, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [200, 200, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 60.3, 0]}
waypoints:
  - {id: W1, position: [101.6, 59.9, 0], window: [0.3, 0.5]}
  - {id: W2, position: [121.6, 29.9, 0], window: [0.4, 0.7]}
airspaces:
  zones:
    - {id: A, box: {min: [55.3, 39.9, 0], max: [79.8, 80.8, 14]}}
"""


@pytest.fixture(scope="module")
def corner() -> Solved:
    return _ok(solve_text(CORNER))


def test_the_flown_arc_stays_outside_round_a_corner(corner: Solved) -> None:
    """Out to W1 and W2 and home round a box: the shortest path hugs its corners. With the
    samples and chords held outside only, the flown parabola cut 1.1 km into the box on the
    way home (n_f = 1: up to ā Δt_f²/8 = 8.3 km); the control point of every arc is held to the
    same side now, and the exact arc check of the verifier passes."""
    solved = corner
    assert [v.waypoint for v in solved.solution.uavs[0].visits] == ["W1"]
    report = verify_solution(solved.solution)
    assert report.checks["airspace_arcs"] == solved.mission.grid.n_fine
    assert len(solved.built.model.airspaces.arc_sides) > 0


# --- 7. the range and the visit radius lose at most a stated small amount ---------------------

FAR = """
name: far
time: {steps: 24, dt: 0.1, fine_steps: 0}
area: {min: [0, 0, 0], max: [400, 100, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 50, 0]}
waypoints:
  - {id: EDGE, position: [WX, 50, 3], window: [0.9, 1.5]}
"""


def test_a_waypoint_just_inside_range_plus_radius_is_visitable() -> None:
    """Range 185 km, sensor radius 10 km: a waypoint 194 km out (ϱ + δ − 1 km) due east — a
    normal of both polytopes, their worst direction — must be seen. With the range polygon of
    the speed's K = 8 only 170.9 + 9.0 km were reachable."""
    mission = load_mission_text(FAR.replace("WX", f"{20 + 194}"))
    derived = derived_parameters(mission)["UAV-1"]
    lost_range = 185 - derived["operating_range"]["range_guaranteed"]
    lost_radius = 10 - derived["core"]["sensor_radius_guaranteed_km"]
    assert 0 <= lost_range <= 0.1 and 0 <= lost_radius <= 0.85
    assert lost_range + lost_radius < 1.0
    solved = _ok(solve_loaded(mission))
    assert [v.waypoint for v in solved.solution.uavs[0].visits] == ["EDGE"]
    # and the true geometry still rules: 196 km (ϱ + δ + 1 km) is out of reach
    beyond = solve_loaded(load_mission_text(FAR.replace("WX", f"{20 + 196}"))).solution
    assert beyond.uavs[0].visits == []


def test_the_plot_draws_the_flown_arcs_through_the_fine_points(corner: Solved) -> None:
    """The plotted track is the flown parabola: it passes every fine point (so the plan and the
    picture agree) and, between them, bends where the chord would not."""
    from uavdsl.drawing.figure import flown_track

    solved = corner
    tr, dt = solved.solution.uavs[0], solved.mission.grid.dt_fine
    xs, ys = flown_track(tr, dt, samples=4)
    assert len(xs) == 4 * (len(tr.t) - 1) + 1
    for t in range(len(tr.t)):
        assert (xs[4 * t], ys[4 * t]) == (
            pytest.approx(tr.x[t], abs=1e-6),
            pytest.approx(tr.y[t], abs=1e-6),
        )
    off_chord = max(
        abs(xs[4 * t + 2] - (tr.x[t] + tr.x[t + 1]) / 2)
        + abs(ys[4 * t + 2] - (tr.y[t] + tr.y[t + 1]) / 2)
        for t in range(len(tr.t) - 1)
    )
    assert off_chord > 0.1  # km: somewhere it turns
