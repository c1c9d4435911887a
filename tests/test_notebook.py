"""The notebook API: ``uavdsl.load`` / ``solve`` / ``plot`` and the solution's tables, and the
plot drawing plugins' layers through their ``draw`` hooks.

The quickstart mission is solved once for the run (about 6 s; conftest's
``quickstart_solution``, which test_missions.py reads too); the tests here reuse it.
"""

from __future__ import annotations

import inspect
import json
import subprocess
import sys
import warnings
from pathlib import Path
from typing import Any

import pytest
import yaml

import uavdsl
from uavdsl.contract.plugin import Plugin, Views
from uavdsl.contract.registry import Registry, discover
from uavdsl.drawing.figure import shape_footprint, solution_figure
from uavdsl.mission.loaded import LoadedMission
from uavdsl.mission.shapes import ShapeSpec
from uavdsl.results.solution import Solution
from uavdsl_plugins.airspaces.draw import draw as draw_airspaces
from uavdsl_plugins.airspaces.plugin import AirspacesPlugin
from uavdsl_plugins.wind.draw import draw as draw_wind
from uavdsl_plugins.wind.plugin import WindPlugin

QUICKSTART = Path(__file__).resolve().parents[1] / "missions" / "quickstart.yaml"

CSV_COLUMNS = [
    "uav",
    "t_h",
    "x_km",
    "y_km",
    "z_km",
    "vx_kmh",
    "vy_kmh",
    "speed_kmh",
    "climb_kmh",
    "descent_kmh",
    "ax_kmh2",
    "ay_kmh2",
    "fuel_kg",
    "airborne",
    "altitude_band",
    "throttle_band",
]
FINE = {
    "x_km": "x",
    "y_km": "y",
    "z_km": "z",
    "vx_kmh": "vx",
    "vy_kmh": "vy",
    "speed_kmh": "speed",
    "climb_kmh": "climb",
    "descent_kmh": "descent",
    "ax_kmh2": "ax",
    "ay_kmh2": "ay",
    "fuel_kg": "fuel",
}


@pytest.fixture(scope="module")
def solution(quickstart_solution: Solution) -> Solution:
    """``uavdsl.solve(uavdsl.load(QUICKSTART), time_limit=120)``, once for the run."""
    return quickstart_solution


def with_series(sol: Solution) -> Solution:
    """The solution with plugin series of every kind: per fine step, per coarse step, and one
    of neither length (which the tables must not misplace)."""
    u = sol.uavs[0]
    series = {
        "wind.drift_x": [0.5 * t for t in range(len(u.t))],
        "wind.zone_jet": [k % 2 for k in range(len(u.airborne))],
        "odd.values": [1.0, 2.0],
    }
    return sol.model_copy(update={"uavs": [u.model_copy(update={"series": series})]})


# --- load --------------------------------------------------------------------------------------


def test_load_from_a_path_and_from_data_give_the_same_mission() -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # quickstart loads without any warning
        from_path = uavdsl.load(QUICKSTART)
        from_str = uavdsl.load(str(QUICKSTART))
        data = yaml.safe_load(QUICKSTART.read_text(encoding="utf-8"))
        from_dict = uavdsl.load(data)
    assert isinstance(from_path, LoadedMission)
    assert from_path.name == "quickstart"
    assert list(from_path.uavs) == ["UAV-1"]
    assert [w.id for w in from_path.spec.waypoints] == ["harbour", "bridge", "lighthouse"]
    assert from_path.grid.dt == pytest.approx(0.1)  # "6 min" converted to hours
    assert from_path.file == str(QUICKSTART)
    # (each load builds its Mission model for its registry: compare the data)
    assert from_str.spec.model_dump() == from_path.spec.model_dump()
    assert from_dict.spec.model_dump() == from_path.spec.model_dump()
    assert from_dict.active == from_path.active
    assert from_dict.file == "<dict>"


def test_a_warning_is_a_python_warning_with_its_location(tmp_path: Path) -> None:
    text = QUICKSTART.read_text(encoding="utf-8") + "wind: {}\n"
    path = tmp_path / "calm.yaml"
    path.write_text(text, encoding="utf-8")
    line = len(text.splitlines())
    with pytest.warns(uavdsl.MissionWarning) as record:
        mission = uavdsl.load(path)
    assert issubclass(uavdsl.MissionWarning, UserWarning)
    messages = [str(w.message) for w in record]
    assert messages == [f"{path}:{line}:1: wind: no wind given: add uniform, bands or zones"]
    found = record[0].message
    assert isinstance(found, uavdsl.MissionWarning)
    assert found.problem is not None and found.problem.path == ("wind",)
    assert [p.message for p in mission.warnings] == ["no wind given: add uniform, bands or zones"]

    data = {**yaml.safe_load(QUICKSTART.read_text(encoding="utf-8")), "wind": {}}
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # `-W error` turns it into an exception
        with pytest.raises(uavdsl.MissionWarning, match=r"^<dict>: wind: no wind given"):
            uavdsl.load(data)


def test_errors_raise_mission_error_with_every_problem() -> None:
    data = yaml.safe_load(QUICKSTART.read_text(encoding="utf-8"))
    data["time"]["steps"] = 0
    data["uavs"][0]["type"] = "no-such-type"
    with pytest.raises(uavdsl.MissionError) as caught:
        uavdsl.load(data)
    assert caught.value.file == "<dict>"
    paths = {p.path for p in caught.value.problems}
    assert ("time", "steps") in paths
    with pytest.raises(uavdsl.MissionError) as missing:
        uavdsl.load(QUICKSTART.with_name("no-such-mission.yaml"))
    assert [p.message for p in missing.value.problems] == ["no such file"]


def test_data_gets_the_checks_of_a_mission_to_solve() -> None:
    """Threads beyond this machine's cores would hang HiGHS: refused for data as for files."""
    data = yaml.safe_load(QUICKSTART.read_text(encoding="utf-8"))
    data["solver"]["threads"] = 100_000
    with pytest.raises(uavdsl.MissionError) as caught:
        uavdsl.load(data)
    assert [p.path for p in caught.value.problems] == [("solver", "threads")]


# --- solve -------------------------------------------------------------------------------------


def test_solve_gives_an_optimal_plan_with_visits(solution: Solution) -> None:
    assert solution.status == "optimal"
    assert solution.objective is not None and solution.objective > 3.0  # three sites, score 1
    assert sorted(solution.visited()) == ["bridge", "harbour", "lighthouse"]
    assert solution.solver["time_limit"] == 120  # the argument wins over the mission's 60 s
    assert solution.mission["name"] == "quickstart"


def test_solve_is_a_plain_function_beside_the_solver_package() -> None:
    import uavdsl.solver.start as start

    assert start.__name__ == "uavdsl.solver.start"
    assert callable(uavdsl.solve)
    assert list(inspect.signature(uavdsl.solve).parameters) == [
        "mission",
        "time_limit",
        "gap",
        "threads",
        "seed",
        "start",
    ]


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"time_limit": 0}, "time_limit must be > 0"),
        ({"gap": -1.0}, "gap must be >= 0"),
        ({"threads": 100_000}, "threads must be in 1.."),
        ({"start": "greedy"}, "start must be routes/grounded/none"),
    ],
)
def test_solve_refuses_bad_settings_before_building(kwargs: dict[str, Any], message: str) -> None:
    mission = uavdsl.load(QUICKSTART)
    with pytest.raises(ValueError, match=message):
        uavdsl.solve(mission, **kwargs)


# --- tables ------------------------------------------------------------------------------------


def test_dataframe_has_one_row_per_uav_and_fine_step(solution: Solution) -> None:
    import pandas as pd

    df = solution.to_dataframe()
    assert list(df.columns) == CSV_COLUMNS
    u = solution.uavs[0]
    assert len(df) == len(u.t) == len(solution.time_grid.t)
    assert df["uav"].tolist() == ["UAV-1"] * len(u.t)
    assert df["t_h"].tolist() == u.t
    for column, attr in FINE.items():
        assert df[column].tolist() == getattr(u, attr), column
    per = solution.time_grid.fine_steps + 1
    assert df["airborne"].tolist() == [u.airborne[t // per] for t in range(len(u.t))]
    for t, (alt, thr) in enumerate(zip(df["altitude_band"], df["throttle_band"], strict=True)):
        band = u.band[t // per]
        if band is None:
            assert pd.isna(alt) and pd.isna(thr)
        else:
            assert (alt, thr) == (band.altitude, band.throttle)
    assert df["airborne"].sum() == (solution.time_grid.fine_steps + 1) * sum(u.airborne)


def test_dataframe_places_plugin_series_by_their_grid(solution: Solution) -> None:
    sol = with_series(solution)
    df = sol.to_dataframe()
    assert list(df.columns) == [*CSV_COLUMNS, "odd.values", "wind.drift_x", "wind.zone_jet"]
    u = sol.uavs[0]
    per = sol.time_grid.fine_steps + 1
    assert df["wind.drift_x"].tolist() == u.series["wind.drift_x"]
    assert df["wind.zone_jet"].tolist() == [(t // per) % 2 for t in range(len(u.t))]
    assert df["odd.values"].isna().all()


def test_visits_table_matches_the_solution(solution: Solution) -> None:
    table = solution.visits
    assert list(table.columns) == ["uav", "waypoint", "step", "time_h", "distance_km", "score"]
    expected = [
        (u.id, v.waypoint, v.step, v.time, v.distance, v.score)
        for u in solution.uavs
        for v in u.visits
    ]
    assert [tuple(row) for row in table.itertuples(index=False)] == expected
    assert len(table) == 3
    assert (table["time_h"] == table["step"] * solution.time_grid.dt).all()
    assert "visits" not in Solution.model_fields  # a property, not data of solution.json
    assert "visits" not in json.loads(solution.model_dump_json())


def test_visits_table_of_a_plan_without_visits(solution: Solution) -> None:
    grounded = solution.model_copy(
        update={"uavs": [u.model_copy(update={"visits": []}) for u in solution.uavs]}
    )
    table = grounded.visits
    assert len(table) == 0
    assert list(table.columns) == ["uav", "waypoint", "step", "time_h", "distance_km", "score"]
    assert str(table["step"].dtype) == "int64"


def test_xarray_has_fine_and_coarse_dimensions(solution: Solution) -> None:
    sol = with_series(solution)
    ds = sol.to_xarray()
    grid, u = sol.time_grid, sol.uavs[0]
    assert dict(ds.sizes) == {"uav": 1, "t": len(grid.t), "k": grid.steps + 1}
    assert ds["t"].values.tolist() == grid.t
    assert ds["t"].attrs["units"] == "h"
    assert ds["t_coarse"].values.tolist() == grid.coarse_t
    assert ds["uav"].values.tolist() == ["UAV-1"]
    assert ds["type"].values.tolist() == ["heron-tp"]
    for attr in FINE.values():
        assert ds[attr].dims == ("uav", "t")
        assert ds[attr].sel(uav="UAV-1").values.tolist() == getattr(u, attr), attr
    assert ds["x"].attrs["units"] == "km" and ds["fuel"].attrs["units"] == "kg"
    assert ds["airborne"].dims == ("uav", "k")
    assert ds["airborne"].sel(uav="UAV-1").values.tolist() == u.airborne
    altitude = ds["altitude_band"].sel(uav="UAV-1").values.tolist()
    assert [a if b else None for a, b in zip(altitude, u.band, strict=True)] == [
        b.altitude if b else None for b in u.band
    ]
    assert ds["altitude_band"].isnull().values.tolist() == [[b is None for b in u.band]]
    assert ds["wind.drift_x"].dims == ("uav", "t")
    assert ds["wind.zone_jet"].dims == ("uav", "k")
    assert ds["wind.zone_jet"].values.tolist() == [u.series["wind.zone_jet"]]
    assert "odd.values" not in ds
    assert ds.attrs["status"] == "optimal"
    assert ds.attrs["objective"] == sol.objective
    # the fuel at the visits, selected by time: the coordinates are the solution's hours
    first = sol.uavs[0].visits[0]
    picked = ds["fuel"].sel(uav="UAV-1", t=first.time, method="nearest").item()
    assert picked == u.fuel[first.step * (grid.fine_steps + 1)]


def test_missing_pandas_or_xarray_names_the_extra(
    solution: Solution, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setitem(sys.modules, "pandas", None)
    monkeypatch.setitem(sys.modules, "xarray", None)
    for get in (solution.to_dataframe, lambda: solution.visits, solution.to_xarray):
        with pytest.raises(ImportError, match=r"pip install 'uavdsl\[notebook\]'"):
            get()


# --- plot --------------------------------------------------------------------------------------


def test_plot_returns_a_figure_and_leaves_the_backend_alone(
    solution: Solution, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import matplotlib
    from matplotlib.figure import Figure

    monkeypatch.chdir(tmp_path)
    before = matplotlib.get_backend()
    fig = uavdsl.plot(solution)
    assert matplotlib.get_backend() == before
    assert isinstance(fig, Figure)
    top, altitude, speed, fuel, windows, view3d = fig.axes
    assert top.get_xlabel() == "x (km east)" and fuel.get_xlabel() == "time (h)"
    assert top.get_title().startswith("quickstart: optimal")
    # waypoints, the track, its fine points, start and ground-station markers, a ring per visit
    assert len(top.lines) == 3 + 2 + 2 + 3
    assert altitude.lines[0].get_ydata().tolist() == solution.uavs[0].z
    capacity = solution.mission["resolved_uavs"]["UAV-1"]["fuel_capacity"]
    share = [100 * f / capacity for f in solution.uavs[0].fuel]
    assert fuel.lines[0].get_ydata().tolist() == pytest.approx(share)
    assert len(speed.lines) == 2 + 2  # |v|, band θ, and the stall and top speed
    # one window bar per waypoint, a marker per visit at its time
    assert len(windows.collections) == 3
    visits = sorted(v.time for v in solution.uavs[0].visits)
    assert sorted(line.get_xdata()[0] for line in windows.lines) == visits
    assert view3d.name == "3d"
    assert list(tmp_path.iterdir()) == []  # nothing written


def test_plot_into_a_given_axes_draws_the_top_view_there(solution: Solution) -> None:
    from matplotlib.figure import Figure

    mine = Figure()
    ax = mine.add_subplot()
    assert len(ax.lines) == 0
    fig = uavdsl.plot(solution, ax=ax)
    assert fig is mine
    assert fig.axes == [ax]  # no profile panels added
    assert len(ax.lines) == 10  # as on the full figure
    track = ax.lines[3]
    assert track.get_label() == "UAV-1 (heron-tp)"
    assert track.get_xdata()[0] == solution.uavs[0].x[0]


def test_import_uavdsl_is_light() -> None:
    heavy = ("pyomo", "pandas", "xarray", "matplotlib", "highspy")
    code = (
        "import json, sys, uavdsl; "
        "print(json.dumps(sorted({m.split('.')[0] for m in sys.modules})))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=60
    )
    loaded = set(json.loads(out.stdout))
    assert "uavdsl" in loaded
    assert loaded.isdisjoint(heavy), loaded & set(heavy)


# --- drawing through the plugins' hooks --------------------------------------------------------

CALLS: list[tuple[str, Any]] = []


class Zeta(Plugin):
    """Required by Alpha: its layer comes first although its name sorts last."""

    name = "zeta"
    default_active = True

    def draw(self, mission: LoadedMission, solution: Solution, cfg: Any, views: Views) -> None:
        CALLS.append((self.name, (mission, solution, cfg, views, len(views.map.lines))))


class Alpha(Zeta):
    name = "alpha"
    requires = ("zeta",)


def test_the_plot_calls_every_active_plugins_draw_hook(solution: Solution) -> None:
    registry = discover(extra=[Zeta, Alpha])
    # plugins absent from the embedded mission's active list were off for that solve
    on = [*solution.mission["active_plugins"], "alpha", "zeta"]
    mission = {**solution.mission, "active_plugins": on}
    solved = solution.model_copy(update={"mission": mission})
    CALLS.clear()
    fig = solution_figure(solved, registry=registry)
    assert [name for name, _ in CALLS] == ["zeta", "alpha"]
    for _, (loaded, sol, cfg, views, lines) in CALLS:
        assert isinstance(loaded, LoadedMission) and loaded.name == "quickstart"
        assert sol is solved
        assert cfg is None  # no Config: no section
        assert views.map is fig.axes[0] and views.fuel is fig.axes[3]
        assert views.windows is fig.axes[4] and views.view3d is fig.axes[5]
        assert lines == 10  # the core's layers are drawn first
    CALLS.clear()
    solution_figure(solution, registry=registry)  # the original solve had them off
    assert CALLS == []


def drawing_registry() -> Registry:
    """The installed plugins with ``airspaces`` and ``wind`` drawing their layers (what their
    one-line ``draw`` methods do)."""

    class DrawingAirspaces(AirspacesPlugin):
        def draw(self, mission: LoadedMission, solution: Solution, cfg: Any, views: Views) -> None:
            draw_airspaces(mission, solution, cfg, views)

    class DrawingWind(WindPlugin):
        def draw(self, mission: LoadedMission, solution: Solution, cfg: Any, views: Views) -> None:
            draw_wind(mission, solution, cfg, views)

    full = discover()
    registry = Registry()
    swap: dict[str, type[Plugin]] = {"airspaces": DrawingAirspaces, "wind": DrawingWind}
    for name, plugin in full.plugins.items():
        registry.add(swap.get(name, type(plugin)), full.origins[name])
    return registry


def test_airspaces_and_wind_zones_are_drawn_by_their_plugins(solution: Solution) -> None:
    mission = {
        **solution.mission,
        "airspaces": {
            "zones": [
                {
                    "id": "R1",
                    "prism": {"footprint": [[100, 100], [150, 100], [150, 150]], "ceiling": 14},
                },
                # reaches beyond the area (x ≤ 200): drawn clipped; it moves
                {
                    "id": "R2",
                    "box": {"min": [150, 0, 0], "max": [260, 40, 14]},
                    "velocity": [10, 0, 0],
                },
            ]
        },
        "wind": {
            "zones": [
                {
                    "id": "jet",
                    "box": {"min": [0, 150, 0], "max": [90, 200, 14]},
                    "wind": [50, 0],
                    "active": [0.5, 1.0],
                }
            ]
        },
        "active_plugins": [*solution.mission["active_plugins"], "airspaces", "wind"],
    }
    solved = solution.model_copy(update={"mission": mission})
    top = solution_figure(solved, registry=drawing_registry()).axes[0]

    def corners(patch: Any) -> set[tuple[float, float]]:
        return {(round(float(x), 6), round(float(y), 6)) for x, y in patch.get_xy()}

    from matplotlib.patches import Polygon

    # the zones are the map's only polygons (markers, range circles and badges are not)
    r1, r2, jet = [p for p in top.patches if isinstance(p, Polygon)]
    assert corners(r1) == {(100, 100), (150, 100), (150, 150)}
    assert corners(r2) == {(150, 0), (200, 0), (200, 40), (150, 40)}
    assert corners(jet) == {(0, 150), (90, 150), (90, 200), (0, 200)}
    assert r1.get_fill() and r2.get_fill()
    assert not jet.get_fill() and jet.get_linestyle() == "--"
    labels = [t.get_text() for t in top.texts]
    assert "R1" in labels and "R2 (moves)" in labels and "jet (temporary)\n50 km/h" in labels


def test_footprints_are_convex_hulls_clipped_to_the_area() -> None:
    """A pyramid's apex projects inside its base: not a corner of the outline."""
    sides = [
        {"normal": [0, 0, -1], "offset": 0},
        {"normal": [-1, 0, 2], "offset": -100},
        {"normal": [1, 0, 2], "offset": 140},
        {"normal": [0, -1, 2], "offset": -100},
        {"normal": [0, 1, 2], "offset": 140},
    ]
    pyramid = ShapeSpec.model_validate({"halfspaces": sides})
    found = shape_footprint(pyramid, (0, 0, 0), (200, 200, 14))
    assert found is not None
    hull, centre = found
    assert [(round(x, 6), round(y, 6)) for x, y in hull] == [
        (100, 100),
        (140, 100),
        (140, 140),
        (100, 140),
    ]
    assert centre == pytest.approx((120, 120))
    outside = ShapeSpec.model_validate({"box": {"min": [300, 0, 0], "max": [400, 10, 1]}})
    assert shape_footprint(outside, (0, 0, 0), (200, 200, 14)) is None
