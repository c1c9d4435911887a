"""The trajectory table is defined once (:mod:`uavdsl.results.table`): ``trajectory.csv``, the
DataFrame, the xarray dataset and the table ``uavdsl verify`` expects hold the same values, on a
solved mission whose wind zone adds a plugin series per coarse step (``wind.zone_jet``).

Also the rules that exist once beside it: the atomic write of every file
(:func:`uavdsl.results.files.atomic_file`) and the objective's gap and bounds rules
(:mod:`uavdsl.results.objective`).

The mission (two UAVs, T = 10, one fine step, a tailwind zone both fly through) is solved once
for the module (about 8 s).
"""

from __future__ import annotations

import csv
import io
import math
import os
from pathlib import Path
from typing import Any

import pytest
import yaml

import uavdsl
from uavdsl.results.files import (
    OutputExistsError,
    atomic_file,
    trajectory_csv,
    write_bytes_atomic,
    write_outputs,
)
from uavdsl.results.objective import bounds_sum, relative_gap, within_gap
from uavdsl.results.solution import Solution
from uavdsl.results.table import (
    TRAJECTORY_COLUMNS,
    on_rows,
    series_grid,
    trajectory_header,
    trajectory_rows,
)
from uavdsl.verify import verify_result

MISSION = """
name: table-wind
time: {steps: 10, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [300, 150, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 75, 0], end: [170, 75, 0]}
  - {id: UAV-2, type: rq-5a-hunter, start: [40, 60, 0]}
waypoints:
  - {id: W, position: [150, 75, 0], window: [0, 0.5]}
  - {id: V, position: [60, 90, 0], window: [0.3, 0.8]}
wind:
  zones:
    - {id: jet, box: {min: [0, 50, 0], max: [300, 100, 14]}, wind: [100, 0]}
"""
#: The header of trajectory.csv before the plugin series (the format of earlier versions).
CORE_HEADER = [
    "uav", "t_h", "x_km", "y_km", "z_km", "vx_kmh", "vy_kmh", "speed_kmh", "climb_kmh",
    "descent_kmh", "ax_kmh2", "ay_kmh2", "fuel_kg", "airborne", "altitude_band", "throttle_band",
]  # fmt: skip

#: CSV column → its variable in the xarray dataset, where the names differ (units in attrs).
XARRAY_NAMES = {
    "x_km": "x", "y_km": "y", "z_km": "z", "vx_kmh": "vx", "vy_kmh": "vy", "speed_kmh": "speed",
    "climb_kmh": "climb", "descent_kmh": "descent", "ax_kmh2": "ax", "ay_kmh2": "ay",
    "fuel_kg": "fuel",
}  # fmt: skip


@pytest.fixture(scope="module")
def solved() -> Solution:
    with pytest.warns(uavdsl.MissionWarning, match="W cannot be reached"):
        mission = uavdsl.load(yaml.safe_load(MISSION))  # in calm air: the jet makes it
    sol = uavdsl.solve(mission, time_limit=120)
    assert sol.status == "optimal"
    for u in sol.uavs:  # the zone flags are per coarse step, the drift per fine step
        assert len(u.series["wind.zone_jet"]) == sol.time_grid.steps + 1
        assert len(u.series["wind.drift_x"]) == len(u.t)
    assert any(any(u.series["wind.zone_jet"]) for u in sol.uavs)  # the jet is used
    return sol


def with_more_series(sol: Solution) -> Solution:
    """``sol`` with series of every other kind too: per coarse interval (``steps`` entries),
    of no grid's length, and one that only the first UAV has."""
    steps = sol.time_grid.steps
    first, *others = sol.uavs
    extra = {
        "test.per_interval": [10.0 + k for k in range(steps)],
        "test.odd": [1.0, 2.0],
        "test.only_first": [0.25 * t for t in range(len(first.t))],
    }
    uavs = [first.model_copy(update={"series": {**first.series, **extra}})]
    uavs += [u.model_copy(update={"series": {**u.series, "test.odd": [3.0]}}) for u in others]
    return sol.model_copy(update={"uavs": uavs})


def _missing(value: Any) -> bool:
    return value is None or (isinstance(value, float) and math.isnan(value))


def _same(a: Any, b: Any) -> bool:
    """Two cells of the table: both missing, or equal (numbers as numbers)."""
    if _missing(a) or _missing(b):
        return _missing(a) and _missing(b)
    return bool(a == b)


def _xarray_rows(sol: Solution) -> dict[str, list[Any]]:
    """The dataset spread back over the table's rows: ``(uav, k)`` by ``k = t // (n_f + 1)``."""
    ds = sol.to_xarray()
    per = sol.time_grid.fine_steps + 1
    out: dict[str, list[Any]] = {}
    for column in trajectory_header(sol):
        var = XARRAY_NAMES.get(column, column)
        if column == "uav":
            out[column] = [u.id for u in sol.uavs for _ in u.t]
        elif column == "t_h":
            out[column] = [t for _ in sol.uavs for t in ds["t"].values.tolist()]
        elif var in ds:
            values = ds[var].values.tolist()
            dims = ds[var].dims
            assert dims in (("uav", "t"), ("uav", "k")), (column, dims)
            out[column] = [
                row[t] if dims[1] == "t" else row[t // per]
                for row, u in zip(values, sol.uavs, strict=True)
                for t in range(len(u.t))
            ]
        else:  # left out: a series no UAV has a fitting length of
            out[column] = [None] * sum(len(u.t) for u in sol.uavs)
    return out


def test_the_four_tables_agree(solved: Solution) -> None:
    sol = with_more_series(solved)
    header = trajectory_header(sol)
    assert header[: len(CORE_HEADER)] == CORE_HEADER == list(TRAJECTORY_COLUMNS)
    assert header[len(CORE_HEADER) :] == [
        "test.odd",
        "test.only_first",
        "test.per_interval",
        "wind.drift_x",
        "wind.drift_y",
        "wind.zone_jet",
    ]
    # verify's expectation and the CSV
    expected = list(trajectory_rows(sol))
    assert [(r.uav, r.step) for r in expected] == [
        (u.id, t) for u in sol.uavs for t in range(len(u.t))
    ]
    written = list(csv.reader(io.StringIO(trajectory_csv(sol), newline="")))
    assert written[0] == header
    assert len(written) - 1 == len(expected)
    for row, cells in zip(written[1:], (r.cells for r in expected), strict=True):
        assert row == ["" if v is None else str(v) for v in cells]
    # the DataFrame and the xarray dataset, column by column
    df = sol.to_dataframe()
    assert list(df.columns) == header
    xr_rows = _xarray_rows(sol)
    for i, column in enumerate(header):
        want = [r.cells[i] for r in expected]
        got_df = df[column].tolist()
        assert all(_same(a, b) for a, b in zip(want, got_df, strict=True)), column
        assert all(_same(a, b) for a, b in zip(want, xr_rows[column], strict=True)), column


def test_coarse_series_lie_on_the_rows_of_their_coarse_step(solved: Solution) -> None:
    sol = with_more_series(solved)
    per, steps = sol.time_grid.fine_steps + 1, sol.time_grid.steps
    df = sol.to_dataframe()
    first = sol.uavs[0]
    mine = df[df["uav"] == first.id]
    flags = first.series["wind.zone_jet"]
    assert mine["wind.zone_jet"].tolist() == [flags[t // per] for t in range(len(first.t))]
    assert mine["airborne"].tolist() == [first.airborne[t // per] for t in range(len(first.t))]
    # a series per coarse interval: entry k on [k, k+1), nothing on the last row
    interval = mine["test.per_interval"].tolist()
    assert interval[:-1] == [10.0 + t // per for t in range(len(first.t) - 1)]
    assert math.isnan(interval[-1])
    assert df["test.odd"].isna().all()
    assert df[df["uav"] != first.id]["test.only_first"].isna().all()
    # the dataset keeps the coarse series on k, and leaves out what fits nowhere
    ds = sol.to_xarray()
    assert ds["wind.zone_jet"].dims == ("uav", "k")
    assert ds["test.per_interval"].dims == ("uav", "k")
    assert ds["test.per_interval"].sizes["k"] == steps + 1
    assert ds["wind.drift_x"].dims == ("uav", "t")
    assert "test.odd" not in ds
    # the CSV: the flags in every row (earlier versions left them empty)
    table = list(csv.DictReader(io.StringIO(trajectory_csv(sol), newline="")))
    assert [int(r["wind.zone_jet"]) for r in table[: len(first.t)]] == mine[
        "wind.zone_jet"
    ].tolist()


def test_the_rule_itself() -> None:
    # T = 3 coarse steps, n_f = 1: 7 fine steps, 2 per coarse step
    assert series_grid(7, 7, 3) == "fine"
    assert series_grid(4, 7, 3) == "coarse"
    assert series_grid(3, 7, 3) == "coarse"
    assert series_grid(5, 7, 3) is None
    assert on_rows([0, 1, 2, 3], 7, 2, 3) == [0, 0, 1, 1, 2, 2, 3]
    assert on_rows([0, 1, 2], 7, 2, 3) == [0, 0, 1, 1, 2, 2, None]
    assert on_rows([9] * 5, 7, 2, 3) == [None] * 7
    # n_f = 0: fine and coarse coincide; either way entry t is on row t
    assert series_grid(4, 4, 3) == "fine"
    assert on_rows([5, 6, 7], 4, 1, 3) == [5, 6, 7, None]


def test_verify_checks_the_coarse_columns(solved: Solution, tmp_path: Path) -> None:
    folder = tmp_path / "out"
    folder.mkdir()
    write_outputs(folder, solved, None)
    report = verify_result(folder)
    assert report.ok, "\n".join(report.lines())
    rows = sum(len(u.t) for u in solved.uavs)
    assert report.checks["trajectory.csv"] == rows
    # one zone flag flipped in the file
    table = list(csv.reader(io.StringIO(trajectory_csv(solved), newline="")))
    column = table[0].index("wind.zone_jet")
    was = int(table[3][column])
    table[3][column] = str(1 - was)
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerows(table)
    (folder / "trajectory.csv").write_text(buf.getvalue(), encoding="utf-8")
    found = verify_result(folder).of("trajectory.csv")
    assert [v.message.split(" (")[0] for v in found] == [
        f"wind.zone_jet is '{1 - was}', solution.json gives {was}"
    ]
    assert found[0].uav == table[3][0]


def test_verify_accepts_the_earlier_layout_of_coarse_columns(
    solved: Solution, tmp_path: Path
) -> None:
    """A table written before the one table left a coarse plugin series empty on every row:
    such a folder still verifies; a column blanked on some rows only is still a difference."""
    folder = tmp_path / "out"
    folder.mkdir()
    write_outputs(folder, solved, None)
    table = list(csv.reader(io.StringIO(trajectory_csv(solved), newline="")))
    column = table[0].index("wind.zone_jet")

    def write(rows: list[list[str]]) -> None:
        buf = io.StringIO()
        csv.writer(buf, lineterminator="\n").writerows(rows)
        (folder / "trajectory.csv").write_text(buf.getvalue(), encoding="utf-8")

    old = [table[0], *[[*r[:column], "", *r[column + 1 :]] for r in table[1:]]]
    write(old)
    report = verify_result(folder)
    assert report.ok, "\n".join(report.lines())
    partly = [table[0], *old[1:3], *table[3:]]
    write(partly)
    found = verify_result(folder).of("trajectory.csv")
    assert [v.message.split(" is ")[0] for v in found] == ["wind.zone_jet"]


# --- atomic writes ------------------------------------------------------------------------------


def test_atomic_file_replaces_only_a_complete_file(tmp_path: Path) -> None:
    target = tmp_path / "model.lp"
    target.write_text("old", encoding="utf-8")
    with pytest.raises(RuntimeError), atomic_file(target) as tmp:
        assert tmp.parent == tmp_path and tmp.name.startswith(".model.lp.")
        tmp.write_text("half", encoding="utf-8")
        raise RuntimeError("the writer failed")
    assert target.read_text(encoding="utf-8") == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["model.lp"]  # no temporary left
    with atomic_file(target) as tmp:
        tmp.write_text("new", encoding="utf-8")  # a writer that opens the name itself
    assert target.read_text(encoding="utf-8") == "new"
    mask = os.umask(0)
    os.umask(mask)
    assert target.stat().st_mode & 0o777 == 0o666 & ~mask
    assert sorted(p.name for p in tmp_path.iterdir()) == ["model.lp"]


def test_atomic_writes_refuse_a_link(tmp_path: Path) -> None:
    elsewhere = tmp_path / "elsewhere.txt"
    elsewhere.write_text("keep", encoding="utf-8")
    link = tmp_path / "link.txt"
    link.symlink_to(elsewhere)
    with pytest.raises(OutputExistsError, match="symbolic link"), atomic_file(link):
        pass
    with pytest.raises(OutputExistsError, match="symbolic link"):
        write_bytes_atomic(link, b"data")
    assert elsewhere.read_text(encoding="utf-8") == "keep" and link.is_symlink()


# --- the objective's rules ----------------------------------------------------------------------


def test_relative_gap_and_optimal_within_the_gap() -> None:
    assert relative_gap(10.0, 10.01) == pytest.approx(1e-3)
    assert relative_gap(0.0, 0.0) == 0.0
    assert relative_gap(0.0, 1.0) is None
    assert relative_gap(None, 1.0) is None and relative_gap(1.0, math.inf) is None
    assert within_gap(10.0, 10.0009, relative=1e-4, absolute=1e-6)
    assert not within_gap(10.0, 10.0011, relative=1e-4, absolute=1e-6)
    assert within_gap(10.0, 10.0011, relative=1e-4, absolute=0.01)  # HiGHS's absolute gap
    assert not within_gap(10.0, None, relative=1.0, absolute=1.0)
    assert not within_gap(0.0, 1e-9, relative=1.0, absolute=1.0)  # relative gap undefined


def test_bounds_sum() -> None:
    bounds = {"a.x": (1.0, 0.0), "b.y": (0.5, 2.0), "c.z": (0.0, 0.25)}
    assert bounds_sum(bounds) == (1.5, 2.25)
    assert bounds_sum(bounds, {"a.x", "c.z"}) == (1.0, 0.25)
    assert bounds_sum(bounds, ["a.x", "missing"]) is None
    assert bounds_sum({}) == (0.0, 0.0)
