"""Plugin ``flight_dynamics``: the flight dynamics of Sect. 2.1.

A UAV that cannot reach its minimum speed within one fine step would never take off under
model (2). This plugin adds the minimum-velocity indicator ``b̄_u(t)`` (``b_bar[u,k]``): the
minimum speed, the bands and the fuel consumption of the bands only apply where ``b̄ = 1``,
which (2.24) forces once the UAV has been airborne for ``t̄_u = ⌈v̲_u/(ā_u Δt)⌉`` coarse steps
and until ``t̄_u`` steps before it lands. It replaces the core's (2.4), (2.8), (2.9), (2.21),
(2.22) by (2.4'), (2.8''), (2.9'), (2.21'), (2.22') and adds the band-dependent descent (2.25)
and climb (2.26) limits and the take-off climb rate ``v̄^{z,+,0}``.

Take-off and landing phases (documented in docs/model.md): read literally, (2.21')–(2.23) and
(2.25) pin speed, altitude and descent to 0 while ``b = 1`` and ``b̄ = 0`` (no band is chosen),
so the speed would have to jump from 0 to ``v̲`` in one fine step — exactly what Sect. 2.1 sets
out to avoid. Every such row gets a ``(b − b̄)`` term: in those phases the speed lies in
``[0, v̲_u]`` (the cap of the paper's (2.8'') without a band), the altitude within the lowest
band and the descent within its rate. The paper charges no band fuel there (it says the burn is
underestimated); uavdsl errs on the safe side and charges the phase fuel flow ``η^0_u``
(``phase_fuel_flow``, default: the highest flow of the lowest altitude band, i.e. take-off
power) through the core's burn slot, on top of the climb surplus ``ξ_u v^{z,+}``.

``b̄`` is continuous in [0, 1]: ``Σ s = b̄`` (2.21') with binary ``s`` makes it integral.
The plugin sets the band speeds of the core's slot to ``θ_{u,i,j}`` (2.22'), so the core's speed
expression ``core.speed`` and the objective's speed term follow.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import pyomo.environ as pyo
from pydantic import Field

from uavdsl.plugin import (
    BuildContext,
    FuelFlow,
    LoadedMission,
    ModelSize,
    PlanningHints,
    Plugin,
    Problem,
    Section,
    TimeGrid,
    UavParams,
    VerifyContext,
    Violation,
    boundary_radius,
    directions_for,
    error,
    family,
    norm_cap,
    warning,
)
from uavdsl_plugins.core import CorePlugin, speed_equality
from uavdsl_plugins.flight_dynamics.size import dynamics_size

#: BADA's reduction from take-off to cruise thrust, C_Tcr = 0.95 (Sect. 2.1, (2.9')).
CRUISE_THRUST = 0.95


class FlightDynamicsConfig(Section):
    """Minimum-velocity indicator and band-dependent limits of Sect. 2.1."""

    cruise_thrust: float = Field(default=CRUISE_THRUST, gt=0, le=1)
    """Cruise / take-off thrust ratio of (2.9'): ``ā (b − (1 − cruise_thrust) b̄)``."""
    min_speed_steps: int | None = Field(default=None, ge=0)
    """``t̄_u`` for every UAV instead of ``⌈v̲_u / (ā_u Δt)⌉`` (Proposition 1)."""
    phase_fuel_flow: FuelFlow | None = Field(default=None, ge=0)
    """Fuel flow (kg/h, or e.g. ``"5 kg/min"``) charged in the take-off and landing phases,
    where no band is flown. Default: the highest flow of each UAV's lowest altitude band (the
    take-off power), which errs on the safe side."""


def phase_fuel_flow(u: UavParams, cfg: FlightDynamicsConfig) -> float:
    """``η^0_u``: the fuel flow of the take-off and landing phases (kg/h)."""
    if cfg.phase_fuel_flow is not None:
        return float(cfg.phase_fuel_flow)
    return max(u.fuel_flow[0])


def band_radius(u: UavParams, i: int, j: int, factor: float) -> float:
    """Radius of the speed polygon of band (i, j) in (2.22'): nearest ``θ_{u,i,j}`` such that the
    true speed stays in ``[v̲_u, v̄_{u,i}]`` (:func:`uavdsl.linear.boundary_radius`)."""
    return boundary_radius(u.band_speeds[i][j], u.min_speed, u.band_max_speeds[i], factor)


def min_speed_steps(u: UavParams, grid: TimeGrid, cfg: FlightDynamicsConfig) -> int:
    """``t̄_u = ⌈v̲_u / (ā_u Δt)⌉``: coarse steps to accelerate from 0 to the minimum speed."""
    if cfg.min_speed_steps is not None:
        return cfg.min_speed_steps
    return math.ceil(u.min_speed / (u.max_acceleration * grid.dt) - 1e-12)


class FlightDynamicsPlugin(Plugin):
    """Sect. 2.1: (2.4'), (2.8''), (2.9'), (2.21'), (2.22'), (2.24)–(2.26)."""

    name = "flight_dynamics"
    Config = FlightDynamicsConfig
    summary = "minimum-velocity indicator and altitude/throttle-band limits of Sect. 2.1"

    def check(self, mission: LoadedMission, cfg: FlightDynamicsConfig) -> list[Problem]:
        out: list[Problem] = []
        factor = math.cos(math.pi / mission.spec.linearization.directions)
        for idx, spec in enumerate(mission.spec.uavs):
            u = mission.uavs[spec.id]
            for i, top in enumerate(u.band_max_speeds):
                if u.min_speed / factor > top:
                    out.append(
                        error(
                            ("linearization", "directions"),
                            f"with {mission.spec.linearization.directions} directions the speed "
                            f"polygon cannot keep UAV {u.id}'s true speed in band "
                            f"{u.band_names[i]} within [{u.min_speed:g}, {top:g}] km/h; use at "
                            f"least {directions_for(u.min_speed, top)} directions",
                        )
                    )
                    break
            steps = min_speed_steps(u, mission.grid, cfg)
            if 2 * steps + 1 > mission.grid.steps:
                out.append(
                    warning(
                        ("uavs", idx),
                        f"UAV {u.id} needs t̄ = {steps} coarse steps to reach its minimum speed; "
                        f"with {mission.grid.steps} steps (2.24) never forces the minimum speed",
                    )
                )
        return out

    def size(self, mission: LoadedMission, cfg: FlightDynamicsConfig) -> ModelSize:
        """What the dynamics add to the core's rows (``b̄``, its indicator, band limits)."""
        return dynamics_size(mission)

    def derive(self, ctx: BuildContext, cfg: FlightDynamicsConfig) -> None:
        """t̄, the phase fuel flow; the band speeds θ_{u,i,j} of (2.22') into the core's slot."""
        c = ctx.polygon.factor
        for uid, u in ctx.uavs.items():
            ctx.slots.band_speed[uid] = u.band_speeds
            ctx.record(
                self.name,
                uid,
                t_bar=min_speed_steps(u, ctx.grid, cfg),
                phase_fuel_flow_kgh=phase_fuel_flow(u, cfg),
                band_speed_range_kmh={
                    f"{u.band_names[i]}/{u.throttle_names[j]}": (
                        band_radius(u, i, j, c) * c,
                        band_radius(u, i, j, c),
                    )
                    for i, j in u.bands
                },
            )

    def contribute(self, ctx: BuildContext, block: Any, cfg: FlightDynamicsConfig) -> None:
        """The phase fuel flow ``η^0_u (b − b̄)`` into the core's burn slot (every fuel balance)."""
        core = ctx.core
        for uid, u in ctx.uavs.items():
            flow = phase_fuel_flow(u, cfg)
            if flow <= 0:
                continue
            for k in sorted(ctx.index.flyable[uid]):
                ctx.slots.add_burn(uid, k, flow * (core.b[uid, k] - block.b_bar[uid, k]), flow)

    def declare(self, ctx: BuildContext, block: Any, cfg: FlightDynamicsConfig) -> None:
        grid = ctx.grid
        uk = [(u, k) for u in ctx.uavs for k in grid.K]
        block.b_bar = pyo.Var(uk, bounds=(0, 1), doc="airborne at minimum speed b̄_u(t)")
        for u, k in uk:
            if k not in ctx.index.flyable[u]:
                block.b_bar[u, k].fix(0)

    # --- (2.24) --------------------------------------------------------------------------
    @family("(2.24)")
    def min_speed_indicator(self, ctx: BuildContext, m: Any, cfg: FlightDynamicsConfig) -> None:
        """b̄(k) ≥ Σ_{|k'−k| ≤ t̄} b(k') − 2t̄ and b̄ ≤ b.

        (2.24)'s domain leaves out the first and last ``t̄`` steps; there the window is cut at
        the horizon, and the time outside counts as the UAV's state at the start (end): on the
        ground it never forces ``b̄`` (the UAV is still accelerating), airborne it does.
        """
        core, grid = ctx.core, ctx.grid
        windows: dict[tuple[str, int], list[int]] = {}
        for uid, u in ctx.uavs.items():
            steps = min_speed_steps(u, grid, cfg)
            for k in sorted(ctx.index.flyable[uid]):
                lo, hi = k - steps, k + steps
                if (lo < 0 and u.start[2] < u.min_altitude) or (
                    hi > grid.steps and u.end[2] < u.min_altitude
                ):
                    continue
                windows[(uid, k)] = [kk for kk in range(lo, hi + 1) if 0 <= kk <= grid.steps]
        m.min_speed_indicator = pyo.Constraint(
            list(windows),
            rule=lambda _m, u, k: (
                m.b_bar[u, k]
                >= sum(core.b[u, kk] for kk in windows[(u, k)]) - (len(windows[(u, k)]) - 1)
            ),
            doc="(2.24) minimum speed once airborne for t̄ steps on both sides",
        )
        m.min_speed_indicator_le = pyo.Constraint(
            [(u, k) for u in ctx.uavs for k in sorted(ctx.index.flyable[u])],
            rule=lambda _m, u, k: m.b_bar[u, k] <= core.b[u, k],
            doc="(2.24) minimum speed only while airborne",
        )

    # --- replacements of core families ---------------------------------------------------
    @family("(2.4')", replaces="core.altitude_limits")
    def altitude_limits(self, ctx: BuildContext, m: Any, cfg: FlightDynamicsConfig) -> None:
        """h̲_u b̄(⟦t⟧) ≤ r^z ≤ h̄_u b(⟦t⟧): the minimum altitude only at minimum speed."""
        core, g = ctx.core, ctx.grid
        hmax = {u: ctx.envelopes[u].hi[2] for u in ctx.uavs}
        m.altitude_limits_lo = pyo.Constraint(
            ctx.index.fly_t,
            rule=lambda _m, u, t: (
                ctx.uavs[u].min_altitude * m.b_bar[u, g.coarse(t)] <= core.z[u, t]
            ),
            doc="(2.4') minimum altitude at minimum speed",
        )
        m.altitude_limits_hi = pyo.Constraint(
            [(u, t) for u in ctx.uavs for t in g.T_f],
            rule=lambda _m, u, t: core.z[u, t] <= hmax[u] * core.b[u, g.coarse(t)],
            doc="(2.4') maximum altitude while airborne, 0 on the ground",
        )

    @family("(2.8'')", replaces="core.speed_limits")
    def speed_limits(self, ctx: BuildContext, m: Any, cfg: FlightDynamicsConfig) -> None:
        """‖v‖ ≤ v̲ b + Σ_i (v̄_{u,i} − v̲) σ_i: band maximum speeds, v̲ in the phases."""
        core, g = ctx.core, ctx.grid

        def cap(u: str, t: int) -> Any:
            p, k = ctx.uavs[u], g.coarse(t)
            bands = CorePlugin.band_sum(
                ctx, core, u, k, lambda i, j: p.band_max_speeds[i] - p.min_speed
            )
            return p.min_speed * core.b[u, k] + bands

        norm_cap(
            ctx,
            m,
            "speed_limits",
            (core.vx, core.vy),
            ctx.index.fly_t,
            cap,
            "(2.8'') maximum speed of the altitude band (v_min in take-off/landing phases)",
        )

    @family("(2.9')", replaces="core.acceleration_limits")
    def acceleration_limits(self, ctx: BuildContext, m: Any, cfg: FlightDynamicsConfig) -> None:
        """‖a‖ ≤ ā_u (gate(t) − (1 − C_Tcr) b̄(⟦t⟧)): cruise thrust once at minimum speed."""
        core, g = ctx.core, ctx.grid
        loss = 1 - cfg.cruise_thrust

        def cap(u: str, t: int) -> Any:
            gate = CorePlugin.accel_gate(ctx, core, u, t)
            return ctx.uavs[u].max_acceleration * (gate - loss * m.b_bar[u, g.coarse(t)])

        norm_cap(
            ctx,
            m,
            "acceleration_limits",
            (core.ax, core.ay),
            ctx.index.move_t,
            cap,
            "(2.9') take-off thrust, cruise thrust (0.95) at minimum speed",
        )

    @family("(2.21')", replaces="core.band_choice")
    def band_choice(self, ctx: BuildContext, m: Any, cfg: FlightDynamicsConfig) -> None:
        """Σ s_{u,i,j} = b̄_u: a band (and its fuel flow) only at minimum speed."""
        core = ctx.core
        m.band_choice = pyo.Constraint(
            [(u, k) for u in ctx.uavs for k in ctx.grid.K],
            rule=lambda _m, u, k: (
                CorePlugin.band_sum(ctx, core, u, k, lambda i, j: 1) == m.b_bar[u, k]
            ),
            doc="(2.21') one band at minimum speed",
        )

    @family("(2.22')", replaces="core.speed_definition")
    def speed_definition(self, ctx: BuildContext, m: Any, cfg: FlightDynamicsConfig) -> None:
        """‖v‖ = θ_{u,i,j} of the band at minimum speed (polygon radius R_{u,i,j}: true speed in
        [v̲_u, v̄_{u,i}]); in [0, v̲_u] while b − b̄ = 1 (take-off and landing phases)."""
        band_speed_rows(ctx, m, "(2.22')", m.b_bar)

    @family("(2.23) relaxed by (b − b̄)", replaces="core.altitude_bands")
    def altitude_bands(self, ctx: BuildContext, m: Any, cfg: FlightDynamicsConfig) -> None:
        """H_{i−1} ≤ z ≤ H_i of the band; within the lowest band while b − b̄ = 1."""
        core, g = ctx.core, ctx.grid

        def lo(_m: Any, u: str, t: int) -> Any:
            p = ctx.uavs[u]
            return (
                CorePlugin.band_sum(ctx, core, u, g.coarse(t), lambda i, j: p.band_floors[i])
                <= core.z[u, t]
            )

        def hi(_m: Any, u: str, t: int) -> Any:
            p, k = ctx.uavs[u], g.coarse(t)
            bands = CorePlugin.band_sum(ctx, core, u, k, lambda i, j: p.band_ceilings[i])
            return core.z[u, t] <= bands + p.band_ceilings[0] * (core.b[u, k] - m.b_bar[u, k])

        m.altitude_bands_lo = pyo.Constraint(ctx.index.fly_t, rule=lo, doc="(2.23) band floor")
        m.altitude_bands_hi = pyo.Constraint(
            ctx.index.fly_t, rule=hi, doc="(2.23) band ceiling (lowest band while b − b̄ = 1)"
        )

    # --- new families --------------------------------------------------------------------
    @family("(2.25)")
    def descent_limits(self, ctx: BuildContext, m: Any, cfg: FlightDynamicsConfig) -> None:
        """v^{z,−}(t) ≤ Σ s_{u,i,j}(⟦t⟧) v̄^{z,−}_{u,i,j} (lowest band's rate while b − b̄ = 1)."""
        core, g = ctx.core, ctx.grid
        rows = []
        for u in ctx.uavs:
            for t in g.T_f_minus:
                if g.coarse(t) in ctx.index.flyable[u]:
                    rows.append((u, t))
                else:
                    core.descent[u, t].fix(0)  # on the ground for the whole coarse step

        def rule(_m: Any, u: str, t: int) -> Any:
            p, k = ctx.uavs[u], g.coarse(t)
            bands = CorePlugin.band_sum(ctx, core, u, k, lambda i, j: p.descent_rates[i][j])
            phase = max(p.descent_rates[0]) * (core.b[u, k] - m.b_bar[u, k])
            return core.descent[u, t] <= bands + phase

        m.descent_limits = pyo.Constraint(rows, rule=rule, doc="(2.25) band descent rate")

    @family("(2.26)")
    def climb_limits(self, ctx: BuildContext, m: Any, cfg: FlightDynamicsConfig) -> None:
        """v^{z,+}(t) ≤ v̄^{z,+,0} − Σ s_{u,i,j}(⟦t⟧)(v̄^{z,+,0} − v̄^{z,+}_{u,i,j}) (take-off)."""
        core, g = ctx.core, ctx.grid
        rows = []
        for u, p in ctx.uavs.items():
            if all(c == p.initial_climb_rate for r in p.climb_rates for c in r) and (
                p.max_climb_rate <= p.initial_climb_rate
            ):
                continue  # every band climbs at the take-off rate: the variable bound suffices
            rows += [(u, t) for t in g.T_f_minus]

        def rule(_m: Any, u: str, t: int) -> Any:
            p = ctx.uavs[u]
            top = p.initial_climb_rate
            less = CorePlugin.band_sum(
                ctx, core, u, g.coarse(t), lambda i, j: top - p.climb_rates[i][j]
            )
            return core.climb[u, t] <= top - less

        m.climb_limits = pyo.Constraint(rows, rule=rule, doc="(2.26) band climb rate")

    def planning_hints(
        self, mission: LoadedMission, cfg: FlightDynamicsConfig
    ) -> dict[str, PlanningHints]:
        """The take-off and landing phases: ``t̄_u`` coarse steps at each end."""
        out = {}
        for uid, u in mission.uavs.items():
            steps = min_speed_steps(u, mission.grid, cfg)
            out[uid] = PlanningHints(takeoff_steps=steps, landing_steps=steps)
        return out

    # --- verification ------------------------------------------------------------------------
    def replay(self, vctx: VerifyContext, cfg: FlightDynamicsConfig) -> None:
        from uavdsl_plugins.flight_dynamics import verify as checks

        checks.replay(vctx, cfg)

    def verify(self, vctx: VerifyContext, cfg: FlightDynamicsConfig) -> list[Violation]:
        from uavdsl_plugins.flight_dynamics import verify as checks

        return checks.verify(vctx, cfg)


def band_speed_rows(
    ctx: BuildContext,
    block: Any,
    eq: str,
    b_bar: Any,
    slack: Callable[[str, int], Any] | None = None,
) -> None:
    """The rows of (2.22') into ``block``: the polygon radius of the band flown, lowered by
    ``slack(u, t)`` on the lower side (``mass_dynamics``: a heavier UAV flies slower), and up
    to ``v̲_u`` in the take-off and landing phases (``b − b̄``)."""
    core, g, c = ctx.core, ctx.grid, ctx.polygon.factor

    def radius(u: str, t: int) -> Any:
        p = ctx.uavs[u]
        return CorePlugin.band_sum(ctx, core, u, g.coarse(t), lambda i, j: band_radius(p, i, j, c))

    def upper(u: str, t: int) -> Any:
        k = g.coarse(t)
        return radius(u, t) + ctx.uavs[u].min_speed * (core.b[u, k] - b_bar[u, k])

    def lower(u: str, t: int) -> Any:
        return radius(u, t) - (slack(u, t) if slack is not None else 0)

    speed_equality(
        ctx,
        block,
        "speed_definition",
        eq,
        upper=upper,
        lower=lower,
        on=lambda u, t: b_bar[u, g.coarse(t)],
    )
