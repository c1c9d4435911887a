"""The core's checks for ``uavdsl verify``: model (2) replayed with true norms.

Each check belongs to one family of the core and is skipped when another plugin replaced that
family (that plugin checks its own version). Everything is recomputed from the mission: the
motion uses the replayed drift slot (not the solution's drift series), the speed limits the
band radii the model derives, the objective terms the trajectory and the waypoints' scores.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from uavdsl.plugin import (
    ACCELERATION_ABS_TOL,
    ACCELERATION_REL_TOL,
    ALTITUDE_TOL,
    DISTANCE_MATCH_TOL,
    DISTANCE_TOL,
    FUEL_TOL,
    POSITION_TOL,
    RATE_TOL,
    SERIES_TOL,
    SPEED_TOL,
    TIME_TOL,
    ReplayUav,
    TimeGrid,
    VerifyContext,
    Violation,
    approach_steps,
    boundary_radius,
    dyn_tol,
    fmt_pt,
    fmt_v,
    glide_ratio,
    lands,
    visit_band,
    visit_points,
)

Check = Callable[[VerifyContext, ReplayUav], list[Violation]]


def replay(ctx: VerifyContext) -> None:
    """The band speeds ``θ_{u,j}`` of (2.22) (``flight_dynamics`` replaces them by θ_{u,i,j})."""
    for uid, u in ctx.uavs.items():
        p = u.params
        ctx.band_speed[uid] = tuple(
            tuple(p.throttle_speeds[j] for j in range(len(p.throttle_speeds))) for _ in p.band_names
        )


def verify(ctx: VerifyContext) -> list[Violation]:
    """Every core check on every replayable UAV, then the visits across UAVs."""
    per_uav: list[tuple[str, Check]] = [
        ("core.start", check_start),
        ("core.end", check_end),
        ("core.motion_horizontal", check_motion),
        ("core.velocity_update", check_velocity),
        ("core.motion_vertical", check_vertical),
        ("core.altitude_limits", check_altitude_limits),
        ("core.speed_limits", check_speed_limits),
        ("core.acceleration_limits", check_acceleration_limits),
        ("core.airborne_definition", check_airborne_block),
        ("core.band_choice", check_band_choice),
        ("core.speed_definition", check_speed_definition),
        ("core.altitude_bands", check_altitude_bands),
        ("core.fuel_start", check_fuel_start),
        ("core.fuel_balance", check_fuel_balance),
        ("core.glide_slope", check_glide_slope),
    ]
    out: list[Violation] = []
    for u in ctx.uavs.values():
        out += check_ground(ctx, u)
        out += check_variable_bounds(ctx, u)
        out += check_speed_series(ctx, u)
        for member, check in per_uav:
            if ctx.built(member):
                out += check(ctx, u)
    out += check_visits(ctx)
    out += check_objective(ctx)
    return out


# --- (2.1), (2.2) ----------------------------------------------------------------------------


def _at(
    ctx: VerifyContext, u: ReplayUav, t: int, target: tuple[float, ...], what: str
) -> list[Violation]:
    ctx.count("start_end")
    pos = u.position(t)
    dist = math.dist(pos, target)
    if dist > POSITION_TOL:
        msg = f"position {fmt_pt(pos)} is {fmt_v(dist)} km from the {what} {fmt_pt(target)}"
        return [ctx.violation("start_end", u.id, t, msg, dist)]
    return []


def check_start(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.1) r_u(0) = R⁰_u."""
    return _at(ctx, u, 0, u.params.start, "start")


def check_end(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.2) r_u(N) = R^T_u."""
    return _at(ctx, u, ctx.grid.n_fine, u.params.end, "end")


# --- (2.5'), (2.6), (2.7) --------------------------------------------------------------------


def check_motion(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.5') ``x(t+1) = x(t) + Δt_f (v(t) + w̃(t)) + Δt_f²/2 a(t)`` with the replayed drift."""
    tr, dt, out = u.traj, ctx.grid.dt_fine, []
    drift = ctx.drift[u.id]
    for t in range(ctx.grid.n_fine):
        ctx.count("motion")
        for axis, pos, vel, acc in (("x", tr.x, tr.vx, tr.ax), ("y", tr.y, tr.vy, tr.ay)):
            w = drift[t][0 if axis == "x" else 1]
            terms = (pos[t], dt * vel[t], dt * w, dt * dt / 2 * acc[t])
            predicted = sum(terms)
            res = pos[t + 1] - predicted
            if abs(res) > dyn_tol(pos[t + 1], *terms):
                out.append(
                    ctx.violation(
                        "motion",
                        u.id,
                        t + 1,
                        f"{axis} = {fmt_v(pos[t + 1])} km, the motion from "
                        f"t={ctx.grid.time(t):.3f} h (wind {fmt_v(w)} km/h) gives "
                        f"{fmt_v(predicted)} km",
                        abs(res),
                    )
                )
    return out


def check_velocity(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.6) ``v(t+1) = v(t) + Δt_f a(t)``."""
    tr, dt, out = u.traj, ctx.grid.dt_fine, []
    for t in range(ctx.grid.n_fine):
        ctx.count("velocity")
        for axis, vel, acc in (("x", tr.vx, tr.ax), ("y", tr.vy, tr.ay)):
            predicted = vel[t] + dt * acc[t]
            res = vel[t + 1] - predicted
            if abs(res) > dyn_tol(vel[t + 1], vel[t], dt * acc[t]):
                out.append(
                    ctx.violation(
                        "velocity",
                        u.id,
                        t + 1,
                        f"v{axis} = {fmt_v(vel[t + 1])} km/h, the acceleration gives "
                        f"{fmt_v(predicted)} km/h",
                        abs(res),
                    )
                )
    return out


def check_vertical(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.7) ``z(t+1) = z(t) + Δt_f (v^{z,+}(t) − v^{z,-}(t))``."""
    tr, dt, out = u.traj, ctx.grid.dt_fine, []
    for t in range(ctx.grid.n_fine):
        ctx.count("vertical")
        predicted = tr.z[t] + dt * (tr.climb[t] - tr.descent[t])
        res = tr.z[t + 1] - predicted
        if abs(res) > dyn_tol(tr.z[t + 1], tr.z[t], dt * tr.climb[t], dt * tr.descent[t]):
            out.append(
                ctx.violation(
                    "vertical",
                    u.id,
                    t + 1,
                    f"z = {fmt_v(tr.z[t + 1])} km, climb and descent give {fmt_v(predicted)} km",
                    abs(res),
                )
            )
    return out


# --- on the ground: nothing moves ------------------------------------------------------------


def check_ground(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """A UAV whose coarse step is grounded (``airborne[k] ≠ 1``) does not move at all: no
    speed, no drift, its position unchanged until the take-off roll (the last fine step before
    an airborne coarse step). Its altitude (0 on the ground) belongs to the altitude limits
    (:func:`ground_altitude_check`), which a plugin may replace (``rcp``: stopped mid-air)."""
    tr, g, out = u.traj, ctx.grid, []
    drift = ctx.drift[u.id]
    for t in range(g.n_fine + 1):
        k = g.coarse(t)
        if u.airborne(k):
            continue
        ctx.count("ground")
        speed = math.hypot(tr.vx[t], tr.vy[t])
        if speed > SPEED_TOL:
            out.append(
                ctx.violation("ground", u.id, t, f"|v| = {fmt_v(speed)} km/h on the ground", speed)
            )
        if t == g.n_fine:
            continue
        w = math.hypot(*drift[t])
        if w > SPEED_TOL:
            out.append(
                ctx.violation("ground", u.id, t, f"wind drift {fmt_v(w)} km/h on the ground", w)
            )
        rolls = g.is_last_fine_of_coarse(t) and u.airborne(k + 1)
        moved = math.dist(u.position(t), u.position(t + 1))
        if not rolls and moved > POSITION_TOL:
            out.append(
                ctx.violation(
                    "ground",
                    u.id,
                    t + 1,
                    f"moves {fmt_v(moved)} km while on the ground (not a take-off roll)",
                    moved,
                )
            )
    return out


# --- variable bounds, (2.4), (2.8), (2.9) ----------------------------------------------------


def check_variable_bounds(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """The core's bounds: position inside the area, climb / descent rates in
    ``[0, v̄^{z,±}_u]``, fuel in ``[0, F_u]``."""
    tr, p, g, out = u.traj, u.params, ctx.grid, []
    lo, hi = ctx.mission.spec.area.min, ctx.mission.spec.area.max
    for t in range(g.n_fine + 1):
        ctx.count("area")
        pos = u.position(t)
        excess = max(max(lo[a] - pos[a], pos[a] - hi[a]) for a in range(3))
        if excess > DISTANCE_TOL:
            out.append(
                ctx.violation(
                    "area",
                    u.id,
                    t,
                    f"position {fmt_pt(pos)} lies outside the area {fmt_pt(lo)}–{fmt_pt(hi)}",
                    excess,
                )
            )
        ctx.count("fuel")
        f = tr.fuel[t]
        if f < -FUEL_TOL:
            out.append(ctx.violation("fuel", u.id, t, f"fuel {fmt_v(f)} kg < 0", -f))
        elif f > p.fuel_capacity + FUEL_TOL:
            out.append(
                ctx.violation(
                    "fuel",
                    u.id,
                    t,
                    f"fuel {fmt_v(f)} kg > tank {fmt_v(p.fuel_capacity)} kg",
                    f - p.fuel_capacity,
                )
            )
        if t == g.n_fine:
            continue
        ctx.count("climb")
        for name, value, top in (
            ("climb", tr.climb[t], p.max_climb_rate),
            ("descent", tr.descent[t], p.max_descent_rate),
        ):
            if value < -RATE_TOL:
                out.append(
                    ctx.violation("climb", u.id, t, f"{name} rate {fmt_v(value)} km/h < 0", -value)
                )
            elif value > top + RATE_TOL:
                out.append(
                    ctx.violation(
                        "climb",
                        u.id,
                        t,
                        f"{name} rate {fmt_v(value)} km/h > max {fmt_v(top)} km/h",
                        value - top,
                    )
                )
    return out


def ground_altitude_check(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.4) and its variants: ``z ≤ h̄ b``, so altitude 0 on the ground."""
    tr, g, out = u.traj, ctx.grid, []
    for t in range(g.n_fine + 1):
        if u.airborne(g.coarse(t)):
            continue
        ctx.count("ground")
        if tr.z[t] > ALTITUDE_TOL:
            out.append(
                ctx.violation("ground", u.id, t, f"z = {fmt_v(tr.z[t])} km on the ground", tr.z[t])
            )
    return out


def check_altitude_limits(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.4) airborne: ``h̲_u ≤ z ≤ min(h̄_u, area top)``; on the ground ``z = 0``."""
    tr, p, g = u.traj, u.params, ctx.grid
    out = ground_altitude_check(ctx, u)
    top = min(p.max_altitude, ctx.mission.spec.area.max[2])
    for t in range(g.n_fine + 1):
        if not u.airborne(g.coarse(t)):
            continue
        ctx.count("altitude")
        z = tr.z[t]
        if z < p.min_altitude - ALTITUDE_TOL:
            msg = f"z = {fmt_v(z)} km below the minimum altitude {fmt_v(p.min_altitude)} km"
            out.append(ctx.violation("altitude", u.id, t, msg, p.min_altitude - z))
        elif z > top + ALTITUDE_TOL:
            out.append(
                ctx.violation(
                    "altitude", u.id, t, f"z = {fmt_v(z)} km > ceiling {fmt_v(top)} km", z - top
                )
            )
    return out


def check_speed_limits(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.8) ``‖v‖ ≤ v̄_u`` (true norm)."""
    tr, p, out = u.traj, u.params, []
    for t in range(ctx.grid.n_fine + 1):
        ctx.count("speed")
        speed = math.hypot(tr.vx[t], tr.vy[t])
        if speed > p.max_speed + SPEED_TOL:
            out.append(
                ctx.violation(
                    "speed",
                    u.id,
                    t,
                    f"|v| = {fmt_v(speed)} km/h > v_max {fmt_v(p.max_speed)} km/h",
                    speed - p.max_speed,
                )
            )
    return out


def accel_gate(u: ReplayUav, grid: TimeGrid, t: int) -> bool:
    """Who may accelerate on ``[t, t+1)``: airborne on ⟦t⟧, or the take-off roll (the last fine
    step before an airborne coarse step), as the core's gate ``b⁺(k+1) + b⁻(k) − 1``."""
    k = grid.coarse(t)
    return u.airborne(k) or (grid.is_last_fine_of_coarse(t) and u.airborne(k + 1))


def check_acceleration_limits(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.9) with the take-off-roll gate: ``‖a‖ ≤ ā_u`` where the UAV may move, 0 elsewhere."""
    return acceleration_check(ctx, u, lambda t, gate: u.params.max_acceleration * gate, "(2.9)")


def acceleration_check(
    ctx: VerifyContext, u: ReplayUav, limit: Callable[[int, bool], float], eq: str
) -> list[Violation]:
    """``‖a(t)‖ ≤ limit(t, gate)`` on every fine step; shared by (2.9) and its variants."""
    tr, g, out = u.traj, ctx.grid, []
    for t in range(g.n_fine):
        ctx.count("acceleration")
        gate = accel_gate(u, g, t)
        top = limit(t, gate)
        acc = math.hypot(tr.ax[t], tr.ay[t])
        if acc > top * (1 + ACCELERATION_REL_TOL) + ACCELERATION_ABS_TOL:
            where = "" if gate else " on the ground, outside a take-off roll"
            out.append(
                ctx.violation(
                    "acceleration",
                    u.id,
                    t,
                    f"|a| = {fmt_v(acc)} km/h² > {eq} limit {fmt_v(top)} km/h²{where}",
                    acc - top,
                )
            )
    return out


# --- (2.10)–(2.12), (2.21) -------------------------------------------------------------------


def check_airborne_block(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.10)–(2.12): one flight, the flags read ``0…0 1…1 0…0``."""
    ctx.count("airborne")
    flags = u.traj.airborne
    ones = u.airborne_steps()
    if not ones:
        return []
    gaps = [k for k in range(ones[0], ones[-1] + 1) if flags[k] != 1]
    if gaps:
        return [
            ctx.violation(
                "airborne",
                u.id,
                ctx.grid.fine_of(gaps[0]),
                f"lands and takes off again: airborne {''.join(map(str, flags))} has a gap at "
                f"coarse step(s) {', '.join(map(str, gaps))}",
                float(len(gaps)),
            )
        ]
    return []


def check_band_choice(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.21) a band exactly while airborne."""
    out = []
    for k in ctx.grid.K:
        ctx.count("airborne")
        has = u.bands[k] is not None
        if u.airborne(k) and not has:
            out.append(
                ctx.violation("airborne", u.id, ctx.grid.fine_of(k), "airborne without a band", 1.0)
            )
        elif not u.airborne(k) and has:
            out.append(
                ctx.violation("airborne", u.id, ctx.grid.fine_of(k), "band set on the ground", 1.0)
            )
    return out


# --- (2.22), (2.23) --------------------------------------------------------------------------


def band_speed_check(
    ctx: VerifyContext,
    u: ReplayUav,
    radius: Callable[[int, int], float],
    eq: str,
    floor: Callable[[int, int, int], float] | None = None,
) -> list[Violation]:
    """The speed equality of a band: true ``‖v‖ ∈ [R cos(π/K), R]`` for the band's polygon
    radius ``R`` (recomputed from the mission), and never below the stall speed ``v̲_u``;
    ``floor(t, i, j)`` replaces the lower end ``R cos(π/K)`` (e.g. mass-limited speeds)."""
    tr, p, g, out = u.traj, u.params, ctx.grid, []
    c = math.cos(math.pi / ctx.mission.spec.linearization.directions)
    for t in range(g.n_fine + 1):
        band = u.bands[g.coarse(t)]
        if band is None or not u.airborne(g.coarse(t)):
            continue
        ctx.count("band_speed")
        ctx.count("stall")
        i, j = band
        r = radius(i, j)
        speed = math.hypot(tr.vx[t], tr.vy[t])
        name = f"{p.band_names[i]}/{p.throttle_names[j]}"
        if speed < p.min_speed - SPEED_TOL:
            out.append(
                ctx.violation(
                    "stall",
                    u.id,
                    t,
                    f"|v| = {fmt_v(speed)} km/h below the stall speed {fmt_v(p.min_speed)} km/h "
                    f"in band {name}",
                    p.min_speed - speed,
                )
            )
        if speed > r + SPEED_TOL:
            out.append(
                ctx.violation(
                    "band_speed",
                    u.id,
                    t,
                    f"|v| = {fmt_v(speed)} km/h above {fmt_v(r)} km/h, the {eq} speed of band "
                    f"{name}",
                    speed - r,
                )
            )
        elif speed < (low := r * c if floor is None else floor(t, i, j)) - SPEED_TOL:
            out.append(
                ctx.violation(
                    "band_speed",
                    u.id,
                    t,
                    f"|v| = {fmt_v(speed)} km/h below {fmt_v(low)} km/h, the {eq} speed of band "
                    f"{name}",
                    low - speed,
                )
            )
    return out


def check_speed_definition(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.22) the band speed ``θ_{u,j}``, as the polygon radius that keeps ``[v̲_u, v̄_u]``."""
    p = u.params
    c = math.cos(math.pi / ctx.mission.spec.linearization.directions)
    return band_speed_check(
        ctx,
        u,
        lambda i, j: boundary_radius(p.throttle_speeds[j], p.min_speed, p.max_speed, c),
        "(2.22)",
    )


def altitude_band_check(
    ctx: VerifyContext, u: ReplayUav, phase_top: float | None
) -> list[Violation]:
    """(2.23) the altitude lies in the chosen altitude band; airborne without a band (a
    take-off or landing phase, only where a plugin allows it) within ``phase_top``."""
    tr, p, g, out = u.traj, u.params, ctx.grid, []
    for t in range(g.n_fine + 1):
        k = g.coarse(t)
        if not u.airborne(k):
            continue
        band, z = u.bands[k], tr.z[t]
        ctx.count("altitude")
        if band is None:
            if phase_top is not None and z > phase_top + ALTITUDE_TOL:
                out.append(
                    ctx.violation(
                        "altitude",
                        u.id,
                        t,
                        f"z = {fmt_v(z)} km above the lowest band ({fmt_v(phase_top)} km) in a "
                        "take-off or landing phase",
                        z - phase_top,
                    )
                )
            continue
        i = band[0]
        lo, hi = p.band_floors[i], p.band_ceilings[i]
        if z < lo - ALTITUDE_TOL:
            out.append(
                ctx.violation(
                    "altitude",
                    u.id,
                    t,
                    f"z = {fmt_v(z)} km < floor {fmt_v(lo)} km of {p.band_names[i]}",
                    lo - z,
                )
            )
        elif z > hi + ALTITUDE_TOL:
            out.append(
                ctx.violation(
                    "altitude",
                    u.id,
                    t,
                    f"z = {fmt_v(z)} km > ceiling {fmt_v(hi)} km of {p.band_names[i]}",
                    z - hi,
                )
            )
    return out


def check_altitude_bands(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.23)."""
    return altitude_band_check(ctx, u, None)


def check_speed_series(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """The solution's ``speed`` series is the speed θ of the band flown (0 without a band)."""
    tr, g, out = u.traj, ctx.grid, []
    table = ctx.band_speed[u.id]
    for t in range(g.n_fine + 1):
        ctx.count("speed_series")
        band = u.bands[g.coarse(t)]
        theta = 0.0 if band is None else table[band[0]][band[1]]
        if abs(tr.speed[t] - theta) > SERIES_TOL:
            out.append(
                ctx.violation(
                    "speed_series",
                    u.id,
                    t,
                    f"reported speed θ = {fmt_v(tr.speed[t])} km/h, the band's is "
                    f"{fmt_v(theta)} km/h",
                    abs(tr.speed[t] - theta),
                )
            )
    return out


# --- (2.19), (2.20) --------------------------------------------------------------------------


def check_fuel_start(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.19) take off with a full tank."""
    ctx.count("fuel")
    g0, full = u.traj.fuel[0], u.params.fuel_capacity
    if abs(g0 - full) > dyn_tol(full):
        msg = f"fuel {fmt_v(g0)} kg at the start, the tank holds {fmt_v(full)} kg"
        return [ctx.violation("fuel", u.id, 0, msg, abs(g0 - full))]
    return []


def band_flow(ctx: VerifyContext, u: ReplayUav, k: int) -> float:
    """The fuel flow of coarse step k (kg/h): the band's ``η`` plus the replayed extra flows."""
    band = u.bands[k]
    eta = 0.0 if band is None else u.params.fuel_flow[band[0]][band[1]]
    return eta + ctx.burn[u.id][k]


def check_fuel_balance(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """(2.20) ``g(t+1) = g(t) − Δt_f (ξ v^{z,+}(t) + η + extra flows)``."""
    tr, p, g, out = u.traj, u.params, ctx.grid, []
    dt = g.dt_fine
    for t in range(g.n_fine):
        ctx.count("fuel")
        flow = band_flow(ctx, u, g.coarse(t))
        climb_burn = dt * p.climb_fuel * tr.climb[t]
        predicted = tr.fuel[t] - climb_burn - dt * flow
        res = tr.fuel[t + 1] - predicted
        if abs(res) > dyn_tol(tr.fuel[t + 1], tr.fuel[t], climb_burn, dt * flow):
            out.append(
                ctx.violation(
                    "fuel",
                    u.id,
                    t + 1,
                    f"fuel {fmt_v(tr.fuel[t + 1])} kg, the balance from t={g.time(t):.3f} h "
                    f"gives {fmt_v(predicted)} kg",
                    abs(res),
                )
            )
    return out


# --- (2.13), (2.14) --------------------------------------------------------------------------


def check_visits(ctx: VerifyContext) -> list[Violation]:
    """Each visit: a known waypoint, on a coarse step of its window, made airborne (``b = 1`` at
    that step: a grounded UAV visits nothing, see docs/model.md), within ``δ_{u,w}`` (true 3-D
    distance), reported distance, time and score correct; every waypoint at most once (2.14)."""
    from uavdsl_plugins.core.plugin import sensor_radius

    g, spec, out = ctx.grid, ctx.mission.spec, []
    index = {w.id: i for i, w in enumerate(spec.waypoints)}
    by_waypoint: dict[str, list[str]] = {}
    for u in ctx.uavs.values():
        for visit in u.traj.visits:
            ctx.count("visits")
            by_waypoint.setdefault(visit.waypoint, []).append(u.id)
            if visit.waypoint not in index:
                msg = f"waypoint {visit.waypoint!r} does not exist"
                out.append(ctx.violation_at("visits", u.id, visit.time, msg, 1.0))
                continue
            wi = index[visit.waypoint]
            wp = spec.waypoints[wi]
            k = visit.step
            if not 0 <= k <= g.steps:
                msg = f"{wp.id}: step {k} outside 0..{g.steps}"
                out.append(ctx.violation_at("visits", u.id, visit.time, msg, 1.0))
                continue
            at, t = g.coarse_time(k), g.fine_of(k)
            if abs(visit.time - at) > TIME_TOL * max(1.0, at):
                msg = f"{wp.id}: time {visit.time:g} h is not the time {at:g} h of step {k}"
                out.append(ctx.violation("visits", u.id, t, msg, abs(visit.time - at)))
            opens, closes = wp.window or (0.0, g.horizon)
            if at < opens - TIME_TOL or at > closes + TIME_TOL:
                msg = f"{wp.id}: visited outside its window [{opens:g}, {closes:g}] h"
                out.append(ctx.violation("visits", u.id, t, msg, max(opens - at, at - closes)))
            if not u.airborne(k):
                z = u.position(t)[2]
                msg = f"{wp.id}: visited on the ground (airborne flag 0 at step {k}, z = {z:g} km)"
                out.append(ctx.violation("visits", u.id, t, msg, 1.0))
            dist = math.dist(u.position(t), wp.position)
            radius = sensor_radius(ctx.mission, wi, u.params)
            if dist > radius + DISTANCE_TOL:
                msg = f"{wp.id}: distance {fmt_v(dist)} km > radius {fmt_v(radius)} km"
                out.append(ctx.violation("visits", u.id, t, msg, dist - radius))
            out += _survey(ctx, u, wi, k, radius)
            if abs(visit.distance - dist) > DISTANCE_MATCH_TOL:
                msg = (
                    f"{wp.id}: reported distance {fmt_v(visit.distance)} km, true {fmt_v(dist)} km"
                )
                out.append(ctx.violation("visits", u.id, t, msg, abs(visit.distance - dist)))
            if abs(visit.score - wp.score) > 1e-9 * max(1.0, wp.score):
                msg = f"{wp.id}: reported score {visit.score:g}, the waypoint's is {wp.score:g}"
                out.append(ctx.violation("visits", u.id, t, msg, abs(visit.score - wp.score)))
    for w, who in by_waypoint.items():
        if len(who) > 1:
            msg = f"{w} visited {len(who)} times (by {', '.join(who)})"
            out.append(ctx.violation("visits", None, None, msg, len(who) - 1))
    return out


def _survey(ctx: VerifyContext, u: ReplayUav, wi: int, k: int, radius: float) -> list[Violation]:
    """A survey visit: inside ``visit_altitude`` on every fine point it holds, and within the
    radius on the dwell's fine points (:mod:`uavdsl.mission.visits`)."""
    g, spec, out = ctx.grid, ctx.mission.spec, []
    wp = spec.waypoints[wi]
    band = visit_band(spec, wp)
    for t in visit_points(wp, g, k):
        if t > g.n_fine:
            msg = f"{wp.id}: the dwell of {wp.dwell:g} h outlasts the horizon"
            out.append(ctx.violation("visits", u.id, g.n_fine, msg, 1.0))
            break
        pos = u.position(t)
        if band is not None and not band[0] - ALTITUDE_TOL <= pos[2] <= band[1] + ALTITUDE_TOL:
            msg = (
                f"{wp.id}: visited at z = {pos[2] * 1000:.0f} m, outside its visit altitude "
                f"[{band[0] * 1000:.0f}, {band[1] * 1000:.0f}] m above the origin"
            )
            out.append(
                ctx.violation("visits", u.id, t, msg, max(band[0] - pos[2], pos[2] - band[1]))
            )
        dist = math.dist(pos, wp.position)
        if t != g.fine_of(k) and dist > radius + DISTANCE_TOL:
            msg = f"{wp.id}: {fmt_v(dist)} km away during its dwell, radius {fmt_v(radius)} km"
            out.append(ctx.violation("visits", u.id, t, msg, dist - radius))
    return out


# --- objective (3) ---------------------------------------------------------------------------


def check_objective(ctx: VerifyContext) -> list[Violation]:
    """The terms of (3), recomputed from the trajectories and the mission (not from the
    solution's visit scores or speed series); replaced terms are left to their plugins."""
    g, w = ctx.grid, ctx.mission.spec.objective
    scores = {wp.id: wp.score for wp in ctx.mission.spec.waypoints}
    n = len(g.T_f)
    uavs = list(ctx.uavs.values())
    if len(uavs) != len(ctx.mission.uavs):
        ctx.skip("objective", "not every UAV could be replayed")
        return []
    terms = {
        "core.objective.score": sum(
            scores.get(v.waypoint, 0.0) for u in uavs for v in u.traj.visits
        ),
        "core.objective.airtime": -sum(
            g.fine_of(k) / (g.n_fine * w.M_air) for u in uavs for k in u.airborne_steps()
        ),
        "core.objective.fuel": sum(
            u.traj.fuel[t] / (n * w.M_fuel * u.params.fuel_capacity) for u in uavs for t in g.T_f
        ),
        "core.objective.altitude": sum(u.traj.z[t] / (n * w.M_alt) for u in uavs for t in g.T_f),
        "core.objective.speed": -sum(
            _theta(ctx, u, t) / (n * w.M_vel) for u in uavs for t in g.T_f
        ),
    }
    out: list[Violation] = []
    for name, value in terms.items():
        if ctx.built(name):
            out += ctx.check_term(name, value)
    return out


def _theta(ctx: VerifyContext, u: ReplayUav, t: int) -> float:
    band = u.bands[ctx.grid.coarse(t)]
    return 0.0 if band is None else ctx.band_speed[u.id][band[0]][band[1]]


# --- the final approach (ours) ---------------------------------------------------------------


def check_glide_slope(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    """A landing UAV's last ``approach_steps`` fine steps before touchdown descend no steeper
    than its glide slope, leg by leg and from the approach's first point straight to the
    touchdown (what the exported approach waypoint and ``NAV_LAND`` fly)."""
    p, grid, tr = u.params, ctx.grid, u.traj
    flown = u.airborne_steps()
    if not lands(p) or not flown or flown[-1] >= grid.steps:
        return []
    touchdown = grid.fine_of(flown[-1] + 1)
    first = max(0, touchdown - approach_steps(p, grid.dt_fine))
    slope, out = glide_ratio(p), []

    def steeper(a: int, b: int) -> float:
        """How far the descent from ``a`` to ``b`` exceeds the glide slope (km); the last
        ``h̲_u`` before touchdown is the flare."""
        run = math.hypot(tr.x[b] - tr.x[a], tr.y[b] - tr.y[a])
        flare = p.min_altitude if b == touchdown else 0.0
        return tr.z[a] - tr.z[b] - slope * run - flare

    legs = [(t, t + 1) for t in range(first, touchdown)]
    for a, b in [*legs, (first, touchdown)] if touchdown - first > 1 else legs:
        ctx.count("glide_slope")
        excess = steeper(a, b)
        if excess > ALTITUDE_TOL + DISTANCE_TOL:
            run = math.hypot(tr.x[b] - tr.x[a], tr.y[b] - tr.y[a])
            angle = math.degrees(math.atan2(tr.z[a] - tr.z[b], run))
            out.append(
                ctx.violation(
                    "glide_slope",
                    u.id,
                    b,
                    f"the final approach from t={grid.time(a):.3f} h descends at {angle:.2f}°, "
                    f"steeper than the glide slope {p.glide_slope:g}°",
                    excess,
                )
            )
    return out
