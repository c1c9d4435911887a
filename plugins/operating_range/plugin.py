"""Plugin ``operating_range``: the UAV stays within radio range of its ground station.

Mode ``constant`` is the paper's (2.3), ``‖r_u(t) − G_u‖₂ ≤ ϱ_u``. Mode ``altitude`` is (2.3'),
``‖r_u(t) − G_u‖₂ ≤ ϱ^alt r^z_u(t) + ϱ̃^init``: without sky propagation the radio horizon grows
with the UAV's altitude (Sect. 2.3, eqs. (8)–(10)). Both use the horizontal 2-D norm, built
with the inscribed polygon so the true distance never exceeds the range. Rows are pruned per
direction where the UAV's reach box cannot leave the polygon anyway — for (2.3') the polygon of
the range at the box's lowest altitude, the smallest one the UAV can have there — and the largest
range (at the highest altitude the UAV can fly) also tightens the reach boxes (via the envelope)
of every other family.

Components: ``operating_range.range_limit[u, t, l]`` (2.3) or
``operating_range.range_altitude[u, t, l]`` (2.3') (l = polygon direction).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Annotated, Any, Literal

import pyomo.environ as pyo
from pydantic import Field

from uavdsl.plugin import (
    RANGE_LOSS_KM,
    BuildContext,
    Km,
    LoadedMission,
    ModelSize,
    NormPolytope,
    PerUav,
    PlanningHints,
    Plugin,
    Problem,
    Section,
    UavParams,
    VerifyContext,
    Violation,
    box_max_dot,
    error,
    family,
    given_endpoints,
    per_uav,
    polygon_for_loss,
    warning,
)
from uavdsl_plugins.operating_range.size import range_size

#: The paper's Sect. 4 value of the constant range ϱ_u.
DEFAULT_RANGE_KM = 185.0
#: Sect. 4: antenna height A_u, earth radius E and upper altitude C of the fit (8).
DEFAULT_ANTENNA_KM = 0.005
DEFAULT_EARTH_RADIUS_KM = 6371.0
DEFAULT_FIT_CEILING_KM = 15.0

NonNegativeKm = Annotated[Km, Field(ge=0)]

#: Fields that only mode ``altitude`` reads.
ALTITUDE_FIELDS = ("antenna_height", "earth_radius", "C", "rho_alt", "rho_init")


PositiveKm = Annotated[Km, Field(gt=0)]


class RangeTable(PerUav[PositiveKm]):
    """Range per UAV: ``default``, overridden per type name, overridden per UAV id (km)."""


class AntennaTable(PerUav[NonNegativeKm]):
    """Antenna height per UAV: ``default``, overridden per type name, per UAV id (km)."""


class OperatingRangeConfig(Section):
    """Radio range to the ground station (active by default with the paper's 185 km)."""

    mode: Literal["constant", "altitude"] = "constant"
    """``constant``: (2.3) with a fixed range per UAV; ``altitude``: (2.3'), the range grows
    linearly with the altitude (the least-squares line (8) of the radio horizon)."""
    range: PositiveKm | RangeTable = Field(default=DEFAULT_RANGE_KM)
    """Range ``ϱ_u`` (km) of mode ``constant``: one value, or ``{default, types, uavs}``."""
    antenna_height: NonNegativeKm | AntennaTable = Field(default=DEFAULT_ANTENNA_KM)
    """Mode ``altitude``: height ``A_u`` of the ground station's antenna (km, default 5 m):
    one value, or ``{default, types, uavs}``."""
    earth_radius: Km = Field(default=DEFAULT_EARTH_RADIUS_KM, gt=0)
    """Mode ``altitude``: earth radius ``E`` (km)."""
    C: Km = Field(default=DEFAULT_FIT_CEILING_KM, gt=0)
    """Mode ``altitude``: upper altitude ``C`` of the least-squares fit (8) (km); must be at
    least every UAV's service ceiling."""
    rho_alt: float | None = Field(default=None, ge=0)
    """Mode ``altitude``: range gained per km of altitude ``ϱ^alt`` (km/km) instead of (8)."""
    rho_init: Km | None = Field(default=None, ge=0)
    """Mode ``altitude``: ground-level range ``ϱ^init`` without the antenna term (km) instead
    of (8)."""


# --- the paper's formulas ---------------------------------------------------------------------


def range_fit(C: float, E: float) -> tuple[float, float]:
    """``(ϱ^alt, ϱ^init)`` of eq. (8): the least-squares line of the radio horizon.

    Without the antenna term, (9) says a UAV at altitude ``z`` sees the ground station up to
    ``√(2Ez − z²)`` away (earth radius ``E``). (10) fits the line ``ϱ^alt z + ϱ^init`` to it in
    the ``L²`` sense on ``[0, C]``; its normal equations are the 2×2 linear system (8), solved
    here exactly (Cramer's rule, determinant ``C⁴/3``). The antenna term of (9) is a constant
    shift and goes into ``ϱ̃^init`` (see :func:`altitude_range`). ``C = 15, E = 6371`` gives the
    paper's ``ϱ^alt = 23.30``, ``ϱ^init = 116.61``.
    """
    q = (E - C) / E
    arc = math.pi / 2 - math.asin(q) - q * math.sqrt(1 - q * q)
    rhs_alt = E**3 * arc - 2 * E**3 / 3 * (1 - q * q) ** 1.5  # = 2 ∫₀^C z √(2Ez − z²) dz
    rhs_init = E**2 * arc  # = 2 ∫₀^C √(2Ez − z²) dz
    a11, a12, a22 = 2 * C**3 / 3, C**2, 2 * C
    det = a11 * a22 - a12 * a12
    return (rhs_alt * a22 - a12 * rhs_init) / det, (a11 * rhs_init - a12 * rhs_alt) / det


def antenna_horizon(A: float, E: float) -> float:
    """``√(2 A E − A²)``: how far an antenna of height ``A`` sees a point on the ground, (9)."""
    return math.sqrt(2 * A * E - A * A)


def altitude_range(z: float, A: float, rho_alt: float, rho_init: float, E: float) -> float:
    """Right-hand side of (2.3') at altitude ``z``: ``ϱ^alt z + ϱ̃^init``,
    ``ϱ̃^init = ϱ^init + √(2 A E − A²)`` (antenna height ``A``, earth radius ``E``)."""
    return rho_alt * z + rho_init + antenna_horizon(A, E)


@dataclass(frozen=True)
class RangeLine:
    """One UAV's range as a function of altitude: ``rho_alt · z + rho_init_tilde`` (km)."""

    rho_alt: float
    rho_init: float
    rho_init_tilde: float

    def at(self, z: float) -> float:
        return self.rho_alt * z + self.rho_init_tilde


@dataclass(frozen=True)
class RangeState:
    """What ``derive`` resolved for the families."""

    lines: dict[str, RangeLine]
    polygon: NormPolytope


def uses_fit(cfg: OperatingRangeConfig) -> bool:
    """Whether (8) is needed, i.e. not both coefficients are given."""
    return cfg.rho_alt is None or cfg.rho_init is None


def range_line(cfg: OperatingRangeConfig, uav_id: str, type_name: str) -> RangeLine:
    """The range of one UAV under ``cfg``; mode ``constant`` is the flat line ``ϱ_u``."""
    if cfg.mode == "constant":
        rho = range_of(cfg, uav_id, type_name)
        return RangeLine(0.0, rho, rho)
    fit_alt, fit_init = range_fit(cfg.C, cfg.earth_radius) if uses_fit(cfg) else (0.0, 0.0)
    rho_alt = fit_alt if cfg.rho_alt is None else float(cfg.rho_alt)
    rho_init = fit_init if cfg.rho_init is None else float(cfg.rho_init)
    antenna = float(per_uav(cfg.antenna_height, uav_id, type_name, DEFAULT_ANTENNA_KM))
    return RangeLine(rho_alt, rho_init, rho_init + antenna_horizon(antenna, cfg.earth_radius))


def range_of(cfg: OperatingRangeConfig, uav_id: str, type_name: str) -> float:
    """The constant range ``ϱ_u`` (mode ``constant``)."""
    return float(per_uav(cfg.range, uav_id, type_name, DEFAULT_RANGE_KM))


def range_at(cfg: OperatingRangeConfig, uav_id: str, type_name: str, z: float) -> float:
    """The range (km) of one UAV at altitude ``z`` in either mode (used by ``uavdsl verify``)."""
    return range_line(cfg, uav_id, type_name).at(z)


def top_altitude(mission: LoadedMission, u: UavParams) -> float:
    """The highest altitude the UAV can fly at: its service ceiling or the area's top."""
    return min(u.max_altitude, mission.spec.area.max[2])


def range_polygon(mission: LoadedMission, cfg: OperatingRangeConfig) -> NormPolytope:
    """The inscribed polygon of (2.3)/(2.3'): ``linearization.range_directions`` directions,
    or (``auto``) the fewest multiple of 8 that lose at most ``RANGE_LOSS_KM`` of the largest
    range any UAV can use (rows only, no binaries: precision is cheap here)."""
    k = mission.spec.linearization.range_directions
    if k == "auto":
        largest = max(
            (
                range_line(cfg, u.id, u.type_name).at(top_altitude(mission, u))
                for u in mission.uavs.values()
            ),
            default=0.0,
        )
        k = polygon_for_loss(largest, RANGE_LOSS_KM)
    return NormPolytope.polygon(int(k))


class OperatingRangePlugin(Plugin):
    """Operating range: constant (2.3) or altitude-dependent (2.3')."""

    name = "operating_range"
    Config = OperatingRangeConfig
    default_active = True
    summary = "horizontal distance to the ground station within the radio range, (2.3)/(2.3')"

    def check(self, mission: LoadedMission, cfg: OperatingRangeConfig) -> list[Problem]:
        out: list[Problem] = []
        known = {"types": {u.type_name for u in mission.uavs.values()}, "uavs": set(mission.uavs)}
        for key in ("range", "antenna_height"):
            table = getattr(cfg, key)
            for kind, name in table.references() if isinstance(table, PerUav) else []:
                if name not in known[kind]:
                    out.append(
                        error(
                            ("operating_range", key, kind, name),
                            f"no {kind[:-1]} {name!r} in this mission",
                        )
                    )
        altitude = cfg.mode == "altitude"
        out += [
            warning(("operating_range", k), f"{k} is not used in mode {cfg.mode}")
            for k in (("range",) if altitude else ALTITUDE_FIELDS)
            if k in cfg.model_fields_set
        ]
        if altitude:
            out += self._check_altitude_inputs(mission, cfg)
            if any(p.is_error for p in out):
                return out  # the range below is not defined
        factor = range_polygon(mission, cfg).factor
        for idx, spec in enumerate(mission.spec.uavs):
            u = mission.uavs[spec.id]
            line = range_line(cfg, u.id, u.type_name)
            for key, point in given_endpoints(spec):
                dist = math.dist(point[:2], u.ground_station[:2])
                rho = line.at(point[2])
                if dist > rho * factor + 1e-9:
                    at = f" at altitude {point[2]:g} km" if altitude else ""
                    out.append(
                        error(
                            ("uavs", idx, key),
                            f"{key} lies {dist:.1f} km from the ground station; "
                            "the range polygon admits "
                            f"{rho * factor:.1f} km in every direction (range {rho:g} km{at})",
                        )
                    )
        lo, hi = mission.spec.area.min, mission.spec.area.max
        for idx, w in enumerate(mission.spec.waypoints):
            outside = any(not lo[a] <= w.position[a] <= hi[a] for a in range(3))
            if not outside and all(
                math.dist(w.position[:2], u.ground_station[:2]) - mission.sensor_radius(idx, u)
                > range_line(cfg, u.id, u.type_name).at(top_altitude(mission, u))
                for u in mission.uavs.values()
            ):
                out.append(
                    warning(
                        ("waypoints", idx), f"waypoint {w.id} lies beyond the range of every UAV"
                    )
                )
        return out

    @staticmethod
    def _check_altitude_inputs(mission: LoadedMission, cfg: OperatingRangeConfig) -> list[Problem]:
        """(8) is fitted on ``[0, C]``: above ``C`` the line is no approximation of (9) at all."""
        out: list[Problem] = []
        if uses_fit(cfg) and cfg.earth_radius <= cfg.C:
            out.append(
                error(
                    ("operating_range", "earth_radius"),
                    f"earth radius {cfg.earth_radius:g} km is not above the fit's ceiling C = "
                    f"{cfg.C:g} km: the radio horizon (9) and its fit (8) need C < E (the "
                    f"earth's is {DEFAULT_EARTH_RADIUS_KM:g} km)",
                )
            )
            return out  # (8) is undefined
        top = max(mission.uavs.values(), key=lambda u: u.max_altitude, default=None)
        if uses_fit(cfg) and top is not None and top.max_altitude > cfg.C:
            out.append(
                error(
                    ("operating_range", "C"),
                    f"C = {cfg.C:g} km lies below the service ceiling {top.max_altitude:g} km of "
                    f"UAV {top.id}; the fit (8) must cover every altitude flown",
                )
            )
        for u in mission.uavs.values():
            antenna = float(per_uav(cfg.antenna_height, u.id, u.type_name, DEFAULT_ANTENNA_KM))
            if antenna >= cfg.earth_radius:
                out.append(
                    error(
                        ("operating_range", "antenna_height"),
                        f"antenna height {antenna:g} km of UAV {u.id} is not below the earth "
                        f"radius {cfg.earth_radius:g} km",
                    )
                )
        return out

    def draw(
        self, mission: LoadedMission, solution: Any, cfg: OperatingRangeConfig, views: Any
    ) -> None:
        """Range circles around every ground station: at the UAV's highest altitude (solid) and,
        with (2.3'), at its lowest flight altitude too (dotted), each named at a point of it
        inside the mission area (``HERON-1 range 185 km``, in the UAV's colour; UAVs sharing a
        circle name it at different points). A circle that misses the area is named in the
        legend instead."""
        from matplotlib.patches import Circle

        from uavdsl.plugin import uav_colour

        lo, hi = mission.spec.area.min, mission.spec.area.max
        inset = 0.04 * max(hi[0] - lo[0], hi[1] - lo[1])
        order = {u.id: i for i, u in enumerate(solution.uavs)}
        for uid, u in mission.uavs.items():
            line = range_line(cfg, uid, u.type_name)
            index = order.get(uid, 0)
            rgb = uav_colour(index)
            colour = (rgb[0] / 255, rgb[1] / 255, rgb[2] / 255)
            g = (u.ground_station[0], u.ground_station[1])
            circles = [(line.at(top_altitude(mission, u)), "-", "")]
            if cfg.mode == "altitude":
                low = (line.at(u.min_altitude), ":", f" at {u.min_altitude:g} km altitude")
                circles.append(low)
            for k, (radius, style, where) in enumerate(circles):
                text = f"{uid} range {radius:.0f} km{where}"
                patch = Circle(g, radius, fill=False, ec=colour, lw=0.7, ls=style, alpha=0.5)
                patch.set_gid(f"range:{uid}")
                views.map.add_patch(patch)
                for step in range(24):  # 15° apart, each UAV and circle from its own angle
                    angle = math.radians(45 + 25 * index + 40 * k + 15 * step)
                    x, y = g[0] + radius * math.cos(angle), g[1] + radius * math.sin(angle)
                    if lo[0] + inset <= x <= hi[0] - inset and lo[1] + inset <= y <= hi[1] - inset:
                        views.map.annotate(
                            text, (x, y), xytext=(2 * math.cos(angle), 2 * math.sin(angle)),
                            textcoords="offset points", fontsize=6.5, color=colour,
                            ha="left" if math.cos(angle) >= 0 else "right",
                            va="bottom" if math.sin(angle) >= 0 else "top",
                            annotation_clip=True, gid=f"range:{uid}",
                        )  # fmt: skip
                        break
                else:
                    patch.set_label(text)

    def planning_hints(
        self, mission: LoadedMission, cfg: OperatingRangeConfig
    ) -> dict[str, PlanningHints]:
        """The radio range the polygon guarantees (at the UAV's highest altitude)."""
        factor = range_polygon(mission, cfg).factor
        return {
            uid: PlanningHints(
                max_range=factor * range_line(cfg, uid, u.type_name).at(top_altitude(mission, u)),
                range_center=(u.ground_station[0], u.ground_station[1]),
            )
            for uid, u in mission.uavs.items()
        }

    def size(self, mission: LoadedMission, cfg: OperatingRangeConfig) -> ModelSize:
        """The range rows at the fine points where a UAV may be out of range."""
        return range_size(mission, cfg)

    def derive(self, ctx: BuildContext, cfg: OperatingRangeConfig) -> None:
        lines: dict[str, RangeLine] = {}
        poly = range_polygon(ctx.mission, cfg)
        for uid, u in ctx.uavs.items():
            line = lines[uid] = range_line(cfg, uid, u.type_name)
            rho = line.at(top_altitude(ctx.mission, u))  # the largest range the UAV can use
            g = u.ground_station
            ctx.envelopes[uid].confine(
                (g[0] - rho, g[1] - rho, -math.inf), (g[0] + rho, g[1] + rho, math.inf)
            )
            ctx.record(self.name, uid, range_directions=poly.size)
            if cfg.mode == "constant":
                ctx.record(self.name, uid, range=rho, range_guaranteed=rho * poly.factor)
            else:
                ctx.record(
                    self.name,
                    uid,
                    rho_alt=line.rho_alt,
                    rho_init=line.rho_init,
                    rho_init_tilde=line.rho_init_tilde,
                    range_at_top=rho,
                    range_guaranteed_at_top=rho * poly.factor,
                )
        ctx.state_of(self.name, RangeState, lambda: RangeState(lines, poly))

    def _rows(self, ctx: BuildContext) -> list[tuple[str, int, int]]:
        """``(u, t, l)`` where the reach box can leave the polygon of the smallest range it
        admits, ``c · line(z_min(t))`` (the range never shrinks with altitude: ``ϱ^alt ≥ 0``)."""
        st = ctx.state_of(self.name, RangeState)
        poly, lines = st.polygon, st.lines
        rows: list[tuple[str, int, int]] = []
        for uid, u in ctx.uavs.items():
            g = u.ground_station
            for t, (lo, hi) in enumerate(ctx.reach[uid]):
                rho = poly.factor * lines[uid].at(lo[2])
                rel_lo, rel_hi = (lo[0] - g[0], lo[1] - g[1]), (hi[0] - g[0], hi[1] - g[1])
                rows += [
                    (uid, t, e)
                    for e in range(poly.size)
                    if box_max_dot(poly.directions[e], rel_lo, rel_hi) > rho
                ]
        return rows

    @family("(2.3)")
    def range_limit(self, ctx: BuildContext, m: Any, cfg: OperatingRangeConfig) -> None:
        """‖r_u(t) − G_u‖₂ ≤ ϱ_u (inscribed polygon, rows only where the reach box can leave it);
        mode ``constant`` only (mode ``altitude`` builds (2.3') instead)."""
        if cfg.mode != "constant":
            return
        core, poly = ctx.core, ctx.state_of(self.name, RangeState).polygon

        def rule(_m: Any, u: str, t: int, e: int) -> Any:
            p = ctx.uavs[u]
            g, rho = p.ground_station, range_of(cfg, u, p.type_name)
            return poly.dot(e, core.x[u, t] - g[0], core.y[u, t] - g[1]) <= poly.factor * rho

        m.range_limit = pyo.Constraint(
            self._rows(ctx), rule=rule, doc="(2.3) within radio range of the ground station"
        )

    @family("(2.3')")
    def range_altitude(self, ctx: BuildContext, m: Any, cfg: OperatingRangeConfig) -> None:
        """‖r_u(t) − G_u‖₂ ≤ ϱ^alt r^z_u(t) + ϱ̃^init (inscribed polygon, pruned like (2.3));
        mode ``altitude`` only."""
        if cfg.mode != "altitude":
            return
        st = ctx.state_of(self.name, RangeState)
        core, poly, lines = ctx.core, st.polygon, st.lines

        def rule(_m: Any, u: str, t: int, e: int) -> Any:
            g, line = ctx.uavs[u].ground_station, lines[u]
            rhs = poly.factor * (line.rho_alt * core.z[u, t] + line.rho_init_tilde)
            return poly.dot(e, core.x[u, t] - g[0], core.y[u, t] - g[1]) <= rhs

        m.range_altitude = pyo.Constraint(
            self._rows(ctx),
            rule=rule,
            doc="(2.3') within the altitude-dependent radio range of the ground station",
        )

    # --- verification ------------------------------------------------------------------------
    def verify(self, vctx: VerifyContext, cfg: OperatingRangeConfig) -> list[Violation]:
        from uavdsl_plugins.operating_range import verify as checks

        return checks.verify(vctx, cfg)
