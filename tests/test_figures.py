"""The mission figure: every output format, its layers, and the hints for missing extras."""

from __future__ import annotations

import dataclasses
import json
import sys
import types
from pathlib import Path
from typing import Any

import pytest

from uavdsl.drawing.figure import BasemapError, add_basemap, solution_figure
from uavdsl.loading.loader import load_mission_text
from uavdsl.pipeline import settings_for, solve_loaded
from uavdsl.results.files import solution_json, write_text_atomic
from uavdsl.results.solution import Solution
from uavdsl.testing import Invoke

MISSION = """\
name: fig
origin: {lat: 46.5, lon: 7.0, alt: 500 m}
time: {steps: 10, dt: 6 min, fine_steps: 1}
area: {min: [-60, -60, 0], max: [60, 60, 14]}
uavs:
  - {id: A, type: heron-tp, start: [0, 0, 0]}
  - {id: B, type: heron-tp, start: [5, 0, 0], ground_station: [0, 5, 0]}
waypoints:
  - {id: n, position: [0, 40, 0], window: [0.2, 0.6]}
  - {id: e, position: [40, 0, 0], window: [0.2, 0.6]}
  - {id: far, position: [58, 58, 0], window: [0.1, 0.2]}
airspaces:
  zones: [{id: R1, box: {min: [15, 15, 0], max: [25, 25, 6]}}]
wind:
  zones: [{id: jet, box: {min: [-40, -20, 0], max: [-20, 20, 14]}, wind: [60, 0]}]
solver: {time_limit: 60 s}
"""


@pytest.fixture(scope="module")
def solved(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Solution]:
    """A plan that sees n and e (far is out of reach): the first one HiGHS finds (gap 1.0), in
    about a second, far within the mission's 60 s; the same plan on any machine. The figures
    need a plan, not the best one."""
    mission = load_mission_text(MISSION)
    settings = dataclasses.replace(settings_for(mission), gap=1.0)
    sol = solve_loaded(mission, settings).solution
    assert sol.uavs and {"n", "e"} <= set(sol.visited())
    folder = tmp_path_factory.mktemp("fig")
    write_text_atomic(folder / "solution.json", solution_json(sol))
    return folder, sol


def test_the_figure_has_every_layer(solved: Any) -> None:
    from matplotlib.patches import Circle, Polygon

    sol: Solution = solved[1]
    fig = solution_figure(sol)
    top, altitude, _speed, _fuel, windows, view3d = fig.axes
    circles = [p for p in top.patches if isinstance(p, Circle)]
    # one sensor circle per waypoint and one range circle per ground station
    assert len(circles) == 3 + 2
    polygons = [p for p in top.patches if isinstance(p, Polygon)]
    assert len(polygons) == 2  # the airspace and the wind zone
    labels = [t.get_text() for t in top.texts]
    assert any(t.startswith("far\n(not visited)") for t in labels)
    assert any(t.startswith("jet\n60 km/h") for t in labels)
    # heading arrows: one quiver per UAV that moves
    assert len([c for c in top.collections if type(c).__name__ == "Quiver"]) == sum(
        1 for u in sol.uavs if any(u.airborne)
    )
    colours = {line.get_label(): line.get_color() for line in top.lines if "(" in line.get_label()}
    assert len(set(colours.values())) == 2  # one colour per UAV
    assert altitude.patches or altitude.lines  # airspace floor/ceiling spans
    assert len(windows.get_yticklabels()) == 3
    assert view3d.name == "3d"
    assert fig.legends  # the legend sits below, off the map
    (x0, x1), (y0, y1) = top.get_xlim(), top.get_ylim()
    assert x0 < -60 < 60 < x1 and y0 < -60 < 60 < y1 and x1 - x0 < 140  # the area, not 185 km


def test_labels_do_not_overlap(solved: Any) -> None:
    fig = solution_figure(solved[1])
    top = fig.axes[0]
    renderer = fig.canvas.get_renderer()
    boxes = [t.get_window_extent(renderer) for t in top.texts if "\n" in t.get_text()][:3]
    for i, a in enumerate(boxes):
        for b in boxes[i + 1 :]:
            assert not a.overlaps(b)


@pytest.mark.parametrize("suffix", [".png", ".pdf", ".svg", ".html"])
def test_plot_writes_each_format(solved: Any, suffix: str, tmp_path: Path, invoke: Invoke) -> None:
    target = tmp_path / f"plan{suffix}"
    result = invoke("plot", solved[0], "-o", target)
    assert result.exit_code == 0, result.output
    head = target.read_bytes()[:200]
    expected = {".png": b"\x89PNG", ".pdf": b"%PDF", ".svg": b"<?xml", ".html": b"<html"}
    assert expected[suffix] in head
    if suffix == ".html":
        text = target.read_text()
        assert "plotly" in text and json.dumps("A (heron-tp)") in text


def test_plot_refuses_unknown_suffix_and_names_the_missing_extra(
    solved: Any, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, invoke: Invoke
) -> None:
    bad = invoke("plot", solved[0], "-o", tmp_path / "x.jpg")
    assert bad.exit_code == 2 and ".png" in bad.output
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(
        importlib.util, "find_spec", lambda name, *a: None if name == "plotly" else real(name, *a)
    )
    missing = invoke("plot", solved[0], "-o", tmp_path / "x.html")
    assert missing.exit_code == 2 and "pip install 'uavdsl[html]'" in missing.output


def test_basemap_reprojects_tiles_into_the_local_frame(
    solved: Any, monkeypatch: pytest.MonkeyPatch
) -> None:
    calls: list[dict[str, Any]] = []
    fake = types.ModuleType("contextily")
    fake.providers = types.SimpleNamespace(  # type: ignore[attr-defined]
        OpenStreetMap=types.SimpleNamespace(Mapnik="osm")
    )
    fake.add_basemap = lambda ax, **kw: calls.append(kw)  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "contextily", fake)
    fig = solution_figure(solved[1])
    add_basemap(solved[1], fig.axes[0])
    (call,) = calls
    assert (
        "+proj=aeqd" in call["crs"] and "+lat_0=46.5" in call["crs"] and "+units=km" in call["crs"]
    )
    assert call["source"] == "osm" and call["zorder"] == 0
    local = solved[1].model_copy(update={"mission": {**solved[1].mission, "origin": None}})
    with pytest.raises(BasemapError, match="origin"):
        add_basemap(local, fig.axes[0])
