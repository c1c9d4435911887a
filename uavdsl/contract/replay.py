"""What the verification's phases share: the mission, the solution, replay slots, the report.

Like the build's :class:`~uavdsl.contract.build.BuildContext`, plugins first ``replay`` — fill the
slots other plugins' checks read, recomputed from the mission (the wind drift ``w̃_u(t)``, extra
fuel flows, the band speeds) — and then ``verify`` their own rules. Checks never read a number
that the solution reports about itself (its drift series, its speed series) as an input: they
recompute it and compare.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from uavdsl.results.report import VerifyReport, Violation

if TYPE_CHECKING:
    from uavdsl.mission.fleet import UavParams
    from uavdsl.mission.loaded import LoadedMission
    from uavdsl.results.solution import Solution, UavTrajectory
    from uavdsl.timegrid import TimeGrid


@dataclass
class ReplayUav:
    """One UAV's trajectory that passed the format checks, with its mission parameters."""

    traj: UavTrajectory
    params: UavParams
    bands: list[tuple[int, int] | None]
    """(altitude band, throttle band) indices per coarse step (``None``: no band)."""

    @property
    def id(self) -> str:
        return self.traj.id

    def airborne(self, k: int) -> bool:
        """``b_u(k) = 1`` (``False`` beyond the horizon)."""
        flags = self.traj.airborne
        return 0 <= k < len(flags) and flags[k] == 1

    def airborne_steps(self) -> list[int]:
        return [k for k, flag in enumerate(self.traj.airborne) if flag == 1]

    def position(self, t: int) -> tuple[float, float, float]:
        tr = self.traj
        return (tr.x[t], tr.y[t], tr.z[t])


@dataclass
class VerifyContext:
    """Shared state of one verification."""

    mission: LoadedMission
    solution: Solution
    uavs: dict[str, ReplayUav]
    """The trajectories that can be replayed (the format checks passed), by UAV id."""
    replaced: dict[str, str]
    """Full names of members that were not built → who replaced or removed them."""
    report: VerifyReport = field(default_factory=VerifyReport)
    drift: dict[str, list[list[float]]] = field(default_factory=dict)
    """Replay slot: per UAV ``[w̃^x(t), w̃^y(t)]`` for ``t ∈ T_f⁻`` (km/h), 0 unless a plugin
    adds wind; the core's motion check and every arc check use it."""
    burn: dict[str, list[float]] = field(default_factory=dict)
    """Replay slot: per UAV and coarse step the extra fuel flow (kg/h) on top of the band's,
    e.g. the take-off and landing phases of ``flight_dynamics``."""
    band_speed: dict[str, tuple[tuple[float, ...], ...]] = field(default_factory=dict)
    """Replay slot: per UAV the speed ``θ`` of band (i, j) that the objective's speed term and
    the solution's ``speed`` series use (the core: ``θ_{u,j}``; ``flight_dynamics``:
    ``θ_{u,i,j}``)."""
    terms_checked: set[str] = field(default_factory=set)
    """Objective terms some plugin recomputed (:meth:`check_term`)."""

    def __post_init__(self) -> None:
        n = self.grid.n_fine
        for uid in self.uavs:
            self.drift.setdefault(uid, [[0.0, 0.0] for _ in range(n)])
            self.burn.setdefault(uid, [0.0] * (self.grid.steps + 1))

    @property
    def grid(self) -> TimeGrid:
        return self.mission.grid

    def config(self, plugin: str) -> object:
        return self.mission.config(plugin)

    def built(self, member: str) -> bool:
        """Whether the member (full name, e.g. ``core.fuel_balance``) was built, i.e. not
        replaced, removed or switched off by its plugin's mode."""
        return member not in self.replaced

    # --- replay slots ------------------------------------------------------------------------
    def add_drift(self, uav: str, t: int, wx: float, wy: float) -> None:
        d = self.drift[uav][t]
        d[0] += wx
        d[1] += wy

    def add_burn(self, uav: str, k: int, flow: float) -> None:
        self.burn[uav][k] += flow

    # --- findings ----------------------------------------------------------------------------
    def count(self, check: str, n: int = 1) -> None:
        """``n`` more items looked at by ``check`` (also registers the check in the report)."""
        self.report.checks[check] = self.report.checks.get(check, 0) + n

    def skip(self, check: str, reason: str) -> None:
        self.report.skipped[check] = reason

    def violation(
        self, check: str, uav: str | None, t: int | None, message: str, excess: float
    ) -> Violation:
        """A violation at fine step ``t`` (``None``: not tied to one instant)."""
        hours = None if t is None else self.grid.time(t)
        return Violation(check, uav, hours, message, max(excess, 0.0))

    def violation_at(
        self, check: str, uav: str | None, hours: float | None, message: str, excess: float
    ) -> Violation:
        """A violation at a time in hours."""
        return Violation(check, uav, hours, message, max(excess, 0.0))

    def check_term(self, name: str, value: float) -> list[Violation]:
        """Compare the solution's objective term ``name`` with its recomputed ``value``."""
        self.terms_checked.add(name)
        self.count("objective")
        reported = self.solution.objective_terms.get(name)
        if reported is None:
            return [self.violation("objective", None, None, f"term {name} is missing", 1.0)]
        tol = 1e-7 + 1e-6 * max(abs(value), abs(reported))
        if abs(reported - value) > tol:
            return [
                self.violation(
                    "objective",
                    None,
                    None,
                    f"term {name} is {reported:.9g}, the trajectory gives {value:.9g}",
                    abs(reported - value),
                )
            ]
        return []
