"""``mass_dynamics`` checks for ``uavdsl verify``: Sect. 2.2 at the solution's fuel."""

from __future__ import annotations

import math

from uavdsl.plugin import (
    ACCELERATION_ABS_TOL,
    ACCELERATION_REL_TOL,
    ALTITUDE_TOL,
    SPEED_TOL,
    ReplayUav,
    VerifyContext,
    Violation,
    dyn_tol,
    fmt_v,
)
from uavdsl_plugins.core import band_flow, band_speed_check
from uavdsl_plugins.flight_dynamics import band_radius
from uavdsl_plugins.mass_dynamics.plugin import MassDynamicsConfig, MassParams


def verify(ctx: VerifyContext, cfg: MassDynamicsConfig) -> list[Violation]:
    out: list[Violation] = []
    for u in ctx.uavs.values():
        mp = MassParams(u.params, cfg)
        out += check_caps(ctx, u, mp)
        if ctx.built("mass_dynamics.speed_definition"):
            out += check_band_speeds(ctx, u, mp, cfg)
        out += check_fuel_balance(ctx, u, mp)
    if len(ctx.uavs) == len(ctx.mission.uavs) and ctx.built("mass_dynamics.objective.takeoff_fuel"):
        w = ctx.mission.spec.objective
        n = len(ctx.uavs)
        value = -sum(
            u.traj.fuel[0] / (n * w.M_fuel * u.params.fuel_capacity) for u in ctx.uavs.values()
        )
        out += ctx.check_term("mass_dynamics.objective.takeoff_fuel", value)
    return out


def check_caps(ctx: VerifyContext, u: ReplayUav, mp: MassParams) -> list[Violation]:
    """(2.27) the ceiling, (2.28) the band's top speed and (2.29) the top acceleration, each at
    the fuel on board."""
    tr, p, g, out = u.traj, u.params, ctx.grid, []
    for t in range(g.n_fine + 1):
        k = g.coarse(t)
        if not u.airborne(k):
            continue
        ctx.count("mass")
        fuel = tr.fuel[t]
        ceiling = min(p.max_altitude, mp.ceiling(fuel))
        if tr.z[t] > ceiling + ALTITUDE_TOL:
            msg = (
                f"z = {fmt_v(tr.z[t])} km > (2.27) ceiling {fmt_v(ceiling)} km at {fmt_v(fuel)} kg"
            )
            out.append(ctx.violation("mass", u.id, t, msg, tr.z[t] - ceiling))
        if mp.phi_acc == 0:
            continue
        band = u.bands[k]
        top_speed = max(p.max_speed, *p.band_max_speeds)
        top = mp.factor(fuel) * (p.band_max_speeds[band[0]] if band else top_speed)
        speed = math.hypot(tr.vx[t], tr.vy[t])
        if speed > top + SPEED_TOL:
            msg = f"|v| = {fmt_v(speed)} km/h > (2.28) cap {fmt_v(top)} km/h at {fmt_v(fuel)} kg"
            out.append(ctx.violation("mass", u.id, t, msg, speed - top))
    if mp.phi_acc == 0:
        return out
    for t in range(g.n_fine):
        fuel = tr.fuel[t]
        acc_top = mp.factor(fuel) * mp.acceleration
        acc = math.hypot(tr.ax[t], tr.ay[t])
        if acc > acc_top * (1 + ACCELERATION_REL_TOL) + ACCELERATION_ABS_TOL:
            msg = (
                f"|a| = {fmt_v(acc)} km/h² > (2.29) cap {fmt_v(acc_top)} km/h² at {fmt_v(fuel)} kg"
            )
            out.append(ctx.violation("mass", u.id, t, msg, acc - acc_top))
    return out


def check_band_speeds(
    ctx: VerifyContext, u: ReplayUav, mp: MassParams, cfg: MassDynamicsConfig
) -> list[Violation]:
    """(2.22') with (2.28): ``mass_limited`` — the true speed of band (i, j) lies in
    ``[max(v̲, c R f(g)), R]`` (``R`` its polygon radius, ``c = cos(π/K)``); ``nominal`` — in
    ``[c R, R]`` as without mass dynamics."""
    c = math.cos(math.pi / ctx.mission.spec.linearization.directions)

    def radius(i: int, j: int) -> float:
        return band_radius(u.params, i, j, c)

    def floor(t: int, i: int, j: int) -> float:
        r = radius(i, j)
        if cfg.band_speeds == "nominal":
            return r * c
        return max(u.params.min_speed, c * r * min(1.0, float(mp.factor(u.traj.fuel[t]))))

    return band_speed_check(ctx, u, radius, "(2.22') with (2.28)", floor)


def check_fuel_balance(ctx: VerifyContext, u: ReplayUav, mp: MassParams) -> list[Violation]:
    """(2.20i)–(2.20iv): airborne ``g(t+1) = g(t) − Δt_f (ξ v^{z,+} + η + extra + φ^fuel g(t))``,
    on the ground constant; the take-off fuel is free ((2.19) is dropped)."""
    tr, p, g, out = u.traj, u.params, ctx.grid, []
    dt = g.dt_fine
    for t in range(g.n_fine):
        k = g.coarse(t)
        ctx.count("fuel")
        if not u.airborne(k):
            predicted = tr.fuel[t]
        else:
            burn = p.climb_fuel * tr.climb[t] + band_flow(ctx, u, k) + mp.phi_fuel * tr.fuel[t]
            predicted = tr.fuel[t] - dt * burn
        res = tr.fuel[t + 1] - predicted
        if abs(res) > dyn_tol(tr.fuel[t + 1], tr.fuel[t]):
            msg = f"fuel {fmt_v(tr.fuel[t + 1])} kg, (2.20i)–(2.20iv) give {fmt_v(predicted)} kg"
            out.append(ctx.violation("fuel", u.id, t + 1, msg, abs(res)))
    return out
