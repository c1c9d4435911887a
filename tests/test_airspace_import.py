"""Airspace import: GeoJSON, OpenAir (openAIP style) and ED-269 files become convex prisms.

The rule under test: the prisms cover every square metre a file restricts inside the mission
area (checked against the file's polygons, circles and arcs computed here, independently of the
import), or the mission is refused with the file, the zone and the reason; every step that
changes a zone's area is a warning that says by how much.
"""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import shapely
from pyproj import Geod
from shapely.geometry import LineString, Point, Polygon, box
from shapely.ops import polygonize, unary_union

from uavdsl.loading.loader import load_mission
from uavdsl.mission.geo import LocalFrame
from uavdsl.mission.loaded import LoadedMission
from uavdsl.mission.problems import MissionError
from uavdsl.mission.shapes import PrismSpec
from uavdsl_plugins.airspaces import decompose, imports
from uavdsl_plugins.airspaces.decompose import convex_pieces
from uavdsl_plugins.airspaces.imports import AirspaceImport, import_airspaces
from uavdsl_plugins.airspaces.plugin import Airspace

DATA = Path(__file__).parent / "data" / "airspace"
FRAME = LocalFrame(47.0, 8.2, 0.43)
FT = 0.3048e-3  # km


def _mission(tmp_path: Path, imports: str, extra: str = "") -> Path:
    for f in DATA.iterdir():
        shutil.copy(f, tmp_path / f.name)
    path = tmp_path / "m.yaml"
    path.write_text(
        "name: imp\n"
        "origin: {lat: 47.0, lon: 8.2, alt: 430 m}\n"
        "time: {steps: 8, dt: 6 min, fine_steps: 0}\n"
        "area: {south: 46.8, west: 7.9, north: 47.35, east: 8.7, ceiling: 14 km AGL}\n"
        "uavs:\n  - {id: U1, type: heron-tp, start: {lat: 46.85, lon: 8.3}}\n"
        f"{extra}"
        "airspaces:\n  import:\n" + imports
    )
    return path


def _zones(path: Path) -> dict[str, Airspace]:
    return {z.id: z for z in load_mission(path).configs["airspaces"].zones}


def _local(lat: float, lon: float) -> tuple[float, float]:
    return FRAME.to_local(lat, lon)[:2]


def _prism(zone: Airspace) -> PrismSpec:
    assert zone.prism is not None, f"{zone.id} is not a prism"
    return zone.prism


def _union(zones: dict[str, Airspace], prefix: str) -> Polygon:
    return unary_union(
        [Polygon(_prism(z).footprint) for k, z in zones.items() if k.startswith(prefix)]
    )


def _convex(poly: Polygon) -> bool:
    return bool(poly.convex_hull.area - poly.area <= 1e-9 * poly.area)


def test_openair_zones_become_convex_prisms_with_converted_limits(tmp_path: Path) -> None:
    zones = _zones(_mission(tmp_path, "    - {file: openaip-sample.txt}\n"))
    l_pieces = [z for k, z in zones.items() if k.startswith("LS-R12")]
    assert len(l_pieces) == 2  # the L needs two convex pieces
    for z in l_pieces:
        assert _convex(Polygon(_prism(z).footprint))
        assert _prism(z).floor == 0.0
        assert _prism(z).ceiling == pytest.approx(10000 * FT - 0.43)  # FL100, above the origin
        assert z.source == "openaip-sample.txt:3"  # its AC line
    m = 1 / 60
    l_shape = Polygon(
        [
            _local(47, 8),
            _local(47, 8 + 12 * m),
            _local(47 + 4 * m, 8 + 12 * m),
            _local(47 + 4 * m, 8 + 4 * m),
            _local(47 + 10 * m, 8 + 4 * m),
            _local(47 + 10 * m, 8),
        ]
    )
    union = _union(zones, "LS-R12")
    assert union.symmetric_difference(l_shape).area < 1e-6 * l_shape.area
    circle = zones["LS-D7-CIRCLE"]
    assert _prism(circle).floor == pytest.approx(2000 * FT)  # AGL: above the flat ground
    assert _prism(circle).ceiling == pytest.approx(6500 * FT - 0.43)  # MSL
    prism = Polygon(_prism(circle).footprint)
    assert _convex(prism)
    from pyproj import Geod

    geod = Geod(ellps="WGS84")
    for bearing in range(0, 360, 3):  # the real circle (3 NM) lies inside its polygon
        lon, lat, _ = geod.fwd(8.5, 47.25, bearing, 3 * 1852.0)
        assert prism.buffer(1e-9).contains(Point(_local(lat, lon)))
    assert prism.area < math.pi * (3 * 1.852) ** 2 * 1.02  # and hugs it
    assert "FAR-AWAY" not in zones  # outside the mission area
    assert "ZURICH-TMA-TEST" in zones


def test_class_filter_keeps_only_the_named_openair_classes(tmp_path: Path) -> None:
    zones = _zones(_mission(tmp_path, "    - {file: openaip-sample.txt, classes: [R, Q]}\n"))
    assert "ZURICH-TMA-TEST" not in zones and "LS-D7-CIRCLE" in zones


def test_geojson_non_convex_polygon_is_split_and_msl_limits_convert(tmp_path: Path) -> None:
    zones = _zones(_mission(tmp_path, "    - {file: zones.geojson}\n"))
    u = [z for k, z in zones.items() if k.startswith("U-shape")]
    assert len(u) >= 3  # a U needs three convex pieces
    assert all(_convex(Polygon(_prism(z).footprint)) for z in u)
    ring = [
        (8.50, 46.90), (8.60, 46.90), (8.60, 47.00), (8.57, 47.00),
        (8.57, 46.93), (8.53, 46.93), (8.53, 47.00), (8.50, 47.00),
    ]  # fmt: skip
    expected = Polygon([_local(lat, lon) for lon, lat in ring])
    assert _union(zones, "U-shape").symmetric_difference(expected).area < 1e-6 * expected.area
    assert _prism(u[0]).ceiling == pytest.approx(6500 * FT - 0.43)  # FL65
    high = zones["high-block"]
    assert (_prism(high).floor, _prism(high).ceiling) == pytest.approx((3.0 - 0.43, 4.5 - 0.43))


def test_ed269_circles_polygons_and_restrictions(tmp_path: Path) -> None:
    zones = _zones(_mission(tmp_path, "    - {file: ed269-sample.json}\n"))
    assert set(zones) == {"CHE-0001", "CHE-0002"}  # NO_RESTRICTION is no no-fly zone
    heliport = zones["CHE-0001"]
    assert (_prism(heliport).floor, _prism(heliport).ceiling) == pytest.approx((0.0, 0.15))
    centre = Point(_local(47.05, 8.31))
    corners = [Point(p) for p in _prism(heliport).footprint]
    assert min(centre.distance(p) for p in corners) >= 2.0  # circumscribed: corners outside r
    reserve = zones["CHE-0002"]
    assert _prism(reserve).ceiling == pytest.approx(9000 * FT - 0.43)


def test_imports_and_hand_written_zones_combine(tmp_path: Path) -> None:
    path = _mission(tmp_path, "    - {file: ed269-sample.json}\n")
    text = path.read_text().replace(
        "airspaces:\n",
        "airspaces:\n  zones:\n    - {id: mine, box: {min: [30, 30, 0], max: [40, 40, 3]}}\n",
    )
    path.write_text(text)
    assert set(_zones(path)) == {"mine", "CHE-0001", "CHE-0002"}


@pytest.mark.parametrize(
    ("imports", "message"),
    [
        ("    - {file: missing.geojson}\n", "missing.geojson: no such file"),
        ("    - {file: broken.json, format: ed269}\n", "broken.json:2: not JSON"),
        ("    - {file: unitless.txt}\n", "unitless.txt:3: altitude '100' has no unit"),
    ],
)
def test_bad_imports_name_the_file_and_line(tmp_path: Path, imports: str, message: str) -> None:
    path = _mission(tmp_path, imports)
    (tmp_path / "broken.json").write_text('{\n  "features": [,]\n}\n')
    (tmp_path / "unitless.txt").write_text(
        "AC R\nAN X\nAH 100\nAL GND\nDP 47:00:00 N 008:00:00 E\nDP 47:00:00 N 008:10:00 E\n"
        "DP 47:05:00 N 008:10:00 E\n"
    )
    with pytest.raises(MissionError) as exc:
        load_mission(path)
    lines = [p.format(str(path)) for p in exc.value.problems]
    # at the import's own entry (line 9 of the mission), not at `airspaces:`
    assert any(
        line.startswith(f"{path}:9:7: airspaces.import[0]: ") and message in line for line in lines
    ), lines
    assert all(line.startswith(f"{path}:") for line in lines)


def test_each_import_error_is_placed_at_its_own_entry(tmp_path: Path) -> None:
    """Two imports, the second bad: the error is at `airspaces.import[1]`, on its line; two bad
    ones are two errors, each at its entry."""
    (tmp_path / "lat91.geojson").write_text(_gj(_corners("91")))
    path = _mission(tmp_path, "    - {file: zones.geojson}\n    - {file: lat91.geojson}\n")
    with pytest.raises(MissionError) as exc:
        load_mission(path)
    (problem,) = exc.value.problems
    assert problem.path == ("airspaces", "import", 1)
    assert (problem.line, problem.column) == (10, 7)
    assert problem.message == (
        "lat91.geojson: feature 0, ring 0, corner 2: latitude 91.0 is outside [-90, 90]"
    )
    path = _mission(tmp_path, "    - {file: missing.geojson}\n    - {file: lat91.geojson}\n")
    with pytest.raises(MissionError) as exc:
        load_mission(path)
    placed = {(p.path, p.line): p.message for p in exc.value.problems}
    assert placed == {
        (("airspaces", "import", 0), 9): "missing.geojson: no such file",
        (("airspaces", "import", 1), 10): problem.message,
    }


def test_import_needs_an_origin(tmp_path: Path) -> None:
    path = tmp_path / "m.yaml"
    shutil.copy(DATA / "zones.geojson", tmp_path / "zones.geojson")
    path.write_text(
        "name: x\ntime: {steps: 4, dt: 0.1}\narea: {min: [0, 0, 0], max: [10, 10, 5]}\n"
        "uavs: [{id: U, type: heron-tp, start: [1, 1, 0]}]\n"
        "airspaces: {import: [{file: zones.geojson}]}\n"
    )
    with pytest.raises(MissionError) as exc:
        load_mission(path)
    assert any("origin" in p.message for p in exc.value.problems)


@pytest.mark.slow
def test_an_imported_openaip_zone_is_flown_around_and_verify_checks_it(tmp_path: Path) -> None:
    """The zone sits between the start and a waypoint; the plan goes round it, the replay
    checks every fine segment against its prisms, and solution.json keeps the prisms."""
    from uavdsl.pipeline import settings_for, solve_loaded
    from uavdsl.results.files import solution_json, write_text_atomic
    from uavdsl.verify import verify_solution

    path = tmp_path / "m.yaml"
    (tmp_path / "zone.txt").write_text(
        "AC R\nAN BLOCK\nAH UNL\nAL GND\n"
        "DP 46:57:00 N 008:05:00 E\nDP 46:57:00 N 008:15:00 E\n"
        "DP 47:03:00 N 008:15:00 E\nDP 47:03:00 N 008:05:00 E\n"
    )
    path.write_text(
        "name: around\n"
        "origin: {lat: 47.0, lon: 8.0, alt: 430 m}\n"
        "time: {steps: 10, dt: 6 min, fine_steps: 1}\n"
        "area: {south: 46.7, west: 7.7, north: 47.3, east: 8.6, ceiling: 14}\n"
        "uavs: [{id: U1, type: heron-tp, start: {lat: 47.0, lon: 7.9}}]\n"
        "waypoints: [{id: east, position: {lat: 47.0, lon: 8.4}, window: [0.3, 0.8]}]\n"
        "airspaces:\n  import: [{file: zone.txt}]\n"
        "solver: {time_limit: 120 s}\n"
    )
    mission = load_mission(path)
    sol = solve_loaded(mission, settings_for(mission, time_limit=120)).solution
    assert sol.visited() == {"east": "U1"}
    block = Polygon(
        [
            _local_at(47.0, 8.0, la, lo)
            for la, lo in [(46.95, 8 + 5 / 60), (46.95, 8.25), (47.05, 8.25), (47.05, 8 + 5 / 60)]
        ]
    )
    u = sol.uavs[0]
    for x, y in zip(u.x, u.y, strict=True):  # unlimited: no way over it
        assert not block.buffer(-1e-6).contains(Point(x, y))
    write_text_atomic(tmp_path / "solution.json", solution_json(sol))
    (tmp_path / "zone.txt").unlink()  # the solution holds the prisms, not the file
    from uavdsl.results.files import read_solution

    report = verify_solution(read_solution(tmp_path / "solution.json"))
    assert report.ok, "\n".join(report.lines())
    assert report.checks["airspace_segments"] > 0


def _local_at(lat0: float, lon0: float, lat: float, lon: float) -> tuple[float, float]:
    return LocalFrame(lat0, lon0, 0.43).to_local(lat, lon)[:2]


@pytest.mark.parametrize(
    ("name", "text", "message"),
    [
        ("a.geojson", "[1, 2]", "expected a GeoJSON FeatureCollection"),
        ("b.geojson", '{"features": [null]}', "feature 0: not a GeoJSON Feature"),
        ("c.geojson", '{"features": [{"geometry": 5}]}', "must be objects"),
        ("d.json", '{"features": [{"geometry": "x"}]}', "geometry must be a list"),
        (
            "e.json",
            '{"features": [{"geometry": [{"horizontalProjection": {"type": "Circle"}}]}]}',
            "a Circle needs center",
        ),
        ("f.txt", "AC R\nAN X\nAH FL10\nAL GND\nDP garbage\n", "f.txt:5:"),
    ],
)
def test_hostile_import_files_are_messages_not_crashes(
    tmp_path: Path, name: str, text: str, message: str
) -> None:
    fmt = ", format: ed269" if name.endswith(".json") else ""
    path = _mission(tmp_path, f"    - {{file: {name}{fmt}}}\n")
    (tmp_path / name).write_text(text)
    with pytest.raises(MissionError) as exc:
        load_mission(path)
    assert any(message in p.message for p in exc.value.problems), exc.value.problems


# --- what the files restrict, computed here --------------------------------------------------

GEOD = Geod(ellps="WGS84")
NM = 1.852  # km
#: km² a file's zone may miss per km² it restricts: GEOS's float noise, nothing more.
COVER_RTOL = 1e-9
LatLon = tuple[float, float]


def _dms(d: int, m: int, s: float = 0.0) -> float:
    return d + m / 60 + s / 3600


def _xy(ring: list[LatLon]) -> list[tuple[float, float]]:
    return [_local(lat, lon) for lat, lon in ring]


def _enclosed(ring: list[LatLon]) -> Any:
    """Everything a ring encloses, whichever way and however often it winds: the faces of its
    noded linework (both lobes of a bow-tie, a pentagram's centre)."""
    pts = _xy(ring)
    return unary_union(list(polygonize(unary_union(LineString([*pts, pts[0]])))))


def _restricted(shell: list[LatLon], holes: list[list[LatLon]] | None = None) -> Any:
    region = _enclosed(shell)
    for hole in holes or []:
        region = region.difference(Polygon(_xy(hole)))
    return region


def _arc(
    center: LatLon, r_km: float, start: float, end: float, clockwise: bool, step: float = 0.5
) -> list[LatLon]:
    """Points on the real geodesic circle from bearing ``start`` to ``end``."""
    sweep = (end - start) % 360 if clockwise else -((start - end) % 360)
    sweep = sweep or (360.0 if clockwise else -360.0)
    n = math.ceil(abs(sweep) / step)
    out = []
    for i in range(n + 1):
        lon, lat, _ = GEOD.fwd(center[1], center[0], start + sweep * i / n, r_km * 1000)
        out.append((lat, lon))
    return out


def _circle(center: LatLon, r_km: float) -> Polygon:
    return Polygon(_xy(_arc(center, r_km, 0.0, 360.0, True)[:-1]))


def _json_rings(rings: list[list[list[float]]]) -> tuple[list[LatLon], list[list[LatLon]]]:
    latlon = [[(p[1], p[0]) for p in r] for r in rings]
    return latlon[0], latlon[1:]


def _geojson_zones() -> dict[str, Any]:
    out = {}
    for f in json.loads((DATA / "hostile.geojson").read_text())["features"]:
        g = f["geometry"]
        polygons = [g["coordinates"]] if g["type"] == "Polygon" else g["coordinates"]
        out[f["properties"]["name"]] = unary_union([_restricted(*_json_rings(p)) for p in polygons])
    return out


def _openair_zones() -> dict[str, Any]:
    """hostile-openair.txt in the test's own words."""
    da = (_dms(47, 10), 8.5)
    db = (_dms(46, 55), 8.5)
    a, b = (_dms(46, 58), 8.5), (_dms(46, 55), _dms(8, 34, 22.7))
    az1, _, r1 = GEOD.inv(db[1], db[0], a[1], a[0])
    az2, _, _ = GEOD.inv(db[1], db[0], b[1], b[0])
    edge = [
        (_dms(46, 52), _dms(8, 5)),
        (_dms(46, 52), _dms(8, 12)),
        (_dms(46, 55), _dms(8, 12)),
        (_dms(46, 54), _dms(8, 8, 30)),
        *_arc((_dms(46, 55), _dms(8, 5)), 1.5 * NM, 90, 0, False),
    ]
    return {
        "BOWTIE-OA": _restricted([(47.0, 8.0), (47.1, 8.1), (47.0, 8.1), (47.1, 8.0)]),
        "CIRCLE-OA": _circle((47.25, _dms(8, 10)), 2.5 * NM),
        "SECTOR-DA": _restricted([da, *_arc(da, 3 * NM, 30, 120, True)]),
        "SECTOR-DB": _restricted([db, a, *_arc(db, r1 / 1000, az1, az2, False), b]),
        "ARC-EDGE": _restricted(edge),
    }


def _ed269_zones() -> dict[str, Any]:
    out = {}
    for f in json.loads((DATA / "hostile-ed269.json").read_text())["features"]:
        g = f["geometry"][0]["horizontalProjection"]
        if g["type"] == "Circle":
            out[f["identifier"]] = _circle((g["center"][1], g["center"][0]), g["radius"] / 1000)
        else:
            out[f["identifier"]] = _restricted(*_json_rings(g["coordinates"]))
    return out


def _loaded(tmp_path: Path, name: str, extra: str = "") -> LoadedMission:
    return load_mission(_mission(tmp_path, f"    - {{file: {name}{extra}}}\n"))


def _area_box(mission: LoadedMission) -> Polygon:
    lo, hi = mission.spec.area.min, mission.spec.area.max
    return box(lo[0], lo[1], hi[0], hi[1])


def _of(zone_id: str, name: str) -> bool:
    return zone_id == name or zone_id.startswith((f"{name}.", f"{name}-"))


def _assert_covers(union: Any, want: Any, what: str) -> None:
    missing = want.difference(union).area
    assert want.area > 0, what
    assert missing <= COVER_RTOL * want.area, f"{what}: {missing:.3g} km² of {want.area:.6g} lost"


ZONES: dict[str, Callable[[], dict[str, Any]]] = {
    "hostile.geojson": _geojson_zones,
    "hostile-openair.txt": _openair_zones,
    "hostile-ed269.json": _ed269_zones,
}


@pytest.mark.parametrize("name", list(ZONES))
def test_the_prisms_cover_every_square_metre_the_file_restricts(tmp_path: Path, name: str) -> None:
    """Bow-ties, a pentagram, holes (one touching the shell), repeated corners, a MultiPolygon,
    a zone cut by the mission area, circles, DA and DB arcs both ways: the union of each zone's
    prisms holds the zone clipped to the area, and is no larger than the zone (polygons) or its
    circumscribed circles (arcs)."""
    mission = _loaded(tmp_path, name)
    zones = mission.configs["airspaces"].zones
    area = _area_box(mission)
    expected = ZONES[name]()
    assert {z.id for z in zones} == {z.id for z in zones if any(_of(z.id, n) for n in expected)}
    for zone_name, region in expected.items():
        mine = [z for z in zones if _of(z.id, zone_name)]
        assert mine, zone_name
        assert all(_convex(Polygon(_prism(z).footprint)) for z in mine)
        union = unary_union([Polygon(_prism(z).footprint) for z in mine])
        want = region.intersection(area)
        _assert_covers(union, want, zone_name)
        arcs = zone_name in {"CIRCLE-OA", "SECTOR-DA", "SECTOR-DB", "ARC-EDGE", "HOS-C"}
        assert union.area <= want.area * (1.01 if arcs else 1 + 1e-9), zone_name


def test_the_bow_tie_keeps_both_lobes(tmp_path: Path) -> None:
    """``buffer(0)`` before ``make_valid`` kept one lobe (one 85 km² triangle); both are
    restricted."""
    ring = [(46.9, 8.3), (47.1, 8.5), (46.9, 8.5), (47.1, 8.3)]
    _geojson_file(tmp_path / "bowtie.geojson", [ring])
    zones = _zones(_mission(tmp_path, "    - {file: bowtie.geojson}\n"))
    lobes = [Polygon(_prism(z).footprint) for z in zones.values()]
    west, east = Point(_local(47.0, 8.33)), Point(_local(47.0, 8.47))
    assert any(p.contains(west) for p in lobes) and any(p.contains(east) for p in lobes)
    want = _restricted(ring)
    _assert_covers(unary_union(lobes), want, "bow-tie")
    assert sum(p.area for p in lobes) == pytest.approx(want.area, rel=1e-9)


def test_limits_read_scientific_notation_and_references(tmp_path: Path) -> None:
    zones = _zones(_mission(tmp_path, "    - {file: hostile.geojson}\n"))
    assert _prism(zones["holes.1"]).ceiling == pytest.approx(3500 * FT - 0.43)  # '3.5e3 ft MSL'
    assert _prism(zones["edge.1"]).floor == pytest.approx(1000 * FT)  # '1000 ft AGL'
    assert _prism(zones["repeated.1"]).ceiling == pytest.approx(14.0)  # UNL: the area's top
    ed = _zones(_mission(tmp_path, "    - {file: hostile-ed269.json}\n"))
    assert _prism(ed["HOS-H.1"]).ceiling == pytest.approx(3500 * FT - 0.43)  # 3.5e3 FT AMSL
    assert _prism(ed["HOS-C"]).ceiling == pytest.approx(0.12)  # 120 m AGL


def _star(n: int, center: LatLon = (47.05, 8.3)) -> list[LatLon]:
    """A star of ``n`` corners, every second one reflex (``n / 2`` of them)."""
    out = []
    for i in range(n):
        r = 0.15 if i % 2 == 0 else 0.08
        a = 2 * math.pi * i / n
        out.append((center[0] + r * math.sin(a), center[1] + r * math.cos(a) / math.cos(0.82)))
    return out


def _geojson_file(path: Path, rings: list[list[LatLon]], name: str = "Z", **props: str) -> None:
    coords = [[[lon, lat] for lat, lon in [*r, r[0]]] for r in rings]
    properties = {"name": name, "floor": "GND", "ceiling": "FL65", **props}
    feature = {"type": "Feature", "properties": properties}
    feature["geometry"] = {"type": "Polygon", "coordinates": coords}
    path.write_text(json.dumps({"type": "FeatureCollection", "features": [feature]}))


def test_a_1200_corner_star_imports_exactly_in_few_pieces(tmp_path: Path) -> None:
    """Through the import alone: the airspace check's O(faces³) clip of a 600-sided core is
    the concern of ``uavdsl.mission.shapes``, not of the decomposition."""
    ring = _star(1200)
    _geojson_file(tmp_path / "star.geojson", [ring])
    area = ((-100.0, -100.0, 0.0), (100.0, 100.0, 14.0))
    result = import_airspaces(AirspaceImport(file="star.geojson"), tmp_path, FRAME, area)
    prints = [Polygon(e["prism"]["footprint"]) for e in result.entries]
    union = unary_union(prints)
    want = _restricted(ring)
    _assert_covers(union, want, "star")
    assert union.area <= want.area * (1 + 1e-9)
    assert all(_convex(p) for p in prints)
    assert len(prints) <= 2 * 600 + 1  # Hertel–Mehlhorn: ≤ 2r + 1 for r reflex corners
    assert result.warnings == ()


def test_decomposing_3000_corners_is_linear_work_with_hertel_mehlhorn_quality(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """Timing-free: one triangulation and O(n) orientation tests (an all-pairs merge of the
    1500 pieces would need millions of shapely calls); pieces within the 2r + 1 bound."""
    n = 3000
    star = Polygon(
        [(20 * math.cos(2 * math.pi * i / n), 20 * math.sin(2 * math.pi * i / n)) for i in range(n)]
    )
    star = Polygon(
        [(x * (1 if i % 2 == 0 else 0.6), y * (1 if i % 2 == 0 else 0.6)) for i, (x, y) in
         enumerate(star.exterior.coords[:-1])]
    )  # fmt: skip
    calls = {"orient": 0, "triangulate": 0}
    orient, triangulate = decompose.orient2d, shapely.constrained_delaunay_triangles

    def counted_orient(*a: Any) -> int:
        calls["orient"] += 1
        return orient(*a)

    def counted_triangulate(g: Any) -> Any:
        calls["triangulate"] += 1
        return triangulate(g)

    monkeypatch.setattr(decompose, "orient2d", counted_orient)
    monkeypatch.setattr(shapely, "constrained_delaunay_triangles", counted_triangulate)
    result = convex_pieces(star)
    assert calls["triangulate"] == 1
    assert calls["orient"] <= 20 * n
    assert result.triangles == n - 2
    reflex = n // 2
    assert len(result.pieces) == reflex + 1  # every spike a triangle, the core one piece
    assert len(result.pieces) <= 2 * reflex + 1
    union = unary_union([Polygon(p) for p in result.pieces])
    assert union.symmetric_difference(star).area <= 1e-9 * star.area
    assert all(_convex(Polygon(p)) for p in result.pieces)


def test_hertel_mehlhorn_joins_an_l_into_two_pieces() -> None:
    points = [(0.0, 0.0), (2.0, 0.0), (2.0, 1.0), (1.0, 1.0), (1.0, 2.0), (0.0, 2.0)]
    triangles = [(0, 1, 2), (0, 2, 3), (0, 3, 5), (3, 4, 5)]
    pieces = decompose.hertel_mehlhorn(points, triangles)
    assert sorted(len(p) for p in pieces) == [4, 4]
    assert sum(decompose.shoelace([points[i] for i in p]) for p in pieces) == pytest.approx(3.0)


def test_a_sliver_zone_and_a_db_sector_are_kept_whole(tmp_path: Path) -> None:
    """A zone of 0.8 m² was dropped as a sliver (MIN_AREA_KM2); a DB sector whose ends turn
    inward by float noise is one prism, not three."""
    sliver = [(47.0, 8.3), (47.0, 8.3001), (47.000002, 8.3)]
    _geojson_file(tmp_path / "sliver.geojson", [sliver])
    zones = _zones(_mission(tmp_path, "    - {file: sliver.geojson}\n"))
    assert list(zones) == ["Z"]
    want = _restricted(sliver)
    assert want.area < 1e-6
    _assert_covers(Polygon(_prism(zones["Z"]).footprint), want, "sliver")
    (tmp_path / "db.txt").write_text(
        "AC R\nAN Q\nAL GND\nAH FL100\nV X=47:00:00 N 008:20:00 E\nDP 47:00:00 N 008:20:00 E\n"
        "DB 47:02:00 N 008:20:00 E,47:00:00 N 008:22:55.4 E\n"
    )
    db = _zones(_mission(tmp_path, "    - {file: db.txt}\n"))
    assert list(db) == ["Q"]
    c, a, b = (47.0, _dms(8, 20)), (_dms(47, 2), _dms(8, 20)), (47.0, _dms(8, 22, 55.4))
    az1, _, r1 = GEOD.inv(c[1], c[0], a[1], a[0])
    az2, _, _ = GEOD.inv(c[1], c[0], b[1], b[0])
    sector = _restricted([c, a, *_arc(c, r1 / 1000, az1, az2, True), b])
    _assert_covers(Polygon(_prism(db["Q"]).footprint), sector, "DB sector")


# --- warnings: every change of area is reported ------------------------------------------------


def _numbers(message: str, *labels: str) -> list[float]:
    out = []
    for label in labels:
        found = re.search(rf"([-+0-9.e]+) km² {label}", message)
        assert found, (label, message)
        out.append(float(found.group(1)))
    return out


def test_repairs_and_cuts_are_warnings_with_the_areas_before_and_after(tmp_path: Path) -> None:
    mission = _loaded(tmp_path, "hostile.geojson")
    at_import = [w for w in mission.warnings if w.path == ("airspaces", "import", 0)]
    assert at_import and all(w.line is not None for w in at_import)
    expected = _geojson_zones()
    bow = next(w.message for w in at_import if "bowtie" in w.message)
    assert bow.startswith("hostile.geojson: feature 0: bowtie: invalid polygon (Self-intersection")
    written, repaired = _numbers(bow, "as written", "repaired")
    bowtie = json.loads((DATA / "hostile.geojson").read_text())["features"][0]["geometry"]
    ring = [(p[1], p[0]) for p in bowtie["coordinates"][0]]
    assert written == pytest.approx(Polygon(_xy(ring)).area, rel=1e-5)  # the lobes cancel
    assert repaired == pytest.approx(expected["bowtie"].area, rel=1e-5)
    star = next(w.message for w in at_import if "pentagram" in w.message)
    assert _numbers(star, "repaired")[0] == pytest.approx(expected["pentagram"].area, rel=1e-5)
    cut = next(w.message for w in at_import if "edge" in w.message)
    assert "lie outside the mission area and are cut off" in cut
    lost, total, kept = _numbers(cut, "of its", "lie outside", "kept\\)")
    inside = expected["edge"].intersection(_area_box(mission)).area
    assert (total, kept) == pytest.approx((expected["edge"].area, inside), rel=1e-5)
    assert lost == pytest.approx(total - kept, rel=1e-5)


def test_zones_outside_the_area_are_left_out_with_a_warning(tmp_path: Path) -> None:
    mission = _loaded(tmp_path, "openaip-sample.txt")
    outside = [w.message for w in mission.warnings if "left out" in w.message]
    assert outside == [
        "openaip-sample.txt: 1 zone(s) lie outside the mission area and are left out: "
        "FAR AWAY (openaip-sample.txt:29)"
    ]
    _geojson_file(tmp_path / "high.geojson", [_star(8)], name="HIGH", floor="FL500", ceiling="UNL")
    high = _loaded(tmp_path, "high.geojson")
    assert any("HIGH" in w.message and "above or below" in w.message for w in high.warnings)


def test_a_second_load_reports_the_cached_warnings_again(tmp_path: Path) -> None:
    path = _mission(tmp_path, "    - {file: hostile-ed269.json}\n")
    first = [w.message for w in load_mission(path).warnings]
    hits = imports._cached.cache_info().hits
    second = [w.message for w in load_mission(path).warnings]
    assert imports._cached.cache_info().hits == hits + 1
    assert sum("HOS-B: invalid polygon" in m for m in first) == 1  # once, not per validator
    assert second == first


def test_a_hole_outside_its_shell_is_repaired_on_the_safe_side(tmp_path: Path) -> None:
    shell = [(46.9, 8.5), (46.9, 8.6), (47.0, 8.6), (47.0, 8.5)]
    hole = [(47.2, 8.0), (47.2, 8.1), (47.3, 8.1), (47.3, 8.0)]
    _geojson_file(tmp_path / "hole.geojson", [shell, hole])
    mission = _loaded(tmp_path, "hole.geojson")
    union = unary_union([Polygon(_prism(z).footprint) for z in mission.configs["airspaces"].zones])
    _assert_covers(union, Polygon(_xy(shell)), "shell")
    assert any("Hole lies outside shell" in w.message for w in mission.warnings)


# --- errors: a message naming the file and the zone, never a crash -----------------------------


def _gj(coords: str, geom: str = "Polygon", props: str | None = None) -> str:
    props = props or '{"name": "Z", "floor": "GND", "ceiling": "FL65"}'
    return (
        f'{{"type": "FeatureCollection", "features": [{{"type": "Feature", "properties": {props},'
        f' "geometry": {{"type": "{geom}", "coordinates": {coords}}}}}]}}'
    )


def _corners(third: str) -> str:
    return f"[[[8.5, 46.9], [8.6, 46.9], [8.6, {third}], [8.5, 47.0], [8.5, 46.9]]]"


def _ed(shape: str, extra: str = "") -> str:
    return (
        '{"features": [{"identifier": "C1", "restriction": "PROHIBITED", "geometry": [{'
        f'"uomDimensions": "M", {extra}"horizontalProjection": {shape}}}]}}]}}'
    )


def _circle_at(center: str = "[8.3, 47.0]", radius: str = "500") -> str:
    return f'{{"type": "Circle", "center": {center}, "radius": {radius}}}'


def _oa(body: str, head: str = "AC R\nAN T\nAL GND\nAH FL100\n") -> str:
    return head + body


TRIANGLE = "DP 47:00:00 N 008:00:00 E\nDP 47:00:00 N 008:10:00 E\nDP 47:05:00 N 008:10:00 E\n"
CENTRE = "V X=47:00:00 N 008:20:00 E\n"
SQUARE = "[[[8.5, 46.9], [8.6, 46.9], [8.6, 47.0], [8.5, 47.0], [8.5, 46.9]]]"
HOSTILE: list[tuple[str, str, str]] = [
    # GeoJSON: coordinates out of WGS84 or not numbers, degenerate shapes, JSON oddities
    ("lat91.geojson", _gj(_corners("91")), "feature 0, ring 0, corner 2: latitude 91.0 is outside"),
    ("big.geojson", _gj(_corners("1e308")), "corner 2: latitude 1e+308 is outside [-90, 90]"),
    ("nan.geojson", _gj(_corners("NaN")), "corner 2: latitude nan is not a finite number"),
    ("inf.geojson", _gj(_corners("1e999")), "corner 2: latitude inf is not a finite number"),
    ("digits.geojson", _gj(_corners("1" + "0" * 400)), "corner 2: latitude 1000"),
    ("lon.geojson", _gj(SQUARE.replace("8.6, 46.9", "200, 46.9")), "longitude 200.0 is outside"),
    ("text.geojson", _gj(SQUARE.replace("8.5, 46.9]", '"8.5", 46.9]', 1)), "must be a number"),
    ("two.geojson", _gj("[[[8.5, 46.9], [8.6, 46.9], [8.5, 46.9]]]"), "2 distinct corner(s)"),
    ("flat.geojson", _gj("[[[8.2, 46.9], [8.2, 47.0], [8.2, 47.1]]]"), "encloses no area"),
    ("nomulti.geojson", _gj("[]", "MultiPolygon"), "feature 0: the MultiPolygon holds no polygon"),
    ("nopoly.geojson", _gj("[]"), "feature 0: a polygon must be a non-empty list of rings"),
    ("pos.geojson", _gj("[[[8.5], [8.6, 46.9], [8.6, 47.0]]]"), "must be [lon, lat], got [8.5]"),
    (
        "name.geojson",
        _gj(SQUARE, props='{"name": {"a": 1}, "floor": "GND", "ceiling": "FL65"}'),
        "feature 0: the name must be a text",
    ),
    (
        "deep.geojson",
        "[" * 100_000 + "]" * 100_000,
        "deep.geojson: not JSON this program can read: nested too deeply",
    ),
    (
        "huge.geojson",
        _gj(_corners("1" + "0" * 5000)),
        "huge.geojson: not JSON this program can read",
    ),
    (
        "same.geojson",
        _gj(SQUARE, props='{"floor": "1000 m", "ceiling": "1000 m"}'),
        "feature 0: zone-0: the floor '1000 m' (z = 0.57 km) is not below the ceiling '1000 m'",
    ),
    (
        "e400.geojson",
        _gj(SQUARE, props='{"floor": "GND", "ceiling": "1e400 ft"}'),
        "feature 0: altitude '1e400 ft' is not a finite number",
    ),
    (
        "absurd.geojson",
        _gj(SQUARE, props='{"floor": "GND", "ceiling": "1e9 ft"}'),
        "altitude '1e9 ft' is 3.05e+05 km, beyond ±100 km",
    ),
    (
        "fl.geojson",
        _gj(SQUARE, props='{"floor": "GND", "ceiling": "FL99999999"}'),
        "beyond ±100 km",
    ),
    # ED-269: circles and polygons
    (
        "rnan.json",
        _ed(_circle_at(radius="NaN")),
        "feature 0: the radius nan is not a finite number",
    ),
    ("rneg.json", _ed(_circle_at(radius="-5")), "the radius -5 m must be a positive finite number"),
    ("rzero.json", _ed(_circle_at(radius="0")), "the radius 0 m must be a positive finite number"),
    ("rhuge.json", _ed(_circle_at(radius="1e9")), "is larger than 1000 km"),
    ("rtext.json", _ed(_circle_at(radius='"500"')), "the radius must be a number, got '500'"),
    (
        "c91.json",
        _ed(_circle_at(center="[8.3, 91]")),
        "feature 0, center: latitude 91.0 is outside",
    ),
    (
        "p95.json",
        _ed(f'{{"type": "Polygon", "coordinates": {_corners("95")}}}'),
        "feature 0, ring 0, corner 2: latitude 95.0 is outside",
    ),
    (
        "ref.json",
        _ed(_circle_at(), '"upperLimit": 100, "upperVerticalReference": "WGS84", '),
        "upperVerticalReference must be AGL or AMSL, got 'WGS84'",
    ),
    (
        "lnan.json",
        _ed(_circle_at(), '"upperLimit": NaN, '),
        "upperLimit nan is not a finite number",
    ),
    ("none.json", '{"features": [{"identifier": "C1", "geometry": []}]}', "geometry is empty"),
    # OpenAir: what aerofiles reads without complaint
    ("dcneg.txt", _oa(CENTRE + "DC -5\n"), "dcneg.txt:6: the radius -5.0 NM must be a positive"),
    ("dcnan.txt", _oa(CENTRE + "DC nan\n"), "dcnan.txt:6: the radius nan NM must be a positive"),
    ("dczero.txt", _oa(CENTRE + "DC 0\n"), "dczero.txt:6: the radius 0.0 NM must be a positive"),
    ("dchuge.txt", _oa(CENTRE + "DC 1e6\n"), "dchuge.txt:6: the radius 1000000.0 NM = 1.852e+06"),
    ("daneg.txt", _oa(CENTRE + "DA -2,0,90\n"), "daneg.txt:6: the radius -2.0 NM must be"),
    ("dainf.txt", _oa(CENTRE + "DA 2,inf,90\n"), "dainf.txt:6: the arc's start angle inf"),
    (
        "dbnone.txt",
        _oa("DB 47:00:00 N 008:20:00 E,47:01:00 N 008:21:00 E\n" + TRIANGLE),
        "dbnone.txt:5: the arc needs a centre: give 'V X=' before it",
    ),
    ("dp91.txt", _oa("DP 91:00:00 N 008:00:00 E\n" + TRIANGLE), "dp91.txt:5: latitude 91.0"),
    ("dplon.txt", _oa("DP 47:00:00 N 181:00:00 E\n" + TRIANGLE), "dplon.txt:5: longitude 181.0"),
    (
        "dpmin.txt",
        _oa("DP 47:75:00 N 008:00:00 E\n" + TRIANGLE),
        "dpmin.txt:5: minutes 75 in '47:75:00' must be below 60",
    ),
    ("vx.txt", _oa("V X=95:00:00 N 008:20:00 E\nDC 2\n"), "vx.txt:5: latitude 95.0 is outside"),
    ("dy.txt", _oa("DY 47:00:00 N 008:20:00 E\n"), "dy.txt:5: airways (DY) are not supported"),
    (
        "noclass.txt",
        _oa(TRIANGLE, "AC\nAN T\nAL GND\nAH FL100\n"),
        "noclass.txt:1: AC needs a class",
    ),
    (
        "orphan.txt",
        _oa(TRIANGLE, "AN T\nAL GND\nAH FL100\n"),
        "orphan.txt:4: DP belongs to no airspace: no AC line before it",
    ),
    (
        "noal.txt",
        _oa(TRIANGLE, "AC R\nAN T\nAH FL100\n"),
        "noal.txt:1: airspace 'T' has no AL line",
    ),
    ("v.txt", _oa("V\n" + TRIANGLE), "v.txt:5: cannot read 'V'"),
    (
        "e400.txt",
        _oa(TRIANGLE, "AC R\nAN T\nAL GND\nAH 1e400 ft\n"),
        "e400.txt:4: altitude '1e400 ft' is not a finite number",
    ),
    (
        "eq.txt",
        _oa(TRIANGLE, "AC R\nAN T\nAL 1000 ft\nAH 1000 ft\n"),
        "eq.txt:1: T: the floor '1000 ft' (z = -0.1252 km) is not below the ceiling '1000 ft'",
    ),
]


@pytest.mark.parametrize(("name", "text", "message"), HOSTILE, ids=[h[0] for h in HOSTILE])
def test_every_hostile_file_is_refused_with_the_file_zone_and_value(
    tmp_path: Path, name: str, text: str, message: str
) -> None:
    fmt = ", format: ed269" if name.endswith(".json") else ""
    path = _mission(tmp_path, f"    - {{file: {name}{fmt}}}\n")
    (tmp_path / name).write_text(text)
    with pytest.raises(MissionError) as exc:
        load_mission(path)
    found = [p.message for p in exc.value.problems if p.path == ("airspaces", "import", 0)]
    assert any(m.startswith(f"{name}") and message in m for m in found), exc.value.problems


def test_a_zone_beyond_the_corner_or_prism_limit_is_refused(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    _geojson_file(tmp_path / "star.geojson", [_star(60)])
    path = _mission(tmp_path, "    - {file: star.geojson}\n")
    monkeypatch.setattr(imports, "MAX_CORNERS", 50)
    with pytest.raises(MissionError) as exc:
        load_mission(path)
    assert any("feature 0: Z: 60 corners inside the mission area, more than the 50" in p.message
               for p in exc.value.problems)  # fmt: skip
    monkeypatch.setattr(imports, "MAX_CORNERS", 20_000)
    monkeypatch.setattr(imports, "MAX_PRISMS", 5)
    (tmp_path / "star.geojson").touch()  # a new version: not from the cache
    with pytest.raises(MissionError) as exc:
        load_mission(path)
    assert any("star.geojson: more than 5 convex prisms" in p.message for p in exc.value.problems)


# --- files that are not files: refused at once, through the command line -----------------------


def _validate(path: Path) -> subprocess.CompletedProcess[str]:
    exe = shutil.which("uavdsl", path=str(Path(sys.executable).parent)) or shutil.which("uavdsl")
    assert exe, "console script uavdsl not installed"
    env = {k: v for k, v in os.environ.items() if k != "UAVDSL_DEBUG"}
    # the timeout only guards against a hang (the bug: reading a FIFO or /dev/zero for ever)
    return subprocess.run(
        [exe, "validate", str(path)],
        capture_output=True,
        text=True,
        cwd=path.parent,
        env=env,
        timeout=120,
        check=False,
    )


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs named pipes")
@pytest.mark.parametrize(
    ("kind", "file", "message"),
    [
        ("fifo", "pipe.geojson", "pipe.geojson: is a named pipe (FIFO), not an airspace file"),
        ("device", "/dev/zero", "/dev/zero: is a character device, not an airspace file"),
        ("link", "zero.geojson", "zero.geojson: is a character device, not an airspace file"),
    ],
)
def test_a_fifo_or_a_device_is_refused_with_exit_2(
    tmp_path: Path, kind: str, file: str, message: str
) -> None:
    if kind == "fifo":
        os.mkfifo(tmp_path / file)  # no writer: opening it for reading would block for ever
    elif kind == "link":
        (tmp_path / file).symlink_to("/dev/zero")
    proc = _validate(_mission(tmp_path, f"    - {{file: {file}}}\n"))
    out = proc.stdout + proc.stderr
    assert proc.returncode == 2, out
    assert message in out and "airspaces.import[0]: " in out
    assert "internal error" not in out and "Traceback" not in out


def test_the_command_line_warns_of_a_repair_and_refuses_latitude_91(tmp_path: Path) -> None:
    proc = _validate(_mission(tmp_path, "    - {file: hostile-ed269.json}\n"))
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    assert re.search(r"airspaces\.import\[0\]: warning: hostile-ed269\.json: feature 2: HOS-B: "
                     r"invalid polygon .* km² as written .* km² repaired", out), out  # fmt: skip
    (tmp_path / "lat91.geojson").write_text(_gj(_corners("91")))
    proc = _validate(_mission(tmp_path, "    - {file: lat91.geojson}\n"))
    out = proc.stdout + proc.stderr
    assert proc.returncode == 2, out
    assert "m.yaml:9:7: airspaces.import[0]: lat91.geojson: feature 0, ring 0, corner 2: " in out
    assert "latitude 91.0 is outside [-90, 90]" in out
