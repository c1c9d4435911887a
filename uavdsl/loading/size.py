"""How large the model of a mission will be, estimated before building it; the size guard.

A mission is small as text and may still be huge as a model: 2000 coarse × 50 fine steps, 50
UAVs and 500 waypoints validate in a second, then take hours and terabytes to build. Every
active plugin estimates its own families and variables in its ``size`` hook
(:meth:`uavdsl.contract.plugin.Plugin.size`, a :class:`~uavdsl.contract.sizes.ModelSize`), from
the same index lists its families use; :func:`estimate_size` sums them, so a third-party
plugin's rows count as much as the built-in ones'. The engine names no plugin: it keeps what
every estimate shares, exported through :mod:`uavdsl.plugin` — the counts of a UAV's index sets
(:func:`size_grid`), the coarse steps a UAV can reach a point or a box at, flying at its top
speed from its start and back to its end (:func:`reachable_steps`, :func:`zone_steps`, the pruning
of visits, airspaces and zones), the faces of a shape (:func:`zone_faces`) and the direction
counts of the visit polyhedron and the range polygon (:func:`sphere_direction_count`,
:func:`range_direction_count`, as ``linearization`` gives or ``auto`` picks them).

The hooks do no per-fine-step work: the estimate takes a millisecond for the shipped missions,
0.2 s for the monster above. The built-in plugins' estimates are calibrated on ``uavdsl build
--stats`` of the shipped missions (within a factor of 2 of the built rows, columns and binaries,
see docs/mission-language.md).

Memory: the process needs about 100 MB, building about 1 KB per row (Pyomo objects) and
building plus a short solve about 1.2 KB per nonzero more (expressions, HiGHS's copy,
factorisations, cut pool, search tree), fitted to the peak RSS of 15-second solves of the
larger shipped missions. A long branch and bound can grow beyond that.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

from uavdsl.contract.plugin import call
from uavdsl.contract.sizes import ModelSize
from uavdsl.linear.norms import (
    RANGE_LOSS_KM,
    VISIT_LOSS_KM,
    polygon_for_loss,
    sphere_directions,
    sphere_for_loss,
)
from uavdsl.mission.problems import Problem, error

if TYPE_CHECKING:
    from uavdsl.contract.resolved import PluginSet
    from uavdsl.mission.fleet import UavParams
    from uavdsl.mission.loaded import LoadedMission
    from uavdsl.mission.shapes import ShapeSpec

#: Peak memory: the process itself, then bytes per row (Pyomo objects) and per nonzero
#: (Pyomo expressions, HiGHS's copy and a short branch and bound).
BASE_BYTES = 100e6
ROW_BYTES = 1_000
NONZERO_BYTES = 1_200


@dataclass(frozen=True)
class SizeEstimate:
    """Estimated size of a mission's model."""

    rows: int
    columns: int
    binaries: int
    nonzeros: int

    @property
    def memory_gb(self) -> float:
        """Peak memory of building and a short solve (GB)."""
        return (BASE_BYTES + self.rows * ROW_BYTES + self.nonzeros * NONZERO_BYTES) / 1e9

    def describe(self) -> str:
        return (
            f"about {self.rows:.3g} rows, {self.columns:.3g} columns and {self.binaries:.3g} "
            f"binaries, needing about {_gb(self.memory_gb)} of memory"
        )


def _gb(x: float) -> str:
    return f"{x:.3g} GB" if x >= 0.1 else f"{x * 1000:.3g} MB"


def estimate_size(mission: LoadedMission, plugins: PluginSet) -> SizeEstimate:
    """The estimated size of ``mission``'s model: the sum of the ``size`` hooks of ``plugins``
    (the active ones, as the mission resolved them), rounded up."""
    total = ModelSize()
    for p in plugins:
        total = total + call(p, "size", mission, mission.configs[p.name])
    return SizeEstimate(
        math.ceil(total.rows),
        math.ceil(total.columns),
        math.ceil(total.binaries),
        math.ceil(total.nonzeros),
    )


def size_problems(mission: LoadedMission, plugins: PluginSet) -> list[Problem]:
    """An error when the estimate exceeds a limit of ``solver.max_model``."""
    limits = mission.spec.solver.max_model
    est = estimate_size(mission, plugins)
    over = [
        f"{name} {limit:.3g}" if name != "memory" else f"memory {_gb(limit)}"
        for name, value, limit in (
            ("rows", est.rows, limits.rows),
            ("columns", est.columns, limits.columns),
            ("binaries", est.binaries, limits.binaries),
            ("memory", est.memory_gb, limits.memory),
        )
        if limit is not None and value > limit
    ]
    if not over:
        return []
    return [
        error(
            ("solver", "max_model"),
            f"the model would have {est.describe()}, more than the limit of {', '.join(over)}; "
            "make the mission smaller (time.steps, time.fine_steps, UAVs, waypoints and their "
            "windows) or raise solver.max_model",
        )
    ]


# --- what every estimate shares (exported through uavdsl.plugin) ---------------------------------


@dataclass(frozen=True)
class SizeGrid:
    """Counts of one UAV's index sets."""

    N: int
    """Fine points ``|T_f|``."""
    M: int
    """Fine steps ``|T_f^-|``."""
    K: int
    """Coarse indices."""
    Kf: int
    """Coarse indices at which the UAV may be airborne (not a grounded start or end)."""
    F: int
    """Fine points on those (the core's flight points)."""
    C: int
    """Fine points per coarse step."""


def size_grid(mission: LoadedMission, u: UavParams) -> SizeGrid:
    """The counts of ``u``'s index sets on the mission's time grid."""
    g = mission.grid
    grounded = int(u.start[2] < u.min_altitude) + int(u.end[2] < u.min_altitude)
    K = g.steps + 1
    Kf = max(K - grounded, 0)
    return SizeGrid(
        g.n_fine + 1, g.n_fine, K, Kf, min(g.n_fine + 1, Kf * g.per_coarse), g.per_coarse
    )


def sphere_direction_count(mission: LoadedMission) -> int:
    """Directions (rows per visit) of the visit polyhedron: ``linearization.sphere_directions``
    equatorial directions as given, or as ``auto`` picks them for the largest sensor radius."""
    k = mission.spec.linearization.sphere_directions
    if not isinstance(k, int):
        largest = max(
            (
                mission.sensor_radius(i, u)
                for i in range(len(mission.spec.waypoints))
                for u in mission.uavs.values()
            ),
            default=0.0,
        )
        k = sphere_for_loss(largest, VISIT_LOSS_KM)
    return len(sphere_directions(k))


def range_direction_count(mission: LoadedMission, reach: float) -> int:
    """Directions of a range polygon of radius ``reach`` (km): ``linearization.range_directions``
    as given, or as ``auto`` picks them: the fewest multiple of 8 that gives away at most
    ``RANGE_LOSS_KM`` of the range (8 for an infinite one)."""
    given = mission.spec.linearization.range_directions
    if isinstance(given, int):
        return given
    return polygon_for_loss(reach, RANGE_LOSS_KM) if math.isfinite(reach) else 8


def reachable_steps(
    mission: LoadedMission,
    u: UavParams,
    lo: tuple[float, ...],
    radius: float,
    window: tuple[float, float] | None = None,
    hi: tuple[float, ...] | None = None,
) -> range:
    """Coarse indices at which ``u`` can be within ``radius`` (km) of the box ``lo``–``hi`` (a
    point if ``hi`` is None; x and y count) flying at its top speed from its start and back to
    its end, in ``window`` (hours)."""
    g = mission.grid
    hi = hi or lo

    def away(p: tuple[float, float, float]) -> float:
        gap = max(max(lo[i] - p[i], p[i] - hi[i], 0.0) for i in range(2)) - radius
        return max(gap, 0.0) / (u.max_speed * g.dt)

    first, last = math.ceil(away(u.start) - 1e-9), g.steps - math.ceil(away(u.end) - 1e-9)
    if window is not None:
        first = max(first, math.ceil(window[0] / g.dt - 1e-9))
        last = min(last, math.floor(window[1] / g.dt + 1e-9))
    return range(max(first, 0), min(last, g.steps) + 1)


def zone_faces(zone: ShapeSpec) -> int:
    """Faces of a shape: 6 for a box, the footprint's sides plus floor and ceiling for a prism,
    the half-spaces' count otherwise."""
    if zone.box is not None:
        return 6
    if zone.prism is not None:
        return len(zone.prism.footprint) + 2
    return len(zone.halfspaces or ())


def zone_steps(mission: LoadedMission, u: UavParams, zone: ShapeSpec) -> range:
    """Coarse steps at which ``u`` may come near ``zone`` (its bounding box, swept by its
    velocity over the horizon; the whole area for half-spaces), while it is active."""
    area = mission.spec.area
    if zone.box is not None:
        lo, hi = list(zone.box.min), list(zone.box.max)
    elif zone.prism is not None:
        xs = [p[0] for p in zone.prism.footprint]
        ys = [p[1] for p in zone.prism.footprint]
        lo, hi = [min(xs), min(ys), zone.prism.floor], [max(xs), max(ys), zone.prism.ceiling]
    else:
        lo, hi = list(area.min), list(area.max)
    if zone.velocity is not None:
        for i, v in enumerate(zone.velocity):
            sweep = v * mission.grid.horizon
            lo[i], hi[i] = min(lo[i], lo[i] + sweep), max(hi[i], hi[i] + sweep)
    top = min(area.max[2], u.max_altitude)
    if lo[2] > top or any(lo[i] > area.max[i] or hi[i] < area.min[i] for i in range(2)):
        return range(0)
    return reachable_steps(mission, u, tuple(lo), 0.0, zone.active, tuple(hi))
