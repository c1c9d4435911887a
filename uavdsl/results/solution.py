"""The solution file ``solution.json``: plain data, independent of Pyomo.

Series on fine steps have one entry per ``t ∈ T_f``. Controls (``ax, ay, climb, descent``) act on
the interval ``[t, t+1)``; their last entry (at ``t = (n_f+1)T``) is 0. Series on coarse steps
(``airborne``, ``band``) have one entry per coarse step ``0..T``. How the tables
(``trajectory.csv``, :meth:`Solution.to_dataframe`, :meth:`Solution.to_xarray`) lay them out:
:mod:`uavdsl.results.table`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from uavdsl.results import table

# the table's core columns, defined in uavdsl.results.table (kept importable from here)
from uavdsl.results.table import TRAJECTORY_COLUMNS as TRAJECTORY_COLUMNS
from uavdsl.results.table import TRAJECTORY_SERIES as TRAJECTORY_SERIES

if TYPE_CHECKING:
    import pandas as pd  # type: ignore[import-untyped]
    import xarray as xr

Status = Literal["optimal", "feasible", "infeasible", "no_solution", "error"]

#: HiGHS's default ``mip_abs_gap``: the absolute gap a
#: solve asks for unless the mission's ``solver.options`` set another.
DEFAULT_ABS_GAP = 1e-6


class _Data(BaseModel):
    model_config = ConfigDict(extra="forbid", use_attribute_docstrings=True)


class TimeGridData(_Data):
    """The two-level time grid the solution lives on."""

    steps: int
    """Coarse steps ``T``."""
    dt: float
    """Coarse step length ``Δt`` (h)."""
    fine_steps: int
    """Fine steps ``n_f`` between coarse steps."""
    dt_fine: float
    """Fine step length ``Δt_f`` (h)."""
    t: list[float]
    """Time (h) of every fine step."""
    coarse_t: list[float]
    """Time (h) of every coarse step."""


class Visit(_Data):
    """A waypoint visit."""

    waypoint: str
    """Waypoint id."""
    step: int
    """Coarse index ``k`` of the visit."""
    time: float
    """Time of the visit (h)."""
    distance: float
    """True 3-D distance to the waypoint at the visit (km)."""
    score: float
    """Score gained."""


class Band(_Data):
    """The altitude and throttle band flown on one coarse step (``null`` on the ground)."""

    altitude: str
    throttle: str


class RequestedGap(_Data):
    """The gap the solve was asked to prove; ``optimal`` claims the bound lies within it
    (:func:`uavdsl.results.objective.within_gap`), so ``uavdsl verify`` needs it, and needs to
    know whether the mission asked for it."""

    relative: float
    """Relative MIP gap (``solver.gap``; HiGHS's ``mip_rel_gap``)."""
    absolute: float
    """Absolute MIP gap (HiGHS's ``mip_abs_gap``: ``solver.options.mip_abs_gap``, else 1e-6)."""
    source: Literal["mission", "override"]
    """``mission``: both as the mission's ``solver`` section asks; ``override``: the solve used
    others (``uavdsl solve --gap``, a bench setting, the Python API's ``gap=``)."""

    @staticmethod
    def asked(gap: float, options: Mapping[str, Any]) -> tuple[float, float]:
        """(relative, absolute) that a ``gap`` setting and raw HiGHS ``options`` ask for; the
        one rule the solution's writer and the verifier share."""
        absolute = options.get("mip_abs_gap", DEFAULT_ABS_GAP)
        if isinstance(absolute, bool) or not isinstance(absolute, int | float):
            absolute = DEFAULT_ABS_GAP  # the loader refuses such options; be safe anyway
        return float(gap), float(absolute)


class UavTrajectory(_Data):
    """The planned flight of one UAV."""

    id: str
    type: str
    t: list[float]
    """Fine-step times (h)."""
    x: list[float]
    y: list[float]
    z: list[float]
    """Positions (km)."""
    vx: list[float]
    vy: list[float]
    """Horizontal airspeed (km/h)."""
    climb: list[float]
    descent: list[float]
    """Climb and descent rates (km/h) on ``[t, t+1)``."""
    ax: list[float]
    ay: list[float]
    """Horizontal acceleration (km/h²) on ``[t, t+1)``."""
    fuel: list[float]
    """Remaining fuel (kg)."""
    speed: list[float]
    """Speed ``θ`` of the band the model assigns (km/h), (2.22)."""
    airborne: list[int]
    """Airborne flag per coarse step."""
    band: list[Band | None]
    """Band per coarse step."""
    visits: list[Visit]
    """Visits in time order."""
    series: dict[str, list[Any]] = Field(default_factory=dict)
    """Extra series added by plugins, named ``plugin.series``."""


class Solution(_Data):
    """Result of ``uavdsl solve``."""

    format: Literal["uavdsl-solution"] = "uavdsl-solution"
    version: int = 2
    """Format version: 2 added ``requested_gap`` (a version-1 file has none)."""
    mission_name: str
    status: Status
    """``optimal`` (gap within tolerance), ``feasible`` (a solution, not proven optimal),
    ``infeasible``, ``no_solution`` (none found within the limits) or ``error``."""
    termination: str
    """The solver's own termination reason."""
    objective: float | None
    """Objective value of the solution (maximised)."""
    bound: float | None
    """Best proven upper bound."""
    gap: float | None
    """Relative gap ``|bound − objective| / |objective|``."""
    objective_terms: dict[str, float]
    """Value of every objective term, by full name."""
    build_seconds: float
    solve_seconds: float
    solver: dict[str, Any]
    """Solver name, version and the settings used."""
    requested_gap: RequestedGap | None = None
    """The gap the solve was asked for and where it came from (``null``: a version-1 file)."""
    model_size: dict[str, int]
    """Rows, columns, binaries of the model."""
    time_grid: TimeGridData
    uavs: list[UavTrajectory]
    mission: dict[str, Any]
    """The normalised mission that was solved (model units)."""
    uavdsl_version: str
    created: str
    """ISO timestamp."""

    def uav(self, uav_id: str) -> UavTrajectory:
        for u in self.uavs:
            if u.id == uav_id:
                return u
        raise KeyError(uav_id)

    def visited(self) -> dict[str, str]:
        """Waypoint id → id of the UAV that visits it."""
        return {v.waypoint: u.id for u in self.uavs for v in u.visits}

    # --- tables for notebooks (pandas / xarray: ``pip install 'uavdsl[notebook]'``) -------------

    @staticmethod
    def _optional(module: str, what: str) -> Any:
        """Import an optional dependency only when a table is asked for, so that
        ``import uavdsl`` and the CLI never pay for it; say which extra brings it."""
        import importlib

        try:
            return importlib.import_module(module)
        except ImportError as exc:
            raise ImportError(
                f"{what} needs {module}: pip install 'uavdsl[notebook]' (pandas and xarray)"
            ) from exc

    def to_dataframe(self) -> pd.DataFrame:
        """The trajectories as one tidy table, one row per UAV and fine step, with the columns of
        ``trajectory.csv`` (units in the names) and its values: coarse-step series (``airborne``,
        the bands, plugins' coarse series) repeated on the fine steps of their coarse step,
        missing (NaN/``None``) where ``trajectory.csv`` has an empty cell
        (:mod:`uavdsl.results.table`)."""
        pd = self._optional("pandas", "Solution.to_dataframe()")
        return pd.DataFrame(table.table_columns(self))

    @property
    def visits(self) -> pd.DataFrame:
        """Every waypoint visit as a table (``uav, waypoint, step, time_h, distance_km, score``),
        UAV by UAV in time order; empty (with those columns) when nothing is visited."""
        pd = self._optional("pandas", "Solution.visits")
        rows = [
            (u.id, v.waypoint, v.step, v.time, v.distance, v.score)
            for u in self.uavs
            for v in u.visits
        ]
        out = pd.DataFrame(
            rows, columns=["uav", "waypoint", "step", "time_h", "distance_km", "score"]
        )
        return out.astype(
            {"step": "int64", "time_h": "float64", "distance_km": "float64", "score": "float64"}
        )

    def to_xarray(self) -> xr.Dataset:
        """The trajectories as a labelled array set: fine-step series on ``(uav, t)`` (``t`` in
        hours), coarse-step ones (``airborne``, the bands, plugins' coarse series) on
        ``(uav, k)`` with the coarse times as coordinate ``t_coarse``; units in ``attrs``.

        The values are the table's (:mod:`uavdsl.results.table`): a plugin series missing for a
        UAV is NaN there; one that fits no UAV's grid is left out."""
        xr = self._optional("xarray", "Solution.to_xarray()")
        data = table.dataset_variables(self)
        coords = table.dataset_coords(self)
        attrs = {
            key: value
            for key, value in (
                ("mission_name", self.mission_name),
                ("status", self.status),
                ("objective", self.objective),
                ("bound", self.bound),
                ("gap", self.gap),
            )
            if value is not None
        }
        return xr.Dataset(data, coords=coords, attrs=attrs)  # type: ignore[no-any-return]
