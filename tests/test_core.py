"""Behaviour of the core model (2) and the airspaces plugin on small missions, checked on values.

Every check recomputes from the solution's own numbers with true Euclidean norms; none trusts
the model's linearisation.
"""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import pytest

from uavdsl.loading.loader import load_mission, load_mission_text
from uavdsl.mission.shapes import box_halfspaces
from uavdsl.pipeline import solve_loaded, solve_text
from uavdsl.results.solution import UavTrajectory
from uavdsl.testing import Solved, variant
from uavdsl.verify import segment_interior, verify_solution

MISSIONS = Path(__file__).resolve().parents[1] / "missions"
TEST_MISSIONS = Path(__file__).parent / "missions"


def survey(overrides: str = "") -> str:
    """``survey.yaml``, with ``overrides`` of the Heron's parameters."""
    start = "start: [20, 20, 0]}"
    changes = {start: f"{start[:-1]}, overrides: {{{overrides}}}}}"} if overrides else {}
    return variant(TEST_MISSIONS / "survey.yaml", replace=changes)


@pytest.fixture(scope="module")
def flown(survey_solved: Solved) -> Solved:
    """The survey of conftest, solved once for the run."""
    return survey_solved


def _traj(solved: Solved) -> UavTrajectory:
    return solved.solution.uavs[0]


def test_the_survey_visits_all_three_sites(flown: Solved) -> None:
    sol = flown.solution
    assert [v.waypoint for v in _traj(flown).visits] == ["A", "B", "C"]
    assert sol.objective_terms["core.objective.score"] == pytest.approx(3.0)
    assert sol.gap is not None and sol.gap <= 1e-4
    assert sol.objective == pytest.approx(sum(sol.objective_terms.values()), abs=1e-6)
    for v in _traj(flown).visits:
        assert v.distance <= 10.0 + 1e-6  # heron-tp sensor radius, true 3-D distance


def test_trajectory_satisfies_equations_of_motion(flown: Solved) -> None:
    """(2.5)–(2.7) recomputed from the solution's own v, a and climb/descent rates."""
    tr, dt = _traj(flown), flown.mission.grid.dt_fine
    worst = 0.0
    for t in range(len(tr.t) - 1):
        x = tr.x[t] + dt * tr.vx[t] + dt * dt / 2 * tr.ax[t]
        y = tr.y[t] + dt * tr.vy[t] + dt * dt / 2 * tr.ay[t]
        vx, vy = tr.vx[t] + dt * tr.ax[t], tr.vy[t] + dt * tr.ay[t]
        z = tr.z[t] + dt * (tr.climb[t] - tr.descent[t])
        worst = max(worst, abs(x - tr.x[t + 1]), abs(y - tr.y[t + 1]), abs(z - tr.z[t + 1]))
        worst = max(worst, abs(vx - tr.vx[t + 1]) * dt, abs(vy - tr.vy[t + 1]) * dt)
    assert worst < 1e-5  # km


def test_speeds_and_accelerations_respect_limits_with_true_norms(flown: Solved) -> None:
    tr, u = _traj(flown), flown.mission.uavs["UAV-1"]
    k_dirs = flown.mission.spec.linearization.directions
    per = flown.mission.grid.per_coarse
    speeds = [math.hypot(a, b) for a, b in zip(tr.vx, tr.vy, strict=True)]
    accels = [math.hypot(a, b) for a, b in zip(tr.ax, tr.ay, strict=True)]
    assert max(speeds) <= u.max_speed + 1e-6
    assert max(accels) <= u.max_acceleration * (1 + 1e-9)
    airborne = [t for t in range(len(tr.t)) if tr.airborne[t // per]]
    assert airborne
    cos = math.cos(math.pi / k_dirs)
    for t in airborne:  # (2.22): true speed in [R cos(π/K), R] ⊆ [v̲, v̄], R nearest θ
        radius = min(max(tr.speed[t], u.min_speed / cos), u.max_speed)
        assert radius * cos - 1e-6 <= speeds[t] <= radius + 1e-6
        assert u.min_speed - 1e-6 <= speeds[t] <= u.max_speed + 1e-6
    assert all(speeds[t] == 0 for t in range(len(tr.t)) if not tr.airborne[t // per])


def test_airborne_block_is_contiguous_and_the_uav_takes_off_and_lands(flown: Solved) -> None:
    tr = _traj(flown)
    flags = "".join(map(str, tr.airborne))
    assert flags.strip("0") == "1" * flags.count("1")  # one block of 1s
    assert flags[0] == "0" and flags[-1] == "0"  # on the ground at start and end
    assert tr.z[0] == 0 and tr.z[-1] == 0
    assert (tr.x[-1], tr.y[-1]) == pytest.approx((20, 20), abs=1e-6)


def test_fuel_burns_exactly_climb_surplus_plus_band_consumption(flown: Solved) -> None:
    """(2.20): g(t+1) = g(t) − Δt_f (ξ v^{z,+}(t) + η of the band of ⟦t⟧)."""
    tr, u, grid = _traj(flown), flown.mission.uavs["UAV-1"], flown.mission.grid
    assert tr.fuel[0] == pytest.approx(u.fuel_capacity)  # (2.19)
    assert u.climb_fuel == pytest.approx(0.2 / 60 * 1000 / 1)  # 0.2 kg/min per m/s → kg/km
    burned_in_air = 0.0
    for t in range(len(tr.t) - 1):
        band = tr.band[t // grid.per_coarse]
        eta = 0.0
        if band is not None:
            i, j = u.band_names.index(band.altitude), u.throttle_names.index(band.throttle)
            eta = u.fuel_flow[i][j]
            burned_in_air += tr.fuel[t] - tr.fuel[t + 1]
        expected = tr.fuel[t] - grid.dt_fine * (u.climb_fuel * tr.climb[t] + eta)
        assert tr.fuel[t + 1] == pytest.approx(expected, abs=1e-6)
    assert burned_in_air > 50  # the flight did burn fuel (≈ 2 kg/min at the least)


def test_an_almost_empty_tank_forces_fewer_visits(flown: Solved) -> None:
    small = solve_text(survey("fuel_capacity: 60 kg"))
    assert small.solution.status == "optimal"
    tr = small.solution.uavs[0]
    assert len(tr.visits) < len(_traj(flown).visits)
    assert min(tr.fuel) >= -1e-6
    assert tr.fuel[0] == pytest.approx(60.0)


def test_waypoint_outside_any_reachable_window_is_visited_once_its_window_moves() -> None:
    path = MISSIONS / "unreachable-window.yaml"
    before = load_mission(path)
    assert any("ridge" in w.message for w in before.warnings)
    first = solve_loaded(before).solution
    assert first.status == "optimal"
    assert "ridge" not in first.visited()
    assert set(first.visited()) == {"depot", "ford"}
    text = path.read_text().replace("window: [0.1, 0.5]", "window: [0.6, 0.9]")
    moved = solve_loaded(load_mission_text(text)).solution
    assert moved.status == "optimal"
    assert "ridge" in moved.visited()


#: The override that makes slow-hunter.yaml's Hunter slow.
OVERRIDE = ", overrides: {max_acceleration: 9000}"


def test_takes_off_and_lands_when_min_speed_is_within_one_fine_step_of_acceleration() -> None:
    """v̲ ≤ ā Δt_f: 167 ≤ 11788.87 km/h² · 1/60 h = 196.5 km/h — the take-off roll makes it."""
    text = variant(TEST_MISSIONS / "slow-hunter.yaml", replace={OVERRIDE: ""})  # type's ā
    solved = solve_text(text)
    u = solved.mission.uavs["H"]
    assert u.min_speed <= u.max_acceleration * solved.mission.grid.dt_fine
    tr = solved.solution.uavs[0]
    assert sum(tr.airborne) > 0 and [v.waypoint for v in tr.visits] == ["W"]
    assert tr.airborne[0] == 0 and tr.airborne[-1] == 0
    assert verify_solution(solved.solution).ok


def test_stays_on_the_ground_when_it_cannot_reach_min_speed_in_one_fine_step(
    slow_hunter_grounded: Solved,
) -> None:
    """slow-hunter.yaml: ā = 9000 km/h², so ā Δt_f = 150 km/h < v̲ = 167 km/h."""
    mission = slow_hunter_grounded.mission
    assert mission.uavs["H"].max_acceleration == 9000
    assert any("never take off" in w.message for w in mission.warnings)
    tr = slow_hunter_grounded.solution.uavs[0]
    assert sum(tr.airborne) == 0 and tr.visits == []


WALL = """
name: wall
time: {steps: 8, dt: 0.1, fine_steps: 0}
area: {min: [0, 0, 0], max: [200, 200, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 50, 0], end: [100, 50, 0]}
airspaces:
  inter_sample: INTER
  zones:
    - {id: wall, box: {min: [55, 0, 0], max: [60, 100, 14]}}
"""
WALL_BOX = box_halfspaces((55, 0, 0), (60, 100, 14))


def _segments_inside(tr: UavTrajectory) -> int:
    points = list(zip(tr.x, tr.y, tr.z, strict=True))
    return sum(
        segment_interior(WALL_BOX, a, b, 1e-6) is not None for a, b in itertools.pairwise(points)
    )


def _points_inside(tr: UavTrajectory) -> int:
    return sum(55 < x < 60 and 0 < y < 100 for x, y in zip(tr.x, tr.y, strict=True))


def test_inter_sample_keeps_every_segment_out_of_the_airspace() -> None:
    tr = solve_text(WALL.replace("INTER", "true")).solution.uavs[0]
    assert _points_inside(tr) == 0
    assert _segments_inside(tr) == 0
    assert max(tr.y) >= 100 - 1e-6  # it flies around the end of the wall


def test_paper_formulation_cuts_through_between_samples() -> None:
    """``inter_sample: false`` is (2.15')–(2.16') exactly: samples outside, a segment inside."""
    tr = solve_text(WALL.replace("INTER", "false")).solution.uavs[0]
    assert _points_inside(tr) == 0
    assert _segments_inside(tr) >= 1
    assert max(tr.y) < 100  # straight through: the wall is never rounded


def test_log_heading_encoding_reaches_the_same_optimum(flown: Solved) -> None:
    """⌈log₂K⌉ Gray-coded edge binaries instead of K one-hot ones: same model, fewer binaries."""
    text = survey() + "linearization: {heading_encoding: log}\n"
    solved = solve_text(text)
    sol, ref = solved.solution, flown.solution
    assert sol.status == "optimal"
    assert sol.objective == pytest.approx(ref.objective, rel=2e-4)
    assert solved.built.model.core.heading.dim() == 3
    assert len(solved.built.model.core.heading) * 8 == len(flown.built.model.core.heading) * 3
    report = verify_solution(sol, solved.mission)
    assert report.ok, "\n".join(report.lines())


def test_core_vars_are_the_core_blocks_components() -> None:
    """``ctx.core`` (``CoreVars``) names exactly the core's components it stands for, and the
    core's score term and visit members by their full names; before the core's ``declare`` it
    is an error to read it."""
    import dataclasses

    from uavdsl.assembly.builder import build_model
    from uavdsl.plugin import BuildContext, CoreVars

    mission = load_mission_text(survey())
    with pytest.raises(RuntimeError, match="core's declare"):
        _ = BuildContext(mission, None).core
    built = build_model(mission)
    core, block = built.core, built.model.core
    assert core is built.ctx.core and isinstance(core, CoreVars)
    for f in dataclasses.fields(CoreVars):
        if f.name not in ("score_term", "visit_members"):
            assert getattr(core, f.name) is block.component(f.name), f.name
    assert core.score_term == "core.objective.score"
    assert core.score_term in built.objective_terms
    assert core.visit_members == ("core.visit_distance", "core.visit_once", "core.objective.score")
    assert {r.full_name for r in built.records} >= set(core.visit_members)


def test_state_of_keeps_one_typed_object_per_plugin() -> None:
    """``ctx.state_of(owner, Kind)``: created on first use (``Kind()`` or ``make``), the same
    object afterwards, a ``TypeError`` when asked for another kind."""
    from dataclasses import dataclass, field

    from uavdsl.plugin import BuildContext

    @dataclass
    class Counts:
        seen: list[int] = field(default_factory=list)

    @dataclass
    class Other:
        value: int

    ctx = BuildContext(load_mission_text(survey()), None)
    first = ctx.state_of("mine", Counts)
    first.seen.append(1)
    assert ctx.state_of("mine", Counts) is first
    assert ctx.state_of("mine", Counts, lambda: Counts([9])).seen == [1]  # make: first use only
    assert ctx.state_of("theirs", Other, lambda: Other(3)).value == 3
    with pytest.raises(TypeError, match="'mine' is a Counts, not a Other"):
        ctx.state_of("mine", Other)
