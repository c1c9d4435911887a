"""How large the model of a mission will be, estimated before building it; the size guard.

A mission is small as text and may still be huge as a model: 2000 coarse × 50 fine steps, 50
UAVs and 500 waypoints validate in a second, then take hours and terabytes to build. The
estimate counts the rows, columns, binaries and nonzeros of the built-in plugins' families per
UAV from the time grid, the fleet's bands, the polygons (``linearization``), the waypoints'
windows and the airspaces and wind zones, with the reach of every UAV (its top speed from start
and end) for the pruning of visits, airspaces and zones. It does no per-fine-step work: a
millisecond for the shipped missions, 0.2 s for the monster above. Calibrated on ``uavdsl build
--stats`` of the shipped missions (within a factor of 2 of the built rows, columns and binaries,
see docs/mission-language.md); sections of third-party plugins are not counted.

Memory: the process needs about 100 MB, building about 1 KB per row (Pyomo objects) and
building plus a short solve about 1.2 KB per nonzero more (expressions, HiGHS's copy,
factorisations, cut pool, search tree), fitted to the peak RSS of 15-second solves of the
larger shipped missions. A long branch and bound can grow beyond that.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from uavdsl.linear.norms import (
    RANGE_LOSS_KM,
    VISIT_LOSS_KM,
    polygon_for_loss,
    sphere_directions,
    sphere_for_loss,
)
from uavdsl.linear.selector import bits, unused_codes
from uavdsl.mission.base import per_uav
from uavdsl.mission.problems import Problem, error

if TYPE_CHECKING:
    from uavdsl.mission.fleet import UavParams
    from uavdsl.mission.loader import LoadedMission
    from uavdsl.mission.shapes import ShapeSpec

#: Peak memory: the process itself, then bytes per row (Pyomo objects) and per nonzero
#: (Pyomo expressions, HiGHS's copy and a short branch and bound).
BASE_BYTES = 100e6
ROW_BYTES = 1_000
NONZERO_BYTES = 1_200
#: What ``auto`` direction counts may give away (km): of a sensor radius, of a range.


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


@dataclass
class _Tally:
    rows: float = 0.0
    columns: float = 0.0
    binaries: float = 0.0
    nonzeros: float = 0.0

    def add(
        self, rows: float = 0.0, per_row: float = 0.0, columns: float = 0.0, binaries: float = 0.0
    ) -> None:
        """``rows`` rows of ``per_row`` nonzeros each, ``columns`` variables (``binaries`` of
        them binary, counted in ``columns`` too)."""
        self.rows += rows
        self.nonzeros += rows * per_row
        self.columns += columns + binaries
        self.binaries += binaries


def estimate_size(mission: LoadedMission) -> SizeEstimate:
    """The estimated size of ``mission``'s model (active plugins as loaded)."""
    tally = _Tally()
    sphere = len(sphere_directions(_sphere(mission)))
    for u in mission.uavs.values():
        _core(mission, u, sphere, tally)
        _plugins(mission, u, tally)
    cfg = mission.configs.get("collision")
    if cfg is not None:
        _collision(mission, cfg, tally)
    return SizeEstimate(
        math.ceil(tally.rows),
        math.ceil(tally.columns),
        math.ceil(tally.binaries),
        math.ceil(tally.nonzeros),
    )


def size_problems(mission: LoadedMission) -> list[Problem]:
    """An error when the estimate exceeds a limit of ``solver.max_model``."""
    limits = mission.spec.solver.max_model
    est = estimate_size(mission)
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


# --- per UAV ------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Grid:
    """Counts of one UAV's index sets."""

    N: int  # fine points |T_f|
    M: int  # fine steps |T_f^-|
    K: int  # coarse indices
    Kf: int  # coarse indices on which it may be airborne
    F: int  # fine points on those (core.fly_t)
    C: int  # fine points per coarse step


def _grid(mission: LoadedMission, u: UavParams) -> _Grid:
    g = mission.grid
    grounded = int(u.start[2] < u.min_altitude) + int(u.end[2] < u.min_altitude)
    K = g.steps + 1
    Kf = max(K - grounded, 0)
    return _Grid(g.n_fine + 1, g.n_fine, K, Kf, min(g.n_fine + 1, Kf * g.per_coarse), g.per_coarse)


def _core(mission: LoadedMission, u: UavParams, sphere: int, t: _Tally) -> None:
    n = _grid(mission, u)
    lin = mission.spec.linearization
    P, B = lin.directions, len(u.bands)
    log = lin.heading_encoding == "log"
    heading = bits(P) if log else P
    t.add(6, 1)  # start, end
    t.add(n.F + n.N, 2)  # altitude limits
    t.add(2 * n.M, 5)  # horizontal motion
    t.add(2 * n.M, 3)  # velocity update
    t.add(n.M, 4)  # vertical motion
    t.add(P * n.F, 3)  # speed limits
    t.add(P * n.F, 3.5)  # acceleration limits
    t.add(3 * n.K, 2.5)  # airborne definition, landing and take-off once
    t.add(n.M + 1, 3 + B)  # fuel balance and start
    t.add(n.K, B + 1)  # band choice
    t.add(2 * P * n.F, B + 3)  # speed definition
    t.add(n.F * (len(unused_codes(P)) if log else 1), heading + 1)  # one edge
    t.add(2 * n.F, B + 1)  # altitude bands
    t.add(columns=6 * n.N + 4 * n.M + 2 * n.K, binaries=n.Kf * (1 + B) + heading * n.F)
    visits = sum(
        len(_reachable(mission, u, w.position, _radius(w.radius, u), w.window))
        for w in mission.spec.waypoints
    )
    t.add(visits * sphere, 4)  # visit distance
    t.add(3 * visits, 3)  # visit once, in flight, airborne long enough
    t.add(binaries=visits)


def _sphere(mission: LoadedMission) -> int:
    """Equatorial directions of the visit polyhedron: as given, or as ``auto`` picks them for
    the largest sensor radius."""
    given = mission.spec.linearization.sphere_directions
    if isinstance(given, int):
        return given
    largest = max(
        (_radius(w.radius, u) for w in mission.spec.waypoints for u in mission.uavs.values()),
        default=0.0,
    )
    return sphere_for_loss(largest, VISIT_LOSS_KM)


def _range_polygon(mission: LoadedMission, reach: float) -> int:
    """Directions of the range polygon: as given (the speed polygon's where the mission language
    has no separate count), or as ``auto`` picks them: the fewest multiple of 8 that gives away
    at most ``RANGE_LOSS_KM`` of the range."""
    given = mission.spec.linearization.range_directions
    if isinstance(given, int):
        return given
    return polygon_for_loss(reach, RANGE_LOSS_KM) if math.isfinite(reach) else 8


def _radius(radius: Any, u: UavParams) -> float:
    if isinstance(radius, dict):
        value = radius.get(u.id, radius.get(u.type_name))
        return u.sensor_radius if value is None else float(value)
    return u.sensor_radius if radius is None else float(radius)


def _reachable(
    mission: LoadedMission,
    u: UavParams,
    lo: tuple[float, ...],
    radius: float,
    window: tuple[float, float] | None = None,
    hi: tuple[float, ...] | None = None,
) -> range:
    """Coarse indices at which ``u`` can be within ``radius`` of the box ``lo``–``hi`` (a point
    if ``hi`` is None) flying at its top speed from its start and back to its end, in
    ``window``."""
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


# --- built-in plugins ----------------------------------------------------------------------------


def _plugins(mission: LoadedMission, u: UavParams, t: _Tally) -> None:
    n, B = _grid(mission, u), len(u.bands)
    cfg = mission.configs.get("operating_range")
    if cfg is not None:
        reach = float(per_uav(getattr(cfg, "range", None), u.id, u.type_name, math.inf))
        if getattr(cfg, "mode", "constant") != "constant":  # radio horizon at the ceiling
            reach = math.sqrt(2 * getattr(cfg, "earth_radius", 6371.0) * u.max_altitude)
        t.add(_range_polygon(mission, reach) * _beyond_range(mission, u, cfg, reach), 2.5)
    cfg = mission.configs.get("flight_dynamics")
    if cfg is not None:  # replaces core rows by as many; adds b̄, its indicator and band limits
        t.add(2 * n.K + n.F, 6 + B)
        t.add(columns=n.K)
    cfg = mission.configs.get("mass_dynamics")
    if cfg is not None:  # fuel balance in four parts, ceiling, band fuel limit
        t.add(3 * n.M + 2 * n.F, 5 + B)
    cfg = mission.configs.get("airspaces")
    if cfg is not None:
        points = n.C + int(bool(getattr(cfg, "inter_sample", True)))
        for zone in getattr(cfg, "zones", []):
            steps = len(_near(mission, u, zone))
            faces = _faces(zone)
            t.add(steps * faces * points, 3.5)  # (2.15')
            t.add(steps, faces)  # (2.16')
            t.add(binaries=steps * faces)
    cfg = mission.configs.get("wind")
    if cfg is not None:
        t.add(2 * n.M, 3 + B * bool(getattr(cfg, "bands", [])))
        t.add(columns=2 * n.M)
        for zone in getattr(cfg, "zones", []):
            steps = len(_near(mission, u, zone))
            faces = _faces(zone)
            t.add(steps * (faces * n.C + 2), 2.5)
            t.add(binaries=steps * (faces + 1))
        if getattr(cfg, "zones", []):
            t.add(n.Kf, 3)


def _beyond_range(mission: LoadedMission, u: UavParams, cfg: Any, reach: float) -> int:
    """Fine points at which the UAV's reach box may leave its range disc ((2.3) rows)."""
    if getattr(cfg, "mode", "constant") != "constant":
        return _grid(mission, u).N  # (2.3') depends on the altitude: assume every point
    g, area, station = mission.grid, mission.spec.area, u.ground_station
    corners = [(x, y) for x in (area.min[0], area.max[0]) for y in (area.min[1], area.max[1])]
    if all(math.dist(c, station[:2]) <= reach for c in corners):
        return 0
    # the box around the start (end) grows by v̄ Δt_f per fine step; its corner leaves the disc
    start = reach - math.dist(u.start[:2], station[:2])
    inside = max(start, 0.0) / (math.sqrt(2) * u.max_speed * g.dt_fine)
    return max(g.n_fine + 1 - 2 * math.floor(inside), 0)


def _faces(zone: ShapeSpec) -> int:
    if zone.box is not None:
        return 6
    if zone.prism is not None:
        return len(zone.prism.footprint) + 2
    return len(zone.halfspaces or ())


def _near(mission: LoadedMission, u: UavParams, zone: ShapeSpec) -> range:
    """Coarse steps at which the UAV may come near ``zone`` (its bounding box, swept by its
    velocity over the horizon; the whole area for half-spaces)."""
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
    return _reachable(mission, u, tuple(lo), 0.0, zone.active, tuple(hi))


def _collision(mission: LoadedMission, cfg: Any, t: _Tally) -> None:
    """(2.17)–(2.18): per pair six rows per fine point, six binaries and a row per coarse step."""
    ids = list(mission.uavs)
    pairs = getattr(cfg, "pairs", None)
    count = len(ids) * (len(ids) - 1) // 2 if pairs is None else len(pairs)
    n = mission.grid
    t.add(count * 6 * (n.n_fine + 1), 3)
    t.add(count * (n.steps + 1), 7)
    t.add(binaries=count * 6 * (n.steps + 1))
