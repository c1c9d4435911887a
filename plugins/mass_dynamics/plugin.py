"""Plugin ``mass_dynamics``: fuel-dependent flight dynamics of Sect. 2.2.

Burned fuel makes a UAV lighter, so it climbs higher, flies and accelerates faster and burns
less. The plugin adds the fuel-dependent ceiling (2.27) and the speed and acceleration caps
(2.28), (2.29) (through the core's cap slots), replaces the fuel balance (2.20) by
(2.20i)–(2.20iv) with the mass-dependent consumption ``φ^fuel g``, drops the full tank at take-off
(2.19) and replaces the fuel term of (3) by that of (3'), which rewards taking off with less
fuel. It requires ``flight_dynamics`` (band maximum speeds ``v̄_{u,i}`` of (2.8'')).

Acceleration reference of (2.29): the paper's ``ā_u`` (eq. (28)) already uses the gross mass
``m_u + F_u``, so multiplying it by the fuel factor of (2.29) counts the fuel mass twice (a full
tank lowers ``ā`` once in (28) and again by ``φ^acc F/(F+m) + 1``). ``acceleration_reference:
empty`` makes ``ā_u`` eq. (28) with the empty mass for the whole mission (``adjust_uav``):
(2.9'), the acceleration bounds, ``t̄_u`` and ``margin: auto`` then all use it, and only (2.29)
accounts for the fuel.

The paper's "absence of mass dependencies" runs keep this plugin with ``phi_fuel: 0``,
``phi_acc: 0`` and ``phi_alt2: 1``: the ceiling and the caps then never bind and are not built,
while take-off fuel stays free and the objective is (3').
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, Literal

import pyomo.environ as pyo

from uavdsl.plugin import (
    BuildContext,
    LoadedMission,
    ModelSize,
    PerUav,
    PlanningHints,
    Plugin,
    Problem,
    Section,
    UavParams,
    VerifyContext,
    Violation,
    acceleration_from_thrust,
    error,
    family,
    objective_term,
    per_uav,
)
from uavdsl_plugins.core import CorePlugin
from uavdsl_plugins.flight_dynamics import band_radius, band_speed_rows
from uavdsl_plugins.mass_dynamics.size import mass_size

#: The paper's Sect. 4 defaults.
DEFAULT_PHI_ALT1 = 0.5
DEFAULT_PHI_ALT2 = 1.0
DEFAULT_PHI_FUEL = 0.0


def phi_acc(empty_mass: float, fuel_capacity: float) -> float:
    """Eq. (4): least-squares slope ``φ^acc_u`` of ``sqrt(m/(m+g)) ≈ φ^acc g/(m+F) + 1`` on
    ``g ∈ [0, F]`` (Proposition 2), the fraction of speed and acceleration lost per unit of fuel.

    ``φ^acc = (m+F) (2((F − 2m) sqrt(m² + F m) + 2m²) − 3F²/2) / F³``; −0.591 for heron-tp
    (m = 4000, F = 2000 kg) and −0.554 for rq-5a-hunter (m = 540, F = 150 kg).
    """
    m, f = empty_mass, fuel_capacity
    return (m + f) * (2 * ((f - 2 * m) * math.sqrt(m * m + f * m) + 2 * m * m) - 1.5 * f * f) / f**3


class FactorTable(PerUav[float]):
    """A dimensionless factor per UAV: ``default``, per type name, per UAV id."""


Factor = float | FactorTable


class MassDynamicsConfig(Section):
    """Fuel-dependent ceiling, speed, acceleration and consumption (Sect. 2.2)."""

    phi_fuel: Factor = DEFAULT_PHI_FUEL
    """``φ^fuel_u`` (1/h) ≥ 0: extra consumption per kg of remaining fuel in (2.20i)–(2.20ii)."""
    phi_acc: Factor | None = None
    """``φ^acc_u`` of (2.28)/(2.29); default: eq. (4) from ``empty_mass`` and ``fuel_capacity``.
    0 switches the mass-dependent caps off."""
    phi_alt1: Factor = DEFAULT_PHI_ALT1
    """``φ^{alt,1}_u`` ∈ [0, 1): the service ceiling is reached with this share of the tank."""
    phi_alt2: Factor = DEFAULT_PHI_ALT2
    """``φ^{alt,2}_u`` ∈ [0, 1]: share of the service ceiling reachable with a full tank
    (1: no fuel-dependent ceiling)."""
    band_speeds: Literal["mass_limited", "nominal"] = "mass_limited"
    """Speed of a throttle band at fuel ``g``: ``mass_limited`` (default) — the band flies at
    ``θ_{u,i,j}`` or slower, down to ``max(v̲_u, f(g) θ_{u,i,j})``, the speed its throttle gives
    the heavier UAV (full throttle is the top speed ``f(g) v̄_{u,i}`` the mass allows), at the
    band's fuel flow; ``nominal`` — the paper's literal (2.22') with (2.28): exactly ``θ``, so a
    band faster than ``f(g) v̄_{u,i}`` cannot be flown (full throttle only with an empty tank)."""
    acceleration_reference: Literal["gross", "empty"] = "gross"
    """Maximum acceleration that (2.29) scales: ``gross`` = the type's ``ā_u`` (the paper), or
    ``empty`` = eq. (28) with the empty mass, so the fuel mass is not counted twice; ``empty``
    sets ``ā_u`` for every use (the acceleration limits, ``t̄_u``, ``margin: auto``)."""


class MassParams:
    """The resolved parameters of one UAV."""

    def __init__(self, u: UavParams, cfg: MassDynamicsConfig) -> None:
        uid, typ = u.id, u.type_name
        self.phi_fuel = float(per_uav(cfg.phi_fuel, uid, typ, DEFAULT_PHI_FUEL))
        given = per_uav(cfg.phi_acc, uid, typ, math.nan)
        self.phi_acc = phi_acc(u.empty_mass, u.fuel_capacity) if math.isnan(given) else float(given)
        self.phi_alt1 = float(per_uav(cfg.phi_alt1, uid, typ, DEFAULT_PHI_ALT1))
        self.phi_alt2 = float(per_uav(cfg.phi_alt2, uid, typ, DEFAULT_PHI_ALT2))
        self.acceleration = u.max_acceleration  # ``adjust_uav`` applied the reference
        self.u = u

    def factor(self, fuel: Any) -> Any:
        """``φ^acc g/(F+m) + 1``: the share of top speed / acceleration left with fuel ``g``."""
        return self.phi_acc * fuel / (self.u.fuel_capacity + self.u.empty_mass) + 1

    def ceiling(self, fuel: Any) -> Any:
        """(2.27): ``h̄ (1 + (1 − φ²)(φ¹ F − g) / (F (1 − φ¹)))``."""
        f, h = self.u.fuel_capacity, self.u.max_altitude
        return h * (
            1 + (1 - self.phi_alt2) * (self.phi_alt1 * f - fuel) / (f * (1 - self.phi_alt1))
        )


@dataclasses.dataclass
class MassState:
    """What ``derive`` resolved for the families (``ctx.state_of``)."""

    params: dict[str, MassParams] = dataclasses.field(default_factory=dict)
    """Per UAV its mass-dependent parameters."""


def mass_params(ctx: BuildContext, uid: str) -> MassParams:
    return ctx.state_of(MassDynamicsPlugin.name, MassState).params[uid]


class MassDynamicsPlugin(Plugin):
    """Sect. 2.2: (2.27)–(2.29), (2.20i)–(2.20iv), objective (3'); drops (2.19)."""

    name = "mass_dynamics"
    Config = MassDynamicsConfig
    requires = ("flight_dynamics",)
    summary = "fuel-dependent ceiling, speed, acceleration and fuel burn of Sect. 2.2"

    def adjust_uav(self, uav: UavParams, cfg: MassDynamicsConfig) -> UavParams:
        """``acceleration_reference: empty``: ``ā_u`` is eq. (28) with the empty mass, for every
        use of it (the check reports a type without ``static_thrust``)."""
        if cfg.acceleration_reference == "empty" and uav.static_thrust is not None:
            acc = acceleration_from_thrust(uav.static_thrust, uav.empty_mass)
            return dataclasses.replace(uav, max_acceleration=acc)
        return uav

    def check(self, mission: LoadedMission, cfg: MassDynamicsConfig) -> list[Problem]:
        out: list[Problem] = []
        known = {"types": {u.type_name for u in mission.uavs.values()}, "uavs": set(mission.uavs)}
        for key in ("phi_fuel", "phi_acc", "phi_alt1", "phi_alt2"):
            value = getattr(cfg, key)
            if isinstance(value, PerUav):
                for kind, name in value.references():
                    if name not in known[kind]:
                        out.append(
                            error((self.name, key, kind, name), f"no {kind[:-1]} {name!r} here")
                        )
        for idx, spec in enumerate(mission.spec.uavs):
            p = MassParams(mission.uavs[spec.id], cfg)
            path = (self.name,)
            if not 0 <= p.phi_alt1 < 1:
                out.append(error((*path, "phi_alt1"), f"{spec.id}: φ^alt,1 must lie in [0, 1)"))
            if not 0 <= p.phi_alt2 <= 1:
                out.append(error((*path, "phi_alt2"), f"{spec.id}: φ^alt,2 must lie in [0, 1]"))
            if p.phi_acc > 0 or p.phi_acc < -1:
                out.append(error((*path, "phi_acc"), f"{spec.id}: φ^acc must lie in [−1, 0]"))
            if p.phi_fuel < 0:
                out.append(
                    error(
                        (*path, "phi_fuel"),
                        f"{spec.id}: φ^fuel = {p.phi_fuel:g} < 0 would let a fuller tank burn "
                        "less (down to a negative burn that refuels in flight); it must be >= 0",
                    )
                )
            if cfg.acceleration_reference == "empty" and p.u.static_thrust is None:
                out.append(
                    error(
                        ("uavs", idx, "type"),
                        f"acceleration_reference: empty needs the type's static_thrust ({spec.id})",
                    )
                )
        return out

    def objective_bounds(
        self, mission: LoadedMission, cfg: MassDynamicsConfig
    ) -> dict[str, tuple[float, float]]:
        """(3')'s take-off fuel term costs at most 1/M_fuel (every tank full), see (29)."""
        return {"mass_dynamics.objective.takeoff_fuel": (1 / mission.spec.objective.M_fuel, 0.0)}

    def planning_hints(
        self, mission: LoadedMission, cfg: MassDynamicsConfig
    ) -> dict[str, PlanningHints]:
        """With a full tank (2.28) caps the speed at ``f(F)`` of the top speed."""
        out = {}
        for uid, u in mission.uavs.items():
            mp = MassParams(u, cfg)
            out[uid] = PlanningHints(speed_share=min(1.0, mp.factor(u.fuel_capacity)))
        return out

    def size(self, mission: LoadedMission, cfg: MassDynamicsConfig) -> ModelSize:
        """What the mass-dependent fuel balance, ceiling and band fuel limit add."""
        return mass_size(mission)

    def derive(self, ctx: BuildContext, cfg: MassDynamicsConfig) -> None:
        table = ctx.state_of(self.name, MassState).params
        table.update({uid: MassParams(u, cfg) for uid, u in ctx.uavs.items()})
        for uid, p in table.items():
            ctx.record(
                self.name,
                uid,
                phi_acc=p.phi_acc,
                phi_fuel=p.phi_fuel,
                phi_alt1=p.phi_alt1,
                phi_alt2=p.phi_alt2,
                ceiling_full_tank_km=min(p.u.max_altitude, p.ceiling(p.u.fuel_capacity)),
                ceiling_reserve_km=min(p.u.max_altitude, p.ceiling(0.0)),
                acceleration_reference_kmh2=p.acceleration,
                top_speed_full_tank_kmh=p.factor(p.u.fuel_capacity) * p.u.max_speed,
            )

    def contribute(self, ctx: BuildContext, block: Any, cfg: MassDynamicsConfig) -> None:
        """(2.28) and (2.29) as caps in the core's slots.

        (2.28) caps ``‖v‖`` at ``f(g) v̄_{u,i} + V̄_u (1 − Σ_j s_{u,i,j})`` for each altitude band.
        For a band as fast as the fastest (all bands of the paper's UAVs) the row holds without
        its big-M: ``‖v‖ ≤ f(g) V̄_u`` is valid in every band, on the ground and in the take-off
        and landing phases (where (2.8'') allows ``v̄_u``; uncapped by the literal (2.28), which
        would let a heavy UAV roll off at full speed). One unconditional row replaces those
        bands; slower bands keep theirs with ``M = V̄_u − f(F) v̄_{u,i}``, the least that is valid.
        """
        core, g = ctx.core, ctx.grid
        idx = ctx.index
        # no mass dependence: the caps equal (2.8'') / (2.9') and are left out
        dependent = {uid for uid in ctx.uavs if mass_params(ctx, uid).phi_acc != 0}
        if not dependent:
            return

        def top(u: str) -> float:
            p = ctx.uavs[u]
            return max(p.max_speed, *p.band_max_speeds)

        overall = {
            (u, t): mass_params(ctx, u).factor(core.fuel[u, t]) * top(u)
            for u, t in idx.fly_t
            if u in dependent
        }
        ctx.slots.add_speed_cap(self.name, "speed_cap", "(2.28)", overall)
        for i in range(max(len(ctx.uavs[u].band_names) for u in dependent)):
            bounds = {}
            for u, t in idx.fly_t:
                p = ctx.uavs[u]
                if u not in dependent or i >= len(p.band_names) or p.band_max_speeds[i] >= top(u):
                    continue
                mp = mass_params(ctx, u)
                in_band = sum(core.s[u, p.band_names[i], j, g.coarse(t)] for j in p.throttle_names)
                slack = top(u) - mp.factor(p.fuel_capacity) * p.band_max_speeds[i]
                bounds[(u, t)] = mp.factor(core.fuel[u, t]) * p.band_max_speeds[i] + slack * (
                    1 - in_band
                )
            if bounds:
                ctx.slots.add_speed_cap(self.name, f"speed_cap_band{i + 1}", "(2.28)", bounds)
        accel = {
            (u, t): mass_params(ctx, u).factor(core.fuel[u, t]) * mass_params(ctx, u).acceleration
            for u, t in idx.move_t
            if u in dependent
        }
        ctx.slots.add_accel_cap(self.name, "acceleration_cap", "(2.29)", accel)

    @family("(2.28) valid inequality")
    def band_fuel_limit(self, ctx: BuildContext, m: Any, cfg: MassDynamicsConfig) -> None:
        """g(t) ≤ F − Σ (F − G_{u,i,j}) s_{u,i,j}(⟦t⟧): a fast band needs a light UAV (a cut).

        In band (i, j) the speed is at least ``R_{u,i,j} cos(π/K)`` by (2.22') (``R`` its polygon
        radius) but at most ``f(g) v̄_{u,i}`` by (2.28), with ``f(g) = φ^acc g/(F+m) + 1`` falling
        in ``g``; so the band can only be flown with at most
        ``G = (1 − R cos(π/K)/v̄_{u,i}) (F+m)/(−φ^acc)`` kg on board. Valid for every integer
        solution; the LP relaxation cannot see it, because it mixes bands, and without it it
        proves optimality many times slower.
        """
        core, g = ctx.core, ctx.grid
        c = ctx.polygon.inner_factor
        limits: dict[str, dict[tuple[int, int], float]] = {}
        for uid, u in ctx.uavs.items():
            mp = mass_params(ctx, uid)
            if mp.phi_acc >= 0:
                continue
            for i, j in u.bands:
                slowest = band_radius(u, i, j, c) * c
                if cfg.band_speeds == "mass_limited":
                    slowest = u.min_speed  # the band may be flown down to the stall speed
                need = slowest / u.band_max_speeds[i]
                most = (1 - need) * (u.fuel_capacity + u.empty_mass) / -mp.phi_acc
                if most < u.fuel_capacity:
                    limits.setdefault(uid, {})[(i, j)] = max(most, 0.0)

        def rule(_m: Any, u: str, t: int) -> Any:
            p, k = ctx.uavs[u], g.coarse(t)
            cut = sum(
                (p.fuel_capacity - most) * core.s[u, p.band_names[i], p.throttle_names[j], k]
                for (i, j), most in limits[u].items()
            )
            return core.fuel[u, t] <= p.fuel_capacity - cut

        m.band_fuel_limit = pyo.Constraint(
            [(u, t) for u, t in ctx.index.fly_t if u in limits],
            rule=rule,
            doc="(2.28) valid inequality: fast bands only with little fuel",
        )

    @family("(2.22') with (2.28)", replaces="flight_dynamics.speed_definition")
    def speed_definition(self, ctx: BuildContext, m: Any, cfg: MassDynamicsConfig) -> None:
        """(2.22') where a heavier UAV flies a band slower: speed in ``[max(v̲, f(g) θ), θ]``.

        Read literally, (2.22') pins the speed of band (i, j) to ``θ_{u,i,j}`` while (2.28) caps
        it at ``f(g) v̄_{u,i}``: full throttle (``θ = v̄``) would need ``g = 0``. With
        ``band_speeds: mass_limited`` the lower side of (2.22') is the band's polygon radius
        ``R`` less a slack ``λ_u(t) ≥ 0`` (``speed_slack``) with ``λ ≤ R (1 − f(g))`` in the band
        flown (``speed_slack_mass``, big-M ``max λ``) and ``λ ≤ R − max(v̲_u/c, f(F) R)`` (no
        stall, ``speed_slack_floor``; 0 without a band). The band's fuel flow is charged
        whatever the speed, which errs on the safe side. ``nominal`` builds (2.22') as written.
        """
        fd = ctx.block("flight_dynamics")
        if cfg.band_speeds == "nominal":
            band_speed_rows(ctx, m, "(2.22')", fd.b_bar)
            return
        core, g, c = ctx.core, ctx.grid, ctx.polygon.factor
        room: dict[str, dict[tuple[int, int], float]] = {}
        for uid, u in ctx.uavs.items():
            mp = mass_params(ctx, uid)
            for i, j in u.bands:
                r = band_radius(u, i, j, c)
                gap = r - max(u.min_speed / c, r * mp.factor(u.fuel_capacity))
                if gap > 1e-9:
                    room.setdefault(uid, {})[(i, j)] = gap
        fly = [(u, t) for u, t in ctx.index.fly_t if u in room]
        m.speed_slack = pyo.Var(
            fly,
            bounds=lambda _m, u, t: (0, max(room[u].values())),
            doc="(2.22') with (2.28): how much slower than θ a heavier UAV flies its band (km/h)",
        )

        def s(u: str, i: int, j: int, t: int) -> Any:
            p = ctx.uavs[u]
            return core.s[u, p.band_names[i], p.throttle_names[j], g.coarse(t)]

        m.speed_slack_floor = pyo.Constraint(
            fly,
            rule=lambda _m, u, t: (
                m.speed_slack[u, t] <= sum(gap * s(u, i, j, t) for (i, j), gap in room[u].items())
            ),
            doc="(2.22') with (2.28): never below the stall speed, none without a band",
        )

        def mass_rule(_m: Any, u: str, t: int, i: int, j: int) -> Any:
            p, mp = ctx.uavs[u], mass_params(ctx, u)
            r = band_radius(p, i, j, c)
            lost = -mp.phi_acc * r * core.fuel[u, t] / (p.fuel_capacity + p.empty_mass)
            return m.speed_slack[u, t] <= lost + max(room[u].values()) * (1 - s(u, i, j, t))

        m.speed_slack_mass = pyo.Constraint(
            [(u, t, i, j) for u, t in fly for (i, j) in room[u]],
            rule=mass_rule,
            doc="(2.22') with (2.28): at most R (1 − f(g)) slower in the band flown",
        )
        band_speed_rows(
            ctx,
            m,
            "(2.22') with (2.28)",
            fd.b_bar,
            slack=lambda u, t: m.speed_slack[u, t] if u in room else 0,
        )

    @family("(2.27)")
    def ceiling(self, ctx: BuildContext, m: Any, cfg: MassDynamicsConfig) -> None:
        """r^z(t) ≤ h̄ (1 + (1 − φ^{alt,2})(φ^{alt,1} F − g(t)) / (F (1 − φ^{alt,1})))."""
        core = ctx.core
        rows = [(u, t) for u, t in ctx.index.fly_t if mass_params(ctx, u).phi_alt2 < 1]
        m.ceiling = pyo.Constraint(
            rows,
            rule=lambda _m, u, t: core.z[u, t] <= mass_params(ctx, u).ceiling(core.fuel[u, t]),
            doc="(2.27) fuel-dependent ceiling",
        )

    @family("(2.20i)–(2.20iv)", replaces=("core.fuel_balance", "core.fuel_start"))
    def fuel_balance(self, ctx: BuildContext, m: Any, cfg: MassDynamicsConfig) -> None:
        """Airborne: g(t+1) = g(t) − Δt_f (ξ v^{z,+} + Σ η s + burn slot + φ^fuel g(t)); grounded:
        constant.

        The paper writes every big-M as ``F_u``; the rows only need the most one fine step can
        burn, so each gets that instead (tighter LP, same integer solutions):
        (2.20i) ``M = Δt_f (ξ v̄^{z,+} + φ^fuel F)`` (no band and no phase on the ground), (2.20ii)
        and (2.20iii) need none (burn ≥ 0, since ``φ^fuel ≥ 0``), (2.20iv)
        ``M = Δt_f (ξ v̄^{z,+} + max η + max burn slot + φ^fuel F)``.
        """
        core, g = ctx.core, ctx.grid
        dt = g.dt_fine
        rows = [(u, t) for u in ctx.uavs for t in g.T_f_minus]

        def burned(u: str, t: int) -> Any:
            p, k = ctx.uavs[u], g.coarse(t)
            bands = CorePlugin.band_sum(ctx, core, u, k, lambda i, j: p.fuel_flow[i][j])
            bands += ctx.slots.extra_burn(u, k)
            extra = mass_params(ctx, u).phi_fuel * core.fuel[u, t]
            return core.fuel[u, t] - dt * (p.climb_fuel * core.climb[u, t] + bands + extra)

        def grounded_burn(u: str) -> float:
            p = ctx.uavs[u]
            return dt * (
                p.climb_fuel * p.max_climb_rate + mass_params(ctx, u).phi_fuel * p.fuel_capacity
            )

        def max_burn(u: str) -> float:
            flows = max(max(r) for r in ctx.uavs[u].fuel_flow) + ctx.slots.max_extra_burn(u)
            return grounded_burn(u) + dt * flows

        def b(u: str, t: int) -> Any:
            return core.b[u, g.coarse(t)]

        m.fuel_balance_i = pyo.Constraint(
            rows,
            rule=lambda _m, u, t: (
                core.fuel[u, t + 1] <= burned(u, t) + grounded_burn(u) * (1 - b(u, t))
            ),
            doc="(2.20i) fuel burn while airborne",
        )
        m.fuel_balance_ii = pyo.Constraint(
            rows,
            rule=lambda _m, u, t: core.fuel[u, t + 1] >= burned(u, t),
            doc="(2.20ii) fuel burn while airborne (needs no big-M: burn ≥ 0)",
        )
        m.fuel_balance_iii = pyo.Constraint(
            rows,
            rule=lambda _m, u, t: core.fuel[u, t + 1] <= core.fuel[u, t],
            doc="(2.20iii) fuel never increases (needs no big-M)",
        )
        m.fuel_balance_iv = pyo.Constraint(
            rows,
            rule=lambda _m, u, t: core.fuel[u, t + 1] >= core.fuel[u, t] - max_burn(u) * b(u, t),
            doc="(2.20iv) no consumption on the ground",
        )

    @objective_term("(3')", replaces="core.objective.fuel")
    def takeoff_fuel(self, ctx: BuildContext, m: Any, cfg: MassDynamicsConfig) -> Any:
        """−1/|U| Σ g_u(0)/(M_fuel F_u): take off with as little fuel as the mission needs."""
        core, w = ctx.core, ctx.mission.spec.objective
        n = len(ctx.uavs)
        return -sum(core.fuel[u, 0] / (n * w.M_fuel * p.fuel_capacity) for u, p in ctx.uavs.items())

    # --- verification ------------------------------------------------------------------------
    def verify(self, vctx: VerifyContext, cfg: MassDynamicsConfig) -> list[Violation]:
        from uavdsl_plugins.mass_dynamics import verify as checks

        return checks.verify(vctx, cfg)
