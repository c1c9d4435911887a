"""An area that follows the sites (issue 19): with an ``origin`` and no ``area``, the mission box
is derived from the positions, the largest sensor radius plus a margin, and the fleet's ceiling.
"""

from __future__ import annotations

import pytest

from uavdsl.loading.loader import DERIVED_AREA_MARGIN_KM, load_mission_text
from uavdsl.mission.problems import MissionError
from uavdsl.testing import Invoke

AIRFIELD = "origin: {lat: 48.0814, lon: 11.2831, alt: 593 m}\n"
FLEET = (
    "uavs:\n"
    "  - {id: H1, type: heron-tp, start: {lat: 48.0814, lon: 11.2831}}\n"
    "  - {id: R1, type: rq-5a-hunter, start: {lat: 48.0814, lon: 11.2851},"
    " ground_station: {lat: 48.10, lon: 11.30}}\n"
)
SITES = (
    "waypoints:\n"
    "  - {id: A, position: {lat: 47.999, lon: 11.174}, window: [0.2, 0.6]}\n"
    "  - {id: B, position: {lat: 48.259, lon: 11.434, alt: 900 m}}\n"
    "  - {id: C, position: {lat: 48.048, lon: 10.878}, radius: 14 km}\n"
)


def mission(origin: str = AIRFIELD, fleet: str = FLEET, sites: str = SITES) -> str:
    time = "time: {steps: 8, dt: 6 min, fine_steps: 0}\n"
    return "name: derived\n" + origin + time + fleet + sites


def test_the_derived_area_holds_every_position_with_sensor_radius_and_margin() -> None:
    loaded = load_mission_text(mission())
    assert loaded.area_derived
    lo, hi = loaded.spec.area.min, loaded.spec.area.max
    points = [w.position for w in loaded.spec.waypoints]
    points += [p for u in loaded.spec.uavs for p in (u.start, u.ground_station) if p is not None]
    grow = 14.0 + DERIVED_AREA_MARGIN_KM  # C's radius is the largest (Heron 10 km, Hunter 3 km)
    for axis in (0, 1):
        assert lo[axis] == pytest.approx(min(p[axis] for p in points) - grow, abs=1e-3)
        assert hi[axis] == pytest.approx(max(p[axis] for p in points) + grow, abs=1e-3)
        assert lo[axis] <= min(p[axis] for p in points) - grow  # rounded outward, never in
        assert hi[axis] >= max(p[axis] for p in points) + grow
    ceiling = max(u.max_altitude for u in loaded.uavs.values())
    assert lo[2] == 0.0 and hi[2] == pytest.approx(ceiling, abs=1e-3) and hi[2] >= ceiling


def test_the_sensor_radius_of_the_fleet_grows_the_area_when_no_waypoint_names_one() -> None:
    sites = SITES.replace(", radius: 14 km", "")
    loaded = load_mission_text(mission(sites=sites))
    west = min(w.position[0] for w in loaded.spec.waypoints)
    heron = loaded.uavs["H1"].sensor_radius
    assert loaded.spec.area.min[0] == pytest.approx(west - heron - DERIVED_AREA_MARGIN_KM, abs=1e-3)


def test_an_area_written_is_kept() -> None:
    text = mission().replace(
        "time:", "area: {south: 47.5, west: 10.5, north: 48.6, east: 11.9, ceiling: 8 km}\ntime:"
    )
    loaded = load_mission_text(text)
    assert not loaded.area_derived
    assert loaded.spec.area.max[2] == pytest.approx(8.0 - 0.593)  # AMSL, above the origin


def test_without_an_origin_a_missing_area_is_an_error_at_area() -> None:
    text = "name: local\ntime: {steps: 8, dt: 6 min, fine_steps: 0}\n"
    text += "uavs:\n  - {id: H1, type: heron-tp, start: [0, 0, 0]}\n"
    with pytest.raises(MissionError) as caught:
        load_mission_text(text)
    (problem,) = [p for p in caught.value.problems if p.is_error]
    assert problem.path == ("area",)
    assert "derived" in problem.message and "origin" in problem.message


def test_a_fleet_that_does_not_resolve_says_why_the_area_is_missing() -> None:
    fleet = "uavs:\n  - {id: H1, type: no-such-type, start: {lat: 48.0814, lon: 11.2831}}\n"
    with pytest.raises(MissionError) as caught:
        load_mission_text(mission(fleet=fleet))
    paths = {p.path: p.message for p in caught.value.problems if p.is_error}
    assert ("area",) in paths and "cannot be derived" in paths[("area",)]
    assert any(path[:2] == ("uavs", 0) for path in paths)  # and the type's own error


def test_validate_prints_the_derived_area_in_lat_lon(tmp_path: object, invoke: Invoke) -> None:
    from pathlib import Path

    path = Path(str(tmp_path)) / "derived.yaml"
    path.write_text(mission(), encoding="utf-8")
    result = invoke("validate", path)
    assert result.exit_code == 0, result.output
    line = next(ln for ln in result.output.splitlines() if ln.startswith("area derived"))
    assert " N, " in line and " E, " in line and "m AMSL" in line
