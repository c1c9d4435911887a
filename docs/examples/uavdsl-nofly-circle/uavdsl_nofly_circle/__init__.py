"""uavdsl plugin ``nofly_circles``: circular no-fly zones — vertical cylinders around a point.

Not part of Schmidt & Fügenschuh (2023), whose restricted airspaces are polyhedra (11): a
temporary flight restriction around an event, a stadium or a power plant is usually a circle.
A cylinder is kept out the way uavdsl keeps every convex shape out, through the shared
disjunction of the plugin API (:class:`uavdsl.plugin.OutsideOneFace`): the circle is replaced by
the regular ``sides``-gon **circumscribing** it (apothem = radius, so the polygon contains the
circle — the safe side; it gives away at most ``r (1/cos(π/K) − 1)``, 2 % of the radius for
K = 16), extruded from ``floor`` to ``ceiling``, and on every coarse step the UAV's fine points,
the next step's first point and the control point of every flown arc lie beyond one face
(:func:`uavdsl.plugin.flight_points`). So neither the points nor the flown path enter.

YAML::

    nofly_circles:
      sides: 16                      # faces of the circumscribing prism (default 16)
      zones:
        - {id: stadium, center: [60, 40], radius: 8, ceiling: 3}       # km; floor 0

The plugin uses the whole lifecycle: ``check`` (ids, starts and ends outside), ``declare`` /
one family (rows ``points``, ``arcs``, cover ``one_side``), ``verify`` (the true circle against
the fine points and the flown arcs), ``draw`` (the circles on the top view) and
``planning_hints`` (the route start goes round circles it cannot overfly).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Annotated, Any

from pydantic import Field, model_validator

from uavdsl.plugin import (
    BuildContext,
    BuildError,
    Identifier,
    Km,
    LoadedMission,
    OutsideOneFace,
    PlanningHints,
    Plugin,
    Problem,
    ReplayUav,
    Section,
    Vec2,
    VerifyContext,
    Views,
    Violation,
    arc_control,
    error,
    family,
    flight_points,
    position,
    prism_halfspaces,
)

__all__ = ["Circle", "NoFlyCirclesPlugin", "NoFlyConfig", "polygon"]
__version__ = "0.1.0"

EQUATION = "extension (not in the paper)"
#: Tolerance of the verifier: a point this close to the circle counts as on it (km).
TOL = 1e-6

PositiveKm = Annotated[Km, Field(gt=0)]


class Circle(Section):
    """A vertical cylinder no UAV may enter."""

    id: Identifier
    """Unique name."""
    center: Vec2
    """Centre ``[x, y]`` (km)."""
    radius: PositiveKm
    """Radius (km, or e.g. ``"5 nmi"``)."""
    floor: Km = 0.0
    """Bottom (km)."""
    ceiling: Km
    """Top (km)."""

    @model_validator(mode="after")
    def _ordered(self) -> Circle:
        if not self.floor < self.ceiling:
            raise ValueError("floor must lie below ceiling")
        return self


class NoFlyConfig(Section):
    """Circular no-fly zones (cylinders), kept out with their flown arcs."""

    sides: int = Field(default=16, ge=6, le=256)
    """Faces of the regular polygon circumscribing each circle in the model."""
    zones: list[Circle] = Field(default_factory=list)
    """The cylinders."""


def polygon(c: Circle, sides: int) -> list[tuple[float, float]]:
    """The regular ``sides``-gon circumscribing the circle (its apothem is the radius)."""
    r = c.radius / math.cos(math.pi / sides)
    return [
        (
            c.center[0] + r * math.cos(math.pi * (2 * i + 1) / sides),
            c.center[1] + r * math.sin(math.pi * (2 * i + 1) / sides),
        )
        for i in range(sides)
    ]


def _inside(c: Circle, p: tuple[float, float, float]) -> float:
    """How far ``p`` lies inside the cylinder (km; ≤ 0 outside)."""
    radial = c.radius - math.hypot(p[0] - c.center[0], p[1] - c.center[1])
    return min(radial, p[2] - c.floor, c.ceiling - p[2])


@dataclass
class NoFlyState:
    """What ``declare`` plans for the family, kept with ``ctx.state_of``."""

    plan: OutsideOneFace = field(default_factory=OutsideOneFace)
    """The disjunctions per (UAV, circle, coarse step)."""


class NoFlyCirclesPlugin(Plugin):
    """Circular no-fly zones as circumscribed prisms; verified against the true circle."""

    name = "nofly_circles"
    Config = NoFlyConfig
    summary = "circular no-fly zones (cylinders), the flown path kept outside"

    def check(self, mission: LoadedMission, cfg: NoFlyConfig) -> list[Problem]:
        out: list[Problem] = []
        seen: set[str] = set()
        for i, c in enumerate(cfg.zones):
            if c.id in seen:
                out.append(error(("nofly_circles", "zones", i, "id"), f"id {c.id!r} used twice"))
            seen.add(c.id)
            for idx, u in enumerate(mission.spec.uavs):
                params = mission.uavs.get(u.id)
                lift = params.min_altitude if params is not None else 0.0
                for key in ("start", "end"):
                    p = getattr(u, key) or u.start
                    lifted = (p[0], p[1], max(p[2], lift))
                    if _inside(c, lifted) > 0:
                        out.append(
                            error(
                                ("uavs", idx, key),
                                f"{key} [{p[0]:g}, {p[1]:g}] lies in no-fly circle {c.id}",
                            )
                        )
        return out

    def declare(self, ctx: BuildContext, block: Any, cfg: NoFlyConfig) -> None:
        """One disjunction per (UAV, circle, coarse step) the UAV can be inside."""
        plan = ctx.state_of(self.name, NoFlyState).plan
        for c in cfg.zones:
            prism = prism_halfspaces(polygon(c, cfg.sides), c.floor, c.ceiling)
            for uid in ctx.uavs:
                for k in ctx.grid.K:
                    if plan.add((uid, c.id, k), prism, flight_points(ctx, uid, k)) == "impossible":
                        raise BuildError(f"UAV {uid} cannot keep out of no-fly circle {c.id}")
        plan.declare(block, "side", f"{EQUATION} outside circle c beyond face i on step k")

    @family(EQUATION)
    def keep_out(self, ctx: BuildContext, m: Any, cfg: NoFlyConfig) -> None:
        """Points, chords and flown arcs beyond one face of each circle's prism."""
        plan = ctx.state_of(self.name, NoFlyState).plan
        plan.build_rows(m, "points", m.side, position(ctx), f"{EQUATION} fine point outside")
        plan.build_rows(
            m, "arcs", m.side, arc_control(ctx), f"{EQUATION} arc control point outside", "arc"
        )
        plan.build_cover(m, "one_side", m.side, lambda key: 1, f"{EQUATION} one face holds")

    # --- after the solve -----------------------------------------------------------------------
    def verify(self, vctx: VerifyContext, cfg: NoFlyConfig) -> list[Violation]:
        """The true circles (not the prisms): no fine point and no flown arc inside."""
        out: list[Violation] = []
        for u in vctx.uavs.values():
            for c in cfg.zones:
                out += self._check(vctx, u, c)
        return out

    def _check(self, vctx: VerifyContext, u: ReplayUav, c: Circle) -> list[Violation]:
        g, out = vctx.grid, []
        tr, dt = u.traj, g.dt_fine
        for t in range(g.n_fine + 1):
            vctx.count("nofly_circles")
            depth = _inside(c, u.position(t))
            if depth > TOL:
                msg = f"inside no-fly circle {c.id} by {depth:.6g} km"
                out.append(vctx.violation("nofly_circles", u.id, t, msg, depth))
                continue
            if t == g.n_fine:
                continue
            # the flown parabola r_t + (v_t + w̃_t) τ + a_t τ²/2 (the replayed wind), z linear
            wx, wy = vctx.drift[u.id][t]
            worst = max(
                _inside(
                    c,
                    (
                        tr.x[t] + (tr.vx[t] + wx) * tau + tr.ax[t] * tau * tau / 2,
                        tr.y[t] + (tr.vy[t] + wy) * tau + tr.ay[t] * tau * tau / 2,
                        tr.z[t] + (tr.z[t + 1] - tr.z[t]) * tau / dt,
                    ),
                )
                for tau in (dt * i / 32 for i in range(1, 32))
            )
            if worst > TOL:
                msg = f"the flown arc to t={g.time(t + 1):.3f} h cuts {worst:.6g} km into {c.id}"
                out.append(vctx.violation("nofly_circles", u.id, t, msg, worst))
        return out

    def draw(self, mission: LoadedMission, solution: Any, cfg: NoFlyConfig, views: Views) -> None:
        """Each circle on the top view (red, dashed: the modelled prism)."""
        from matplotlib.patches import Circle as Disc
        from matplotlib.patches import Polygon

        for c in cfg.zones:
            views.map.add_patch(Disc(tuple(c.center), c.radius, color="tab:red", alpha=0.25))
            views.map.add_patch(
                Polygon(polygon(c, cfg.sides), closed=True, fill=False, ls="--", ec="tab:red")
            )
            views.map.annotate(c.id, tuple(c.center), ha="center", fontsize=8, color="tab:red")

    def planning_hints(self, mission: LoadedMission, cfg: NoFlyConfig) -> dict[str, PlanningHints]:
        """Circles a UAV can neither overfly nor underfly: go round their prisms."""
        top = mission.spec.area.max[2]
        out = {}
        for uid, u in mission.uavs.items():
            ceiling = min(u.max_altitude, top)
            out[uid] = PlanningHints(
                forbidden=[
                    polygon(c, cfg.sides)
                    for c in cfg.zones
                    if c.floor <= u.min_altitude and c.ceiling >= ceiling
                ]
            )
        return out
