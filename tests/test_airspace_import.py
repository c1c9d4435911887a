"""Airspace import: GeoJSON, OpenAir (openAIP style) and ED-269 files become convex prisms."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import pytest
from shapely.geometry import Point, Polygon
from shapely.ops import unary_union

from uavdsl.mission.geo import LocalFrame
from uavdsl.mission.loader import load_mission
from uavdsl.mission.problems import MissionError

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
        "area: {south: 46.8, west: 7.9, north: 47.35, east: 8.7, ceiling: 14}\n"
        "uavs:\n  - {id: U1, type: heron-tp, start: {lat: 46.85, lon: 8.3}}\n"
        f"{extra}"
        "airspaces:\n  import:\n" + imports
    )
    return path


def _zones(path: Path) -> dict[str, object]:
    return {z.id: z for z in load_mission(path).configs["airspaces"].zones}


def _local(lat: float, lon: float) -> tuple[float, float]:
    return FRAME.to_local(lat, lon)[:2]


def _union(zones: dict[str, object], prefix: str) -> Polygon:
    return unary_union(
        [Polygon(z.prism.footprint) for k, z in zones.items() if k.startswith(prefix)]  # type: ignore[attr-defined]
    )


def _convex(poly: Polygon) -> bool:
    return poly.convex_hull.area - poly.area <= 1e-9 * poly.area


def test_openair_zones_become_convex_prisms_with_converted_limits(tmp_path: Path) -> None:
    zones = _zones(_mission(tmp_path, "    - {file: openaip-sample.txt}\n"))
    l_pieces = [z for k, z in zones.items() if k.startswith("LS-R12")]
    assert len(l_pieces) == 2  # the L needs two convex pieces
    for z in l_pieces:
        assert _convex(Polygon(z.prism.footprint))
        assert z.prism.floor == 0.0
        assert z.prism.ceiling == pytest.approx(10000 * FT - 0.43)  # FL100, above the origin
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
    assert circle.prism.floor == pytest.approx(2000 * FT)  # AGL: above the flat ground
    assert circle.prism.ceiling == pytest.approx(6500 * FT - 0.43)  # MSL
    prism = Polygon(circle.prism.footprint)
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
    assert all(_convex(Polygon(z.prism.footprint)) for z in u)
    ring = [
        (8.50, 46.90), (8.60, 46.90), (8.60, 47.00), (8.57, 47.00),
        (8.57, 46.93), (8.53, 46.93), (8.53, 47.00), (8.50, 47.00),
    ]  # fmt: skip
    expected = Polygon([_local(lat, lon) for lon, lat in ring])
    assert _union(zones, "U-shape").symmetric_difference(expected).area < 1e-6 * expected.area
    assert u[0].prism.ceiling == pytest.approx(6500 * FT - 0.43)  # FL65
    high = zones["high-block"]
    assert (high.prism.floor, high.prism.ceiling) == pytest.approx((3.0 - 0.43, 4.5 - 0.43))


def test_ed269_circles_polygons_and_restrictions(tmp_path: Path) -> None:
    zones = _zones(_mission(tmp_path, "    - {file: ed269-sample.json}\n"))
    assert set(zones) == {"CHE-0001", "CHE-0002"}  # NO_RESTRICTION is no no-fly zone
    heliport = zones["CHE-0001"]
    assert (heliport.prism.floor, heliport.prism.ceiling) == pytest.approx((0.0, 0.15))
    centre = Point(_local(47.05, 8.31))
    corners = [Point(p) for p in heliport.prism.footprint]
    assert min(centre.distance(p) for p in corners) >= 2.0  # circumscribed: corners outside r
    reserve = zones["CHE-0002"]
    assert reserve.prism.ceiling == pytest.approx(9000 * FT - 0.43)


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
        ("    - {file: missing.geojson}\n", "missing.geojson: No such file"),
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
    assert any(message in line and "airspaces" in line for line in lines), lines
    assert all(line.startswith(f"{path}:") for line in lines)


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
