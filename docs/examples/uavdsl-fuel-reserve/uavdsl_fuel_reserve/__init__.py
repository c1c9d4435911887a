"""uavdsl plugin ``fuel_reserve``: land with at least a share of the tank left.

Not part of Schmidt & Fügenschuh (2023), where a UAV may land with an empty tank (its empty
mass includes "a small reserve"). Operators plan with a reserve on top — 10 % is common — so the
plugin adds, per UAV ``u``,

    g_u(N) ≥ share · F_u            (extension, not in the paper)

on the fuel ``core.fuel[u, N]`` at the last fine step: after landing the fuel stays constant
((2.20) burns nothing on the ground), so this is the fuel at touchdown.

YAML::

    fuel_reserve: {share: 0.1}

The whole lifecycle in a few lines: one family, ``verify`` (the plan's last fuel against the
reserve, recomputed from the mission's tank size), ``draw`` (the reserve on the fuel panel).
"""

from __future__ import annotations

from typing import Any

import pyomo.environ as pyo
from pydantic import Field

from uavdsl.plugin import (
    BuildContext,
    LoadedMission,
    Plugin,
    Section,
    VerifyContext,
    Views,
    Violation,
    family,
)

__all__ = ["FuelReservePlugin", "ReserveConfig"]
__version__ = "0.1.0"

EQUATION = "extension (not in the paper)"


class ReserveConfig(Section):
    """Land with at least ``share`` of the tank left."""

    share: float = Field(default=0.1, ge=0, lt=1)
    """Share of the tank ``F_u`` left at the end of the mission."""


class FuelReservePlugin(Plugin):
    """Every UAV ends the mission with ``share · F_u`` kg of fuel or more."""

    name = "fuel_reserve"
    Config = ReserveConfig
    summary = "land with at least a share of the tank left"

    @family(EQUATION)
    def reserve(self, ctx: BuildContext, m: Any, cfg: ReserveConfig) -> None:
        """g_u(N) ≥ share · F_u: the fuel at the end (after landing it stays constant)."""
        core, n = ctx.core, ctx.grid.n_fine
        m.reserve = pyo.Constraint(
            list(ctx.uavs),
            rule=lambda _m, u: core.fuel[u, n] >= cfg.share * ctx.uavs[u].fuel_capacity,
            doc=f"{EQUATION} land with at least share * F_u",
        )

    def verify(self, vctx: VerifyContext, cfg: ReserveConfig) -> list[Violation]:
        """The plan's last fuel against the reserve of each UAV's tank."""
        out = []
        for uid, u in vctx.uavs.items():
            vctx.count("fuel_reserve")
            need = cfg.share * u.params.fuel_capacity
            left = u.traj.fuel[-1]
            if left < need - 1e-6:
                msg = f"lands with {left:.6g} kg, the reserve is {need:.6g} kg"
                out.append(vctx.violation("fuel_reserve", uid, vctx.grid.n_fine, msg, need - left))
        return out

    def draw(self, mission: LoadedMission, solution: Any, cfg: ReserveConfig, views: Views) -> None:
        """The reserve as a dotted line on the fuel panel (in % of capacity)."""
        if views.fuel is None:
            return
        views.fuel.axhline(100 * cfg.share, ls=":", lw=0.8, color="grey")
