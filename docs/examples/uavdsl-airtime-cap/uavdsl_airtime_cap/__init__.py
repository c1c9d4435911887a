"""uavdsl plugin ``airtime_cap``: cap the total airborne time of each UAV.

This is an *extension*, not part of Schmidt & Fügenschuh (2023): the paper bounds a flight
only indirectly, through the fuel balance (2.19)–(2.20) and the horizon. Real operations often
have a harder limit — crew duty time, a battery swap schedule, an airspace slot — so the plugin
adds, per capped UAV ``u``,

    Δt · Σ_k b_u(k) ≤ max_hours_u            (extension, not in the paper)

where ``b_u(k)`` is the core's airborne binary on coarse index ``k`` (``core.b[u, k]``) and
``Δt`` the coarse step. Airborne time is counted in whole coarse steps, exactly as the core
counts it (``uavdsl solve`` prints ``Σ airborne · Δt`` per UAV), so the cap that actually binds
is ``⌊max_hours / Δt⌋`` steps.

YAML::

    airtime_cap:
      max_hours: 0.4                # every UAV; or "24 min"
    # or per UAV type / id (a UAV that no entry matches is not capped):
    airtime_cap:
      max_hours: {default: 2, types: {heron-tp: 1.5}, uavs: {UAV-2: "45 min"}}

Component: ``airtime_cap.cap[u]`` (one row per capped UAV whose cap can bind).
Output series: ``airtime_cap.airborne_hours`` per coarse step (cumulative airborne time).

The package touches nothing in uavdsl: it registers itself through the ``uavdsl.plugins``
entry-point group (see its ``pyproject.toml``) and uses only the public plugin contract.
"""

from __future__ import annotations

import math
from typing import Annotated, Any

import pyomo.environ as pyo
from pydantic import Field

from uavdsl.plugin import (
    BuildContext,
    Hours,
    LoadedMission,
    PerUav,
    Plugin,
    Problem,
    Section,
    TimeGrid,
    VerifyContext,
    Violation,
    error,
    family,
    per_uav,
    warning,
)

__all__ = ["EQUATION", "AirtimeCapConfig", "AirtimeCapPlugin", "CapTable", "cap_of"]
__version__ = "0.1.0"

#: Equation label of the family: shown by ``uavdsl plugins`` and ``build --stats`` and put at
#: the front of the constraint's ``doc``, where the built-in plugins put the paper's number.
EQUATION = "extension (not in the paper)"

#: An airborne time in hours (a number, or a string such as ``"24 min"``); 0 keeps a UAV grounded.
CapHours = Annotated[Hours, Field(ge=0)]

#: Tolerance when turning a cap in hours into whole coarse steps (``0.3 / 0.1`` is 2.999…).
_EPS = 1e-9


class CapTable(PerUav[CapHours]):
    """Airtime caps by UAV type and id (a named subclass keeps the schema's ``$defs`` readable)."""


class AirtimeCapConfig(Section):
    """Cap on the total airborne time of each UAV (an extension, not in the paper)."""

    max_hours: CapHours | CapTable
    """Most hours a UAV may be airborne in total, counted in whole coarse steps ``Δt``: one value
    for every UAV, or ``{default, types, uavs}``; a UAV that no entry matches is not capped."""


def cap_of(cfg: AirtimeCapConfig, uav_id: str, type_name: str) -> float | None:
    """The cap of one UAV in hours, or ``None`` when a per-UAV table leaves it uncapped."""
    value = per_uav(cfg.max_hours, uav_id, type_name, None)
    return None if value is None else float(value)


def max_steps(cap: float, grid: TimeGrid) -> int:
    """The number of airborne coarse steps a cap of ``cap`` hours allows."""
    return math.floor(cap / grid.dt + _EPS)


class AirtimeCapPlugin(Plugin):
    """At most ``max_hours`` airborne per UAV: Δt · Σ_k b_u(k) ≤ max_hours_u."""

    name = "airtime_cap"
    Config = AirtimeCapConfig
    requires = ("core",)  # reads core.b; core is always active, listed to make the use explicit
    summary = "total airborne time per UAV at most max_hours (extension, not in the paper)"

    def default_config(self) -> AirtimeCapConfig:
        """Config when the plugin is active without a section (another plugin requires it).

        ``max_hours`` is required in YAML, so the base class's ``Config()`` would fail; an empty
        table caps nobody, which is the only safe meaning of "no section".
        """
        return AirtimeCapConfig(max_hours=CapTable())

    # --- check: runs at load time, before any model exists -------------------------------------
    def check(self, mission: LoadedMission, cfg: AirtimeCapConfig) -> list[Problem]:
        """Reject table entries that name no UAV type / id of the mission.

        A typo in ``uavs: {UAV-l: 1}`` would otherwise silently leave ``UAV-1`` uncapped.
        """
        out: list[Problem] = []
        if isinstance(cfg.max_hours, PerUav):
            known = {
                "types": {u.type_name for u in mission.uavs.values()},
                "uavs": set(mission.uavs),
            }
            for kind, ref in cfg.max_hours.references():
                if ref not in known[kind]:
                    out.append(
                        error(
                            (self.name, "max_hours", kind, ref),
                            f"no UAV {'type' if kind == 'types' else 'id'} {ref!r} in this mission "
                            f"(known: {', '.join(sorted(known[kind])) or 'none'})",
                        )
                    )
        dt = mission.grid.dt
        for idx, spec in enumerate(mission.spec.uavs):
            u = mission.uavs.get(spec.id)
            cap = None if u is None else cap_of(cfg, u.id, u.type_name)
            if cap is not None and 0 < cap < dt - _EPS:
                # Not an error (0 is a valid way to ground a UAV), but rarely what was meant.
                out.append(
                    warning(
                        ("uavs", idx),
                        f"airtime cap {cap:g} h of {spec.id} is shorter than one time step "
                        f"(Δt = {dt:g} h): it cannot fly at all",
                    )
                )
        return out

    # --- derive: parameters for `uavdsl derive`, before any variable ---------------------------
    def derive(self, ctx: BuildContext, cfg: AirtimeCapConfig) -> None:
        """Record each UAV's cap so ``uavdsl derive`` shows it next to the core's parameters."""
        for uid, values in self.derived(ctx, cfg).items():
            ctx.record(self.name, uid, **values)

    def derived(self, ctx: BuildContext, cfg: AirtimeCapConfig) -> dict[str, dict[str, Any]]:
        """Per UAV: the cap in hours and the whole airborne steps it allows (``None``: uncapped)."""
        out: dict[str, dict[str, Any]] = {}
        for uid, u in ctx.uavs.items():
            cap = cap_of(cfg, uid, u.type_name)
            out[uid] = {
                "max_hours": cap,
                "max_airborne_steps": None if cap is None else max_steps(cap, ctx.grid),
            }
        return out

    # --- the constraint family -----------------------------------------------------------------
    @family(EQUATION)
    def cap(self, ctx: BuildContext, m: Any, cfg: AirtimeCapConfig) -> None:
        """Δt · Σ_k b_u(k) ≤ max_hours_u: each UAV's total airborne time stays within its cap."""
        core, grid = ctx.core, ctx.grid
        caps: dict[str, float] = {}
        for uid, u in ctx.uavs.items():
            cap = cap_of(cfg, uid, u.type_name)
            # The core fixes b to 0 where a UAV cannot fly (first / last step on the ground); a
            # row whose cap covers every other step could never bind and is left out.
            flyable = sum(
                1 for k in grid.K if not (core.b[uid, k].fixed and not core.b[uid, k].value)
            )
            if cap is not None and max_steps(cap, grid) < flyable:
                caps[uid] = cap

        def rule(_m: Any, u: str) -> Any:
            return grid.dt * sum(core.b[u, k] for k in grid.K) <= caps[u]

        m.cap = pyo.Constraint(
            list(caps), rule=rule, doc=f"{EQUATION} total airborne time at most max_hours"
        )

    # --- output ------------------------------------------------------------------------------
    def series(
        self, ctx: BuildContext, block: Any, cfg: AirtimeCapConfig
    ) -> dict[str, dict[str, list[Any]]]:
        """``airborne_hours``: airborne time flown up to each coarse step (compare with the cap)."""
        core, grid = ctx.core, ctx.grid
        out: dict[str, dict[str, list[Any]]] = {}
        for uid in ctx.uavs:
            total, hours = 0, []
            for k in grid.K:
                total += round(pyo.value(core.b[uid, k], exception=False) or 0.0)
                hours.append(round(total * grid.dt, 9))
            out[uid] = {"airborne_hours": hours}
        return out

    # --- verification --------------------------------------------------------------------------
    def verify(self, vctx: VerifyContext, cfg: AirtimeCapConfig) -> list[Violation]:
        """The airborne time of the plan (whole coarse steps) within each UAV's cap."""
        out = []
        for uid, u in vctx.uavs.items():
            cap = cap_of(cfg, uid, u.params.type_name)
            if cap is None:
                continue
            vctx.count("airtime_cap")
            hours = len(u.airborne_steps()) * vctx.grid.dt
            if hours > cap + 1e-9:
                msg = f"airborne {hours:g} h > cap {cap:g} h"
                out.append(vctx.violation("airtime_cap", uid, None, msg, hours - cap))
        return out
