"""The solution file ``solution.json``: plain data, independent of Pyomo.

Series on fine steps have one entry per ``t ∈ T_f``. Controls (``ax, ay, climb, descent``) act on
the interval ``[t, t+1)``; their last entry (at ``t = (n_f+1)T``) is 0. Series on coarse steps
(``airborne``, ``band``) have one entry per coarse step ``0..T``.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

Status = Literal["optimal", "feasible", "infeasible", "no_solution", "error"]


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
    version: int = 1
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
