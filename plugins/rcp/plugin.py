"""Plugin ``rcp``: the Random Circle Problem of Sect. 3, in 2-D (3.1) and 3-D (3.2).

UAVs start in the air on a circle around ``C``, heading for the centre, and fly to the point
opposite their start without breaking each other's safety box. Against the mission model:

* the initial heading (14), ``v_u(0) = γ_u (C − R⁰_u)``, ``γ_u ≥ 0`` (``rcp.gamma``);
* ``b_u`` and ``b̄_u`` become ``b⁻_u`` (``rcp.stop_indicator``): airborne from the start
  (``b⁺ = 1``, ``b(0) = 1``) until the UAV *stops* at its end point, after which it holds still
  (no speed by (2.8''), no acceleration by (2.9'), no climb or descent by ``rcp.stopped``) and
  leaves the collision rows ((2.18) needs both airborne). Every airborne step flies a band, so
  the minimum speed holds from the first step on;
* the altitude (27) ``h̲ ≤ r^z ≤ h̄`` replaces (2.4)/(2.4'), also while stopped; in 2-D every UAV
  keeps its start altitude (climb and descent fixed to 0) and flies only the altitude band of
  that altitude (the throttle band binaries ``s_{u,j}`` of Sect. 3.1); in 3-D the bands that
  overlap ``[h̲, h̄]`` remain, (2.23) relaxed by ``h̄ (1 − b⁻)`` for a stopped UAV;
* no waypoints and no range limit; the objective is feasibility (every term of (3)/(3')
  replaced by nothing) or, with ``objective: arrival``, the latest arrival step.

Condition (15), ``Δt_f ≤ max(ε^x, ε^y)/V̄``, is checked at load time: with a longer step two
UAVs could swap places between two samples without ever being inside each other's box.
"""

from __future__ import annotations

import math
from typing import Any, Literal

import pyomo.environ as pyo
from pydantic import Field

from uavdsl.plugin import (
    BuildContext,
    Km,
    LoadedMission,
    Plugin,
    Problem,
    Section,
    Solution,
    Vec2,
    VerifyContext,
    Violation,
    error,
    family,
    objective_term,
    warning,
)
from uavdsl_plugins.core import CorePlugin

#: Every term of the mission objective (3)/(3') that the RCP leaves out.
MISSION_TERMS = (
    "core.objective.score",
    "core.objective.airtime",
    "core.objective.fuel",
    "core.objective.altitude",
    "core.objective.speed",
    "mass_dynamics.objective.takeoff_fuel",
)


class RcpConfig(Section):
    """Random Circle Problem (Sect. 3): circle, dimension, altitude bounds, objective."""

    center: Vec2
    """Centre ``C`` of the circle (km); the UAVs head for it at ``t = 0`` (14)."""
    radius: Km = Field(gt=0)
    """Radius ``r^RCP`` of the circle (km), used by the bounds of Propositions 4 and 5."""
    dim: Literal[2, 3] = 2
    """2: every UAV keeps its start altitude (Sect. 3.1); 3: altitudes within ``altitude``
    (Sect. 3.2, constraint (27))."""
    altitude: tuple[Km, Km] | None = None
    """``[h̲, h̄]`` of (27) (km), required in 3-D (the paper: [9, 10.972])."""
    objective: Literal["feasibility", "arrival"] = "feasibility"
    """``feasibility``: any plan that brings every UAV home in ``T`` steps (the sequential
    method); ``arrival``: the one whose last UAV arrives earliest."""


def altitude_range(mission: LoadedMission, cfg: RcpConfig, uid: str) -> tuple[float, float]:
    """``[h̲, h̄]`` of UAV ``uid``: the configured bounds in 3-D, its start altitude in 2-D."""
    if cfg.dim == 3 and cfg.altitude is not None:
        return (float(cfg.altitude[0]), float(cfg.altitude[1]))
    z = mission.uavs[uid].start[2]
    return (z, z)


def top_speed(mission: LoadedMission) -> float:
    """``V̄``: the fastest any UAV flies, of its type or of any altitude band."""
    return max(max(u.max_speed, *u.band_max_speeds) for u in mission.uavs.values())


def largest_step(mission: LoadedMission) -> float | None:
    """The largest fine step (h) that condition (15) admits, ``max(ε^x, ε^y)/V̄``; ``None``
    without collision avoidance."""
    if "collision" not in mission.active:
        return None
    eps = mission.configs["collision"].safety
    return max(float(eps[0]), float(eps[1])) / top_speed(mission)


class RcpPlugin(Plugin):
    """Sect. 3: (14), (27), ``b⁻`` instead of ``b`` and ``b̄``, condition (15)."""

    name = "rcp"
    Config = RcpConfig
    requires = ("mass_dynamics",)
    summary = "Random Circle Problem (Sect. 3): start in the air, stop at the end, (14), (27)"

    # --- load ----------------------------------------------------------------------------------
    def check(self, mission: LoadedMission, cfg: RcpConfig) -> list[Problem]:
        out: list[Problem] = []
        if cfg.dim == 3 and cfg.altitude is None:
            out.append(error((self.name, "dim"), "a 3-D RCP needs altitude: [h_min, h_max] (27)"))
        if cfg.dim == 2 and cfg.altitude is not None:
            out.append(
                warning((self.name, "altitude"), "ignored in 2-D: UAVs keep their start altitude")
            )
        if cfg.altitude is not None and cfg.altitude[0] > cfg.altitude[1]:
            out.append(error((self.name, "altitude"), "h_min must not exceed h_max"))
        if mission.spec.waypoints:
            out.append(error(("waypoints",), "a Random Circle Problem has no waypoints"))
        if any(p.is_error for p in out):
            return out
        for idx, spec in enumerate(mission.spec.uavs):
            u = mission.uavs[spec.id]
            lo, hi = altitude_range(mission, cfg, u.id)
            if u.start[2] < max(u.min_altitude, 1e-9):
                out.append(error(("uavs", idx, "start"), f"{u.id} must start in the air (Sect. 3)"))
            if math.dist(u.start[:2], cfg.center) < 1e-9:
                out.append(
                    error(("uavs", idx, "start"), f"{u.id} starts at the centre: no heading (14)")
                )
            for key, point in (("start", u.start), ("end", u.end)):
                if not lo - 1e-9 <= point[2] <= hi + 1e-9:
                    where = key if key == "start" or spec.end is not None else "start"
                    what = f"[{lo:g}, {hi:g}] km (27)"
                    if cfg.dim == 2:
                        what = f"its start altitude {lo:g} km (2-D)"
                    out.append(
                        error(
                            ("uavs", idx, where),
                            f"{u.id}: {key} altitude {point[2]:g} km outside {what}",
                        )
                    )
            if lo < u.min_altitude:
                out.append(
                    error(
                        (self.name, "altitude"),
                        f"h_min {lo:g} km below {u.id}'s minimum altitude {u.min_altitude:g} km",
                    )
                )
        step = largest_step(mission)
        if step is None:
            out.append(warning((self.name,), "collision is disabled: every UAV flies as if alone"))
        elif mission.grid.dt_fine > step * (1 + 1e-9):
            out.append(
                error(
                    ("time",),
                    f"condition (15): a fine step of {mission.grid.dt_fine:g} h lets two UAVs at "
                    f"{top_speed(mission):g} km/h swap places between samples of the safety box; "
                    f"the largest admissible step is max(εx, εy)/V̄ = {step:.6g} h",
                )
            )
        return out

    # --- build ---------------------------------------------------------------------------------
    def derive(self, ctx: BuildContext, cfg: RcpConfig) -> None:
        """The altitude range (27) into every envelope (it bounds the reach boxes)."""
        for uid in ctx.uavs:
            lo, hi = altitude_range(ctx.mission, cfg, uid)
            env = ctx.envelopes[uid]
            env.lo[2], env.hi[2] = max(env.lo[2], lo), min(env.hi[2], hi)
            ctx.record(self.name, uid, altitude_range_km=[lo, hi])

    def declare(self, ctx: BuildContext, block: Any, cfg: RcpConfig) -> None:
        """``γ_u`` of (14); airborne from the start; in 2-D no climb or descent; band binaries
        only for the altitude bands that meet ``[h̲, h̄]``."""
        core, grid = ctx.core, ctx.grid
        dist = {u: math.dist(p.start[:2], cfg.center) for u, p in ctx.uavs.items()}
        block.gamma = pyo.Var(
            list(ctx.uavs),
            bounds=lambda _m, u: (0, ctx.uavs[u].max_speed / dist[u]),
            doc="(14) initial speed per km towards the centre γ_u (1/h)",
        )
        for uid, u in ctx.uavs.items():
            for k in grid.K:
                core.b_plus[uid, k].fix(1)  # started in the air: b = b⁻
            core.b[uid, 0].fix(1)
            lo, hi = altitude_range(ctx.mission, cfg, uid)
            for i, j in u.bands:
                floor, ceiling = u.band_floors[i], u.band_ceilings[i]
                if min(ceiling, hi) - max(floor, lo) <= 0 and not floor <= lo <= hi <= ceiling:
                    for k in grid.K:
                        core.s[uid, u.band_names[i], u.throttle_names[j], k].fix(0)
            if cfg.dim == 2:
                for t in grid.T_f_minus:
                    core.climb[uid, t].fix(0)
                    core.descent[uid, t].fix(0)
        if cfg.objective == "arrival":
            block.arrival = pyo.Var(
                bounds=(0, grid.steps), doc="latest arrival: coarse steps until the last stops"
            )

    @family("(14)")
    def initial_heading(self, ctx: BuildContext, m: Any, cfg: RcpConfig) -> None:
        """v_u(0) = γ_u (C − R⁰_u): every UAV starts heading for the centre."""
        core = ctx.core
        vel = (core.vx, core.vy)
        m.initial_heading = pyo.Constraint(
            [(u, a) for u in ctx.uavs for a in (0, 1)],
            rule=lambda _m, u, a: (
                vel[a][u, 0] == m.gamma[u] * (cfg.center[a] - ctx.uavs[u].start[a])
            ),
            doc="(14) initial heading towards the centre",
        )

    @family(
        "(Sect. 3) b = b̄ = b⁻",
        replaces=(
            "core.airborne_definition",
            "core.takeoff_once",
            "flight_dynamics.min_speed_indicator",
        ),
    )
    def stop_indicator(self, ctx: BuildContext, m: Any, cfg: RcpConfig) -> None:
        """b_u = b⁻_u and b̄_u = b_u: in the air until the UAV stops, at minimum speed all along."""
        core, fd = ctx.core, ctx.block("flight_dynamics")
        uk = [(u, k) for u in ctx.uavs for k in ctx.grid.K]
        m.stop_indicator = pyo.Constraint(
            uk,
            rule=lambda _m, u, k: core.b[u, k] == core.b_minus[u, k],
            doc="(Sect. 3) airborne b = b⁻ (started in the air)",
        )
        m.stop_indicator_bar = pyo.Constraint(
            uk,
            rule=lambda _m, u, k: fd.b_bar[u, k] == core.b[u, k],
            doc="(Sect. 3) at minimum speed b̄ = b⁻ (no take-off or landing phase)",
        )

    @family("(27)", replaces=("core.altitude_limits", "flight_dynamics.altitude_limits"))
    def altitude_limits(self, ctx: BuildContext, m: Any, cfg: RcpConfig) -> None:
        """h̲ ≤ r^z_u(t) ≤ h̄ at every fine step, also once stopped (the start altitude in 2-D)."""
        core = ctx.core
        ut = [(u, t) for u in ctx.uavs for t in ctx.grid.T_f]
        rng = {u: altitude_range(ctx.mission, cfg, u) for u in ctx.uavs}
        m.altitude_limits_lo = pyo.Constraint(
            ut, rule=lambda _m, u, t: rng[u][0] <= core.z[u, t], doc="(27) minimum altitude"
        )
        m.altitude_limits_hi = pyo.Constraint(
            ut, rule=lambda _m, u, t: core.z[u, t] <= rng[u][1], doc="(27) maximum altitude"
        )

    @family("(2.23) with b⁻", replaces="flight_dynamics.altitude_bands")
    def altitude_bands(self, ctx: BuildContext, m: Any, cfg: RcpConfig) -> None:
        """H_{i−1} ≤ z ≤ H_i of the band flown; a stopped UAV flies none (relaxed by h̄(1 − b⁻))."""
        core, g = ctx.core, ctx.grid

        def lo(_m: Any, u: str, t: int) -> Any:
            p = ctx.uavs[u]
            floors = CorePlugin.band_sum(ctx, core, u, g.coarse(t), lambda i, j: p.band_floors[i])
            return floors <= core.z[u, t]

        def hi(_m: Any, u: str, t: int) -> Any:
            p, k = ctx.uavs[u], g.coarse(t)
            top = altitude_range(ctx.mission, cfg, u)[1]
            ceilings = CorePlugin.band_sum(ctx, core, u, k, lambda i, j: p.band_ceilings[i])
            return core.z[u, t] <= ceilings + top * (1 - core.b[u, k])

        m.altitude_bands_lo = pyo.Constraint(ctx.index.fly_t, rule=lo, doc="(2.23) band floor")
        m.altitude_bands_hi = pyo.Constraint(
            ctx.index.fly_t, rule=hi, doc="(2.23) band ceiling (none once stopped)"
        )

    @family("(Sect. 3) stopped")
    def stopped(self, ctx: BuildContext, m: Any, cfg: RcpConfig) -> None:
        """v^{z,±}_u(t) ≤ v̄^{z,±}_u b⁻_u(⟦t⟧): a stopped UAV neither climbs nor descends (its
        speed and acceleration are 0 by (2.8'') and (2.9') already)."""
        if cfg.dim == 2:
            return  # climb and descent are fixed to 0
        core, g = ctx.core, ctx.grid
        rows = [(u, t) for u in ctx.uavs for t in g.T_f_minus]
        m.stopped_climb = pyo.Constraint(
            rows,
            rule=lambda _m, u, t: (
                core.climb[u, t] <= ctx.uavs[u].max_climb_rate * core.b[u, g.coarse(t)]
            ),
            doc="(Sect. 3) no climb once stopped",
        )
        m.stopped_descent = pyo.Constraint(
            rows,
            rule=lambda _m, u, t: (
                core.descent[u, t] <= ctx.uavs[u].max_descent_rate * core.b[u, g.coarse(t)]
            ),
            doc="(Sect. 3) no descent once stopped",
        )

    @family("(Sect. 3) latest arrival")
    def latest_arrival(self, ctx: BuildContext, m: Any, cfg: RcpConfig) -> None:
        """arrival ≥ Σ_{k<T} b⁻_u(k) for every UAV (``objective: arrival`` only): the coarse step
        at which the last UAV stops (T if it reaches its end point flying, at the horizon)."""
        if cfg.objective != "arrival":
            return
        core, grid = ctx.core, ctx.grid
        m.latest_arrival = pyo.Constraint(
            list(ctx.uavs),
            rule=lambda _m, u: m.arrival >= sum(core.b[u, k] for k in grid.K[:-1]),
            doc="(Sect. 3) latest arrival",
        )

    @objective_term("(Sect. 3)", replaces=MISSION_TERMS)
    def arrival(self, ctx: BuildContext, m: Any, cfg: RcpConfig) -> Any:
        """−(latest arrival step) with ``objective: arrival``; nothing (feasibility) otherwise."""
        if cfg.objective != "arrival":
            return None
        return -m.arrival

    def warm_start(self, ctx: BuildContext, block: Any, cfg: RcpConfig) -> list[tuple[Any, float]]:
        """The construction behind Proposition 4/5 (fly in, half a turn, fly out): every UAV
        airborne until ``T`` and per pair and step the safety face it keeps; ``[]`` when ``T`` is
        shorter than the construction needs."""
        from uavdsl_plugins.rcp.construct import fixings

        return fixings(ctx, ctx.separated)

    # --- after the solve -----------------------------------------------------------------------
    def verify(self, vctx: VerifyContext, cfg: RcpConfig) -> list[Violation]:
        from uavdsl_plugins.rcp import verify as checks

        return checks.verify(vctx, cfg)

    def draw(self, mission: LoadedMission, solution: Solution, cfg: RcpConfig, views: Any) -> None:
        from uavdsl_plugins.rcp import draw

        draw.draw(mission, solution, cfg, views)
