"""The trajectory table, defined once: ``trajectory.csv``, :meth:`Solution.to_dataframe`,
:meth:`Solution.to_xarray` and the table ``uavdsl verify`` compares with the file all come
from here, so they cannot disagree.

Rows
    One per UAV (in the solution's order) and fine step ``t`` of its ``t`` series, in step
    order. Row ``t`` lies in coarse step ``k = t // (n_f + 1)``.
Columns
    ``uav``; the fine-step core series (:data:`FINE_COLUMNS`, ``t_h`` … ``fuel_kg``: the unit in
    the name, the same unit in :attr:`Column.unit`); the coarse-step core series
    (:data:`COARSE_COLUMNS`: ``airborne``, ``altitude_band``, ``throttle_band``); then every
    plugin series any UAV has, sorted by name (:func:`trajectory_header`).
How a series is placed on the rows (the one rule, :func:`series_grid` and :func:`on_rows`)
    * *fine*: one entry per fine step (as many as the UAV's times): entry ``t`` on row ``t``;
    * *coarse*: one entry per coarse step (``steps + 1``, like ``airborne`` and the bands) or
      per coarse interval (``steps``: entry ``k`` covers ``[k, k+1)``): entry ``k`` on every row
      of coarse step ``k``, missing on a row whose ``k`` the series has no entry for (the last
      row, for a series of ``steps`` entries);
    * any other length, or a series the UAV does not have: missing on every row.

    Fine wins when the lengths coincide (``n_f = 0``; both rules then put entry ``t`` on row
    ``t`` anyway). The core's coarse columns follow the same coarse rule; the bands are missing
    where the UAV is on the ground.
Missing
    ``None`` in :func:`trajectory_rows` and :func:`table_columns`: an empty cell in
    ``trajectory.csv``, ``None``/NaN in the DataFrame, NaN (``None`` in the object arrays of the
    bands) in the xarray dataset.
The xarray dataset (:func:`dataset_variables`)
    Does not repeat a coarse series on the fine steps: fine columns lie on ``(uav, t)``, coarse
    ones on ``(uav, k)`` (coordinate ``t_coarse``), units in ``attrs``. A plugin series lies on
    ``k`` when every UAV that has it has a coarse one (padded with NaN to ``steps + 1``), else
    on ``t`` with exactly the rows' values; one that no UAV has a fitting length of is left out
    (it would hold nothing). Spreading ``k`` over ``t`` by ``k = t // (n_f + 1)`` gives the
    table's columns.

Up to issue 18 ``trajectory.csv`` left a coarse plugin series (such as ``wind.zone_<id>``)
empty on every row while the DataFrame repeated it on its coarse step's rows and the xarray
dataset dropped a series of ``steps`` entries; all now follow the rule above.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal, NamedTuple, Protocol


class UavTrajectory(Protocol):
    """What the table reads of a trajectory (:class:`uavdsl.results.solution.UavTrajectory`;
    a protocol, so that the solution can build its tables without a cycle of imports)."""

    @property
    def id(self) -> str: ...
    @property
    def type(self) -> str: ...
    @property
    def t(self) -> list[float]: ...
    @property
    def band(self) -> Sequence[Any]: ...
    @property
    def series(self) -> Mapping[str, list[Any]]: ...


class TimeGrid(Protocol):
    """The solution's grid (:class:`uavdsl.results.solution.TimeGridData`)."""

    @property
    def steps(self) -> int: ...
    @property
    def fine_steps(self) -> int: ...
    @property
    def t(self) -> list[float]: ...
    @property
    def coarse_t(self) -> list[float]: ...


class Solution(Protocol):
    """What the table reads of a solution (:class:`uavdsl.results.solution.Solution`)."""

    @property
    def time_grid(self) -> TimeGrid: ...
    @property
    def uavs(self) -> Sequence[UavTrajectory]: ...


Grid = Literal["fine", "coarse"]


@dataclass(frozen=True)
class Column:
    """One core column of the table."""

    name: str
    """Its header in ``trajectory.csv`` and the DataFrame (unit in the name)."""
    var: str
    """The :class:`~uavdsl.results.solution.UavTrajectory` series it holds, and its variable
    in the xarray dataset (``t``: the coordinate)."""
    unit: str | None
    long_name: str
    grid: Grid

    def series(self, uav: UavTrajectory) -> list[Any]:
        """The column's series of ``uav`` as ``solution.json`` holds it (a band: its name, or
        ``None`` on the ground)."""
        if self.var == "altitude_band":
            return [b.altitude if b else None for b in uav.band]
        if self.var == "throttle_band":
            return [b.throttle if b else None for b in uav.band]
        values: list[Any] = getattr(uav, self.var)
        return values

    @property
    def attrs(self) -> dict[str, str]:
        """The variable's attributes in the xarray dataset."""
        units = {"units": self.unit} if self.unit else {}
        return {**units, "long_name": self.long_name}


def _fine(name: str, var: str, unit: str, long_name: str) -> Column:
    return Column(name, var, unit, long_name, "fine")


def _coarse(name: str, long_name: str) -> Column:
    return Column(name, name, None, long_name, "coarse")


#: The fine-step core columns, in file order (after ``uav``).
FINE_COLUMNS = (
    _fine("t_h", "t", "h", "time of the fine step"),
    _fine("x_km", "x", "km", "position x"),
    _fine("y_km", "y", "km", "position y"),
    _fine("z_km", "z", "km", "altitude"),
    _fine("vx_kmh", "vx", "km/h", "horizontal airspeed x"),
    _fine("vy_kmh", "vy", "km/h", "horizontal airspeed y"),
    _fine("speed_kmh", "speed", "km/h", "speed θ of the band (2.22)"),
    _fine("climb_kmh", "climb", "km/h", "climb rate on [t, t+1)"),
    _fine("descent_kmh", "descent", "km/h", "descent rate on [t, t+1)"),
    _fine("ax_kmh2", "ax", "km/h²", "horizontal acceleration x on [t, t+1)"),
    _fine("ay_kmh2", "ay", "km/h²", "horizontal acceleration y on [t, t+1)"),
    _fine("fuel_kg", "fuel", "kg", "remaining fuel"),
)
#: The coarse-step core columns, in file order (after the fine ones).
COARSE_COLUMNS = (
    _coarse("airborne", "airborne"),
    _coarse("altitude_band", "altitude band (missing on the ground)"),
    _coarse("throttle_band", "throttle band (missing on the ground)"),
)
#: Fine-step column → the :class:`UavTrajectory` series it holds.
TRAJECTORY_SERIES: dict[str, str] = {c.name: c.var for c in FINE_COLUMNS}
#: The core's columns in file order; plugin series follow, sorted by name.
TRAJECTORY_COLUMNS = ("uav", *TRAJECTORY_SERIES, *(c.name for c in COARSE_COLUMNS))


# --- the rule ----------------------------------------------------------------------------------


def series_grid(length: int, rows: int, steps: int) -> Grid | None:
    """Which grid a series of ``length`` entries lies on, for a UAV of ``rows`` fine steps on a
    grid of ``steps`` coarse steps: ``fine``, ``coarse`` (``steps + 1`` or ``steps`` entries) or
    ``None`` (placed nowhere)."""
    if length == rows:
        return "fine"
    if length in (steps + 1, steps):
        return "coarse"
    return None


def spread(values: Sequence[Any], rows: int, per: int) -> list[Any]:
    """A coarse series on ``rows`` fine steps of ``per`` (``n_f + 1``) per coarse step: entry
    ``t // per`` on row ``t``, ``None`` where the series has no such entry."""
    n = len(values)
    return [values[k] if k < n else None for k in (t // per for t in range(rows))]


def on_rows(values: Sequence[Any], rows: int, per: int, steps: int) -> list[Any]:
    """A plugin series' entry on every row (``None``: missing), by :func:`series_grid`."""
    grid = series_grid(len(values), rows, steps)
    if grid == "fine":
        return list(values)
    if grid == "coarse":
        return spread(values, rows, per)
    return [None] * rows


# --- the table ---------------------------------------------------------------------------------


class TrajectoryRow(NamedTuple):
    """One data row: whose, which fine step, and its cells as values in header order (``csv``
    prints ``str`` of each, ``""`` for ``None``)."""

    uav: str
    step: int
    cells: list[Any]


def per_coarse(solution: Solution) -> int:
    """``n_f + 1``: fine steps per coarse step."""
    return solution.time_grid.fine_steps + 1


def plugin_columns(solution: Solution) -> list[str]:
    """Every plugin series any UAV has, sorted by name."""
    return sorted({name for u in solution.uavs for name in u.series})


def trajectory_header(solution: Solution) -> list[str]:
    """The header: the core's columns, then every plugin series by name."""
    return [*TRAJECTORY_COLUMNS, *plugin_columns(solution)]


def misfit(solution: Solution) -> str | None:
    """Why no table can be laid out of ``solution`` (``None``: it can): a hostile file may have
    core series of other lengths than its times, or a grid without fine steps. ``uavdsl
    verify``'s format checks report that; the file's table is then neither read nor compared."""
    per = per_coarse(solution)
    if per < 1:
        return f"solution.json has {solution.time_grid.fine_steps} fine steps"
    for u in solution.uavs:
        n = len(u.t)
        coarse = (n - 1) // per + 1 if n else 0
        short = [c.var for c in FINE_COLUMNS if len(c.series(u)) != n]
        short += [a for a in ("airborne", "band") if len(getattr(u, a)) < coarse]
        if short:
            return f"the series {', '.join(short)} of {u.id} do not fit its {n} times"
    return None


def uav_columns(solution: Solution, uav: UavTrajectory, plugins: Sequence[str]) -> list[list[Any]]:
    """The table's columns of one UAV (header order, ``plugins`` the plugin columns), each with
    one value per row; needs a solution that fits (:func:`misfit`)."""
    rows, per, steps = len(uav.t), per_coarse(solution), solution.time_grid.steps
    out: list[list[Any]] = [[uav.id] * rows]
    out += [list(c.series(uav)) for c in FINE_COLUMNS]
    out += [spread(c.series(uav), rows, per) for c in COARSE_COLUMNS]
    out += [
        on_rows(uav.series[name], rows, per, steps) if name in uav.series else [None] * rows
        for name in plugins
    ]
    return out


def trajectory_rows(solution: Solution) -> Iterator[TrajectoryRow]:
    """The rows of the table, UAV by UAV, step by step: what ``trajectory.csv`` holds and what
    ``uavdsl verify`` compares the file with."""
    plugins = plugin_columns(solution)
    for u in solution.uavs:
        columns = uav_columns(solution, u, plugins)
        for t, cells in enumerate(zip(*columns, strict=True)):
            yield TrajectoryRow(u.id, t, list(cells))


def trajectory_csv(solution: Solution) -> str:
    """``trajectory.csv``: :func:`trajectory_header` and :func:`trajectory_rows`."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(trajectory_header(solution))
    w.writerows(row.cells for row in trajectory_rows(solution))
    return buf.getvalue()


def table_columns(solution: Solution) -> dict[str, list[Any]]:
    """The table column by column (header → one value per row): the DataFrame's data."""
    header = trajectory_header(solution)
    plugins = header[len(TRAJECTORY_COLUMNS) :]
    out: dict[str, list[Any]] = {name: [] for name in header}
    for u in solution.uavs:
        for name, values in zip(header, uav_columns(solution, u, plugins), strict=True):
            out[name] += values
    return out


# --- the xarray dataset ------------------------------------------------------------------------

Variable = tuple[tuple[str, str], Any, dict[str, str]]
"""An xarray variable as ``xr.Dataset`` takes it: (dims, values, attrs)."""


def dataset_variables(solution: Solution) -> dict[str, Variable]:
    """The data variables of :meth:`Solution.to_xarray` (see the module doc)."""
    import numpy as np

    uavs, grid = solution.uavs, solution.time_grid
    per, n_coarse = per_coarse(solution), len(grid.coarse_t)
    data: dict[str, Variable] = {
        c.var: (("uav", "t"), [c.series(u) for u in uavs], c.attrs) for c in FINE_COLUMNS[1:]
    }
    for c in COARSE_COLUMNS:
        values: Any = [c.series(u) for u in uavs]
        if c.var != "airborne":  # text: an object array keeps None as None, not 'None'
            values = np.array(values, dtype=object)
        data[c.var] = (("uav", "k"), values, c.attrs)
    for name in plugin_columns(solution):
        grids = {
            series_grid(len(u.series[name]), len(u.t), grid.steps) for u in uavs if name in u.series
        }
        attrs = {"long_name": f"plugin series {name}"}
        if grids == {"coarse"}:
            values = [_padded(u.series.get(name, []), n_coarse) for u in uavs]
            data[name] = (("uav", "k"), values, attrs)
        elif grids - {None}:
            rows = [
                on_rows(u.series[name], len(u.t), per, grid.steps) if name in u.series else []
                for u in uavs
            ]
            values = [_padded(r, len(u.t)) for r, u in zip(rows, uavs, strict=True)]
            data[name] = (("uav", "t"), values, attrs)
    return data


def dataset_coords(solution: Solution) -> dict[str, Any]:
    """The coordinates of :meth:`Solution.to_xarray`: ``uav`` (with ``type``), the fine times
    ``t`` and the coarse steps ``k`` with their times ``t_coarse``."""
    grid, time = solution.time_grid, FINE_COLUMNS[0]
    return {
        "uav": [u.id for u in solution.uavs],
        "type": ("uav", [u.type for u in solution.uavs]),
        "t": ("t", grid.t, time.attrs),
        "k": ("k", list(range(len(grid.coarse_t))), {"long_name": "coarse step"}),
        "t_coarse": ("k", grid.coarse_t, {"units": "h", "long_name": "time of the coarse step"}),
    }


def _padded(values: Sequence[Any], size: int) -> list[Any]:
    """``values`` with NaN for every missing entry and up to ``size`` entries."""
    out = [math.nan if v is None else v for v in values[:size]]
    return out + [math.nan] * (size - len(out))
