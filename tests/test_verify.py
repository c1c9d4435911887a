"""Tests of :mod:`uavdsl.verify`: optimal solves pass, tampered solutions are caught.

Two small missions are solved once each (module-scoped fixtures); every tampering test works on
a deep copy and asserts which check fires and by how much, so a verifier that accepts anything
(or rejects everything) fails here.
"""

from __future__ import annotations

import csv
import io
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from uavdsl.cli import app
from uavdsl.cli.support import EXIT_INVALID, EXIT_SOLVER_ERROR
from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.loaded import LoadedMission
from uavdsl.pipeline import Solved, solve_text
from uavdsl.results.files import solution_json, trajectory_csv
from uavdsl.results.report import MAX_VIOLATION_LINES, VerifyReport
from uavdsl.results.solution import Solution, UavTrajectory, Visit
from uavdsl.verify import (
    arc_depth,
    arc_interior,
    segment_depth,
    segment_interior,
    verify_result,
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

#: A waypoint on the start (window from 0 h): the UAV stands on it before take-off.
HOME = """
name: verify-home
time: {steps: 6, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [200, 200, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}
waypoints:
  - {id: home, position: [20, 20, 0], score: 5, window: [0, 0.3]}
  - {id: W1, position: [60, 40, 5], score: 10}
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
    """A small box around the midpoint of one flown segment that contains neither end: the
    segment of least acceleration, so the flown arc (bulging ``|a| Δt_f² / 8`` from the chord)
    passes through the box too."""
    traj = sol.uavs[0]
    dt = sol.time_grid.dt_fine

    def length(t: int) -> float:
        return math.dist(
            (traj.x[t], traj.y[t], traj.z[t]), (traj.x[t + 1], traj.y[t + 1], traj.z[t + 1])
        )

    steps = [t for t in _airborne_fine(sol, traj) if length(t) > 4.0]
    t = min(steps, key=lambda t: math.hypot(traj.ax[t], traj.ay[t]))
    assert math.hypot(traj.ax[t], traj.ay[t]) * dt * dt / 8 < 0.5  # the arc stays in the box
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


# --- 5. a visit is airborne ----------------------------------------------------------------------


@pytest.fixture(scope="module")
def home() -> Solved:
    solved = solve_text(HOME)
    assert solved.solution.status == "optimal"
    return solved


@pytest.mark.parametrize("formulation", ["strong", "paper"])
def test_a_waypoint_at_the_start_is_visited_in_the_air(home: Solved, formulation: str) -> None:
    """Before ``core.visit_in_flight`` the solve scored ``home`` at 0 h, still on the ground."""
    solved = home if formulation == "strong" else solve_text(HOME + "formulation: paper\n")
    sol = solved.solution
    (traj,) = sol.uavs
    assert sol.status == "optimal"
    visits = {v.waypoint: v for v in traj.visits}
    assert set(visits) == {"home", "W1"}  # both scored: home from the air
    assert visits["home"].step >= 1
    assert all(traj.airborne[v.step] == 1 for v in traj.visits)
    assert sol.objective_terms["core.objective.score"] == pytest.approx(15.0)
    assert verify_solution(sol).ok


def test_a_waypoint_seen_only_from_the_ground_is_not_visited() -> None:
    """A window that closes before the UAV can be airborne (only step 0): no visit, no score."""
    sol = solve_text(HOME.replace("window: [0, 0.3]", "window: [0, 0.05]")).solution
    assert sol.status == "optimal"
    assert [v.waypoint for v in sol.uavs[0].visits] == ["W1"]
    assert sol.objective_terms["core.objective.score"] == pytest.approx(10.0)


def test_the_model_ties_every_visit_to_its_airborne_flag(home: Solved) -> None:
    core = home.built.model.core
    keys = list(core.d)
    assert ("UAV-1", "home", 0) in keys  # the window and the reach box allow it: the row decides
    # Only a waypoint whose sensor ball holds the start or the end can be seen from the ground;
    # W1 is far from both, and (2.13) alone keeps a grounded UAV from it.
    assert sorted(core.visit_in_flight) == sorted(k for k in keys if k[1] == "home")
    assert any(k[1] == "W1" for k in keys)
    row = core.visit_in_flight["UAV-1", "home", 0]
    assert row.upper == 0 and row.lower is None
    assert str(row.body) == "core.d[UAV-1,home,0] - core.b[UAV-1,0]"


def test_a_grounded_visit_is_caught(home: Solved) -> None:
    sol, traj = _copy(home)
    visit = next(v for v in traj.visits if v.waypoint == "home")
    visit.step, visit.time = 0, 0.0
    visit.distance = math.dist((traj.x[0], traj.y[0], traj.z[0]), (20.0, 20.0, 0.0))
    report = verify_solution(sol)
    (found,) = report.violations
    assert (found.check, found.uav, found.t, found.excess) == ("visits", "UAV-1", 0.0, 1.0)
    assert found.message == "home: visited on the ground (airborne flag 0 at step 0, z = 0 km)"
    assert found.line().startswith("UAV-1 t=0.000 h visits: home: visited on the ground")


def test_a_visit_after_landing_is_caught(home: Solved) -> None:
    sol, traj = _copy(home)
    landed = next(
        k for k in range(1, len(traj.airborne)) if traj.airborne[k - 1] > traj.airborne[k]
    )
    per = _per_coarse(sol)
    visit = next(v for v in traj.visits if v.waypoint == "home")
    t = landed * per
    visit.step, visit.time = landed, sol.time_grid.coarse_t[landed]
    visit.distance = math.dist((traj.x[t], traj.y[t], traj.z[t]), (20.0, 20.0, 0.0))
    wide = load_mission_text(HOME.replace("window: [0, 0.3]", "window: [0, 0.6]"))
    grounded = [v for v in verify_solution(sol, wide).of("visits") if "on the ground" in v.message]
    assert [(v.uav, v.t) for v in grounded] == [("UAV-1", pytest.approx(landed * 0.1))]


# --- 6. the table beside the solution ------------------------------------------------------------


def _folder(solved: Solved, where: Path, table: str | None = None) -> Path:
    """A result folder as ``uavdsl solve`` writes it (``table``: another trajectory.csv)."""
    where.mkdir(parents=True, exist_ok=True)
    sol = solved.solution
    (where / "solution.json").write_text(solution_json(sol), encoding="utf-8")
    text = trajectory_csv(sol) if table is None else table
    (where / "trajectory.csv").write_text(text, encoding="utf-8")
    return where


def _table(sol: Solution) -> list[list[str]]:
    return list(csv.reader(io.StringIO(trajectory_csv(sol), newline="")))


def _text(rows: list[list[str]]) -> str:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerows(rows)
    return buf.getvalue()


def test_a_folder_has_its_table_checked(basic: Solved, tmp_path: Path) -> None:
    folder = _folder(basic, tmp_path / "out")
    report = verify_result(folder)
    assert report.ok, "\n".join(report.lines())
    assert report.checks["trajectory.csv"] == len(basic.solution.uavs[0].t)
    (folder / "trajectory.csv").unlink()
    report = verify_result(folder)
    assert report.ok
    assert report.skipped["trajectory.csv"] == "the folder holds none"
    assert "trajectory.csv" not in report.checks


def test_edited_cells_are_named_by_uav_time_column_and_amount(
    basic: Solved, tmp_path: Path
) -> None:
    sol = basic.solution
    rows = _table(sol)
    header = rows[0]
    p = _per_coarse(sol)
    t = _airborne_fine(sol, sol.uavs[0])[1]
    band = rows[1 + t][header.index("altitude_band")]
    rows[1 + t][header.index("altitude_band")] = "band-9"
    rows[1 + t + 1][header.index("fuel_kg")] = repr(
        float(rows[1 + t + 1][header.index("fuel_kg")]) - 7.5
    )
    rows[1 + t + 2][header.index("vx_kmh")] = "fast"
    report = verify_result(_folder(basic, tmp_path / "out", _text(rows)))
    found = {v.message.split(" ")[0]: v for v in report.of("trajectory.csv")}
    assert set(found) == {"altitude_band", "fuel_kg", "vx_kmh"}
    assert len(report.violations) == 3
    assert found["altitude_band"].message.startswith(
        f"altitude_band is 'band-9', solution.json gives {band!r}"
    )
    assert (found["altitude_band"].t, found["altitude_band"].excess) == (sol.uavs[0].t[t], 1.0)
    assert found["fuel_kg"].t == sol.uavs[0].t[t + 1]
    assert found["fuel_kg"].excess == pytest.approx(7.5)
    assert found["vx_kmh"].message.startswith("vx_kmh is 'fast', solution.json gives ")
    assert all(v.uav == "UAV-1" for v in found.values())
    assert t // p >= 1  # a band of a flight, not the ground's empty cell


def test_a_changed_header_or_foreign_rows_are_caught(basic: Solved, tmp_path: Path) -> None:
    sol = basic.solution
    rows = _table(sol)
    rows[0][rows[0].index("z_km")] = "z_m"
    report = verify_result(_folder(basic, tmp_path / "renamed", _text(rows)))
    (found,) = report.violations
    assert (
        found.message
        == "header differs from the writer's (missing z_km; not written by uavdsl: z_m)"
    )
    assert (found.uav, found.t, found.excess) == (None, None, 2.0)

    rows = _table(sol)
    rows[3] = rows[3][:-1]  # a cell short
    rows.append(["UAV-9", *rows[1][1:]])  # a UAV the solution does not have
    rows[5][1] = repr(float(rows[5][1]) + 0.013)  # a time on no fine step
    report = verify_result(_folder(basic, tmp_path / "rows", _text(rows)))
    lines = [v.line() for v in report.violations]
    n = len(sol.uavs[0].t)
    times = sol.uavs[0].t
    assert lines == [
        f"trajectory.csv: {n + 1} data rows, solution.json gives {n} "
        "(one per UAV and fine step) (+1)",
        f"UAV-1 t={times[2]:.3f} h trajectory.csv: line 4 has {len(rows[0]) - 1} cells, the header "
        f"{len(rows[0])} (+1)",
        f"UAV-9 trajectory.csv: line {n + 2}: a row solution.json does not have (+1)",
        f"UAV-1 t={times[4]:.3f} h trajectory.csv: t_h is {rows[5][1]!r}, solution.json gives "
        f"{times[4]!r} (differs on 1 of {n} rows of UAV-1) (+0.013)",
    ]


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs named pipes")
@pytest.mark.parametrize("kind", ["fifo", "device"])
def test_a_table_that_is_no_regular_file_is_refused_without_blocking(
    basic: Solved, tmp_path: Path, kind: str
) -> None:
    folder = _folder(basic, tmp_path / "out")
    (folder / "trajectory.csv").unlink()
    if kind == "fifo":
        target = tmp_path / "pipe"
        os.mkfifo(target)  # no writer: a blocking open would hang
        what = "a named pipe (FIFO)"
    else:
        target = Path("/dev/zero")  # never ends
        what = "a character device"
    (folder / "trajectory.csv").symlink_to(target)
    uavdsl = Path(sys.executable).with_name("uavdsl")
    proc = subprocess.run(  # a subprocess: a read that blocked would hang the test run
        [str(uavdsl), "verify", str(folder)], capture_output=True, text=True, timeout=120
    )
    assert proc.returncode == EXIT_INVALID, proc.stdout + proc.stderr
    assert proc.stderr.startswith(
        f"error: {folder / 'trajectory.csv'} is not a regular file (is {what}, not the "
        "trajectory table of this solution"
    ), proc.stderr
    assert "Traceback" not in proc.stderr


def test_a_table_far_larger_than_the_solution_is_refused(basic: Solved, tmp_path: Path) -> None:
    table = trajectory_csv(basic.solution)
    cap = 2 * len(table.encode()) + 64 * 1024
    folder = _folder(basic, tmp_path / "out", table + "\n" * cap)
    result = CliRunner().invoke(app, ["verify", str(folder)])
    assert result.exit_code == EXIT_INVALID, result.output
    assert f"trajectory.csv is larger than {cap} bytes" in result.stderr
    folder = _folder(basic, tmp_path / "fits", table + "\n" * (cap - len(table.encode())))
    result = CliRunner().invoke(app, ["verify", str(folder)])
    assert result.exit_code == EXIT_SOLVER_ERROR, result.output  # read, and found wanting
    assert "error:" not in result.stderr
    assert "trajectory.csv: line " in result.stdout  # the blank lines are rows of nothing


# --- 7. the requested gap -------------------------------------------------------------------------


def test_the_solution_records_the_gap_it_was_asked_for(basic: Solved) -> None:
    from uavdsl.pipeline import settings_for
    from uavdsl.solver.extract import requested_gap

    rg = basic.solution.requested_gap
    assert rg is not None
    assert (rg.relative, rg.absolute, rg.source) == (1e-4, 1e-6, "mission")
    assert basic.solution.version == 2
    asked = load_mission_text(BASIC + "solver: {gap: 0.002, options: {mip_abs_gap: 0.5}}\n")
    own = requested_gap(asked, settings_for(asked))
    assert (own.relative, own.absolute, own.source) == (0.002, 0.5, "mission")
    flag = requested_gap(asked, settings_for(asked, gap=0.01))  # `uavdsl solve --gap 0.01`
    assert (flag.relative, flag.absolute, flag.source) == (0.01, 0.5, "override")


def test_an_optimal_beyond_the_missions_gap_is_caught(basic: Solved) -> None:
    """Whatever the file records as requested: with ``source: mission`` the mission decides."""
    sol, _ = _copy(basic)
    assert sol.objective is not None and sol.requested_gap is not None
    sol.bound = sol.objective * 1.003
    sol.gap = 0.003
    report = verify_solution(sol)
    (found,) = report.violations
    assert found.message == (
        "status optimal with gap 0.003 above the mission's requested gap 0.0001 (absolute 1e-06)"
    )
    assert found.excess == pytest.approx(0.0029)
    sol.requested_gap.relative = 0.01
    sol.solver["gap"] = 0.01
    messages = [v.message for v in verify_solution(sol).of("summary")]
    assert messages == [
        "requested gap 0.01 (absolute 1e-06) is not the 0.0001 (absolute 1e-06) that the "
        "mission's solver section asks for",
        "status optimal with gap 0.003 above the mission's requested gap 0.0001 (absolute 1e-06)",
    ]
    sol.status = "feasible"  # no claim of optimality: only the record is wrong
    assert [v.message for v in verify_solution(sol).of("summary")] == messages[:1]


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs named pipes")
def test_a_table_is_not_compared_with_a_solution_that_cannot_have_one(
    basic: Solved, tmp_path: Path
) -> None:
    """Series of other lengths than the times (a hostile solution.json): the format check fails
    the file, and the table, which no writer could have made of it, is not even read."""
    sol, traj = _copy(basic)
    traj.band.pop()
    folder = tmp_path / "out"
    folder.mkdir()
    (folder / "solution.json").write_text(solution_json(sol), encoding="utf-8")
    os.mkfifo(folder / "trajectory.csv")  # reading it would be an error (exit 2): not touched
    report = verify_result(folder)
    assert report.skipped["trajectory.csv"] == (
        "not compared: the series band of UAV-1 do not fit its 21 times"
    )
    assert [v.check for v in report.violations] == ["format"]
