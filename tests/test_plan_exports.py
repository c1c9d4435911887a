"""Plan exports, each read back by a real reader: pymavlink (WPL), the geojson package and
shapely (GeoJSON), JSON structure of QGroundControl's plan format (its fixed-wing landing
pattern expanded as QGroundControl does). The fixed-wing flyability of the MAVLink missions is
tests/test_fixed_wing_exports.py's."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import pytest
from typer.testing import CliRunner

from uavdsl.cli import app
from uavdsl.exports.mavlink import (
    MAV_CMD_DO_CHANGE_SPEED,
    MAV_CMD_DO_LAND_START,
    MAV_CMD_NAV_LAND,
    MAV_CMD_NAV_LOITER_TIME,
    MAV_CMD_NAV_TAKEOFF,
    MAV_CMD_NAV_WAYPOINT,
    flights,
    mission_items,
)
from uavdsl.exports.plan import GeoPlan, Track, geo_plan
from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.geo import LocalFrame, distance_m
from uavdsl.mission.landing import approach_steps
from uavdsl.pipeline import settings_for, solve_loaded
from uavdsl.results.files import solution_json, write_text_atomic
from uavdsl.results.solution import Solution

MISSION = """\
name: two-sites
origin: {lat: 46.95, lon: 7.45, alt: 510 m}
start_time: 2027-03-01T07:30:00+01:00
time: {steps: 10, dt: 6 min, fine_steps: 1}
area: {south: 46.5, west: 6.9, north: 47.4, east: 8.1, ceiling: 14 km AGL}
uavs:
  - {id: A, type: heron-tp, start: {lat: 46.95, lon: 7.45}}
  - {id: B, type: heron-tp, start: {lat: 46.95, lon: 7.46}}
waypoints:
  - {id: north, position: {lat: 47.25, lon: 7.45}, window: [0.2, 0.6]}
  - {id: east, position: {lat: 46.95, lon: 7.85}, window: [0.2, 0.6]}
airspaces:
  zones:
    - id: box
      prism:
        footprint: [{lat: 47.05, lon: 7.60}, {lat: 47.05, lon: 7.70}, {lat: 47.12, lon: 7.70},
                    {lat: 47.12, lon: 7.60}]
        floor: 0 m AGL
        ceiling: 4 km AGL
solver: {start: none, score_bound: false, threads: 1, options: {mip_max_improving_sols: 4}}
"""
#: Waypoints and loiters: the items at the trajectory's points.
POSITIONS = (MAV_CMD_NAV_WAYPOINT, MAV_CMD_NAV_LOITER_TIME)


@pytest.fixture(scope="module")
def solved(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Solution]:
    mission = load_mission_text(MISSION)
    sol = solve_loaded(mission, settings_for(mission)).solution  # a solution limit, no clock
    assert sol.uavs and len(sol.visited()) == 2, "both sites are reachable in time"
    folder = tmp_path_factory.mktemp("plan")
    write_text_atomic(folder / "solution.json", solution_json(sol))
    return folder, sol


@pytest.fixture(scope="module")
def plan(solved: tuple[Path, Solution]) -> GeoPlan:
    return geo_plan(solved[1])


def _export(folder: Path, *args: str) -> Any:
    return CliRunner().invoke(app, ["export-plan", str(folder), *args])


def test_tracks_convert_back_to_the_solved_positions(plan: GeoPlan, solved: Any) -> None:
    sol: Solution = solved[1]
    frame = LocalFrame(46.95, 7.45, 0.51)
    for track, uav in zip(plan.tracks, sol.uavs, strict=True):
        for lat, lon, alt, x, y, z in zip(
            track.lat, track.lon, track.alt_m, uav.x, uav.y, uav.z, strict=True
        ):
            back = frame.to_local(lat, lon, alt / 1000.0)
            assert abs(back[0] - x) < 1e-3 and abs(back[1] - y) < 1e-3  # 1 m
            assert back[2] == pytest.approx(z, abs=1e-6)
    assert plan.tracks[0].lat[0] == pytest.approx(46.95) and plan.tracks[0].lon[0] == pytest.approx(
        7.45
    )


def _points(plan: GeoPlan, track: Track) -> list[int]:
    """Fine indices of the trajectory points the mission flies through: every airborne coarse
    step before the final approach, then the approach point (mavlink.py's docstring)."""
    steps = approach_steps(plan.mission.uavs[track.uav], plan.solution.time_grid.dt_fine)
    out: list[int] = []
    for first, last in flights(track):
        approach = max(first, last + 1 - steps)
        out += [i for i in range(first, approach) if i % track.per_coarse == 0] + [approach]
    return out


def test_wpl_is_read_back_by_pymavlink_item_by_item(plan: GeoPlan, solved: Any) -> None:
    from pymavlink import mavwp

    folder = solved[0]
    result = _export(folder, "-f", "wpl", "-o", str(folder / "m.waypoints"))
    assert result.exit_code == 0, result.output
    assert any(any(t.airborne) for t in plan.tracks)
    for track in plan.tracks:
        path = folder / f"m-{track.uav}.waypoints"
        loader = mavwp.MAVWPLoader()
        count = loader.load(str(path))
        expected = mission_items(plan, track)
        assert count == len(expected) + 1  # item 0 is home
        home = loader.wp(0)
        assert (home.x, home.y) == pytest.approx((track.lat[0], track.lon[0]), abs=1e-7)
        for seq, item in enumerate(expected, start=1):
            got = loader.wp(seq)
            assert got.seq == seq and got.command == item.command and got.frame == item.frame
            assert [got.param1, got.param2, got.param3, got.param4] == pytest.approx(
                list(item.params), abs=1e-5
            )
            assert (got.x, got.y) == pytest.approx((item.lat, item.lon), abs=1e-7)
            assert got.z == pytest.approx(item.alt, abs=1e-3)
        if not any(track.airborne):
            assert expected == []
            continue
        commands = [i.command for i in expected]
        assert commands[0] == MAV_CMD_NAV_TAKEOFF and MAV_CMD_DO_CHANGE_SPEED in commands
        assert commands[-3:] == [MAV_CMD_DO_LAND_START, MAV_CMD_NAV_WAYPOINT, MAV_CMD_NAV_LAND]
        # One waypoint or loiter per point; the approach point is a waypoint after the
        # DO_LAND_START (and a loiter before it, where the plan waits there).
        flown = [(i.lat, i.lon, i.alt) for i in expected if i.command in POSITIONS]
        planned = [(track.lat[i], track.lon[i], track.alt_m[i]) for i in _points(plan, track)]
        assert list(dict.fromkeys(flown)) == planned


def test_every_visit_lies_on_the_mission_leg_at_its_coarse_step(plan: GeoPlan) -> None:
    """A visit happens at a coarse step: a waypoint or loiter is at the track's position then
    (a visit on the final approach, which has no item, is on its way to the approach point)."""
    checked = 0
    for track in plan.tracks:
        nav = [i for i in mission_items(plan, track) if i.command in POSITIONS]
        points = set(_points(plan, track))
        for visit in track.visits:
            i = track.coarse(visit["step"])
            if i not in points:
                continue
            checked += 1
            assert any(distance_m((n.lat, n.lon), (track.lat[i], track.lon[i])) < 1.0 for n in nav)
    assert checked == sum(len(t.visits) for t in plan.tracks) > 0


def _qgc_expanded(items: list[dict[str, Any]]) -> list[tuple[int, float, float, float]]:
    """``(command, lat, lon, alt)`` of the mission items QGroundControl sends for the
    ``.plan``'s items: a fixed-wing landing pattern without loiter is ``DO_LAND_START``, a
    waypoint at the approach coordinate and ``NAV_LAND`` (LandingComplexItem.cc)."""
    out: list[tuple[int, float, float, float]] = []
    for item in items:
        if item["type"] == "SimpleItem":
            lat, lon, alt = item["params"][4:]
            out.append((item["command"], lat, lon, alt))
            continue
        assert item["complexItemType"] == "fwLandingPattern" and item["version"] == 2
        assert item["useLoiterToAlt"] is False and item["altitudesAreRelative"] is False
        (lat, lon, alt), land = item["landingApproachCoordinate"], item["landCoordinate"]
        out += [
            (MAV_CMD_DO_LAND_START, lat, lon, alt),
            (MAV_CMD_NAV_WAYPOINT, lat, lon, alt),
            (MAV_CMD_NAV_LAND, land[0], land[1], land[2]),
        ]
    return out


def test_qgc_plan_has_the_mission_and_the_airspace_as_exclusion_fence(
    plan: GeoPlan, solved: Any
) -> None:
    folder = solved[0]
    result = _export(folder, "-f", "qgc")
    assert result.exit_code == 0, result.output
    assert "no floor or ceiling" in result.output
    for track in plan.tracks:
        doc = json.loads((folder / f"two-sites-{track.uav}.plan").read_text())
        assert doc["fileType"] == "Plan" and doc["version"] == 1
        mission = doc["mission"]
        assert mission["version"] == 2 and mission["vehicleType"] == 1
        assert mission["globalPlanAltitudeMode"] == 2  # AMSL
        expected = mission_items(plan, track)
        got = _qgc_expanded(mission["items"])
        assert [g[0] for g in got] == [i.command for i in expected]
        for (_, *position), item in zip(got, expected, strict=True):
            if item.command != MAV_CMD_DO_CHANGE_SPEED:
                assert position == pytest.approx([item.lat, item.lon, item.alt], abs=1e-3)
        # doJumpId is the sequence number: a pattern counts the three items it sends.
        seq, jumps = 1, []
        for item in mission["items"]:
            if item["type"] == "SimpleItem":
                jumps.append((item["doJumpId"], seq))
            seq += 1 if item["type"] == "SimpleItem" else 3
        assert all(jump == n for jump, n in jumps)
        landings = [i for i in mission["items"] if i["type"] == "ComplexItem"]
        assert len(landings) == len(flights(track))
        home = mission["plannedHomePosition"]
        assert home[:2] == pytest.approx([track.lat[0], track.lon[0]], abs=1e-7)
        assert home[2] == pytest.approx(track.alt_m[0], abs=1e-3) and home[2] == 510  # AMSL
        (fence,) = doc["geoFence"]["polygons"]
        assert fence["inclusion"] is False
        corners = {(round(a, 3), round(b, 3)) for a, b in fence["polygon"]}
        assert corners == {(47.05, 7.6), (47.05, 7.7), (47.12, 7.7), (47.12, 7.6)}


def test_geojson_is_valid_rfc7946(plan: GeoPlan, solved: Any) -> None:
    import geojson
    from shapely.geometry import LineString, Polygon, shape

    folder = solved[0]
    result = _export(folder, "-f", "geojson", "-o", str(folder / "p.geojson"))
    assert result.exit_code == 0, result.output
    text = (folder / "p.geojson").read_text()
    collection = geojson.loads(text)
    assert collection.is_valid, collection.errors()
    kinds = [f["properties"]["kind"] for f in collection["features"]]
    assert kinds.count("track") == 2 and kinds.count("waypoint") == 2
    assert kinds.count("airspace") == 1
    for feature in collection["features"]:
        geom = shape(feature["geometry"])
        props = feature["properties"]
        if props["kind"] == "track":
            assert isinstance(geom, LineString)
            track = next(t for t in plan.tracks if t.uav == props["uav"])
            coords = feature["geometry"]["coordinates"]
            assert len(coords) == len(track.t) == len(props["coordTimes"])
            assert coords[0][:2] == pytest.approx([track.lon[0], track.lat[0]])  # lon first
            assert props["coordTimes"][0] == "2027-03-01T07:30:00+01:00"
            assert max(c[2] for c in coords) == pytest.approx(max(track.alt_m), abs=0.01)
        elif props["kind"] == "airspace":
            assert isinstance(geom, Polygon) and geom.is_valid
            assert geom.exterior.is_ccw  # the right-hand rule
            assert props["floor_m"] == pytest.approx(510) and props["ceiling_m"] == pytest.approx(
                4510
            )
        else:
            w = next(w for w in plan.waypoints if w.id == props["id"])
            assert feature["geometry"]["coordinates"][:2] == pytest.approx([w.lon, w.lat])
            assert props["visited_by"] in ("A", "B") and props["visit_time_h"] is not None


def test_an_export_never_overwrites_and_never_follows_a_link(solved: Any, tmp_path: Path) -> None:
    folder = solved[0]
    target = tmp_path / "x.geojson"
    target.write_text("mine")
    result = _export(folder, "-f", "geojson", "-o", str(target))
    assert result.exit_code == 2 and "--force" in result.output
    assert target.read_text() == "mine"
    link = tmp_path / "link.geojson"
    os.symlink(tmp_path / "elsewhere", link)
    result = _export(folder, "-f", "geojson", "-o", str(link), "--force")
    assert result.exit_code == 2 and "symbolic link" in result.output
    assert not (tmp_path / "elsewhere").exists()
    assert _export(folder, "-f", "geojson", "-o", str(target), "--force").exit_code == 0
    assert json.loads(target.read_text())["type"] == "FeatureCollection"


def test_unknown_format_and_two_formats_with_one_file_are_refused(solved: Any) -> None:
    folder = solved[0]
    bad = _export(folder, "-f", "gpx")
    assert bad.exit_code == 2 and "qgc" in bad.output
    two = _export(folder, "-f", "qgc", "-f", "wpl", "-o", str(folder / "one"))
    assert two.exit_code == 2


def test_a_mission_without_origin_is_refused_by_wgs84_formats(tmp_path: Path) -> None:
    text = MISSION.split("origin:")[0] + "time:" + MISSION.split("time:", 1)[1]
    text = text.replace("start_time: 2027-03-01T07:30:00+01:00\n", "")
    local = (
        text.split("area:")[0]
        + "area: {min: [-50, -50, 0], max: [50, 50, 14]}\nuavs:\n"
        + "  - {id: A, type: heron-tp, start: [0, 0, 0]}\n"
        + "waypoints:\n  - {id: n, position: [0, 30, 0]}\n"
    )
    path = tmp_path / "local.yaml"
    path.write_text(local)
    result = CliRunner().invoke(
        app, ["solve", str(path), "-o", str(tmp_path / "o"), "--export", "qgc"]
    )
    assert result.exit_code == 2 and "origin" in result.output
    assert not (tmp_path / "o").exists()  # refused before solving


def test_kml_validates_against_the_ogc_schema_and_tracks_are_time_tagged(
    plan: GeoPlan, solved: Any
) -> None:
    from fastkml import kml

    folder = solved[0]
    result = _export(folder, "-f", "kml")
    assert result.exit_code == 0, result.output
    doc = kml.KML.parse(str(folder / "two-sites.kml"))  # validates against the KML 2.2 XSD
    (document,) = doc.features
    folders = {f.name: f for f in document.features}
    assert set(folders) == {"UAVs", "Waypoints", "Zones"}
    for placemark in folders["UAVs"].features:
        track = next(t for t in plan.tracks if t.uav == placemark.name)
        items = placemark.kml_geometry.track_items
        assert len(items) == len(track.t)
        for item, h, lat, lon, alt in zip(
            items, track.t, track.lat, track.lon, track.alt_m, strict=True
        ):
            assert item.when.dt == plan.when(h)
            assert (item.coord.x, item.coord.y) == pytest.approx((lon, lat), abs=1e-7)
            assert item.coord.z == pytest.approx(alt, abs=0.01)
    assert {p.name for p in folders["Waypoints"].features} == {"north", "east"}
    (zone,) = folders["Zones"].features
    ring = zone.kml_geometry.outer_boundary.geometry.coords
    assert {(round(x, 3), round(y, 3)) for x, y, _ in ring} == {
        (7.6, 47.05),
        (7.7, 47.05),
        (7.7, 47.12),
        (7.6, 47.12),
    }
    assert all(z == pytest.approx(4510) for _, _, z in ring)


def test_czml_reads_back_with_czml3(plan: GeoPlan, solved: Any) -> None:
    from czml3 import Document

    folder = solved[0]
    result = _export(folder, "-f", "czml")
    assert result.exit_code == 0, result.output
    packets = json.loads((folder / "two-sites.czml").read_text())
    doc = Document(packets=packets)  # czml3's own validation of every packet
    assert doc.packets[0].id == "document"
    for t in plan.tracks:
        (packet,) = [p for p in packets if p["id"] == f"uav/{t.uav}"]
        samples = packet["position"]["cartographicDegrees"]
        assert len(samples) == 4 * len(t.t)
        assert samples[-4] == pytest.approx(t.t[-1] * 3600.0)
        assert samples[1:4] == pytest.approx([t.lon[0], t.lat[0], t.alt_m[0]], abs=1e-6)
        assert packet["position"]["epoch"].startswith("2027-03-01T06:30:00")  # 07:30+01:00
    (zone,) = [p for p in packets if p["id"] == "airspace/box"]
    assert zone["polygon"]["extrudedHeight"] == pytest.approx(4510)


def test_netcdf_is_a_cf_trajectory_dataset(plan: GeoPlan, solved: Any) -> None:
    import numpy as np
    import xarray as xr

    folder = solved[0]
    result = _export(folder, "-f", "netcdf")
    assert result.exit_code == 0, result.output
    with xr.open_dataset(folder / "two-sites.nc") as ds:
        assert ds.attrs["featureType"] == "trajectory" and ds.attrs["Conventions"] == "CF-1.8"
        assert ds["trajectory"].attrs["cf_role"] == "trajectory_id"
        assert list(ds["trajectory"].values) == [t.uav for t in plan.tracks]
        assert ds["lat"].attrs["units"] == "degrees_north"
        for i, t in enumerate(plan.tracks):
            assert np.allclose(ds["lat"].values[i], t.lat) and np.allclose(
                ds["fuel"].values[i], t.fuel
            )
            first = ds["time"].values[i][0]
            assert str(first).startswith("2027-03-01T06:30:00")  # UTC
            step = (ds["time"].values[i][1] - first) / np.timedelta64(1, "s")
            assert step == pytest.approx((t.t[1] - t.t[0]) * 3600.0)


def test_a_local_mission_exports_netcdf_in_km_and_refuses_wgs84_formats(tmp_path: Path) -> None:
    import xarray as xr

    local = """\
name: local
time: {steps: 6, dt: 6 min, fine_steps: 0}
area: {min: [-50, -50, 0], max: [50, 50, 14]}
uavs:
  - {id: A, type: heron-tp, start: [0, 0, 0]}
waypoints:
  - {id: n, position: [0, 25, 0]}
"""
    path = tmp_path / "local.yaml"
    path.write_text(local)
    solved = CliRunner().invoke(app, ["solve", str(path), "-o", str(tmp_path / "o"), "-q"])
    assert solved.exit_code == 0, solved.output
    for fmt in ("qgc", "wpl", "geojson", "kml", "czml"):
        refused = _export(tmp_path / "o", "-f", fmt)
        assert refused.exit_code == 2 and "origin" in refused.output, fmt
    ok = _export(tmp_path / "o", "-f", "netcdf")
    assert ok.exit_code == 0 and "local km frame" in ok.output
    with xr.open_dataset(tmp_path / "o" / "local.nc") as ds:
        assert "lat" not in ds and ds["x"].attrs["units"] == "km"
        assert ds["y"].values.max() >= 25 - 10  # reached the waypoint's sensor radius
