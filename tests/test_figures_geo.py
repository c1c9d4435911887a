"""The figure of a geographic mission and of aircraft sharing an airfield: the latitude/longitude
graticule (matplotlib and HTML), ``uavdsl plot --basemap``, start/home/ground-station markers
that all stay visible, the labelled range circles and speed limits, and the notebook figure's
documented size."""

from __future__ import annotations

import dataclasses
import importlib.machinery
import importlib.util
import math
import re
import sys
import types
from pathlib import Path
from typing import Any

import pytest

from uavdsl.drawing.figure import COL_POINTS, MARKERS, ROW_POINTS, solution_figure
from uavdsl.drawing.graticule import choose_step, degrees_label
from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.geo import LocalFrame
from uavdsl.mission.loaded import LoadedMission
from uavdsl.pipeline import settings_for, solve_loaded
from uavdsl.results.files import solution_json, write_text_atomic
from uavdsl.results.solution import Solution
from uavdsl.testing import Invoke

ROOT = Path(__file__).resolve().parents[1]

#: Two Herons from one airfield (start and ground station at the origin) to one home
#: elsewhere, a range circle that shows inside the area.
MISSION = """\
name: figgeo
origin: {lat: 47.092, lon: 8.305, alt: 0.426}
time: {steps: 8, dt: 6 min, fine_steps: 1}
area: {min: [-50, -50, 0], max: [50, 50, 14]}
uavs:
  - {id: A, type: heron-tp, start: [0, 0, 0], end: [20, -20, 0]}
  - {id: B, type: heron-tp, start: [0, 0, 0], end: [20, -20, 0]}
waypoints:
  - {id: n, position: [0, 30, 0], window: [0.2, 0.6]}
  - {id: e, position: [30, 0, 0], window: [0.2, 0.6]}
operating_range: {range: 40 km}
solver: {time_limit: 30 s}
"""

DEGREES = re.compile(r"^(\d+(?:\.\d+)?)°([NSEW])$")


@pytest.fixture(scope="module")
def plan() -> tuple[LoadedMission, Solution]:
    """The first plan HiGHS finds (gap 1.0): the figures need a plan, not the best one."""
    mission = load_mission_text(MISSION)
    settings = dataclasses.replace(settings_for(mission), gap=1.0)
    sol = solve_loaded(mission, settings).solution
    assert [u.id for u in sol.uavs] == ["A", "B"]
    return mission, sol


def _local(sol: Solution) -> Solution:
    """The same plan in a mission without an origin (its positions are km already)."""
    return sol.model_copy(update={"mission": {**sol.mission, "origin": None}})


def _signed(label: str) -> tuple[str, float]:
    match = DEGREES.match(label)
    assert match, label
    value = float(match[1])
    kind = "lat" if match[2] in "NS" else "lon"
    return kind, -value if match[2] in "SW" else value


def _by_gid(artists: Any, gid: str) -> list[Any]:
    """The artists of one ``gid`` (``graticule``, ``start:A``; ``start:`` is a shared place)."""
    return [a for a in artists if a.get_gid() == gid]


def test_graticule_lines_and_labels_lie_on_their_parallels_and_meridians(plan: Any) -> None:
    _, sol = plan
    frame = LocalFrame(47.092, 8.305, 0.426)
    top = solution_figure(sol).axes[0]
    lines = _by_gid(top.lines, "graticule")
    kinds = [_signed(line.get_label().removeprefix("_")) for line in lines]
    lats = sorted(v for k, v in kinds if k == "lat")
    lons = sorted(v for k, v in kinds if k == "lon")
    assert len(lats) >= 3 and len(lons) >= 3  # ~0.9° of latitude, ~1.3° of longitude
    assert all(46.5 < v < 47.6 for v in lats) and all(7.6 < v < 9.05 for v in lons)
    step = round(lats[1] - lats[0], 9)
    assert step in (0.1, 0.2, 0.25) and all(abs(v / step - round(v / step)) < 1e-9 for v in lats)
    for line, (kind, value) in zip(lines, kinds, strict=True):
        for x, y in line.get_xydata()[::6]:
            lat, lon, _ = frame.to_geodetic(float(x), float(y))
            assert abs((lat if kind == "lat" else lon) - value) < 1e-6
    labels = _by_gid(top.texts, "graticule")
    assert {t.get_text() for t in labels} <= {line.get_label()[1:] for line in lines}
    (x0, _), (y0, _) = top.get_xlim(), top.get_ylim()
    seen = set()
    for text in labels:
        kind, value = _signed(text.get_text())
        x, y = text.xy
        lat, lon, _ = frame.to_geodetic(x, y)
        assert abs((lat if kind == "lat" else lon) - value) < 1e-6
        # parallels are named on the left edge, meridians on the bottom edge
        assert abs((x - x0) if kind == "lat" else (y - y0)) < 1e-6
        seen.add(kind)
    assert seen == {"lat", "lon"}
    assert any(t.get_text().endswith("°N") for t in labels)
    assert any(t.get_text().endswith("°E") for t in labels)


def test_a_mission_without_origin_has_no_graticule(plan: Any) -> None:
    top = solution_figure(_local(plan[1])).axes[0]
    assert not _by_gid(top.lines, "graticule") and not _by_gid(top.texts, "graticule")
    assert not any("°" in t.get_text() for t in top.texts)
    assert top.get_xlabel() == "x (km east)"


def test_html_map_has_the_graticule_only_with_an_origin(plan: Any) -> None:
    pytest.importorskip("plotly")
    from uavdsl.drawing.html import html_figure

    frame = LocalFrame(47.092, 8.305, 0.426)
    fig = html_figure(plan[1])
    lines = [t for t in fig.data if t.legendgroup == "graticule" and t.mode == "lines"]
    assert {_signed(t.name)[0] for t in lines} == {"lat", "lon"}
    for trace in lines:
        kind, value = _signed(trace.name)
        for x, y in list(zip(trace.x, trace.y, strict=True))[::8]:
            lat, lon, _ = frame.to_geodetic(x, y)
            assert abs((lat if kind == "lat" else lon) - value) < 1e-6
    (labels,) = [t for t in fig.data if t.mode == "text" and t.name == "graticule"]
    assert all(DEGREES.match(text) for text in labels.text)
    assert list(fig.layout.xaxis.range) == pytest.approx([-53.0, 53.0])
    names = {t.name for t in fig.data}
    assert {"A start", "B start", "A home", "A ground station", "B ground station"} <= names
    local = html_figure(_local(plan[1]))
    assert not [t for t in local.data if t.name and "°" in t.name]


def test_html_markers_of_a_shared_airfield_nest(plan: Any) -> None:
    """The plotly map cannot shift markers by pixels: at one place they nest instead, each
    UAV's larger than the next one's, each kind drawn over the larger kind before it."""
    pytest.importorskip("plotly")
    from uavdsl.drawing.html import MARKERS as HTML_MARKERS
    from uavdsl.drawing.html import html_figure

    data = list(html_figure(plan[1]).data)
    order = [t.name for t in data]
    for kind in HTML_MARKERS:
        a, b = (data[order.index(f"{uid} {kind}")] for uid in ("A", "B"))
        assert (a.x, a.y) == (b.x, b.y)  # one place: the airfield, or the shared home
        assert a.marker.size > b.marker.size  # B's on top of A's, A's still round it
        assert a.marker.color != b.marker.color
        assert order.index(f"A {kind}") < order.index(f"B {kind}")
    kinds = [name.split(" ", 1)[1] for name in order if name and name[:2] in ("A ", "B ")]
    kinds = [k for k in kinds if k in HTML_MARKERS]
    assert kinds == sorted(kinds, key=list(HTML_MARKERS).index)  # kind by kind, largest first
    smallest_star = min(data[order.index(f"{u} ground station")].marker.size for u in "AB")
    largest_start = max(data[order.index(f"{u} start")].marker.size for u in "AB")
    assert smallest_star > largest_start  # the stars show round the triangles
    # a marker alone at its place keeps its kind's size
    mission = dict(plan[1].mission)
    mission["uavs"] = [mission["uavs"][0], {**mission["uavs"][1], "ground_station": [10, 10, 0]}]
    apart = list(html_figure(plan[1].model_copy(update={"mission": mission})).data)
    (alone,) = [t for t in apart if t.name == "B ground station"]
    assert (alone.x, alone.y, alone.marker.size) == (
        (10.0,),
        (10.0,),
        HTML_MARKERS["ground station"][1],
    )


def _screen(line: Any) -> Any:
    """Where a one-point line's marker is drawn (pixels)."""
    return line.get_transform().transform(line.get_xydata())[0]


def test_markers_of_a_shared_airfield_all_stay_visible(plan: Any) -> None:
    _, sol = plan
    fig = solution_figure(sol)
    top = fig.axes[0]
    px = fig.dpi / 72
    places = {"start": (0.0, 0.0), "ground station": (0.0, 0.0), "home": (20.0, -20.0)}
    rows = {}
    for kind, (marker, size, _) in MARKERS.items():
        a, b = (_by_gid(top.lines, f"{kind}:{uid}") for uid in ("A", "B"))
        assert len(a) == len(b) == 1, kind
        (a,), (b,) = a, b
        assert a.get_marker() == b.get_marker() == marker and a.get_markersize() == size
        assert a.get_color() != b.get_color()  # each in its UAV's colour
        # one place in data, side by side on the screen
        assert tuple(a.get_xydata()[0]) == tuple(b.get_xydata()[0]) == places[kind]
        (ax_, ay), (bx, by) = _screen(a), _screen(b)
        assert bx - ax_ == pytest.approx(COL_POINTS * px) and ay == pytest.approx(by)
        rows[kind] = (ax_, bx, ay)
    assert len({m for m, _, _ in MARKERS.values()}) == 3  # a shape and a size per kind
    assert len({s for _, s, _ in MARKERS.values()}) == 3
    # the airfield: a row of starts above a row of ground stations, round the place's dot
    airfield, home = (top.transData.transform(places[k]) for k in ("start", "home"))
    assert rows["start"][2] - rows["ground station"][2] == pytest.approx(ROW_POINTS * px)
    middle = [(rows[k][0] + rows[k][1]) / 2 for k in ("start", "ground station")]
    assert middle == pytest.approx([airfield[0]] * 2)
    assert (rows["start"][2] + rows["ground station"][2]) / 2 == pytest.approx(airfield[1])
    # the shared home: one row, centred on its place
    assert ((rows["home"][0] + rows["home"][1]) / 2, rows["home"][2]) == pytest.approx(tuple(home))
    dots = [tuple(d.get_offsets()[0]) for d in _by_gid(top.collections, "place")]
    assert sorted(dots) == [(0.0, 0.0), (20.0, -20.0)]
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    for entry in ("start", "home (end of plan", "ground station", "shared place"):
        assert any(t.startswith(entry) for t in legend), entry
    # in axes of the caller's, the legend says the same
    from matplotlib.figure import Figure

    own = Figure().add_subplot()
    solution_figure(sol, ax=own)
    texts = [t.get_text() for t in own.get_legend().get_texts()]
    assert "ground station" in texts and any(t.startswith("home (end of plan") for t in texts)


def test_markers_apart_are_not_moved(plan: Any) -> None:
    """B's ground station moved off the airfield: alone at its place, drawn where it is."""
    _, sol = plan
    data = dict(sol.mission)
    data["uavs"] = [data["uavs"][0], {**data["uavs"][1], "ground_station": [10, 10, 0]}]
    fig = solution_figure(sol.model_copy(update={"mission": data}))
    top = fig.axes[0]
    (b,) = _by_gid(top.lines, "ground station:B")
    assert tuple(_screen(b)) == pytest.approx(tuple(top.transData.transform((10.0, 10.0))))
    airfield = top.transData.transform((0.0, 0.0))
    (a,) = _by_gid(top.lines, "ground station:A")  # the lower row, alone in it
    low = (airfield[0], airfield[1] - ROW_POINTS * fig.dpi / 72 / 2)
    assert tuple(_screen(a)) == pytest.approx(low)
    (start,) = _by_gid(top.lines, "start:A")  # the upper row, beside B's start
    assert _screen(start)[0] < airfield[0] and _screen(start)[1] > airfield[1]
    assert len(_by_gid(top.collections, "place")) == 2  # the airfield and the home


def test_a_home_at_the_start_is_the_start_marker(plan: Any) -> None:
    """A plan that ends where it started shows its start there, no second marker."""
    _, sol = plan
    a = sol.uavs[0]
    back = a.model_copy(update={"x": [*a.x[:-1], a.x[0]], "y": [*a.y[:-1], a.y[0]]})
    top = solution_figure(sol.model_copy(update={"uavs": [back, sol.uavs[1]]})).axes[0]
    assert not _by_gid(top.lines, "home:A") and _by_gid(top.lines, "home:B")
    assert _by_gid(top.lines, "start:A")


def test_range_circles_are_labelled_on_the_circle(plan: Any) -> None:
    from matplotlib.colors import to_rgb

    _, sol = plan
    top = solution_figure(sol).axes[0]
    points = []
    for uid in ("A", "B"):
        (circle,) = [p for p in top.patches if p.get_gid() == f"range:{uid}"]
        (label,) = _by_gid(top.texts, f"range:{uid}")
        assert label.get_text() == f"{uid} range 40 km"
        assert math.hypot(*label.xy) == pytest.approx(40.0)  # on the circle round (0, 0)
        assert -50 < label.xy[0] < 50 and -50 < label.xy[1] < 50  # inside the area
        assert to_rgb(label.get_color()) == pytest.approx(to_rgb(circle.get_edgecolor()))
        points.append(label.xy)
    assert math.dist(*points) > 5  # one circle, two names, apart


def test_a_range_circle_beyond_the_map_is_named_in_the_legend(plan: Any) -> None:
    _, sol = plan
    far = sol.model_copy(update={"mission": {**sol.mission, "operating_range": {"range": 500}}})
    fig = solution_figure(far)
    assert not _by_gid(fig.axes[0].texts, "range:A") and not _by_gid(fig.axes[0].texts, "range:B")
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert "A range 500 km" in legend and "B range 500 km" in legend


def test_both_circles_of_the_altitude_mode_are_labelled(plan: Any) -> None:
    mission, sol = plan
    section = {"mode": "altitude", "rho_alt": 1.0, "rho_init": 30.0}
    top = solution_figure(
        sol.model_copy(update={"mission": {**sol.mission, "operating_range": section}})
    ).axes[0]
    texts = sorted(t.get_text() for t in _by_gid(top.texts, "range:A"))
    low = mission.uavs["A"].min_altitude
    assert texts == [f"A range 38 km at {low:g} km altitude", "A range 52 km"]  # 14 km up: 52


def test_speed_limits_are_named_per_aircraft_in_its_colour(plan: Any) -> None:
    mission, sol = plan
    fig = solution_figure(sol)
    top, speed = fig.axes[0], fig.axes[2]
    tracks = {line.get_label().split()[0]: line.get_color() for line in top.lines
              if line.get_label().endswith("(heron-tp)")}  # fmt: skip
    offsets = []
    for uid in ("A", "B"):
        params = mission.uavs[uid]
        labels = {t.get_text(): t for t in _by_gid(speed.texts, f"speed limit:{uid}")}
        low, high = f"{uid} v̲ {params.min_speed:.0f}", f"{uid} v̄ {params.max_speed:.0f}"
        assert set(labels) == {low, high}
        assert labels[low].xy[1] == params.min_speed and labels[high].xy[1] == params.max_speed
        for text in labels.values():
            assert text.get_color() == tracks[uid]
            (line,) = [
                ln for ln in speed.lines
                if ln.get_label() == f"_{uid} {text.get_text().split()[1]}"
            ]  # fmt: skip
            assert line.get_ydata()[0] == text.xy[1] and line.get_color() == tracks[uid]
        offsets.append(labels[low].xyann)
    assert offsets[0] != offsets[1]  # equal limits: the names are stacked, not on each other


def test_notebook_figure_has_the_documented_size(plan: Any) -> None:
    import uavdsl

    doc = (ROOT / "docs" / "notebook.md").read_text(encoding="utf-8")
    (width, height), *_ = re.findall(r"Figure\((\d+)x(\d+)\)", doc)
    inches = re.search(r"Figure` of (\d+) × (\d+) inches at (\d+) dpi", doc)
    assert inches, "docs/notebook.md states the figure's size in inches"
    fig = uavdsl.plot(plan[1])
    assert tuple(fig.get_size_inches()) == (float(inches[1]), float(inches[2]))
    assert fig.dpi == float(inches[3])
    assert (fig.bbox.width, fig.bbox.height) == (int(width), int(height))
    assert str(fig).startswith(f"Figure({width}x{height})")


def test_degree_labels_and_steps() -> None:
    assert degrees_label(47.2, "lat", 0.2) == "47.2°N"
    assert degrees_label(-8.25, "lon", 0.25) == "8.25°W"
    assert degrees_label(-0.5, "lat", 0.5) == "0.5°S"
    assert degrees_label(0.0, "lon", 1.0) == "0°"
    assert degrees_label(8.0, "lon", 1.0) == "8°E"
    assert choose_step(0.9) == 0.2 and choose_step(1.3) == 0.25 and choose_step(0.05) == 0.01


# --- uavdsl plot --basemap -------------------------------------------------------------------


@pytest.fixture(scope="module")
def folders(plan: Any, tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """The plan written as ``solution.json``: of the geographic mission, and without origin."""
    geo, local = tmp_path_factory.mktemp("geo"), tmp_path_factory.mktemp("local")
    write_text_atomic(geo / "solution.json", solution_json(plan[1]))
    write_text_atomic(local / "solution.json", solution_json(_local(plan[1])))
    return geo, local


def _fake_contextily(monkeypatch: pytest.MonkeyPatch, fail: bool = False) -> list[Any]:
    """A stand-in for contextily (no tiles are fetched): records each ``add_basemap`` call's
    axes and arguments; ``fail``: the tile server cannot be reached."""
    calls: list[Any] = []

    def add_basemap(ax: Any, **kw: Any) -> None:
        if fail:
            raise ConnectionError("tile.openstreetmap.org: name resolution failed")
        calls.append((ax, kw))

    fake = types.ModuleType("contextily")
    fake.__spec__ = importlib.machinery.ModuleSpec("contextily", None)
    fake.providers = types.SimpleNamespace(  # type: ignore[attr-defined]
        OpenStreetMap=types.SimpleNamespace(Mapnik="osm")
    )
    fake.add_basemap = add_basemap  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "contextily", fake)
    return calls


def test_plot_basemap_lays_tiles_under_the_map(
    folders: Any, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, invoke: Invoke
) -> None:
    calls = _fake_contextily(monkeypatch)
    target = tmp_path / "map.png"
    result = invoke("plot", folders[0], "-o", target, "--basemap")
    assert result.exit_code == 0, result.output
    assert target.read_bytes().startswith(b"\x89PNG")
    ((ax, kw),) = calls
    assert ax.get_xlabel() == "x (km east)"  # the map, not a time panel
    assert (
        "+proj=aeqd" in kw["crs"] and "+lat_0=47.092" in kw["crs"] and "+lon_0=8.305" in kw["crs"]
    )
    assert kw["source"] == "osm"
    graticule = _by_gid(ax.lines, "graticule")
    assert graticule and kw["zorder"] < min(line.get_zorder() for line in graticule)
    plain = invoke("plot", folders[0], "-o", tmp_path / "plain.png")
    assert plain.exit_code == 0 and len(calls) == 1  # tiles only when asked for


def test_plot_basemap_without_contextily_names_the_extra(
    folders: Any, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, invoke: Invoke
) -> None:
    monkeypatch.setitem(sys.modules, "contextily", None)  # an import fails, as when missing
    real = importlib.util.find_spec
    monkeypatch.setattr(
        importlib.util,
        "find_spec",
        lambda name, *a: None if name == "contextily" else real(name, *a),
    )
    target = tmp_path / "map.png"
    result = invoke("plot", folders[0], "-o", target, "--basemap")
    assert result.exit_code == 2
    assert "--basemap needs contextily: pip install 'uavdsl[basemap]'" in result.output
    assert not target.exists()


def test_plot_basemap_refuses_what_it_cannot_draw(
    plan: Any, folders: Any, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, invoke: Invoke
) -> None:
    calls = _fake_contextily(monkeypatch)
    local = invoke("plot", folders[1], "-o", tmp_path / "local.png", "--basemap")
    assert local.exit_code == 2 and "--basemap needs a geographic mission (`origin" in local.output
    html = invoke("plot", folders[0], "-o", tmp_path / "map.html", "--basemap")
    assert html.exit_code == 2 and "the .html figure has none" in html.output
    assert not calls and not list(tmp_path.iterdir())
    from uavdsl.drawing.figure import BasemapError, plot_solution

    with pytest.raises(BasemapError, match=r"\.png, \.pdf or \.svg figure only"):
        plot_solution(_local(plan[1]), tmp_path / "api.html", basemap=True)
    assert not list(tmp_path.iterdir())


def test_plot_basemap_reports_an_unreachable_tile_server(
    folders: Any, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, invoke: Invoke
) -> None:
    _fake_contextily(monkeypatch, fail=True)
    target = tmp_path / "map.png"
    result = invoke("plot", folders[0], "-o", target, "--basemap")
    assert result.exit_code == 2
    assert "error: no basemap tiles:" in result.output and "name resolution" in result.output
    assert not target.exists()
