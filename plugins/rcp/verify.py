"""``rcp`` checks for ``uavdsl verify``: Sect. 3 replayed from the mission.

A UAV is airborne from the first step until it stops, and from then on it holds still at its
end point; it heads for the centre at ``t = 0`` (14); its altitude stays within (27); while
airborne it flies a band (``b̄ = b⁻``) whose altitude range holds it (2.23); the latest-arrival
term is recomputed from the airborne flags.
"""

from __future__ import annotations

import math

from uavdsl.plugin import (
    ALTITUDE_TOL,
    POSITION_TOL,
    RATE_TOL,
    SPEED_TOL,
    ReplayUav,
    VerifyContext,
    Violation,
    fmt_pt,
    fmt_v,
)
from uavdsl_plugins.core import altitude_band_check
from uavdsl_plugins.rcp.plugin import RcpConfig, altitude_range

#: Sine of the largest angle between v(0) and C − R⁰ accepted as "heading for the centre".
HEADING_TOL = 1e-6


def verify(ctx: VerifyContext, cfg: RcpConfig) -> list[Violation]:
    out: list[Violation] = []
    for u in ctx.uavs.values():
        out += check_stop(ctx, u)
        out += check_heading(ctx, u, cfg)
        out += check_altitude(ctx, u, cfg)
        out += check_band_while_airborne(ctx, u)
        if ctx.built("rcp.altitude_bands"):
            out += altitude_band_check(ctx, u, None)
    if len(ctx.uavs) == len(ctx.mission.uavs) and cfg.objective == "arrival":
        latest = max(min(arrival_step(ctx, u), ctx.grid.steps) for u in ctx.uavs.values())
        out += ctx.check_term("rcp.objective.arrival", -float(latest))
    return out


def arrival_step(ctx: VerifyContext, u: ReplayUav) -> int:
    """The coarse step at which the UAV stops (``T + 1`` if it is still flying at the horizon,
    where the core holds it at its end point)."""
    flags = u.traj.airborne
    return next((k for k, f in enumerate(flags) if f != 1), len(flags))


def check_stop(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """Airborne ``1…1 0…0`` from step 0; once stopped: no speed, no climb or descent, and the
    position of the end point."""
    g, tr, out = ctx.grid, u.traj, []
    flags = tr.airborne
    ctx.count("rcp_stop")
    stop = arrival_step(ctx, u)
    if stop == 0:
        return [ctx.violation("rcp_stop", u.id, 0, "not airborne at the start (Sect. 3)", 1.0)]
    again = [k for k in range(stop, len(flags)) if flags[k] == 1]
    if again:
        out.append(
            ctx.violation(
                "rcp_stop",
                u.id,
                g.fine_of(again[0]),
                f"flies on after it stopped at step {stop}: airborne {''.join(map(str, flags))}",
                float(len(again)),
            )
        )
    end = u.params.end
    for t in range(g.fine_of(stop), g.n_fine + 1):
        if u.airborne(g.coarse(t)):
            continue
        ctx.count("rcp_stop")
        dist = math.dist(u.position(t), end)
        if dist > POSITION_TOL:
            msg = f"stopped at {fmt_pt(u.position(t))}, {fmt_v(dist)} km from its end {fmt_pt(end)}"
            out.append(ctx.violation("rcp_stop", u.id, t, msg, dist))
        speed = math.hypot(tr.vx[t], tr.vy[t])
        if speed > SPEED_TOL:
            out.append(
                ctx.violation("rcp_stop", u.id, t, f"|v| = {fmt_v(speed)} km/h once stopped", speed)
            )
        if t < g.n_fine and max(tr.climb[t], tr.descent[t]) > RATE_TOL:
            rate = max(tr.climb[t], tr.descent[t])
            msg = f"climbs or descends at {fmt_v(rate)} km/h once stopped"
            out.append(ctx.violation("rcp_stop", u.id, t, msg, rate))
    return out


def check_heading(ctx: VerifyContext, u: ReplayUav, cfg: RcpConfig) -> list[Violation]:
    """(14) ``v(0) = γ (C − R⁰)`` with ``γ ≥ 0``: parallel to the way to the centre, not away."""
    ctx.count("rcp_heading")
    tr = u.traj
    to_c = (cfg.center[0] - u.params.start[0], cfg.center[1] - u.params.start[1])
    v = (tr.vx[0], tr.vy[0])
    speed, dist = math.hypot(*v), math.hypot(*to_c)
    if speed <= SPEED_TOL or dist == 0:
        return []
    cross = (v[0] * to_c[1] - v[1] * to_c[0]) / (speed * dist)
    dot = v[0] * to_c[0] + v[1] * to_c[1]
    if abs(cross) > HEADING_TOL or dot < 0:
        angle = math.degrees(math.atan2(abs(cross), dot / (speed * dist)))
        msg = f"v(0) = {fmt_pt(v)} km/h is {angle:.3g}° off the heading to the centre (14)"
        return [ctx.violation("rcp_heading", u.id, 0, msg, speed * abs(cross))]
    return []


def check_altitude(ctx: VerifyContext, u: ReplayUav, cfg: RcpConfig) -> list[Violation]:
    """(27) ``h̲ ≤ z ≤ h̄`` at every fine step (the start altitude in 2-D)."""
    lo, hi = altitude_range(ctx.mission, cfg, u.id)
    out = []
    for t, z in enumerate(u.traj.z):
        ctx.count("altitude")
        if z < lo - ALTITUDE_TOL or z > hi + ALTITUDE_TOL:
            msg = f"z = {fmt_v(z)} km outside [{fmt_v(lo)}, {fmt_v(hi)}] km (27)"
            out.append(ctx.violation("altitude", u.id, t, msg, max(lo - z, z - hi)))
    return out


def check_band_while_airborne(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """``b̄ = b⁻``: a band on every airborne step (no take-off or landing phase), none after."""
    out = []
    for k in ctx.grid.K:
        ctx.count("airborne")
        has = u.bands[k] is not None
        if u.airborne(k) != has:
            what = "airborne without a band" if u.airborne(k) else "a band once stopped"
            out.append(ctx.violation("airborne", u.id, ctx.grid.fine_of(k), what, 1.0))
    return out
