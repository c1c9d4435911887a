"""Geographic missions: WGS84 positions converted once at load time, and back for exports."""

from __future__ import annotations

import random
import textwrap

import pytest

from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.geo import LocalFrame, distance_m
from uavdsl.mission.problems import MissionError

ORIGINS = [
    (47.092, 8.305, 0.426),  # central Europe
    (-33.95, 151.18, 0.006),  # southern hemisphere, east
    (69.68, 18.92, 0.01),  # far north: meridians converge fast
    (0.0, 179.9, 0.0),  # on the equator, next to the antimeridian
    (37.62, -122.38, 0.004),  # western hemisphere
]


@pytest.mark.parametrize("origin", ORIGINS, ids=lambda o: f"{o[0]},{o[1]}")
def test_round_trip_lat_lon_km_lat_lon_within_one_metre(origin: tuple[float, float, float]) -> None:
    frame = LocalFrame(*origin)
    rnd = random.Random(hash(origin))
    for _ in range(200):
        lat = origin[0] + rnd.uniform(-1.5, 1.5)
        lon = origin[1] + rnd.uniform(-1.5, 1.5)
        lon = (lon + 180.0) % 360.0 - 180.0  # across the antimeridian
        alt = origin[2] + rnd.uniform(0.0, 14.0)
        x, y, z = frame.to_local(lat, lon, alt)
        back = frame.to_geodetic(x, y, z)
        assert distance_m((lat, lon), back[:2]) < 1.0
        assert back[2] == pytest.approx(alt, abs=1e-6)


def test_the_local_frame_keeps_distance_and_bearing_from_the_origin() -> None:
    frame = LocalFrame(47.0, 8.0, 0.4)
    x, y, z = frame.to_local(47.0, 9.0, 0.4)  # due east, one degree of longitude
    geodesic_km = distance_m((47.0, 8.0), (47.0, 9.0)) / 1000.0
    assert (x**2 + y**2) ** 0.5 == pytest.approx(geodesic_km, rel=1e-9)
    assert x > 0 and abs(y) < 1.0  # east, with the small northing of the geodesic
    assert z == 0.0
    x, y, _ = frame.to_local(48.0, 8.0)
    assert abs(x) < 1e-6 and y == pytest.approx(distance_m((47.0, 8.0), (48.0, 8.0)) / 1000.0)


MISSION = """\
name: geo
origin: {lat: 47.0, lon: 8.0, alt: 430 m}
time: {steps: 8, dt: 6 min, fine_steps: 0}
area: {south: 46.6, west: 7.5, north: 47.4, east: 8.5, ceiling: 14 km AGL}
uavs:
  - {id: U1, type: heron-tp, start: {lat: 47.0, lon: 8.0}}
waypoints:
  - {id: geo, position: {lat: 47.2, lon: 8.2, alt: 1.43 km}}
  - {id: km, position: [-20, 10, 0]}
"""


def test_a_mission_mixes_lat_lon_and_km_positions() -> None:
    mission = load_mission_text(MISSION)
    frame = LocalFrame(47.0, 8.0, 0.43)
    geo, km = mission.spec.waypoints
    assert geo.position == pytest.approx(frame.to_local(47.2, 8.2, 1.43))
    assert geo.position[2] == pytest.approx(1.0)
    assert km.position == (-20.0, 10.0, 0.0)
    assert mission.spec.uavs[0].start == (0.0, 0.0, 0.0)
    assert mission.spec.origin is not None and mission.spec.origin.alt == pytest.approx(0.43)


def test_a_lat_lon_area_becomes_the_smallest_local_box_holding_it() -> None:
    area = load_mission_text(MISSION).spec.area
    frame = LocalFrame(47.0, 8.0, 0.43)
    corners = [frame.to_local(la, lo) for la in (46.6, 47.4) for lo in (7.5, 8.5)]
    edges = [frame.to_local(la, 8.0) for la in (46.6, 47.4)]
    for x, y, _ in corners + edges:
        assert area.min[0] - 1e-9 <= x <= area.max[0] + 1e-9
        assert area.min[1] - 1e-9 <= y <= area.max[1] + 1e-9
    # tight: the southern corners give the extreme x, the edge midpoints the extreme y
    assert area.max[0] == pytest.approx(max(c[0] for c in corners), abs=1e-6)
    assert area.min[1] == pytest.approx(min(e[1] for e in edges), abs=0.01)
    assert (area.min[2], area.max[2]) == (0.0, 14.0)


@pytest.mark.parametrize(
    ("change", "where", "message"),
    [
        (("origin: {lat: 47.0, lon: 8.0, alt: 430 m}\n", ""), "waypoints[0].position", "origin"),
        (("lat: 47.2, lon: 8.2", "lat: 97.2, lon: 8.2"), "waypoints[0].position", "lat"),
        (("alt: 1.43 km", "alt: 1.43 kg"), "waypoints[0].position", "length"),
        (("south: 46.6", "south: 47.6"), "area", "south must lie below north"),
        (("lat: 47.0, lon: 8.0}}", "lat: 47.0}}"), "uavs[0].start", "lon"),
    ],
)
def test_bad_geographic_input_names_the_line_and_path(
    change: tuple[str, str], where: str, message: str
) -> None:
    text = MISSION.replace(*change)
    with pytest.raises(MissionError) as exc:
        load_mission_text(text, file="geo.yaml")
    lines = [p.format("geo.yaml") for p in exc.value.problems]
    hit = [line for line in lines if where in line]
    assert hit, lines
    assert message in hit[0]
    assert hit[0].startswith("geo.yaml:")


def test_the_schema_offers_both_forms_of_a_position(tmp_path: object) -> None:
    from uavdsl.schema import mission_schema

    schema = mission_schema()
    position = schema["definitions"]["Waypoint"]["properties"]["position"]
    kinds = {s.get("type") or s.get("$ref", "").rsplit("/", 1)[-1] for s in position["anyOf"]}
    assert kinds == {"array", "GeoPoint"}
    area = {s["$ref"].rsplit("/", 1)[-1] for s in schema["properties"]["area"]["anyOf"]}
    assert area == {"Area", "GeoBox"}


def test_start_time_needs_a_zone() -> None:
    text = MISSION + "start_time: 2027-06-14T06:00:00\n"
    with pytest.raises(MissionError) as exc:
        load_mission_text(textwrap.dedent(text))
    assert any("start_time" in p.format("x") for p in exc.value.problems)
    ok = load_mission_text(MISSION + "start_time: 2027-06-14T06:00:00Z\n")
    assert ok.spec.start_time is not None and ok.spec.start_time.hour == 6
