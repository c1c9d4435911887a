"""The shipped missions: each validates, solves to its documented plan and passes the replay."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from uavdsl.loading.loader import load_mission
from uavdsl.pipeline import settings_for, solve_loaded
from uavdsl.results.solution import Solution
from uavdsl.verify import verify_solution

MISSIONS = Path(__file__).resolve().parents[1] / "missions"


@pytest.mark.parametrize("path", sorted(MISSIONS.glob("*.yaml")), ids=lambda p: p.name)
def test_every_mission_validates(path: Path) -> None:
    mission = load_mission(path)
    assert mission.spec.description, "every mission says what it is"
    assert len(path.read_text().splitlines()[1:4]) == 3  # a commented header


def test_quickstart_is_optimal(quickstart_solution: Solution) -> None:
    """Solved once for the run (conftest, through the notebook API); seconds on any machine."""
    mission = load_mission(MISSIONS / "quickstart.yaml")
    sol = quickstart_solution
    assert sol.status == "optimal"
    assert sol.gap is not None and sol.gap <= 1e-4
    assert sorted(sol.visited()) == ["bridge", "harbour", "lighthouse"]
    report = verify_solution(sol, mission)
    assert report.ok, "\n".join(report.lines())


@pytest.mark.slow
def test_two_types_share_the_waypoints_around_the_restricted_area() -> None:
    """Documented: optimal in ~35 s on 2 cores. The limit of 240 s only ends a hang (HiGHS does
    not return to Python for pytest-timeout); what is asserted is the optimum's."""
    mission = load_mission(MISSIONS / "two-types-airspace.yaml")
    solved = solve_loaded(mission, settings_for(mission, time_limit=240))
    sol = solved.solution
    assert sol.status == "optimal"
    visited = sol.visited()
    assert len(visited) == 7  # eight waypoints, one does not fit into the horizon
    assert set(visited.values()) == {"HERON", "HUNTER"}  # both types are used
    assert sol.objective is not None and 7 < sol.objective < 7.1
    report = verify_solution(sol, mission)
    assert report.ok, "\n".join(report.lines())
    assert report.checks["airspace_segments"] > 0


@pytest.mark.slow
def test_the_geographic_mission_visits_every_site_and_exports_for_qgroundcontrol(
    tmp_path: Path,
) -> None:
    """Documented: optimal in ~30 s on 2 cores (no clock here: the search runs to its proof);
    real coordinates round-trip through the plan."""
    from uavdsl.exports.mavlink import MAV_CMD_NAV_LOITER_TIME, MAV_CMD_NAV_WAYPOINT, qgc_text
    from uavdsl.exports.plan import geo_plan
    from uavdsl.mission.geo import distance_m

    mission = load_mission(MISSIONS / "emmen-survey.yaml")
    settings = dataclasses.replace(settings_for(mission), time_limit=None)
    sol = solve_loaded(mission, settings).solution
    assert sol.status == "optimal"
    assert set(sol.visited()) == {"zug-harbour", "engelberg", "fluelen-pier", "sursee-station"}
    report = verify_solution(sol, mission)
    assert report.ok, "\n".join(report.lines())
    assert report.checks["airspace_segments"] > 0
    plan = geo_plan(sol)
    (track,) = plan.tracks
    assert distance_m((track.lat[0], track.lon[0]), (47.092, 8.305)) < 1.0  # Emmen
    import json

    doc = json.loads(qgc_text(plan, track))
    (fence,) = doc["geoFence"]["polygons"]
    assert {(round(a, 3), round(b, 3)) for a, b in fence["polygon"]} == {
        (46.93, 8.18), (46.93, 8.33), (47.03, 8.33), (47.03, 8.18)
    }  # fmt: skip
    site = next(w for w in plan.waypoints if w.id == "engelberg")
    assert distance_m((site.lat, site.lon), (46.821, 8.401)) < 1.0  # type: ignore[arg-type]
    assert site.alt_m == pytest.approx(1000.0)
    # a waypoint per coarse step, or a loiter where the plan arrives early and waits there
    positions = (MAV_CMD_NAV_WAYPOINT, MAV_CMD_NAV_LOITER_TIME)
    assert any(i.get("command") in positions for i in doc["mission"]["items"])
