"""Tests of :mod:`uavdsl.verify`: optimal solves pass, tampered solutions are caught.

Two small missions are solved once each (module-scoped fixtures); every tampering test works on
a deep copy and asserts which check fires and by how much, so a verifier that accepts anything
(or rejects everything) fails here.
"""

from __future__ import annotations

import math

import pytest

from uavdsl.mission.loader import LoadedMission, load_mission_text
from uavdsl.pipeline import Solved, solve_text
from uavdsl.results.solution import Solution, UavTrajectory, Visit
from uavdsl.verify import (
    MAX_VIOLATION_LINES,
    VerifyReport,
    arc_depth,
    arc_interior,
    segment_depth,
    segment_interior,
    verify_solution,
)

BASIC = """
name: verify-basic
time: {steps: 10, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [200, 200, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}
waypoints:
  - {id: W1, position: [60, 40, 5], score: 10}
  - {id: W2, position: [40, 80, 3], score: 5}
"""

AIRSPACE = """
name: verify-airspace
time: {steps: 10, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [200, 200, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}
waypoints:
  - {id: W1, position: [80, 20, 3], score: 10}
airspaces:
  inter_sample: true
  zones:
    - {id: A, box: {min: [45, 0, 0], max: [55, 35, 14]}}
"""

#: The box of AIRSPACE, for the geometric assertions.
BOX_MIN, BOX_MAX = (45.0, 0.0, 0.0), (55.0, 35.0, 14.0)


@pytest.fixture(scope="module")
def basic() -> Solved:
    solved = solve_text(BASIC)
    assert solved.solution.status == "optimal"
    return solved


@pytest.fixture(scope="module")
def airspace() -> Solved:
    solved = solve_text(AIRSPACE)
    assert solved.solution.status == "optimal"
    return solved


def _copy(solved: Solved) -> tuple[Solution, UavTrajectory]:
    sol = solved.solution.model_copy(deep=True)
    return sol, sol.uavs[0]


def _per_coarse(sol: Solution) -> int:
    return sol.time_grid.fine_steps + 1


def _airborne_fine(sol: Solution, traj: UavTrajectory) -> list[int]:
    """Fine steps strictly inside the flight (their coarse step and the next are airborne),
    that are not coarse steps themselves (so no visit sits there)."""
    p = _per_coarse(sol)
    n = len(traj.t) - 1
    return [
        t
        for t in range(1, n)
        if t % p != 0 and traj.airborne[t // p] == 1 and traj.airborne[(t + 1) // p] == 1
    ]


def _violated(report: VerifyReport) -> set[str]:
    return {v.check for v in report.violations}


def _with_section(text: str, section: str) -> LoadedMission:
    return load_mission_text(text + section)


# --- 1. an optimal solve passes ----------------------------------------------------------------


def test_optimal_solution_passes_every_check(basic: Solved) -> None:
    sol = basic.solution
    report = verify_solution(sol)
    assert report.ok, "\n".join(report.lines())
    assert report.violations == []
    n = sol.time_grid.steps * _per_coarse(sol)  # last fine index N
    traj = sol.uavs[0]
    assert len(traj.visits) >= 1  # the mission is only a test of visits if something is visited
    assert report.checks["motion"] == n
    assert report.checks["velocity"] == n
    assert report.checks["speed"] == n + 1
    assert report.checks["acceleration"] == n
    assert report.checks["fuel"] == 1 + n + (n + 1)  # start, balance rows, bounds
    assert report.checks["visits"] == len(traj.visits)
    assert report.checks["range"] == n + 1
    assert report.checks["objective"] == 5  # every term of (3) recomputed
    assert "airspaces" not in report.checks  # an inactive plugin checks nothing
    lines = report.lines()
    assert lines[-1] == f"verification passed: {sum(report.checks.values())} items checked"
    assert "motion: 20 checked, ok" in lines


def test_embedded_and_given_mission_agree(basic: Solved) -> None:
    embedded = verify_solution(basic.solution)
    given = verify_solution(basic.solution, basic.mission)
    assert embedded.checks == given.checks
    assert embedded.ok and given.ok


# --- 2. tampering is caught --------------------------------------------------------------------


def test_shifted_position_breaks_motion(basic: Solved) -> None:
    sol, traj = _copy(basic)
    t = _airborne_fine(sol, traj)[2]
    traj.x[t] += 1.0
    report = verify_solution(sol)
    assert _violated(report) == {"motion"}
    motion = report.of("motion")
    dt = sol.time_grid.dt_fine
    # the equation into t and the one out of t both break, by exactly the shift
    assert sorted(v.t for v in motion if v.t is not None) == pytest.approx([t * dt, (t + 1) * dt])
    assert [v.excess for v in motion] == pytest.approx([1.0, 1.0], abs=1e-6)
    assert all(v.uav == "UAV-1" for v in motion)


def test_overspeed_is_caught(basic: Solved) -> None:
    sol, traj = _copy(basic)
    vmax = basic.mission.uavs["UAV-1"].max_speed
    t = next(t for t in _airborne_fine(sol, traj) if math.hypot(traj.vx[t], traj.vy[t]) > 1)
    scale = 1.2 * vmax / math.hypot(traj.vx[t], traj.vy[t])
    traj.vx[t] *= scale
    traj.vy[t] *= scale
    report = verify_solution(sol)
    assert "speed" in _violated(report)
    over = [v for v in report.of("speed") if "v_max" in v.message]
    assert len(over) == 1
    assert over[0].excess == pytest.approx(0.2 * vmax, rel=1e-9)
    assert over[0].t == pytest.approx(t * sol.time_grid.dt_fine)
    assert over[0].line().startswith(f"UAV-1 t={t * sol.time_grid.dt_fine:.3f} h speed: |v| = ")
    # the band's speed is exceeded as well: its polygon radius is at most v̄
    assert any("speed of band" in v.message for v in report.of("band_speed"))


def test_excess_acceleration_is_caught(basic: Solved) -> None:
    sol, traj = _copy(basic)
    amax = basic.mission.uavs["UAV-1"].max_acceleration
    t = _airborne_fine(sol, traj)[0]
    traj.ax[t], traj.ay[t] = 2 * amax * 0.6, 2 * amax * 0.8
    report = verify_solution(sol)
    acc = report.of("acceleration")
    assert len(acc) == 1
    assert acc[0].excess == pytest.approx(amax, rel=1e-9)
    assert "(2.9) limit" in acc[0].message
    assert {"motion", "velocity"} <= _violated(report)  # the replay no longer matches either


def test_acceleration_on_the_ground_is_caught(basic: Solved) -> None:
    sol, traj = _copy(basic)
    p, n = _per_coarse(sol), len(traj.t) - 1

    def rolling(t: int) -> bool:  # the documented take-off-roll gate of the core
        return (t + 1) % p == 0 and traj.airborne[(t + 1) // p] == 1

    # the optimal solution does accelerate on the ground, on its take-off roll, and passes
    roll = [t for t in range(n) if traj.airborne[t // p] == 0 and rolling(t)]
    assert roll and math.hypot(traj.ax[roll[0]], traj.ay[roll[0]]) > 100.0
    assert verify_solution(sol).ok
    grounded = [t for t in range(n) if traj.airborne[t // p] == 0 and not rolling(t)]
    t = grounded[-1]  # on the ground after landing
    traj.ax[t] = 100.0
    report = verify_solution(sol)
    (bad,) = report.of("acceleration")
    assert "on the ground" in bad.message
    assert bad.excess == pytest.approx(100.0)


def test_second_flight_breaks_airborne_block(basic: Solved) -> None:
    sol, traj = _copy(basic)
    flying = [k for k, b in enumerate(traj.airborne) if b == 1]
    assert len(flying) >= 3
    k = flying[len(flying) // 2]
    traj.airborne[k] = 0
    report = verify_solution(sol)
    messages = [v.message for v in report.of("airborne")]
    assert any(f"gap at coarse step(s) {k}" in m for m in messages)
    assert "band set on the ground" in messages


def test_changed_fuel_breaks_balance(basic: Solved) -> None:
    sol, traj = _copy(basic)
    t = _airborne_fine(sol, traj)[1]
    traj.fuel[t] -= 10.0
    report = verify_solution(sol)
    assert _violated(report) == {"fuel", "objective"}  # the fuel term is recomputed too
    assert [v.excess for v in report.of("fuel")] == pytest.approx([10.0, 10.0], abs=1e-6)


def test_fuel_start_must_be_full(basic: Solved) -> None:
    sol, traj = _copy(basic)
    traj.fuel = [f - 5.0 for f in traj.fuel]  # balance intact, start not full
    report = verify_solution(sol)
    assert [v.message.split(",")[0] for v in report.of("fuel")] == ["fuel 1995 kg at the start"]


def test_moved_waypoint_breaks_visit(basic: Solved) -> None:
    sol, _ = _copy(basic)
    moved = load_mission_text(BASIC.replace("[60, 40, 5]", "[160, 40, 5]"))
    report = verify_solution(sol, moved)
    assert _violated(report) == {"visits"}
    (far,) = [v for v in report.of("visits") if "radius" in v.message]
    assert far.message.startswith("W1: distance ")
    assert far.excess > 80.0  # moved by 100 km, was within 10 km
    assert any("reported distance" in v.message for v in report.of("visits"))


def test_double_and_unknown_visits(basic: Solved) -> None:
    sol, traj = _copy(basic)
    first = traj.visits[0]
    traj.visits.append(first.model_copy())
    traj.visits.append(
        Visit(waypoint="nowhere", step=first.step, time=first.time, distance=0.0, score=1.0)
    )
    report = verify_solution(sol)
    messages = [v.message for v in report.of("visits")]
    assert f"{first.waypoint} visited 2 times (by UAV-1, UAV-1)" in messages
    assert "waypoint 'nowhere' does not exist" in messages


def test_visit_outside_window(basic: Solved) -> None:
    sol, traj = _copy(basic)
    v = traj.visits[0]
    window = f"window: [{v.time + 0.15:.2f}, 1.0]"
    text = BASIC.replace(
        f"{{id: {v.waypoint}, position:", f"{{id: {v.waypoint}, {window}, position:"
    )
    report = verify_solution(sol, load_mission_text(text))
    assert _violated(report) == {"visits"}
    assert "outside its window" in report.of("visits")[0].message


def test_start_end_and_area(basic: Solved) -> None:
    sol, traj = _copy(basic)
    traj.x[0] = -0.5
    report = verify_solution(sol)
    assert {"start_end", "area", "motion"} <= _violated(report)
    (start,) = report.of("start_end")
    assert start.excess == pytest.approx(20.5)


def test_altitude_band_and_ground(basic: Solved) -> None:
    sol, traj = _copy(basic)
    p = _per_coarse(sol)
    t = _airborne_fine(sol, traj)[0]
    band = traj.band[t // p]
    assert band is not None
    params = basic.mission.uavs["UAV-1"]
    i = params.band_names.index(band.altitude)
    traj.z[t] = params.band_ceilings[i] + 0.5
    traj.z[-1] = 0.25  # on the ground at the end
    report = verify_solution(sol)
    assert [round(v.excess, 9) for v in report.of("altitude")] == [0.5]
    (ground,) = [v for v in report.of("ground") if "z = " in v.message]
    assert ground.excess == pytest.approx(0.25)


def test_climb_rate_limit(basic: Solved) -> None:
    sol, traj = _copy(basic)
    top = basic.mission.uavs["UAV-1"].max_climb_rate
    traj.climb[4] = top + 3.0
    traj.descent[5] = -1.0
    report = verify_solution(sol)
    assert sorted(v.excess for v in report.of("climb")) == pytest.approx([1.0, 3.0])


def test_a_series_of_an_inactive_plugin_is_refused(basic: Solved) -> None:
    """The motion replays the wind the mission defines, never a drift series of the file: a
    made-up ``wind.drift_x`` in a calm mission is a format violation, not a gust."""
    sol, traj = _copy(basic)
    n = len(traj.t) - 1
    drift = [0.0] * (n + 1)
    drift[_airborne_fine(sol, traj)[0]] = 40.0
    traj.series["wind.drift_x"] = drift
    report = verify_solution(sol)
    assert _violated(report) == {"format"}
    assert "wind.drift_x" in report.of("format")[0].message
    assert report.checks.get("motion", 0) == 0  # that UAV is not replayed


def test_range_limit(basic: Solved) -> None:
    far = max(
        math.hypot(x - 20.0, y - 20.0)
        for x, y in zip(basic.solution.uavs[0].x, basic.solution.uavs[0].y, strict=True)
    )
    tight = _with_section(BASIC, f"operating_range: {{range: {far - 1.0:.6f}}}\n")
    report = verify_solution(basic.solution, tight)
    assert _violated(report) == {"range"}
    assert max(v.excess for v in report.of("range")) == pytest.approx(1.0, abs=1e-5)


def test_grid_mismatch_is_a_format_violation(basic: Solved) -> None:
    other = load_mission_text(BASIC.replace("steps: 10", "steps: 11"))
    report = verify_solution(basic.solution, other)
    assert _violated(report) == {"format"}
    assert "motion" not in report.checks


def test_no_trajectory_fails(basic: Solved) -> None:
    sol, _ = _copy(basic)
    sol.uavs = []
    sol.status = "infeasible"
    report = verify_solution(sol)
    assert not report.ok
    assert "no trajectories to verify (status infeasible)" in report.violations[0].message


def test_report_lines_are_capped(basic: Solved) -> None:
    sol, traj = _copy(basic)
    traj.fuel = [f + 3000.0 for f in traj.fuel]  # every point above the tank
    traj.x = [x + 500.0 for x in traj.x]  # every point outside the area and the range
    report = verify_solution(sol)
    n = len(report.violations)
    assert n > MAX_VIOLATION_LINES
    lines = report.lines()
    assert len(lines) == MAX_VIOLATION_LINES + 1 + len(report.checks) + 1
    assert lines[MAX_VIOLATION_LINES] == f"… {n - MAX_VIOLATION_LINES} more"
    assert lines[-1] == f"verification FAILED: {n} violations"
    fuel = len(report.of("fuel"))
    assert fuel == len(traj.fuel) + 1  # every bound and the start
    assert any(
        line.startswith(f"fuel: {report.checks['fuel']} checked, {fuel} violations")
        for line in lines
    )
    assert "motion: 20 checked, ok" in lines  # a rigid shift keeps the dynamics


# --- 3. airspaces ------------------------------------------------------------------------------


def test_airspace_solution_passes(airspace: Solved) -> None:
    sol = airspace.solution
    report = verify_solution(sol)
    assert report.ok, "\n".join(report.lines())
    n = sol.time_grid.steps * _per_coarse(sol)
    assert report.checks["airspaces"] == n + 1
    assert report.checks["airspace_segments"] == n
    assert report.checks["airspace_arcs"] == n
    assert len(sol.uavs[0].visits) == 1  # it did fly round the box to the waypoint
    assert report.skipped["airspace_margin"] == "no margin configured"


def test_point_inside_airspace_is_caught(airspace: Solved) -> None:
    sol, traj = _copy(airspace)
    t = _airborne_fine(sol, traj)[3]
    traj.x[t], traj.y[t], traj.z[t] = 50.0, 17.5, 7.0  # the box's centre: 5 km from every side
    report = verify_solution(sol)
    (inside,) = report.of("airspaces")
    assert inside.excess == pytest.approx(5.0)
    assert "inside airspace A" in inside.message
    assert "airspace_segments" in _violated(report)


def _box_depth(p: tuple[float, float, float]) -> float:
    """Signed depth of the AIRSPACE box: the largest amount by which ``p`` is beyond a face."""
    return max(max(lo - c, c - hi) for c, lo, hi in zip(p, BOX_MIN, BOX_MAX, strict=True))


def test_margin_violation(airspace: Solved) -> None:
    sol = airspace.solution
    traj = sol.uavs[0]
    gap = min(_box_depth(p) for p in zip(traj.x, traj.y, traj.z, strict=True))
    assert gap > -1e-6  # outside the box itself
    margin = round(gap + 1.0, 6)  # 1 km more than the closest approach
    text = AIRSPACE.replace("inter_sample: true", f"inter_sample: true\n  margin: {margin}")
    report = verify_solution(sol, load_mission_text(text))
    assert _violated(report) == {"airspace_margin"}
    worst = max(v.excess for v in report.of("airspace_margin"))
    assert worst == pytest.approx(margin - gap, abs=1e-6)
    assert report.checks["airspace_margin"] == len(traj.t)


def _zone_between_samples(sol: Solution) -> tuple[int, str]:
    """A small box around the midpoint of one flown segment that contains neither end."""
    traj = sol.uavs[0]
    t = _airborne_fine(sol, traj)[1]
    a = (traj.x[t], traj.y[t], traj.z[t])
    b = (traj.x[t + 1], traj.y[t + 1], traj.z[t + 1])
    assert math.dist(a, b) > 4.0
    mid = [(p + q) / 2 for p, q in zip(a, b, strict=True)]
    lo = [round(c - 1.0, 6) for c in mid]
    hi = [round(c + 1.0, 6) for c in mid]
    return t, f"{{id: Z, box: {{min: {lo}, max: {hi}}}}}"


def test_segment_through_airspace_between_samples(basic: Solved) -> None:
    t, zone = _zone_between_samples(basic.solution)
    section = f"airspaces:\n  inter_sample: true\n  zones:\n    - {zone}\n"
    report = verify_solution(basic.solution, _with_section(BASIC, section))
    # no sample lies inside; the chord does, and so does the flown arc (a small bulge)
    assert _violated(report) == {"airspace_segments", "airspace_arcs"}
    (seg,) = report.of("airspace_segments")
    assert seg.t == pytest.approx(t * basic.solution.time_grid.dt_fine)
    assert seg.excess == pytest.approx(1.0, abs=1e-6)  # through the centre of a 2 km box
    assert report.checks["airspaces"] == len(basic.solution.uavs[0].t)

    paper = f"airspaces:\n  inter_sample: false\n  zones:\n    - {zone}\n"
    report = verify_solution(basic.solution, _with_section(BASIC, paper))
    (seg,) = report.of("airspace_segments")  # the verifier trusts no formulation
    assert "inter_sample is off" in seg.message


UNIT_BOX = [
    ((1.0, 0.0, 0.0), 1.0),
    ((-1.0, 0.0, 0.0), 0.0),
    ((0.0, 1.0, 0.0), 1.0),
    ((0.0, -1.0, 0.0), 0.0),
    ((0.0, 0.0, 1.0), 1.0),
    ((0.0, 0.0, -1.0), 0.0),
]


def test_segment_cutting_a_corner_is_flagged() -> None:
    p0, p1 = (0.4, -0.5, 0.5), (1.5, 0.6, 0.5)  # both outside; the line y = x − 0.9 cuts (1, 0)
    assert min(_depth(p0), _depth(p1)) > 0
    interval = segment_interior(UNIT_BOX, p0, p1)
    assert interval is not None
    lo, hi = interval
    # inside for x in (0.9, 1): s = (x − 0.4)/1.1
    assert lo == pytest.approx(0.5 / 1.1)
    assert hi == pytest.approx(0.6 / 1.1)
    assert segment_depth(UNIT_BOX, p0, p1) == pytest.approx(-0.05)
    # still flagged with the verifier's grazing tolerance, no longer when shrunk past its depth
    assert segment_interior(UNIT_BOX, p0, p1, shrink=1e-6) is not None
    assert segment_interior(UNIT_BOX, p0, p1, shrink=0.06) is None


def test_segment_passing_outside_is_not_flagged() -> None:
    p0, p1 = (0.6, -0.5, 0.5), (1.5, 0.4, 0.5)  # the line y = x − 1.1 misses the corner
    assert segment_interior(UNIT_BOX, p0, p1) is None
    assert segment_depth(UNIT_BOX, p0, p1) > 0
    # along a face: touching is not entering
    assert segment_interior(UNIT_BOX, (-0.5, 0.0, 0.5), (1.5, 0.0, 0.5)) is None
    assert segment_depth(UNIT_BOX, (-0.5, 0.0, 0.5), (1.5, 0.0, 0.5)) == pytest.approx(0.0)
    # through the vertex (1, 0, z) exactly: a single point, no interior
    assert segment_interior(UNIT_BOX, (0.5, -0.5, 0.5), (1.5, 0.5, 0.5)) is None


def test_segment_inside_and_degenerate() -> None:
    assert segment_interior(UNIT_BOX, (0.2, 0.2, 0.2), (0.8, 0.8, 0.8)) == (0.0, 1.0)
    assert segment_interior(UNIT_BOX, (0.5, 0.5, 0.5), (0.5, 0.5, 0.5)) == (0.0, 1.0)
    assert segment_interior(UNIT_BOX, (2.0, 0.5, 0.5), (2.0, 0.5, 0.5)) is None
    assert segment_depth(UNIT_BOX, (0.5, 0.5, 0.5), (0.5, 0.5, 0.5)) == pytest.approx(-0.5)


def _depth(p: tuple[float, float, float]) -> float:
    from uavdsl.mission.shapes import signed_depth

    return signed_depth(UNIT_BOX, p)


# --- 4. the flown arc --------------------------------------------------------------------------


def test_arc_bulging_into_a_box_is_flagged_though_its_chord_is_outside() -> None:
    """The parabola from (−0.5, 0.5) to (1.5, 0.5) at z = 0.5 along y = 0.5 − ... with its
    control point at (0.5, 1.6): the chord y = 0.5... lies inside; shift it out and bulge in."""
    p0, p2 = (-0.5, 1.2, 0.5), (1.5, 1.2, 0.5)  # chord at y = 1.2: outside the unit box
    assert segment_interior(UNIT_BOX, p0, p2) is None
    p1 = (0.5, 0.2, 0.5)  # velocity pointing into the box: the arc dips to y = 0.7 at s = 1/2
    interval = arc_interior(UNIT_BOX, p0, p1, p2)
    assert interval is not None
    lo, hi = interval
    # y(s) = 1.2 − 2 s (1 − s) → y < 1 for s(1−s) > 0.1, x(s) = −0.5 + 2 s in (0, 1) for s in (¼, ¾)
    inner = (1 - math.sqrt(1 - 0.4)) / 2
    assert lo == pytest.approx(max(0.25, inner))
    assert hi == pytest.approx(min(0.75, 1 - inner))
    assert arc_depth(UNIT_BOX, p0, p1, p2, interval) == pytest.approx(0.3, abs=1e-3)
    # the same arc bulging away, and a straight "arc" (control point on the chord), stay out
    assert arc_interior(UNIT_BOX, p0, (0.5, 2.2, 0.5), p2) is None
    assert arc_interior(UNIT_BOX, p0, (0.5, 1.2, 0.5), p2) is None
