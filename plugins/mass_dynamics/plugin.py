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
empty`` uses eq. (28) with the empty mass instead, so only (2.29) accounts for the fuel.

The paper's "absence of mass dependencies" runs keep this plugin with ``phi_fuel: 0``,
``phi_acc: 0`` and ``phi_alt2: 1``: the ceiling and the caps then never bind and are not built,
while take-off fuel stays free and the objective is (3').
"""

from __future__ import annotations

import math
from typing import Any, ClassVar, Literal

import pyomo.environ as pyo

from uavdsl.build.context import BuildContext
from uavdsl.build.plugin import Plugin, family, objective_term
from uavdsl.mission.base import PerUav, Section, per_uav
from uavdsl.mission.fleet import UavParams, acceleration_from_thrust
from uavdsl.mission.loader import LoadedMission
from uavdsl.mission.problems import Problem, error
from uavdsl_plugins.core.plugin import CorePlugin, core_index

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
    """``φ^fuel_u`` (1/h): extra consumption per kg of remaining fuel in (2.20i)–(2.20ii)."""
    phi_acc: Factor | None = None
    """``φ^acc_u`` of (2.28)/(2.29); default: eq. (4) from ``empty_mass`` and ``fuel_capacity``.
    0 switches the mass-dependent caps off."""
    phi_alt1: Factor = DEFAULT_PHI_ALT1
    """``φ^{alt,1}_u`` ∈ [0, 1): the service ceiling is reached with this share of the tank."""
    phi_alt2: Factor = DEFAULT_PHI_ALT2
    """``φ^{alt,2}_u`` ∈ [0, 1]: share of the service ceiling reachable with a full tank
    (1: no fuel-dependent ceiling)."""
    acceleration_reference: Literal["gross", "empty"] = "gross"
    """Maximum acceleration that (2.29) scales: ``gross`` = the type's ``ā_u`` (the paper), or
    ``empty`` = eq. (28) with the empty mass, so the fuel mass is not counted twice."""


class MassParams:
    """The resolved parameters of one UAV."""

    def __init__(self, u: UavParams, cfg: MassDynamicsConfig) -> None:
        uid, typ = u.id, u.type_name
        self.phi_fuel = float(per_uav(cfg.phi_fuel, uid, typ, DEFAULT_PHI_FUEL))
        given = per_uav(cfg.phi_acc, uid, typ, math.nan)
        self.phi_acc = phi_acc(u.empty_mass, u.fuel_capacity) if math.isnan(given) else float(given)
        self.phi_alt1 = float(per_uav(cfg.phi_alt1, uid, typ, DEFAULT_PHI_ALT1))
        self.phi_alt2 = float(per_uav(cfg.phi_alt2, uid, typ, DEFAULT_PHI_ALT2))
        if cfg.acceleration_reference == "empty" and u.static_thrust is not None:
            self.acceleration = acceleration_from_thrust(u.static_thrust, u.empty_mass)
        else:
            self.acceleration = u.max_acceleration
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


def mass_params(ctx: BuildContext, uid: str) -> MassParams:
    table: dict[str, MassParams] = ctx.state["mass_dynamics"]
    return table[uid]


class MassDynamicsPlugin(Plugin):
    """Sect. 2.2: (2.27)–(2.29), (2.20i)–(2.20iv), objective (3'); drops (2.19)."""

    name = "mass_dynamics"
    Config = MassDynamicsConfig
    requires = ("flight_dynamics",)
    summary = "fuel-dependent ceiling, speed, acceleration and fuel burn of Sect. 2.2"
    replaces: ClassVar[dict[str, str]] = {
        "core.fuel_balance": "(2.20i)–(2.20iv)",
        "core.objective.fuel": "(3') take-off fuel",
    }
    removes: ClassVar[tuple[str, ...]] = ("core.fuel_start",)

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

    def derive(self, ctx: BuildContext, cfg: MassDynamicsConfig) -> None:
        table = {uid: MassParams(u, cfg) for uid, u in ctx.uavs.items()}
        ctx.state[self.name] = table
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
        """(2.28) per altitude band and (2.29) as caps in the core's slots."""
        core, g = ctx.block("core"), ctx.grid
        idx = core_index(ctx)
        # no mass dependence: the caps equal (2.8'') / (2.9') and are left out
        dependent = {
            uid
            for uid, u in ctx.uavs.items()
            if mass_params(ctx, uid).phi_acc != 0
            or mass_params(ctx, uid).acceleration != u.max_acceleration
        }
        if not dependent:
            return
        for i in range(max(len(ctx.uavs[u].band_names) for u in dependent)):
            bounds = {}
            for u, t in idx.fly_t:
                p = ctx.uavs[u]
                if u not in dependent or i >= len(p.band_names):
                    continue
                in_band = sum(core.s[u, p.band_names[i], j, g.coarse(t)] for j in p.throttle_names)
                factor = mass_params(ctx, u).factor(core.fuel[u, t])
                bounds[(u, t)] = factor * p.band_max_speeds[i] + max(p.band_max_speeds) * (
                    1 - in_band
                )
            ctx.slots.add_speed_cap(self.name, f"speed_cap_band{i + 1}", "(2.28)", bounds)
        # (2.28) leaves the take-off and landing phases (no band: b − b̄ = 1) uncapped; cap them at
        # the mass-dependent share of v̄_u, so a heavy UAV does not roll off at full speed.
        fd = ctx.block("flight_dynamics")
        phase = {}
        for u, t in idx.fly_t:
            if u in dependent:
                p, k = ctx.uavs[u], g.coarse(t)
                slack = max(p.band_max_speeds) * (1 - core.b[u, k] + fd.b_bar[u, k])
                phase[(u, t)] = mass_params(ctx, u).factor(core.fuel[u, t]) * p.max_speed + slack
        ctx.slots.add_speed_cap(self.name, "speed_cap_phase", "(2.28) take-off/landing", phase)
        accel = {
            (u, t): mass_params(ctx, u).factor(core.fuel[u, t]) * mass_params(ctx, u).acceleration
            for u, t in idx.move_t
            if u in dependent
        }
        ctx.slots.add_accel_cap(self.name, "acceleration_cap", "(2.29)", accel)

    @family("(2.27)")
    def ceiling(self, ctx: BuildContext, m: Any, cfg: MassDynamicsConfig) -> None:
        """r^z(t) ≤ h̄ (1 + (1 − φ^{alt,2})(φ^{alt,1} F − g(t)) / (F (1 − φ^{alt,1})))."""
        core = ctx.block("core")
        rows = [(u, t) for u, t in core_index(ctx).fly_t if mass_params(ctx, u).phi_alt2 < 1]
        m.ceiling = pyo.Constraint(
            rows,
            rule=lambda _m, u, t: core.z[u, t] <= mass_params(ctx, u).ceiling(core.fuel[u, t]),
            doc="(2.27) fuel-dependent ceiling",
        )

    @family("(2.20i)–(2.20iv)")
    def fuel_balance(self, ctx: BuildContext, m: Any, cfg: MassDynamicsConfig) -> None:
        """Airborne: g(t+1) = g(t) − Δt_f (ξ v^{z,+} + Σ η s + φ^fuel g(t)); grounded: constant."""
        core, g = ctx.block("core"), ctx.grid
        dt = g.dt_fine
        rows = [(u, t) for u in ctx.uavs for t in g.T_f_minus]

        def burned(u: str, t: int) -> Any:
            p, k = ctx.uavs[u], g.coarse(t)
            bands = CorePlugin.band_sum(ctx, core, u, k, lambda i, j: p.fuel_flow[i][j])
            extra = mass_params(ctx, u).phi_fuel * core.fuel[u, t]
            return core.fuel[u, t] - dt * (p.climb_fuel * core.climb[u, t] + bands + extra)

        def cap(u: str) -> float:
            return ctx.uavs[u].fuel_capacity

        def b(u: str, t: int) -> Any:
            return core.b[u, g.coarse(t)]

        m.fuel_balance_i = pyo.Constraint(
            rows,
            rule=lambda _m, u, t: core.fuel[u, t + 1] <= cap(u) * (1 - b(u, t)) + burned(u, t),
            doc="(2.20i) fuel burn while airborne",
        )
        m.fuel_balance_ii = pyo.Constraint(
            rows,
            rule=lambda _m, u, t: core.fuel[u, t + 1] >= -cap(u) * (1 - b(u, t)) + burned(u, t),
            doc="(2.20ii) fuel burn while airborne",
        )
        m.fuel_balance_iii = pyo.Constraint(
            rows,
            rule=lambda _m, u, t: core.fuel[u, t + 1] <= core.fuel[u, t] + cap(u) * b(u, t),
            doc="(2.20iii) no consumption on the ground",
        )
        m.fuel_balance_iv = pyo.Constraint(
            rows,
            rule=lambda _m, u, t: core.fuel[u, t + 1] >= core.fuel[u, t] - cap(u) * b(u, t),
            doc="(2.20iv) no consumption on the ground",
        )

    @objective_term("(3')")
    def takeoff_fuel(self, ctx: BuildContext, m: Any, cfg: MassDynamicsConfig) -> Any:
        """−1/|U| Σ g_u(0)/(M_fuel F_u): take off with as little fuel as the mission needs."""
        core, w = ctx.block("core"), ctx.mission.spec.objective
        n = len(ctx.uavs)
        return -sum(core.fuel[u, 0] / (n * w.M_fuel * p.fuel_capacity) for u, p in ctx.uavs.items())
