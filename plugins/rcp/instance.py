"""An RCP mission as the numbers the bounds and the construction need, and its bounds.

:class:`Instance` reads a loaded mission with an ``rcp`` section; :func:`paper_bounds` evaluates
the paper's formulas (``uavdsl rcp bounds``); :func:`model_speed` is the speed the model can
hold along any direction for a whole flight, which sizes the constructive warm start.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from typing import Any

from uavdsl.plugin import LoadedMission
from uavdsl_plugins.rcp import bounds
from uavdsl_plugins.rcp.plugin import RcpConfig

#: Angles closer than this (rad) to an even spacing count as evenly spaced (Corollary 2).
EVEN_TOL = 1e-6


@dataclass(frozen=True)
class Instance:
    """The geometry and the fleet's limits of one RCP mission (model units)."""

    center: tuple[float, float]
    radius: float
    dim: int
    altitude: tuple[float, float] | None
    starts: tuple[tuple[float, float, float], ...]
    safety: tuple[float, float, float]
    dt: float
    fastest: float
    """The largest ``v̄_u`` (for the lower bound)."""
    slowest: float
    """The smallest ``v̄_u`` (for the upper bounds: every UAV can fly the construction)."""
    climb: float
    descent: float

    @classmethod
    def from_mission(cls, mission: LoadedMission) -> Instance:
        cfg: RcpConfig = mission.configs["rcp"]
        uavs = list(mission.uavs.values())
        eps: Any = (
            mission.configs["collision"].safety if "collision" in mission.active else (0, 0, 0)
        )
        return cls(
            center=(float(cfg.center[0]), float(cfg.center[1])),
            radius=float(cfg.radius),
            dim=cfg.dim,
            altitude=None if cfg.altitude is None else (cfg.altitude[0], cfg.altitude[1]),
            starts=tuple(tuple(u.start) for u in uavs),  # type: ignore[misc]
            safety=(float(eps[0]), float(eps[1]), float(eps[2])),
            dt=mission.grid.dt_fine,
            fastest=max(u.max_speed for u in uavs),
            slowest=min(u.max_speed for u in uavs),
            climb=min(u.max_climb_rate for u in uavs),
            descent=min(u.max_descent_rate for u in uavs),
        )

    @property
    def starts2d(self) -> list[tuple[float, float]]:
        return [(s[0], s[1]) for s in self.starts]

    @property
    def safety_norm(self) -> float:
        """``‖ε‖`` of the horizontal safety box, the separation Proposition 4 keeps."""
        return math.hypot(self.safety[0], self.safety[1])

    def evenly_spaced(self) -> bool:
        """All on the circle at equal angular distances (Corollary 2 applies)."""
        n = len(self.starts)
        if n < 2:
            return False
        if any(abs(math.dist(s, self.center) - self.radius) > 1e-6 for s in self.starts2d):
            return False
        angles = sorted(
            math.atan2(y - self.center[1], x - self.center[0]) for x, y in self.starts2d
        )
        gaps = [b - a for a, b in itertools.pairwise(angles)]
        gaps.append(angles[0] + 2 * math.pi - angles[-1])
        return all(abs(gap - 2 * math.pi / n) < EVEN_TOL for gap in gaps)


@dataclass(frozen=True)
class PaperBounds:
    """What ``uavdsl rcp bounds`` prints."""

    t_lower: int
    t_upper: int
    t_corollary2: int | None
    t_prime: int | None
    r_ub: float
    layers: tuple[int, ...] | None = None
    """3-D: the layer (0-based) of every UAV in the partition that gave ``t_upper``."""

    def as_dict(self) -> dict[str, Any]:
        return {
            "t_lower": self.t_lower,
            "t_upper": self.t_upper,
            "t_corollary2": self.t_corollary2,
            "t_prime": self.t_prime,
            "r_ub_km": self.r_ub,
            "layers": list(self.layers) if self.layers is not None else None,
        }


def paper_bounds(inst: Instance, speed: float | None = None) -> PaperBounds:
    """``T_lower``, Proposition 4 (2-D) or 5 (3-D, the smallest bound over
    :func:`bounds.layer_partitions`), Corollary 2 for an evenly spaced fleet; at the UAVs' top
    speed ``v̄`` unless ``speed`` is given."""
    v = inst.slowest if speed is None else speed
    low = bounds.t_lower(inst.radius, inst.fastest, inst.dt)
    flat = bounds.straight_in(inst.starts2d, inst.center, v, inst.dt, inst.safety_norm)
    upper = bounds.proposition4(inst.radius, flat.r_ub, v, inst.dt)
    layers: tuple[int, ...] | None = None
    if inst.dim == 3 and inst.altitude is not None and inst.safety[2] > 0:
        count = bounds.layer_count(inst.altitude[0], inst.altitude[1], inst.safety[2])
        best = min(
            (
                bounds.proposition5(
                    inst.starts,
                    inst.center,
                    inst.radius,
                    inst.safety,
                    inst.altitude,
                    v,
                    inst.climb,
                    inst.descent,
                    inst.dt,
                    partition,
                )
                for partition in bounds.layer_partitions(
                    inst.starts, inst.center, count, inst.altitude, inst.safety[2]
                )
            ),
            key=lambda layered: layered.bound,
        )
        upper, layers = best.bound, best.layers
    cor2 = None
    if inst.evenly_spaced():
        cor2 = bounds.corollary2(
            len(inst.starts), inst.radius, (inst.safety[0], inst.safety[1]), v, inst.dt
        )
    return PaperBounds(low, upper, cor2, flat.t_prime, flat.r_ub, layers)


def model_speed(mission: LoadedMission, steps: int) -> float:
    """The true speed every UAV can hold in every direction for ``steps`` coarse steps: the
    fastest band at the flight altitude, held to ``f(g) v̄`` by (2.28) with the fuel such a
    flight burns aboard, times ``cos(π/K)`` (the speed polygon's edge midpoints)."""
    from uavdsl_plugins.mass_dynamics import MassParams

    cfg: RcpConfig = mission.configs["rcp"]
    c = math.cos(math.pi / mission.spec.linearization.directions)
    hours = steps * mission.grid.dt
    out = math.inf
    for u in mission.uavs.values():
        lo, hi = (u.start[2], u.start[2]) if cfg.dim == 2 or cfg.altitude is None else cfg.altitude
        bands = [
            i
            for i in range(len(u.band_names))
            if u.band_floors[i] <= hi and u.band_ceilings[i] >= lo
        ]
        top = max(u.band_max_speeds[i] for i in bands)
        flow = max(max(u.fuel_flow[i]) for i in bands)
        mass = MassParams(u, mission.configs["mass_dynamics"])
        fuel = flow * hours * math.exp(mass.phi_fuel * hours)  # (2.20i) with φ^fuel g
        factor = min(1.0, mass.factor(min(fuel, u.fuel_capacity)))
        out = min(out, c * factor * top)
    return out
