"""``flight_dynamics`` checks for ``uavdsl verify``: the primed families of Sect. 2.1.

``b̄_u(k)`` (at minimum speed) is not in the solution; it is exactly "a band is set on step k"
((2.21'): ``Σ s = b̄``). The take-off and landing phases are the airborne steps without a band.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from uavdsl.plugin import (
    ALTITUDE_TOL,
    RATE_TOL,
    SPEED_TOL,
    ReplayUav,
    VerifyContext,
    Violation,
    fmt_v,
)
from uavdsl_plugins.core import (
    acceleration_check,
    altitude_band_check,
    band_speed_check,
    ground_altitude_check,
)
from uavdsl_plugins.flight_dynamics.plugin import (
    FlightDynamicsConfig,
    band_radius,
    min_speed_steps,
    phase_fuel_flow,
)


def replay(ctx: VerifyContext, cfg: FlightDynamicsConfig) -> None:
    """Band speeds ``θ_{u,i,j}`` (2.22'); the phase fuel flow on airborne steps without a band."""
    for uid, u in ctx.uavs.items():
        ctx.band_speed[uid] = u.params.band_speeds
        flow = phase_fuel_flow(u.params, cfg)
        for k in ctx.grid.K:
            if u.airborne(k) and u.bands[k] is None:
                ctx.add_burn(uid, k, flow)


def verify(ctx: VerifyContext, cfg: FlightDynamicsConfig) -> list[Violation]:
    out: list[Violation] = []
    checks: list[tuple[str, Callable[[ReplayUav], list[Violation]]]] = [
        ("min_speed_indicator", lambda u: check_min_speed_indicator(ctx, u, cfg)),
        ("altitude_limits", lambda u: check_altitude_limits(ctx, u)),
        ("speed_limits", lambda u: check_speed_limits(ctx, u)),
        ("acceleration_limits", lambda u: check_acceleration(ctx, u, cfg)),
        ("speed_definition", lambda u: check_speed_definition(ctx, u)),
        ("altitude_bands", lambda u: altitude_band_check(ctx, u, u.params.band_ceilings[0])),
        ("descent_limits", lambda u: check_rates(ctx, u)),
    ]
    for u in ctx.uavs.values():
        for member, check in checks:
            if ctx.built(f"flight_dynamics.{member}"):
                out += check(u)
    return out


def check_min_speed_indicator(
    ctx: VerifyContext, u: ReplayUav, cfg: FlightDynamicsConfig
) -> list[Violation]:
    """(2.21'), (2.24): a band only while airborne, and on every airborne step whose ``t̄_u``
    neighbours on both sides are airborne (the horizon counts as the start / end state)."""
    g, p, out = ctx.grid, u.params, []
    steps = min_speed_steps(p, g, cfg)
    ground_start, ground_end = p.start[2] < p.min_altitude, p.end[2] < p.min_altitude
    for k in g.K:
        ctx.count("airborne")
        has = u.bands[k] is not None
        if has and not u.airborne(k):
            out.append(ctx.violation("airborne", u.id, g.fine_of(k), "band set on the ground", 1.0))
            continue
        lo, hi = k - steps, k + steps
        if not u.airborne(k) or (lo < 0 and ground_start) or (hi > g.steps and ground_end):
            continue
        window = range(max(0, lo), min(g.steps, hi) + 1)
        if not has and all(u.airborne(kk) for kk in window):
            out.append(
                ctx.violation(
                    "airborne",
                    u.id,
                    g.fine_of(k),
                    f"airborne for {steps} steps before and after, but no band (2.24): a "
                    "take-off or landing phase lasts at most t̄ steps",
                    1.0,
                )
            )
    return out


def check_altitude_limits(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.4') ``h̲_u b̄ ≤ z ≤ min(h̄_u, area top)`` while airborne, 0 on the ground."""
    tr, p, g = u.traj, u.params, ctx.grid
    out = ground_altitude_check(ctx, u)
    top = min(p.max_altitude, ctx.mission.spec.area.max[2])
    for t in range(g.n_fine + 1):
        k = g.coarse(t)
        if not u.airborne(k):
            continue
        ctx.count("altitude")
        z, floor = tr.z[t], p.min_altitude if u.bands[k] is not None else 0.0
        if z < floor - ALTITUDE_TOL:
            msg = f"z = {fmt_v(z)} km below the minimum altitude {fmt_v(floor)} km"
            out.append(ctx.violation("altitude", u.id, t, msg, floor - z))
        elif z > top + ALTITUDE_TOL:
            msg = f"z = {fmt_v(z)} km > ceiling {fmt_v(top)} km"
            out.append(ctx.violation("altitude", u.id, t, msg, z - top))
    return out


def check_speed_limits(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.8'') ``‖v‖ ≤ v̄_{u,i}`` of the band flown, ``≤ v̲_u`` in the take-off and landing
    phases (true norm)."""
    tr, p, g, out = u.traj, u.params, ctx.grid, []
    for t in range(g.n_fine + 1):
        k = g.coarse(t)
        if not u.airborne(k):
            continue
        ctx.count("speed")
        band = u.bands[k]
        top = p.band_max_speeds[band[0]] if band is not None else p.min_speed
        what = f"band {p.band_names[band[0]]}" if band is not None else "a take-off/landing phase"
        speed = math.hypot(tr.vx[t], tr.vy[t])
        if speed > top + SPEED_TOL:
            msg = f"|v| = {fmt_v(speed)} km/h > {fmt_v(top)} km/h, the (2.8'') cap in {what}"
            out.append(ctx.violation("speed", u.id, t, msg, speed - top))
    return out


def check_acceleration(
    ctx: VerifyContext, u: ReplayUav, cfg: FlightDynamicsConfig
) -> list[Violation]:
    """(2.9') ``‖a‖ ≤ ā_u (gate − (1 − C_Tcr) b̄)``: cruise thrust once at minimum speed."""
    g, loss = ctx.grid, 1 - cfg.cruise_thrust

    def limit(t: int, gate: bool) -> float:
        at_speed = u.bands[g.coarse(t)] is not None
        return u.params.max_acceleration * (float(gate) - loss * float(at_speed))

    return acceleration_check(ctx, u, limit, "(2.9')")


def check_speed_definition(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.22') the band speed ``θ_{u,i,j}`` (polygon radius within ``[v̲_u, v̄_{u,i}]``)."""
    c = math.cos(math.pi / ctx.mission.spec.linearization.directions)
    return band_speed_check(ctx, u, lambda i, j: band_radius(u.params, i, j, c), "(2.22')")


def check_rates(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.25) descent at most the band's rate (the lowest band's fastest in a phase, 0 on the
    ground); (2.26) climb at most the band's rate (the take-off rate without a band)."""
    tr, p, g, out = u.traj, u.params, ctx.grid, []
    for t in range(g.n_fine):
        k = g.coarse(t)
        ctx.count("climb")
        band = u.bands[k]
        if band is not None:
            climb_top, descent_top = (
                p.climb_rates[band[0]][band[1]],
                p.descent_rates[band[0]][band[1]],
            )
        elif u.airborne(k):
            climb_top, descent_top = p.initial_climb_rate, max(p.descent_rates[0])
        else:
            climb_top, descent_top = p.initial_climb_rate, 0.0
        for name, value, top, eq in (
            ("climb", tr.climb[t], min(climb_top, p.max_climb_rate), "(2.26)"),
            ("descent", tr.descent[t], descent_top, "(2.25)"),
        ):
            if value > top + RATE_TOL:
                msg = f"{name} rate {fmt_v(value)} km/h > {eq} limit {fmt_v(top)} km/h"
                out.append(ctx.violation("climb", u.id, t, msg, value - top))
    return out
