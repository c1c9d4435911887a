"""``collision`` check for ``uavdsl verify``: (2.17)–(2.18) at every fine point."""

from __future__ import annotations

from uavdsl.plugin import VerifyContext, Violation, fmt_pt
from uavdsl_plugins.collision.plugin import CollisionConfig, pair_list

#: Safety box (2.17): an axis counts as separated when ``|Δ| ≥ ε_axis − COLLISION_TOL`` (km).
COLLISION_TOL = 1e-6


def verify(ctx: VerifyContext, cfg: CollisionConfig) -> list[Violation]:
    """Every pair the section names keeps the safety box at every fine point where both are
    airborne: on at least one axis the true coordinate difference is at least ``ε_axis``.
    Between fine points nothing is checked (the plugin does not enforce it either)."""
    eps = [float(e) for e in cfg.safety]
    g, out = ctx.grid, []
    for a, b in pair_list(cfg, [u.id for u in ctx.mission.spec.uavs]):
        if a not in ctx.uavs or b not in ctx.uavs:
            continue  # reported by `format`
        ua, ub = ctx.uavs[a], ctx.uavs[b]
        for t in range(g.n_fine + 1):
            k = g.coarse(t)
            if not (ua.airborne(k) and ub.airborne(k)):
                continue
            ctx.count("collision")
            gap = [abs(pa - pb) for pa, pb in zip(ua.position(t), ub.position(t), strict=True)]
            if any(gap[i] >= eps[i] - COLLISION_TOL for i in range(3)):
                continue
            msg = f"{b} within the safety box: |Δ| = {fmt_pt(gap)} km, ε = {fmt_pt(eps)} km"
            out.append(
                ctx.violation("collision", a, t, msg, min(eps[i] - gap[i] for i in range(3)))
            )
    return out
