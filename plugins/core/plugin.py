"""Plugin ``core``: model (2) of the paper on the two-level time grid, objective (3).

Components in block ``core`` (index ``u`` = UAV id, ``t`` = fine step, ``k`` = coarse index):

* positions ``x, y, z[u,t]``, velocities ``vx, vy[u,t]``, accelerations ``ax, ay[u,t]`` (t ∈ T_f^-),
  climb / descent rates ``climb, descent[u,t]`` (t ∈ T_f^-), fuel ``fuel[u,t]``;
* binaries ``b[u,k]`` (airborne), ``s[u,i,j,k]`` (altitude band i, throttle band j),
  ``heading[u,t,l]`` (which polygon edge the velocity lies on, for the speed equality (2.22)),
  ``d[u,w,k]`` (visit, only for the (u, w, k) that the window and reachability allow);
* ``b_plus, b_minus[u,k]`` of (2.10)–(2.12) are continuous in [0, 1]: with ``b`` binary they are
  integral at every vertex that matters, so they need no branching;
* expression ``speed[u,t] = Σ θ_{u,j} s_{u,i,j}(⟦t⟧)``: the speed defined by (2.22).

Other plugins and the solver read these as ``ctx.core`` (:class:`~uavdsl.plugin.CoreVars`, set in
``declare``), never by name from the block.

Deviation from the literal model (documented in docs/model.md): the acceleration of the last
fine step before a coarse step ``k+1`` is gated by ``b⁺(k+1) + b⁻(k) − 1`` instead of ``b(k)``,
which is 1 while airborne *and* on the take-off roll. Read literally, (2.8)–(2.9) pin ``v = a = 0``
on the last grounded fine step, so the first airborne point would have ``v = 0`` against
``‖v‖ ≥ v̲``: no UAV could take off. With the gate, a UAV takes off whenever ``v̲ ≤ ā Δt_f``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import cache
from typing import Any

import pyomo.environ as pyo

from uavdsl.plugin import (
    VISIT_LOSS_KM,
    BuildContext,
    BuildError,
    CoreIndex,
    CoreVars,
    Envelope,
    LoadedMission,
    ModelSize,
    NormPolytope,
    Plugin,
    Problem,
    UavParams,
    VerifyContext,
    Violation,
    boundary_radius,
    box_max_dot,
    family,
    lands,
    norm_cap,
    objective_term,
    selector,
    sphere_for_loss,
    visit_band,
    visit_points,
)
from uavdsl_plugins.core.approach import Approach, approach
from uavdsl_plugins.core.checks import check_core
from uavdsl_plugins.core.conflicts import clique_window, conflict_cliques, pair_gaps
from uavdsl_plugins.core.reach import box_distance, reach_boxes
from uavdsl_plugins.core.size import core_size
from uavdsl_plugins.core.survey import check_survey


def visit_polyhedron(mission: LoadedMission) -> NormPolytope:
    """The inscribed polyhedron of the visit distance (2.13): ``linearization.sphere_directions``
    equatorial directions, or (``auto``) the fewest that lose at most ``VISIT_LOSS_KM`` of the
    largest ``δ_{u,w}`` (rows only, so precision is cheap)."""
    k = mission.spec.linearization.sphere_directions
    if k == "auto":
        largest = max(
            (
                sensor_radius(mission, i, u)
                for i in range(len(mission.spec.waypoints))
                for u in mission.uavs.values()
            ),
            default=0.0,
        )
        k = sphere_for_loss(largest, VISIT_LOSS_KM)
    return _polyhedron(int(k))


@cache
def _polyhedron(k: int) -> NormPolytope:
    return NormPolytope.polyhedron(k)


def sensor_radius(mission: LoadedMission, w_index: int, u: UavParams) -> float:
    """``δ_{u,w}`` (:meth:`uavdsl.mission.loaded.LoadedMission.sensor_radius`)."""
    return mission.sensor_radius(w_index, u)


class CorePlugin(Plugin):
    """The paper's model (2): motion, limits, airborne block, visits, fuel and bands."""

    name = "core"
    default_active = True
    summary = "model (2) on the two-level time grid and objective (3)"

    # --- checks / derived parameters --------------------------------------------------------
    def check(self, mission: LoadedMission, cfg: Any) -> list[Problem]:
        return check_core(mission) + check_survey(mission)

    def objective_bounds(self, mission: LoadedMission, cfg: Any) -> dict[str, tuple[float, float]]:
        """Largest penalty / reward of the subordinate terms of (3), as in (29)–(30)."""
        w, grid = mission.spec.objective, mission.grid
        steps = grid.steps
        airtime = len(mission.uavs) * sum(k / (steps * w.M_air) for k in grid.K)
        return {
            "core.objective.airtime": (airtime, 0.0),
            "core.objective.speed": (
                sum(u.max_speed for u in mission.uavs.values()) / w.M_vel,
                0.0,
            ),
            "core.objective.fuel": (0.0, len(mission.uavs) / w.M_fuel),
            "core.objective.altitude": (
                0.0,
                sum(min(u.max_altitude, mission.spec.area.max[2]) for u in mission.uavs.values())
                / w.M_alt,
            ),
        }

    def size(self, mission: LoadedMission, cfg: Any) -> ModelSize:
        """Model (2) per UAV on its index sets; visits only where window and reach allow."""
        return core_size(mission)

    def derive(self, ctx: BuildContext, cfg: Any) -> None:
        area = ctx.mission.spec.area
        for uid, u in ctx.uavs.items():
            ctx.slots.band_speed[uid] = tuple(tuple(u.throttle_speeds) for _ in u.band_names)
            ctx.envelopes[uid] = Envelope(
                max_ground_speed=u.max_speed,  # inscribed polygons: true ‖v‖ ≤ v̄
                max_climb_rate=u.max_climb_rate,
                max_descent_rate=u.max_descent_rate,
                lo=list(area.min),
                hi=[area.max[0], area.max[1], min(area.max[2], u.max_altitude)],
            )

    # --- variables ---------------------------------------------------------------------------
    def declare(self, ctx: BuildContext, block: Any, cfg: Any) -> None:
        grid, m = ctx.grid, block
        paper = ctx.mission.spec.formulation == "paper"
        for uid, u in ctx.uavs.items():
            env = ctx.envelopes[uid]
            boxes = reach_boxes(u, env, grid)
            if isinstance(boxes, str):
                raise BuildError(boxes)
            if paper:  # the paper prunes nothing by reachability: every box is the static one
                static = ((env.lo[0], env.lo[1], env.lo[2]), (env.hi[0], env.hi[1], env.hi[2]))
                boxes = [static] * len(boxes)
            ctx.reach[uid] = boxes
        U = list(ctx.uavs)
        ut = [(u, t) for u in U for t in grid.T_f]
        ut_minus = [(u, t) for u in U for t in grid.T_f_minus]
        uk = [(u, k) for u in U for k in grid.K]

        def pos_bounds(axis: int) -> Any:
            return lambda _m, u, t: (ctx.reach[u][t][0][axis], ctx.reach[u][t][1][axis])

        m.x = pyo.Var(ut, bounds=pos_bounds(0), doc="position x (km)")
        m.y = pyo.Var(ut, bounds=pos_bounds(1), doc="position y (km)")
        m.z = pyo.Var(ut, bounds=pos_bounds(2), doc="altitude (km)")
        vmax = {u: p.max_speed for u, p in ctx.uavs.items()}
        amax = {u: p.max_acceleration for u, p in ctx.uavs.items()}
        m.vx = pyo.Var(ut, bounds=lambda _m, u, t: (-vmax[u], vmax[u]), doc="airspeed x (km/h)")
        m.vy = pyo.Var(ut, bounds=lambda _m, u, t: (-vmax[u], vmax[u]), doc="airspeed y (km/h)")
        m.ax = pyo.Var(ut_minus, bounds=lambda _m, u, t: (-amax[u], amax[u]), doc="acceleration x")
        m.ay = pyo.Var(ut_minus, bounds=lambda _m, u, t: (-amax[u], amax[u]), doc="acceleration y")
        m.climb = pyo.Var(
            ut_minus,
            bounds=lambda _m, u, t: (0, ctx.uavs[u].max_climb_rate),
            doc="climb rate v^{z,+}",
        )
        m.descent = pyo.Var(
            ut_minus,
            bounds=lambda _m, u, t: (0, ctx.uavs[u].max_descent_rate),
            doc="descent rate v^{z,-}",
        )
        m.fuel = pyo.Var(
            ut, bounds=lambda _m, u, t: (0, ctx.uavs[u].fuel_capacity), doc="fuel g (kg)"
        )
        m.b = pyo.Var(uk, domain=pyo.Binary, doc="airborne b_u(t)")
        m.b_plus = pyo.Var(uk, bounds=(0, 1), doc="task started b^+ (integral given b)")
        m.b_minus = pyo.Var(uk, bounds=(0, 1), doc="still on its way b^- (integral given b)")
        bands = [
            (u, ctx.uavs[u].band_names[i], ctx.uavs[u].throttle_names[j], k)
            for u in U
            for (i, j) in ctx.uavs[u].bands
            for k in grid.K
        ]
        m.s = pyo.Var(bands, domain=pyo.Binary, doc="altitude band i and throttle band j s_{u,i,j}")

        # Coarse steps on which a UAV may be airborne: not the first / last if it starts / ends
        # on the ground (then (2.4) forces b = 0 there anyway; fixing it prunes the model).
        flyable: dict[str, set[int]] = {}
        for uid, u in ctx.uavs.items():
            ks = set(grid.K)
            if u.start[2] < u.min_altitude:
                ks.discard(0)
            if u.end[2] < u.min_altitude:
                ks.discard(grid.steps)
            flyable[uid] = ks
            for k in grid.K:
                if k not in ks:
                    m.b[uid, k].fix(0)
                    for i, j in u.bands:
                        m.s[uid, u.band_names[i], u.throttle_names[j], k].fix(0)
                    for t in grid.fine_in(k):
                        m.vx[uid, t].fix(0)
                        m.vy[uid, t].fix(0)
        fly_t = [(u, t) for u, t in ut if grid.coarse(t) in flyable[u]]
        move_t = []
        for uid, t in ut_minus:
            k = grid.coarse(t)
            if k in flyable[uid] or (grid.is_last_fine_of_coarse(t) and k + 1 in flyable[uid]):
                move_t.append((uid, t))
            else:
                m.ax[uid, t].fix(0)
                m.ay[uid, t].fix(0)
        visits = visit_index(ctx)
        ctx.core_index = CoreIndex(flyable, fly_t, visits, move_t)
        pk = ctx.polygon.size
        if ctx.mission.spec.linearization.heading_encoding == "log":
            m.heading = pyo.Var(
                [(u, t, bit) for u, t in fly_t for bit in range(selector.bits(pk))],
                domain=pyo.Binary,
                doc="Gray-code bit of the polygon edge the velocity lies on ((2.22))",
            )
        else:
            m.heading = pyo.Var(
                [(u, t, edge) for u, t in fly_t for edge in range(pk)],
                domain=pyo.Binary,
                doc="velocity on polygon edge l (speed equality (2.22))",
            )
        theta = ctx.slots.band_speed
        m.speed = pyo.Expression(
            ut,
            rule=lambda _m, u, t: self.band_sum(
                ctx, m, u, grid.coarse(t), lambda i, j: theta[u][i][j]
            ),
            doc="(2.22) speed sum theta s_{u,i,j}(⟦t⟧) (km/h), theta from the band-speed slot",
        )
        m.d = pyo.Var(visits, domain=pyo.Binary, doc="visit d_{u,w}(t)")
        full = {member.method: member.full_name(self.name) for member in self.members}
        ctx.core_vars = CoreVars(
            x=m.x,
            y=m.y,
            z=m.z,
            vx=m.vx,
            vy=m.vy,
            ax=m.ax,
            ay=m.ay,
            climb=m.climb,
            descent=m.descent,
            fuel=m.fuel,
            b=m.b,
            b_plus=m.b_plus,
            b_minus=m.b_minus,
            s=m.s,
            heading=m.heading,
            speed=m.speed,
            d=m.d,
            score_term=full["score"],
            visit_members=(full["visit_distance"], full["visit_once"], full["score"]),
        )

    # --- helpers shared with other plugins ---------------------------------------------------
    @staticmethod
    def band_sum(ctx: BuildContext, m: Any, u: str, k: int, coef: Any) -> Any:
        """``Σ_{i,j} coef(i, j) · s_{u,i,j}(k)``; ``m`` has the band binaries ``s`` (the core's
        block, or ``ctx.core`` from another plugin)."""
        p = ctx.uavs[u]
        return sum(coef(i, j) * m.s[u, p.band_names[i], p.throttle_names[j], k] for i, j in p.bands)

    @staticmethod
    def accel_gate(ctx: BuildContext, m: Any, u: str, t: int) -> Any:
        """Who may accelerate at fine step ``t``: ``b(⟦t⟧)``, and on the last fine step before a
        coarse step ``k+1`` also the take-off roll: ``b⁺(k+1) + b⁻(k) − 1`` (see module doc);
        ``m`` as for :meth:`band_sum`."""
        grid = ctx.grid
        k = grid.coarse(t)
        if grid.is_last_fine_of_coarse(t):
            return m.b_plus[u, k + 1] + m.b_minus[u, k] - 1
        return m.b[u, k]

    # --- constraint families -----------------------------------------------------------------
    @family("(2.1)")
    def start(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """Start location r_u(0) = R^0_u."""
        rows = [(u, axis) for u in ctx.uavs for axis in range(3)]
        var = (m.x, m.y, m.z)
        m.start = pyo.Constraint(
            rows,
            rule=lambda _m, u, a: var[a][u, 0] == ctx.uavs[u].start[a],
            doc="(2.1) start location",
        )

    @family("(2.2)")
    def end(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """End location r_u((n_f+1)T) = R^T_u."""
        n = ctx.grid.n_fine
        rows = [(u, axis) for u in ctx.uavs for axis in range(3)]
        var = (m.x, m.y, m.z)
        m.end = pyo.Constraint(
            rows, rule=lambda _m, u, a: var[a][u, n] == ctx.uavs[u].end[a], doc="(2.2) end location"
        )

    @family("(2.4)")
    def altitude_limits(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """Altitude within [h̲_u, h̄_u] while airborne, 0 on the ground."""
        g = ctx.grid
        hmax = {u: ctx.envelopes[u].hi[2] for u in ctx.uavs}
        m.altitude_limits_lo = pyo.Constraint(
            ctx.index.fly_t,
            rule=lambda _m, u, t: ctx.uavs[u].min_altitude * m.b[u, g.coarse(t)] <= m.z[u, t],
            doc="(2.4) minimum altitude while airborne",
        )
        m.altitude_limits_hi = pyo.Constraint(
            [(u, t) for u in ctx.uavs for t in g.T_f],
            rule=lambda _m, u, t: m.z[u, t] <= hmax[u] * m.b[u, g.coarse(t)],
            doc="(2.4) maximum altitude while airborne, 0 on the ground",
        )

    @family("(2.5)")
    def motion_horizontal(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """Horizontal equation of motion with the drift slot w̃ of (2.5')."""
        dt = ctx.grid.dt_fine
        drift = ctx.slots.drift
        rows = [(u, t, axis) for u in ctx.uavs for t in ctx.grid.T_f_minus for axis in (0, 1)]
        pos, vel, acc = (m.x, m.y), (m.vx, m.vy), (m.ax, m.ay)

        def rule(_m: Any, u: str, t: int, a: int) -> Any:
            wind = sum(term[a] for term in drift.get((u, t), ()))
            return pos[a][u, t + 1] == (
                pos[a][u, t] + dt * vel[a][u, t] + dt * wind + dt * dt / 2 * acc[a][u, t]
            )

        m.motion_horizontal = pyo.Constraint(rows, rule=rule, doc="(2.5)/(2.5') horizontal motion")

    @family("(2.6)")
    def velocity_update(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """Velocity integrates the acceleration."""
        dt = ctx.grid.dt_fine
        rows = [(u, t, axis) for u in ctx.uavs for t in ctx.grid.T_f_minus for axis in (0, 1)]
        vel, acc = (m.vx, m.vy), (m.ax, m.ay)
        m.velocity_update = pyo.Constraint(
            rows,
            rule=lambda _m, u, t, a: vel[a][u, t + 1] == vel[a][u, t] + dt * acc[a][u, t],
            doc="(2.6) velocity update",
        )

    @family("(2.7)")
    def motion_vertical(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """Altitude integrates climb minus descent (over T_f^-, the paper's T_f is a typo)."""
        dt = ctx.grid.dt_fine
        rows = [(u, t) for u in ctx.uavs for t in ctx.grid.T_f_minus]
        m.motion_vertical = pyo.Constraint(
            rows,
            rule=lambda _m, u, t: (
                m.z[u, t + 1] == m.z[u, t] + dt * (m.climb[u, t] - m.descent[u, t])
            ),
            doc="(2.7) vertical motion",
        )

    @family("(2.8)")
    def speed_limits(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """‖v‖ ≤ v̄_u b_u(⟦t⟧) (inscribed polygon); the lower side is implied by (2.22)."""
        g = ctx.grid
        norm_cap(
            ctx,
            m,
            "speed_limits",
            (m.vx, m.vy),
            ctx.index.fly_t,
            lambda u, t: ctx.uavs[u].max_speed * m.b[u, g.coarse(t)],
            "(2.8) maximum speed while airborne",
        )

    @family("(2.9)")
    def acceleration_limits(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """‖a‖ ≤ ā_u · gate(t): airborne, or rolling for take-off (see module doc)."""
        norm_cap(
            ctx,
            m,
            "acceleration_limits",
            (m.ax, m.ay),
            ctx.index.move_t,
            lambda u, t: ctx.uavs[u].max_acceleration * self.accel_gate(ctx, m, u, t),
            "(2.9) maximum acceleration (airborne or take-off roll)",
        )

    @family("(2.10)")
    def airborne_definition(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """b = b⁺ + b⁻ − 1."""
        m.airborne_definition = pyo.Constraint(
            [(u, k) for u in ctx.uavs for k in ctx.grid.K],
            rule=lambda _m, u, k: m.b[u, k] == m.b_plus[u, k] + m.b_minus[u, k] - 1,
            doc="(2.10) airborne = started and not finished",
        )

    @family("(2.11)")
    def landing_once(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """b⁻ never increases: once landed, a UAV stays on the ground."""
        m.landing_once = pyo.Constraint(
            [(u, k) for u in ctx.uavs for k in ctx.grid.K[:-1]],
            rule=lambda _m, u, k: m.b_minus[u, k + 1] <= m.b_minus[u, k],
            doc="(2.11) lands at most once",
        )

    @family("(2.12)")
    def takeoff_once(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """b⁺ never decreases: a UAV takes off at most once."""
        m.takeoff_once = pyo.Constraint(
            [(u, k) for u in ctx.uavs for k in ctx.grid.K[:-1]],
            rule=lambda _m, u, k: m.b_plus[u, k] <= m.b_plus[u, k + 1],
            doc="(2.12) takes off at most once",
        )

    @family("final approach (ours, docs/model.md)")
    def glide_slope(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """A landing UAV's last fine steps descend no steeper than its glide slope, straight in
        (:mod:`uavdsl_plugins.core.approach`)."""
        grid, poly = ctx.grid, ctx.polygon
        log = ctx.mission.spec.linearization.heading_encoding == "log"
        width = selector.bits(poly.size) if log else 1
        fly = set(ctx.index.fly_t)
        plans: dict[str, Approach] = {}
        descent_rows: list[tuple[str, int, int, int, int]] = []
        straight_rows: list[tuple[str, int, int, int, int]] = []
        for uid, u in ctx.uavs.items():
            if not lands(u):
                continue
            plan = approach(u, grid, max(0.0, ctx.envelopes[uid].max_ground_speed - u.max_speed))
            plans[uid] = plan
            descent_rows += [
                (uid, t, k, last, e)
                for t, k, last in plan.descent
                if (uid, t) in fly
                for e in range(poly.size)
            ]
            straight_rows += [
                (uid, t, a, last, e)
                for t, a, last in plan.straight
                if (uid, t) in fly and (uid, t + 1) in fly
                for e in range(poly.size)
            ]

        def off(u: str, t: int, e: int) -> Any:
            """0 when the velocity lies on edge ``e`` at ``t``, at least 1 otherwise."""
            if log:
                bits = [m.heading[u, t, i] for i in range(width)]
                return selector.hamming_expr(bits, selector.gray_code(e, width))
            return 1 - m.heading[u, t, e]

        def descent_rule(_m: Any, u: str, t: int, k: int, last: int, e: int) -> Any:
            plan = plans[u]
            dx, dy = poly.directions[e]
            advance = dx * (m.x[u, t + 1] - m.x[u, t]) + dy * (m.y[u, t + 1] - m.y[u, t])
            void = off(u, t, e) + 1 - m.b_minus[u, k] + m.b_minus[u, last]
            return m.descent[u, t] <= plan.slope * advance / dt + plan.big_m * void

        def edgeless_rule(_m: Any, u: str, t: int, k: int, last: int) -> Any:
            """One-hot with no edge chosen (``flight_dynamics``' landing phase, slower than
            stall): no descent but the touchdown's last ``h̲_u``."""
            p, plan = ctx.uavs[u], plans[u]
            touchdown = m.b_minus[u, k] - m.b_minus[u, k + 1] if k + 1 <= last else 0
            chosen = sum(m.heading[u, t, e] for e in range(poly.size))
            void = chosen + 1 - m.b_minus[u, k] + m.b_minus[u, last]
            return m.descent[u, t] <= p.min_altitude / dt * touchdown + plan.big_m * void

        dt = grid.dt_fine
        m.glide_slope = pyo.Constraint(
            descent_rows,
            rule=descent_rule,
            doc="final approach: descent at most tan(glide slope) x the chord's advance along "
            "the velocity's polygon edge",
        )
        if not log:
            edgeless = sorted({(u, t, k, last) for u, t, k, last, _e in descent_rows})
            m.glide_slope_edgeless = pyo.Constraint(
                edgeless,
                rule=edgeless_rule,
                doc="final approach: no descent below stall speed (no polygon edge)",
            )
        m.glide_slope_straight = pyo.Constraint(
            straight_rows,
            rule=lambda _m, u, t, a, last, e: (
                off(u, t + 1, e)
                <= width * off(u, t, e) + width * (1 - m.b_minus[u, a] + m.b_minus[u, last])
            ),
            doc="final approach: straight in (the velocity keeps its polygon edge)",
        )

    @family("(2.13)")
    def visit_distance(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """‖r_u(t) − p_w‖₃ ≤ δ_{u,w} + M(1 − d_{u,w}(t)), M per row from the reach box."""
        sph, g = visit_polyhedron(ctx.mission), ctx.grid
        wps = {w.id: (i, w) for i, w in enumerate(ctx.mission.spec.waypoints)}
        rows: list[tuple[str, str, int, int]] = []
        big_m: dict[tuple[str, str, int, int], float] = {}
        for u, w, k in ctx.index.visits:
            i, wp = wps[w]
            t = g.fine_of(k)
            lo, hi = ctx.reach[u][t]
            reach = sph.factor * sensor_radius(ctx.mission, i, ctx.uavs[u])
            rel_lo = [lo[a] - wp.position[a] for a in range(3)]
            rel_hi = [hi[a] - wp.position[a] for a in range(3)]
            for e in range(sph.size):
                worst = box_max_dot(sph.directions[e], rel_lo, rel_hi)
                if worst > reach:  # otherwise the row holds anywhere in the reach box
                    rows.append((u, w, k, e))
                    big_m[(u, w, k, e)] = worst - reach

        for uid, p in ctx.uavs.items():
            ms = [v for key, v in big_m.items() if key[0] == uid]
            ctx.record(
                "core",
                uid,
                visit_big_m_max_km=max(ms, default=0.0),
                visit_polyhedron_directions=sph.size,
                sensor_radius_guaranteed_km=sph.factor * p.sensor_radius,
            )

        def rule(_m: Any, u: str, w: str, k: int, e: int) -> Any:
            i, wp = wps[w]
            t = g.fine_of(k)
            rel = (
                m.x[u, t] - wp.position[0],
                m.y[u, t] - wp.position[1],
                m.z[u, t] - wp.position[2],
            )
            reach = sph.factor * sensor_radius(ctx.mission, i, ctx.uavs[u])
            return sph.dot(e, *rel) <= reach + big_m[(u, w, k, e)] * (1 - m.d[u, w, k])

        m.visit_distance = pyo.Constraint(
            rows, rule=rule, doc="(2.13) within sensor range when visiting"
        )

    @family("(2.13) survey altitude (ours)")
    def visit_altitude(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """A visit of a waypoint with ``visit_altitude`` is flown inside the band on every fine
        point it holds (:mod:`uavdsl.mission.visits`): ``z ≥ low·d``, ``z ≤ high + M(1 − d)``
        with ``M`` the reach box's top above ``high``."""
        spec, g = ctx.mission.spec, ctx.grid
        wps = {w.id: w for w in spec.waypoints}
        bands = {w.id: band for w in spec.waypoints if (band := visit_band(spec, w)) is not None}
        low_rows, high_rows = [], []
        for u, w, k in ctx.index.visits:
            if w not in bands:
                continue
            low, high = bands[w]
            for t in visit_points(wps[w], g, k):
                if low > ctx.reach[u][t][0][2]:
                    low_rows.append((u, w, k, t))
                if high < ctx.reach[u][t][1][2]:
                    high_rows.append((u, w, k, t))
        m.visit_altitude_low = pyo.Constraint(
            low_rows,
            rule=lambda _m, u, w, k, t: m.z[u, t] >= bands[w][0] * m.d[u, w, k],
            doc="(2.13) survey: a visit flies at or above the band's low altitude",
        )
        m.visit_altitude_high = pyo.Constraint(
            high_rows,
            rule=lambda _m, u, w, k, t: (
                m.z[u, t]
                <= bands[w][1] + (ctx.reach[u][t][1][2] - bands[w][1]) * (1 - m.d[u, w, k])
            ),
            doc="(2.13) survey: a visit flies at or below the band's high altitude",
        )

    @family("(2.13) survey dwell (ours)")
    def visit_dwell(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """A visit of a waypoint with ``dwell`` keeps the UAV within ``δ_{u,w}`` on the fine
        points after the visit's coarse point too: (2.13) on each, same polyhedron and big-M
        from that point's reach box."""
        sph, g = visit_polyhedron(ctx.mission), ctx.grid
        wps = {w.id: (i, w) for i, w in enumerate(ctx.mission.spec.waypoints)}
        rows: list[tuple[str, str, int, int, int]] = []
        big_m: dict[tuple[str, str, int, int, int], float] = {}
        for u, w, k in ctx.index.visits:
            i, wp = wps[w]
            reach = sph.factor * sensor_radius(ctx.mission, i, ctx.uavs[u])
            for t in visit_points(wp, g, k)[1:]:
                lo, hi = ctx.reach[u][t]
                rel_lo = [lo[a] - wp.position[a] for a in range(3)]
                rel_hi = [hi[a] - wp.position[a] for a in range(3)]
                for e in range(sph.size):
                    worst = box_max_dot(sph.directions[e], rel_lo, rel_hi)
                    if worst > reach:
                        rows.append((u, w, k, t, e))
                        big_m[(u, w, k, t, e)] = worst - reach

        def rule(_m: Any, u: str, w: str, k: int, t: int, e: int) -> Any:
            i, wp = wps[w]
            rel = (
                m.x[u, t] - wp.position[0],
                m.y[u, t] - wp.position[1],
                m.z[u, t] - wp.position[2],
            )
            reach = sph.factor * sensor_radius(ctx.mission, i, ctx.uavs[u])
            return sph.dot(e, *rel) <= reach + big_m[(u, w, k, t, e)] * (1 - m.d[u, w, k])

        m.visit_dwell = pyo.Constraint(
            rows, rule=rule, doc="(2.13) survey: within sensor range for the whole dwell"
        )

    @family("(2.14)")
    def visit_once(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """Every waypoint is visited at most once."""
        by_w: dict[str, list[tuple[str, str, int]]] = {}
        for key in ctx.index.visits:
            by_w.setdefault(key[1], []).append(key)
        m.visit_once = pyo.Constraint(
            sorted(by_w),
            rule=lambda _m, w: sum(m.d[k] for k in by_w[w]) <= 1,
            doc="(2.14) one visit",
        )

    @family("(2.13)")
    def visit_in_flight(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """d_{u,w}(k) ≤ b_u(k): a visit is made in flight, never on the ground.

        (2.13) alone lets a grounded UAV "see" a waypoint within δ of where it stands (at its
        start before take-off, after landing): a score for nothing. A visit is airborne
        (docs/model.md), so its step's ``b`` is 1 and (2.4), (2.8) hold the UAV at altitude and
        speed there. Part of the model, not a cut: ``formulation: paper`` builds it too.

        A grounded UAV stands at its start or its end (no motion on the ground, (2.8)), and the
        visit polyhedron of (2.13) lies inside the sensor ball, so only the visits of waypoints
        whose ball holds the start or the end need the row; elsewhere (2.13) already keeps a
        grounded UAV from the visit, and the model stays as it was.
        """
        wps = {wp.id: (i, wp) for i, wp in enumerate(ctx.mission.spec.waypoints)}

        def near_ground(u: str, w: str) -> bool:
            i, wp = wps[w]
            p = ctx.uavs[u]
            radius = sensor_radius(ctx.mission, i, p) * (1 + 1e-6) + 1e-6
            return any(math.dist(home, wp.position) <= radius for home in (p.start, p.end))

        near = {(u, w) for u, w, _ in ctx.index.visits if near_ground(u, w)}
        m.visit_in_flight = pyo.Constraint(
            [key for key in ctx.index.visits if key[:2] in near],
            rule=lambda _m, u, w, k: m.d[u, w, k] <= m.b[u, k],
            doc="(2.13) a visit is made airborne: b = 1, so (2.4) and (2.8) hold there",
        )

    @family("(2.13) valid inequality")
    def visit_airborne(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """Σ_{t ∈ S} d_{u,w}(t) ≤ b_u(t'): a visit needs the UAV airborne long enough (a cut).

        To be within δ of ``p_w`` at coarse step k, a UAV that starts (ends) on the ground must
        have been airborne for at least ``gap = (‖p_w − R⁰‖ − δ − v̄Δt_f/2) / (v̄ Δt)`` coarse
        steps before k (the half fine step is the take-off roll), and must stay airborne about as
        long to get back. ``S`` collects every visit step of w that needs step t' airborne; at most
        one of them is used (2.14), so the aggregated row is valid for every integer solution. It
        tightens the LP relaxation, which otherwise spreads a visit over its window beside an
        almost-grounded UAV.
        """
        g = ctx.grid
        needs: dict[tuple[str, str, int], list[int]] = {}
        wps = {wp.id: (i, wp) for i, wp in enumerate(ctx.mission.spec.waypoints)}
        for u, w, k in ctx.index.visits:
            p = ctx.uavs[u]
            i, wp = wps[w]
            speed = ctx.envelopes[u].max_ground_speed
            slack = sensor_radius(ctx.mission, i, p) + speed * g.dt_fine / 2
            needed: set[int] = set()
            # Out: airborne since k0 ≤ k − ⌈gap⌉, so b on k0..k. Back: b on k..k+⌈gap⌉−1 suffices,
            # because the last airborne step k+s−1 still flies until the landing point at k+s.
            for home, first, count in ((p.start, -1, 1), (p.end, 1, 0)):
                if home[2] > 0:  # starts / ends airborne: nothing to infer
                    continue
                gap = (math.dist(home[:2], wp.position[:2]) - slack) / (speed * g.dt)
                if gap > 0:
                    needed.update(k + first * s for s in range(math.ceil(gap) + count))
            for kk in needed & set(g.K):
                needs.setdefault((u, w, kk), []).append(k)
        m.visit_airborne = pyo.Constraint(
            sorted(needs),
            rule=lambda _m, u, w, kk: sum(m.d[u, w, k] for k in needs[(u, w, kk)]) <= m.b[u, kk],
            doc="(2.13) valid inequality: a visit needs the UAV airborne long enough",
        )

    @family("(2.13)-(2.14) valid inequality")
    def visit_conflicts(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """Σ_{w ∈ C} Σ_{k ∈ window} d_{u,w}(k) ≤ 1: visits no flight can join (cliques).

        Two visits of one UAV conflict when the waypoints' sensor balls are farther apart than
        the UAV can fly between the two steps (:mod:`uavdsl_plugins.core.conflicts`); with
        (2.14) every clique of such visits holds at most one. Cuts the LP relaxation's
        fractional visits of waypoints no route can join.
        """
        rows: list[list[tuple[str, str, int]]] = []
        for uid, p in ctx.uavs.items():
            visits = [(w, k) for u, w, k in ctx.index.visits if u == uid]
            gaps = self._gaps(ctx, uid, p)
            cliques = conflict_cliques(visits, gaps, max_window=clique_window(len(ctx.uavs)))
            rows += [[(uid, w, k) for w, k in c] for c in cliques]
            ctx.record("core", uid, visit_conflict_rows=len(cliques))
        m.visit_conflicts = pyo.Constraint(
            range(len(rows)),
            rule=lambda _m, r: sum(m.d[key] for key in rows[r]) <= 1,
            doc="(2.13)-(2.14) valid inequality: at most one of visits no flight can join",
        )

    @staticmethod
    def _gaps(ctx: BuildContext, uid: str, p: UavParams) -> dict[tuple[str, str], int]:
        """Fewest coarse steps between visits of two waypoints by UAV ``uid``."""
        wps = {w.id: (i, w) for i, w in enumerate(ctx.mission.spec.waypoints)}
        ids = {w for u, w, _ in ctx.index.visits if u == uid}
        return pair_gaps(
            {w: (wps[w][1].position[0], wps[w][1].position[1]) for w in ids},
            {w: sensor_radius(ctx.mission, wps[w][0], p) for w in ids},
            ctx.envelopes[uid].max_ground_speed,
            ctx.grid.dt,
        )

    @family("(2.19)")
    def fuel_start(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """Take off with a full tank: g_u(0) = F_u."""
        m.fuel_start = pyo.Constraint(
            list(ctx.uavs),
            rule=lambda _m, u: m.fuel[u, 0] == ctx.uavs[u].fuel_capacity,
            doc="(2.19) full tank",
        )

    @family("(2.20)")
    def fuel_balance(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """g(t+1) = g(t) − Δt_f (ξ_u v^{z,+}(t) + Σ η_{u,i,j} s_{u,i,j}(⟦t⟧) + burn slot)."""
        g = ctx.grid
        dt = g.dt_fine

        def rule(_m: Any, u: str, t: int) -> Any:
            p, k = ctx.uavs[u], g.coarse(t)
            burn = self.band_sum(ctx, m, u, k, lambda i, j: p.fuel_flow[i][j])
            burn += ctx.slots.extra_burn(u, k)
            return m.fuel[u, t + 1] == m.fuel[u, t] - dt * (p.climb_fuel * m.climb[u, t] + burn)

        m.fuel_balance = pyo.Constraint(
            [(u, t) for u in ctx.uavs for t in g.T_f_minus], rule=rule, doc="(2.20) fuel balance"
        )

    @family("(2.21)")
    def band_choice(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """Exactly one (altitude, throttle) band while airborne: Σ s = b."""
        m.band_choice = pyo.Constraint(
            [(u, k) for u in ctx.uavs for k in ctx.grid.K],
            rule=lambda _m, u, k: self.band_sum(ctx, m, u, k, lambda i, j: 1) == m.b[u, k],
            doc="(2.21) one band while airborne",
        )

    @family("(2.22)")
    def speed_definition(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """‖v‖ = θ_{u,j} of the chosen band: v on the boundary of the inscribed polygon of radius
        R_{u,j}, the radius nearest θ whose boundary keeps the true speed in [v̲_u, v̄_u]."""
        g, c = ctx.grid, ctx.polygon.factor

        def radius(u: str, t: int) -> Any:
            p = ctx.uavs[u]
            return self.band_sum(
                ctx,
                m,
                u,
                g.coarse(t),
                lambda i, j: boundary_radius(p.throttle_speeds[j], p.min_speed, p.max_speed, c),
            )

        speed_equality(
            ctx,
            m,
            "speed_definition",
            "(2.22)",
            upper=radius,
            lower=radius,
            on=lambda u, t: m.b[u, g.coarse(t)],
        )

    @family("(2.23)")
    def altitude_bands(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """The altitude lies in the chosen altitude band: H_{i-1} ≤ z ≤ H_i."""
        g = ctx.grid

        def lo(_m: Any, u: str, t: int) -> Any:
            p = ctx.uavs[u]
            return self.band_sum(ctx, m, u, g.coarse(t), lambda i, j: p.band_floors[i]) <= m.z[u, t]

        def hi(_m: Any, u: str, t: int) -> Any:
            p = ctx.uavs[u]
            return m.z[u, t] <= self.band_sum(
                ctx, m, u, g.coarse(t), lambda i, j: p.band_ceilings[i]
            )

        m.altitude_bands_lo = pyo.Constraint(ctx.index.fly_t, rule=lo, doc="(2.23) band floor")
        m.altitude_bands_hi = pyo.Constraint(ctx.index.fly_t, rule=hi, doc="(2.23) band ceiling")

    @family("slot", name="extra_caps")
    def extra_caps(self, ctx: BuildContext, m: Any, cfg: Any) -> None:
        """Speed / acceleration caps other plugins put into the core's slots (e.g. (2.28))."""

        def bound_of(bounds: dict[tuple[str, int], Any]) -> Callable[[str, int], Any]:
            return lambda u, t: bounds[(u, t)]

        for cap, vector in [
            *((c, (m.vx, m.vy)) for c in ctx.slots.speed_caps),
            *((c, (m.ax, m.ay)) for c in ctx.slots.accel_caps),
        ]:
            norm_cap(
                ctx,
                ctx.block(cap.owner),
                cap.name,
                vector,
                list(cap.bounds),
                bound_of(cap.bounds),
                f"{cap.equations} {cap.name}",
            )

    # --- objective (3) ----------------------------------------------------------------------
    @objective_term("(3)")
    def score(self, ctx: BuildContext, m: Any, cfg: Any) -> Any:
        """Σ S_w d_{u,w}(t): score of the visited waypoints."""
        score = {w.id: w.score for w in ctx.mission.spec.waypoints}
        return sum(score[w] * m.d[u, w, k] for (u, w, k) in ctx.index.visits)

    @objective_term("(3)")
    def airtime(self, ctx: BuildContext, m: Any, cfg: Any) -> Any:
        """−1/((n_f+1)T) Σ t/M_air · b_u(t): late airborne steps cost more (land early)."""
        g, w = ctx.grid, ctx.mission.spec.objective
        return -sum(g.fine_of(k) / (g.n_fine * w.M_air) * m.b[u, k] for u in ctx.uavs for k in g.K)

    @objective_term("(3)")
    def fuel(self, ctx: BuildContext, m: Any, cfg: Any) -> Any:
        """1/|T_f| Σ g_u(t)/(M_fuel F_u): remaining fuel, normalised by F_u as in (3')."""
        g, w = ctx.grid, ctx.mission.spec.objective
        n = len(g.T_f)
        return sum(
            m.fuel[u, t] / (n * w.M_fuel * ctx.uavs[u].fuel_capacity)
            for u in ctx.uavs
            for t in g.T_f
        )

    @objective_term("(3)")
    def altitude(self, ctx: BuildContext, m: Any, cfg: Any) -> Any:
        """1/|T_f| Σ r^z_u(t)/M_alt: flying high saves fuel."""
        g, w = ctx.grid, ctx.mission.spec.objective
        n = len(g.T_f)
        return sum(m.z[u, t] / (n * w.M_alt) for u in ctx.uavs for t in g.T_f)

    @objective_term("(3)")
    def speed(self, ctx: BuildContext, m: Any, cfg: Any) -> Any:
        """−1/|T_f| Σ ‖v_u(t)‖/M_vel, with ‖v‖ the speed of (2.22)."""
        g, w = ctx.grid, ctx.mission.spec.objective
        n = len(g.T_f)
        return -sum(m.speed[u, t] / (n * w.M_vel) for u, t in ctx.index.fly_t)

    # --- verification ------------------------------------------------------------------------
    def replay(self, vctx: VerifyContext, cfg: Any) -> None:
        from uavdsl_plugins.core import verify as checks

        checks.replay(vctx)

    def verify(self, vctx: VerifyContext, cfg: Any) -> list[Violation]:
        from uavdsl_plugins.core import verify as checks

        return checks.verify(vctx)


def speed_equality(
    ctx: BuildContext,
    block: Any,
    name: str,
    eq: str,
    upper: Callable[[str, int], Any],
    lower: Callable[[str, int], Any],
    on: Callable[[str, int], Any],
) -> None:
    """Put v on the boundary of the inscribed polygon: ``c·lower ≤ d_e·v`` on the chosen edge
    ``e`` and ``d_e·v ≤ c·upper`` on all, for every airborne fine step (``ctx.index.fly_t``).

    Shared by (2.22) and its variants (e.g. (2.22') of ``flight_dynamics``): ``upper`` and
    ``lower`` are polygon radii (expressions in the band binaries, each radius at most the
    UAV's top speed), ``on`` the indicator that an edge must be chosen (one-hot encoding:
    ``Σ_e heading = on``). Builds ``{name}_le``, ``{name}_ge``, ``{name}_edge`` into ``block``
    over the core's ``heading`` binaries.
    """
    core, poly = ctx.core, ctx.polygon
    fly_t = ctx.index.fly_t
    rows = [(u, t, e) for u, t in fly_t for e in range(poly.size)]
    vx, vy = core.vx, core.vy
    block.add_component(
        f"{name}_le",
        pyo.Constraint(
            rows,
            rule=lambda _m, u, t, e: poly.dot(e, vx[u, t], vy[u, t]) <= poly.factor * upper(u, t),
            doc=f"{eq} speed at most the band radius R <= v_max (inscribed polygon)",
        ),
    )
    big_m = {  # every radius R ≤ v̄_u (boundary_radius), ‖v‖ ≤ v̄_u
        u: poly.ge_big_m(max(p.max_speed, *p.band_max_speeds), p.max_speed)
        for u, p in ctx.uavs.items()
    }
    for u, value in big_m.items():
        ctx.record("core", u, speed_equality_big_m_kmh=value)
    log = ctx.mission.spec.linearization.heading_encoding == "log"
    width = selector.bits(poly.size)

    def off(u: str, t: int, e: int) -> Any:
        """0 when edge e is the chosen one, ≥ 1 otherwise."""
        if log:
            z = [core.heading[u, t, i] for i in range(width)]
            return selector.hamming_expr(z, selector.gray_code(e, width))
        return 1 - core.heading[u, t, e]

    block.add_component(
        f"{name}_ge",
        pyo.Constraint(
            rows,
            rule=lambda _m, u, t, e: (
                poly.dot(e, vx[u, t], vy[u, t])
                >= poly.factor * lower(u, t) - big_m[u] * off(u, t, e)
            ),
            doc=f"{eq} speed at least R*cos(pi/K) >= v_min on the chosen edge",
        ),
    )
    if log:
        unused = selector.unused_codes(poly.size)
        edge = pyo.Constraint(
            [(u, t, c) for u, t in fly_t for c in range(len(unused))],
            rule=lambda _m, u, t, c: (
                selector.hamming_expr([core.heading[u, t, i] for i in range(width)], unused[c]) >= 1
            ),
            doc=f"{eq} no code beyond the K edges",
        )
    else:
        edge = pyo.Constraint(
            fly_t,
            rule=lambda _m, u, t: sum(core.heading[u, t, e] for e in range(poly.size)) == on(u, t),
            doc=f"{eq} one polygon edge while the speed equality holds",
        )
    block.add_component(f"{name}_edge", edge)


def visit_index(ctx: BuildContext) -> list[tuple[str, str, int]]:
    """(u, w, k) with k in the window of w and w's sensor ball touching u's reach box at k."""
    g = ctx.grid
    out = []
    for i, w in enumerate(ctx.mission.spec.waypoints):
        opens, closes = w.window or (0.0, g.horizon)
        for k in g.coarse_in_window(opens, closes):
            if visit_points(w, g, k)[-1] > g.n_fine:  # the dwell would outlast the horizon
                continue
            for uid, u in ctx.uavs.items():
                if box_distance(w.position, ctx.reach[uid][g.fine_of(k)]) <= sensor_radius(
                    ctx.mission, i, u
                ):
                    out.append((uid, w.id, k))
    return out
