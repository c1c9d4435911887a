"""Plugin ``operating_range``: the UAV stays within radio range of its ground station.

Mode ``constant`` is the paper's (2.3), ``‖r_u(t) − G_u‖₂ ≤ ϱ_u`` with the horizontal 2-D norm,
built with the inscribed polygon so the true distance never exceeds ``ϱ_u``. Rows are pruned per
direction where the UAV's reach box cannot leave the polygon anyway, and the range also
tightens the reach boxes (via the envelope) of every other family.

Component: ``operating_range.range_limit[u, t, l]`` (l = polygon direction).
"""

from __future__ import annotations

import math
from typing import Any, Literal

import pyomo.environ as pyo
from pydantic import Field

from uavdsl.build.context import BuildContext
from uavdsl.build.plugin import Plugin, family
from uavdsl.linear import box_max_dot
from uavdsl.mission.base import Km, PerUav, Section, per_uav
from uavdsl.mission.fleet import given_endpoints
from uavdsl.mission.loader import LoadedMission
from uavdsl.mission.problems import Problem, error, warning

#: The paper's Sect. 4 value of the constant range ϱ_u.
DEFAULT_RANGE_KM = 185.0


class RangeTable(PerUav[Km]):
    """Range per UAV: ``default``, overridden per type name, overridden per UAV id (km)."""


class OperatingRangeConfig(Section):
    """Radio range to the ground station (active by default with the paper's 185 km)."""

    mode: Literal["constant"] = "constant"
    """``constant``: (2.3) with a fixed range per UAV."""
    range: Km | RangeTable = Field(default=DEFAULT_RANGE_KM)
    """Range ``ϱ_u`` (km): one value, or ``{default, types, uavs}``."""


def range_of(cfg: OperatingRangeConfig, uav_id: str, type_name: str) -> float:
    return float(per_uav(cfg.range, uav_id, type_name, DEFAULT_RANGE_KM))


class OperatingRangePlugin(Plugin):
    """Constant operating range (2.3)."""

    name = "operating_range"
    Config = OperatingRangeConfig
    default_active = True
    summary = "horizontal distance to the ground station within the radio range, (2.3)"

    def check(self, mission: LoadedMission, cfg: OperatingRangeConfig) -> list[Problem]:
        from uavdsl_plugins.core.plugin import sensor_radius

        out: list[Problem] = []
        if isinstance(cfg.range, PerUav):
            known = {
                "types": {u.type_name for u in mission.uavs.values()},
                "uavs": set(mission.uavs),
            }
            for kind, name in cfg.range.references():
                if name not in known[kind]:
                    out.append(
                        error(
                            ("operating_range", "range", kind, name),
                            f"no {kind[:-1]} {name!r} in this mission",
                        )
                    )
        factor = math.cos(math.pi / mission.spec.linearization.directions)
        for idx, spec in enumerate(mission.spec.uavs):
            u = mission.uavs[spec.id]
            rho = range_of(cfg, u.id, u.type_name)
            for key, point in given_endpoints(spec):
                dist = math.dist(point[:2], u.ground_station[:2])
                if dist > rho * factor + 1e-9:
                    out.append(
                        error(
                            ("uavs", idx, key),
                            f"{key} lies {dist:.1f} km from the ground station; "
                            "the range polygon admits "
                            f"{rho * factor:.1f} km in every direction (range {rho:g} km)",
                        )
                    )
        lo, hi = mission.spec.area.min, mission.spec.area.max
        for idx, w in enumerate(mission.spec.waypoints):
            outside = any(not lo[a] <= w.position[a] <= hi[a] for a in range(3))
            if not outside and all(
                math.dist(w.position[:2], u.ground_station[:2]) - sensor_radius(mission, idx, u)
                > range_of(cfg, u.id, u.type_name)
                for u in mission.uavs.values()
            ):
                out.append(
                    warning(
                        ("waypoints", idx), f"waypoint {w.id} lies beyond the range of every UAV"
                    )
                )
        return out

    def derive(self, ctx: BuildContext, cfg: OperatingRangeConfig) -> None:
        for uid, u in ctx.uavs.items():
            rho = range_of(cfg, uid, u.type_name)
            g = u.ground_station
            ctx.envelopes[uid].confine(
                (g[0] - rho, g[1] - rho, -math.inf), (g[0] + rho, g[1] + rho, math.inf)
            )
            ctx.record(self.name, uid, range=rho, range_guaranteed=rho * ctx.polygon.factor)

    @family("(2.3)")
    def range_limit(self, ctx: BuildContext, m: Any, cfg: OperatingRangeConfig) -> None:
        """‖r_u(t) − G_u‖₂ ≤ ϱ_u (inscribed polygon, rows only where the reach box can leave it)."""
        core, poly = ctx.block("core"), ctx.polygon
        rows: list[tuple[str, int, int]] = []
        for uid, u in ctx.uavs.items():
            rho = range_of(cfg, uid, u.type_name) * poly.factor
            g = u.ground_station
            for t, (lo, hi) in enumerate(ctx.reach[uid]):
                rel_lo, rel_hi = (lo[0] - g[0], lo[1] - g[1]), (hi[0] - g[0], hi[1] - g[1])
                rows += [
                    (uid, t, e)
                    for e in range(poly.size)
                    if box_max_dot(poly.directions[e], rel_lo, rel_hi) > rho
                ]

        def rule(_m: Any, u: str, t: int, e: int) -> Any:
            p = ctx.uavs[u]
            g = p.ground_station
            rho = range_of(cfg, u, p.type_name)
            return poly.dot(e, core.x[u, t] - g[0], core.y[u, t] - g[1]) <= poly.factor * rho

        m.range_limit = pyo.Constraint(
            rows, rule=rule, doc="(2.3) within radio range of the ground station"
        )
