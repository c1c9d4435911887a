"""``operating_range`` check for ``uavdsl verify``: the true horizontal distance to the ground
station at every fine point, against ``ϱ_u`` (2.3) or ``ϱ^alt z + ϱ̃^init`` (2.3')."""

from __future__ import annotations

import math

from uavdsl.plugin import DISTANCE_TOL, VerifyContext, Violation, fmt_v
from uavdsl_plugins.operating_range.plugin import OperatingRangeConfig, range_at


def verify(ctx: VerifyContext, cfg: OperatingRangeConfig) -> list[Violation]:
    out = []
    for u in ctx.uavs.values():
        tr, p = u.traj, u.params
        gs = p.ground_station
        for t in range(ctx.grid.n_fine + 1):
            ctx.count("range")
            rho = float(range_at(cfg, p.id, p.type_name, tr.z[t]))
            d = math.hypot(tr.x[t] - gs[0], tr.y[t] - gs[1])
            if d > rho + DISTANCE_TOL:
                at = f" at altitude {fmt_v(tr.z[t])} km" if cfg.mode == "altitude" else ""
                msg = f"{fmt_v(d)} km from the ground station > range {fmt_v(rho)} km{at}"
                out.append(ctx.violation("range", u.id, t, msg, d - rho))
    return out
