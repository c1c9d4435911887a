"""Survey visits: a waypoint's ``visit_altitude`` band and ``dwell`` (uavdsl.mission.visits),
their rows (``core.visit_altitude``, ``core.visit_dwell``), checks and verification."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from uavdsl import testing
from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.problems import MissionError
from uavdsl.mission.visits import visit_band, visit_points
from uavdsl.verify import verify_solution

SURVEY = Path(__file__).parent / "missions" / "survey.yaml"
A = "{id: A, position: [60, 30, 0], window: [0.2, 0.5]}"


def _survey(a: str) -> str:
    return testing.variant(SURVEY, "solver: {gap: 0.02}", replace={A: a})


def _visit(solved: testing.Solved, waypoint: str) -> tuple[int, object]:
    (tr,) = solved.solution.uavs
    (visit,) = [v for v in tr.visits if v.waypoint == waypoint]
    return visit.step, tr


def test_a_visit_flies_inside_its_altitude_band() -> None:
    """The objective rewards altitude: unconstrained, the Heron sees A from high up (slant
    range up to its 10 km sensor radius). With a band of 1.5–2.5 km every visit point is in
    the band, recomputed from the trajectory."""
    a = "{id: A, position: [60, 30, 0], window: [0.2, 0.5], visit_altitude: [1.5, 2.5]}"
    solved = testing.solve(_survey(a), time_limit=None)
    assert solved.report is not None and solved.report.ok, solved.report
    k, tr = _visit(solved, "A")
    t = solved.mission.grid.fine_of(k)
    assert 1.5 - 1e-6 <= tr.z[t] <= 2.5 + 1e-6, tr.z[t]  # type: ignore[attr-defined]


def test_a_dwell_keeps_the_uav_in_view() -> None:
    """``dwell: 6 min`` on a 4 km radius: the UAV stays within 4 km of A on the visit's coarse
    point and the three fine points after it (Δt_f = 2 min)."""
    a = "{id: A, position: [60, 30, 0], window: [0.2, 0.5], radius: 4, dwell: 6 min}"
    solved = testing.solve(_survey(a), time_limit=None)
    assert solved.report is not None and solved.report.ok, solved.report
    wp = solved.mission.spec.waypoints[0]
    k, tr = _visit(solved, "A")
    points = visit_points(wp, solved.mission.grid, k)
    assert len(points) == 4
    for t in points:
        pos = (tr.x[t], tr.y[t], tr.z[t])  # type: ignore[attr-defined]
        assert math.dist(pos, wp.position) <= 4 + 1e-6, (t, pos)


def test_verify_catches_a_visit_outside_its_band_and_a_short_dwell() -> None:
    a = (
        "{id: A, position: [60, 30, 0], window: [0.2, 0.5], visit_altitude: [1.5, 2.5], "
        "radius: 3, dwell: 4 min}"
    )
    solved = testing.solve(_survey(a), time_limit=None)
    tampered = solved.solution.model_copy(deep=True)
    (tr,) = tampered.uavs
    (visit,) = [v for v in tr.visits if v.waypoint == "A"]
    t = solved.mission.grid.fine_of(visit.step)
    tr.z[t + 1] = 3.5  # a kilometre above the band, and out of range, during the dwell
    messages = [v.message for v in verify_solution(tampered, solved.mission).violations]
    assert any("outside its visit altitude [1500, 2500] m" in m for m in messages), messages
    assert any("during its dwell, radius 3 km" in m for m in messages), messages


GEO = """
name: geo-survey
origin: {lat: 48.0814, lon: 11.2831, alt: 593 m}
time: {steps: 10, dt: 0.1, fine_steps: 2}
area: {min: [-100, -100, 0], max: [100, 100, 14]}
uavs:
  - {id: H, type: heron-tp, start: [0, 0, 0]}
waypoints:
  - {id: S, position: {lat: 48.3, lon: 11.5, alt: 1093 m}, visit_altitude: BAND}
"""


@pytest.mark.parametrize(
    ("band", "z"),
    [
        ('["1500 m AGL", "2500 m AGL"]', (2.0, 3.0)),  # above the site, at 500 m above the origin
        ('["3000 m", "4000 m AMSL"]', (2.407, 3.407)),  # above mean sea level
        ('["1 km above origin", "2 km above origin"]', (1.0, 2.0)),
    ],
    ids=["agl", "amsl", "above-origin"],
)
def test_a_band_says_what_it_is_measured_from(band: str, z: tuple[float, float]) -> None:
    mission = load_mission_text(GEO.replace("BAND", band))
    got = visit_band(mission.spec, mission.spec.waypoints[0])
    assert got is not None and got == pytest.approx(z, abs=1e-9)


@pytest.mark.parametrize(
    ("band", "message"),
    [
        ("[2.5, 1.5]", "low altitude must lie below its high one"),
        ('["3000 m AMSL", "4000 m AMSL"]', "AMSL needs the mission's top-level `origin"),
        ('["500 m AGL", "0.3 km"]', "the band [500, 300] m above the origin is empty"),
    ],
)
def test_a_bad_band_is_an_error(band: str, message: str) -> None:
    """In a mission without an origin plain numbers are the local ``z`` and ``AGL`` is above
    the site (here on the ground): 500 m AGL to 300 m is empty."""
    text = testing.variant(SURVEY, replace={A: A[:-1] + f", visit_altitude: {band}}}"})
    with pytest.raises(MissionError) as exc:
        load_mission_text(text, "m.yaml")
    found = [p for p in exc.value.problems if p.is_error]
    assert any(message in p.message for p in found), found
    assert all(p.path[:3] == ("waypoints", 0, "visit_altitude") for p in found), found


def test_a_band_out_of_every_uavs_reach_warns() -> None:
    """The Heron's 10 km sensor ball around a site on the ground ends at 10 km: a band at
    12–13 km can never hold a visit."""
    text = testing.variant(SURVEY, replace={A: A[:-1] + ", visit_altitude: [12, 13]}"})
    mission = load_mission_text(text)
    (w,) = [p for p in mission.warnings if p.path[:2] == ("waypoints", 0)]
    assert "can never be visited" in w.message
