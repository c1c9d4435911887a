"""Time-varying restricted airspaces, (11) with ``c_{q,i}(⌊t⌋)``: ``active`` windows and moving
shapes. Every check recomputes from the solution's positions and the shapes' own half-spaces."""

from __future__ import annotations

import itertools

import pytest

from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.problems import MissionError, format_path
from uavdsl.mission.shapes import HalfSpace3, ShapeSpec, halfspaces_at_step, halfspaces_per_step
from uavdsl.pipeline import solve_loaded
from uavdsl.results.solution import UavTrajectory
from uavdsl.timegrid import TimeGrid
from uavdsl.verify import segment_interior, verify_solution

WALL = """
name: wall-in-time
time: {steps: 8, dt: 0.1, fine_steps: 0}
area: {min: [0, 0, 0], max: [200, 200, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 50, 0], end: [100, 50, 0]}
airspaces:
  zones:
    - {id: wall, box: {min: [55, 0, 0], max: [60, 100, 14]}EXTRA}
"""


def wall(extra: str) -> str:
    return WALL.replace("EXTRA", f", {extra}" if extra else "")


def _steps(text: str) -> tuple[list[list[HalfSpace3] | None], TimeGrid]:
    mission = load_mission_text(text)
    return halfspaces_per_step(mission.config("airspaces").zones[0], mission.grid), mission.grid


def _violations(tr: UavTrajectory, steps: list[list[HalfSpace3] | None], grid: TimeGrid) -> int:
    """Fine points inside the airspace of their coarse step, and segments [t, t+1] through the
    airspace of step ⌊t⌋ (inter_sample holds both ends of a step's last segment to it)."""
    pts = list(zip(tr.x, tr.y, tr.z, strict=True))
    bad = 0
    for t, p in enumerate(pts):
        hs = steps[grid.coarse(t)]
        bad += hs is not None and max(sum(n[a] * p[a] for a in range(3)) - o for n, o in hs) < -1e-6
    for t, (a, b) in enumerate(itertools.pairwise(pts)):
        hs = steps[grid.coarse(t)]
        bad += hs is not None and segment_interior(hs, a, b, 1e-6) is not None
    return bad


def _crossing_step(tr: UavTrajectory) -> int:
    """The fine step t whose segment [t, t+1] passes the wall's x range [55, 60]."""
    return next(t for t in range(len(tr.x) - 1) if tr.x[t] < 60 and tr.x[t + 1] > 55)


def _solve(text: str) -> UavTrajectory:
    mission = load_mission_text(text)
    solved = solve_loaded(mission)
    assert solved.solution.status == "optimal"
    report = verify_solution(solved.solution, mission)
    assert report.ok, "\n".join(report.lines())
    return solved.solution.uavs[0]


def test_halfspaces_per_coarse_step() -> None:
    """``active`` is sampled at kΔt with from ≤ kΔt < to; ``velocity`` shifts every offset."""
    grid = TimeGrid(steps=8, dt=0.1, fine_steps=1)
    shape = ShapeSpec.model_validate(
        {"box": {"min": [0, 0, 0], "max": [10, 10, 5]}, "active": [0.2, 0.5]}
    )
    assert [halfspaces_at_step(shape, grid, k) is not None for k in grid.K] == [
        False,
        False,
        True,
        True,
        True,
        False,  # the step starting at 0.5 h has no airspace any more
        False,
        False,
        False,
    ]
    moving = ShapeSpec.model_validate(
        {"box": {"min": [0, 0, 0], "max": [10, 10, 5]}, "velocity": ["100 km/h", 0, 0]}
    )
    hs = halfspaces_at_step(moving, grid, 3)
    assert hs is not None
    assert hs[0] == ((1.0, 0.0, 0.0), pytest.approx(40.0))  # x ≤ 10 + 100 · 0.3
    assert hs[1] == ((-1.0, 0.0, 0.0), pytest.approx(-30.0))  # x ≥ 0 + 100 · 0.3
    assert hs[2:] == moving.halfspaces_list()[2:]
    assert not ShapeSpec.model_validate({"box": {"min": [0, 0, 0], "max": [1, 1, 1]}}).varies


def test_blocked_while_active_free_after() -> None:
    """The wall exists during [0, 0.5] h: no point or segment is inside it then, so the UAV
    crosses x ∈ [55, 60] only once it is gone (or rounds it). Active during [0.6, 0.8] h only,
    the same mission flies straight through the wall's place before it appears."""
    early = wall("active: [0, 0.5]")
    steps, grid = _steps(early)
    tr = _solve(early)
    assert _violations(tr, steps, grid) == 0
    crossing = _crossing_step(tr)
    goes_round = max(tr.y) >= 100 - 1e-6
    assert goes_round or grid.coarse(crossing) >= 5  # k = 5 (t = 0.5 h) has no wall any more
    if not goes_round:  # the crossing segment does pass through the wall's (former) place
        assert segment_interior(steps[0] or [], *_points(tr, crossing), 1e-6) is not None

    late = wall("active: [0.6, 0.8]")
    steps, grid = _steps(late)
    tr = _solve(late)
    assert _violations(tr, steps, grid) == 0
    assert max(tr.y) < 100  # no detour: straight through while the wall does not exist
    crossing = _crossing_step(tr)
    assert grid.coarse(crossing) < 6
    always = _steps(wall(""))[0][0] or []
    assert segment_interior(always, *_points(tr, crossing), 1e-6) is not None
    # The verifier uses the step's shape: the same trajectory fails against a permanent wall.
    solved = solve_loaded(load_mission_text(late))
    report = verify_solution(solved.solution, load_mission_text(wall("")))
    assert "airspace_segments" in {v.check for v in report.violations}


def _points(tr: UavTrajectory, t: int) -> tuple[tuple[float, ...], tuple[float, ...]]:
    return (tr.x[t], tr.y[t], tr.z[t]), (tr.x[t + 1], tr.y[t + 1], tr.z[t + 1])


def test_moving_airspace_opens_a_gap() -> None:
    """A wall sliding south at 200 km/h uncovers y = 50 at t = 0.25 h: the UAV crosses behind it
    instead of rounding its northern end (which a static wall forces, see test_core), and stays
    outside the wall where it is on every step."""
    text = wall("velocity: [0, -200 km/h, 0]")
    steps, grid = _steps(text)
    tr = _solve(text)
    assert _violations(tr, steps, grid) == 0
    assert max(tr.y) < 100 - 1e-6
    crossing = _crossing_step(tr)
    wall_top = 100 - 200 * grid.coarse_time(grid.coarse(crossing))
    assert min(tr.y[crossing], tr.y[crossing + 1]) >= wall_top - 1e-6


@pytest.mark.parametrize(
    ("extra", "path", "message"),
    [
        ("active: [0.5, 0.2]", "airspaces.zones[0]", "needs from < to"),
        ("active: [0.1]", "airspaces.zones[0].active", "expected 2 values"),
        ("velocity: [1, 2]", "airspaces.zones[0].velocity", "expected 3 values"),
        ("velocity: [1 m, 0, 0]", "airspaces.zones[0].velocity[0]", "expected a speed"),
    ],
)
def test_time_fields_are_validated(extra: str, path: str, message: str) -> None:
    with pytest.raises(MissionError) as exc:
        load_mission_text(wall(extra))
    found = [(format_path(p.path), p.message) for p in exc.value.problems]
    assert any(p == path and message in m for p, m in found), found


def test_endpoint_checks_look_at_the_step_they_are_on() -> None:
    """An airborne start inside an airspace that only appears later is fine (the UAV leaves
    first), inside one active at t = 0 it is not; on the ground right under an airspace the UAV
    may wait for it to go, unless it never goes."""
    over = WALL.replace(
        "[55, 0, 0], max: [60, 100, 14]}EXTRA", "[0, 0, 0], max: [30, 100, 14]}EXTRA"
    )
    airborne = over.replace("start: [20, 50, 0]", "start: [20, 50, 1]")
    load_mission_text(airborne.replace("EXTRA", ", active: [0.3, 0.8]"))
    waits = load_mission_text(over.replace("EXTRA", ", active: [0, 0.3]"))
    (warned,) = waits.warnings  # covered on the first step: it cannot take off at once
    assert format_path(warned.path) == "uavs[0].start"
    assert "airspace wall covers the ground start" in warned.message
    assert "cannot take off before t = 0.3 h" in warned.message
    for text, where in (
        (airborne.replace("EXTRA", ", active: [0, 0.3]"), "inside"),
        (over.replace("EXTRA", ""), "right under"),
    ):
        with pytest.raises(MissionError) as exc:
            load_mission_text(text)
        (problem,) = exc.value.problems
        assert format_path(problem.path) == "uavs[0].start"
        assert f"lies {where} airspace wall" in problem.message
