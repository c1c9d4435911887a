"""``wind`` for ``uavdsl verify``: the drift ``w̃_u(t)`` recomputed from the mission.

The zone a UAV is in is decided by its true positions, as the corrected (2.30)–(2.32) decide it:
on coarse step k it takes zone p's wind when every fine point of k lies inside p, none when
one face keeps every fine point out. Only on a face (both hold) may the solution's own zone
flag choose; a step that is neither (partly inside) cannot come out of the model and is a
violation. The blend is that of (12) and (2.34) with the next step's wind only while airborne
(``grounded_calm``), the uniform wind is gated by ``b_u(⟦t⟧)``.
"""

from __future__ import annotations

from dataclasses import dataclass

from uavdsl.plugin import (
    SERIES_TOL,
    ZONE_TOL,
    HalfSpace3,
    ReplayUav,
    VerifyContext,
    Violation,
    fmt_v,
    signed_depth,
)
from uavdsl_plugins.wind.plugin import (
    Vec,
    WindConfig,
    _blend,
    _zone_shapes,
    band_winds,
    wind_series,
)


@dataclass
class _Zones:
    """Per UAV and zone the recomputed flag per coarse step, and what was wrong with the
    solution's flags (computed by ``replay`` for the drift, again by ``verify`` to report)."""

    flags: dict[str, dict[str, list[bool]]]
    violations: list[Violation]


def replay(ctx: VerifyContext, cfg: WindConfig) -> None:
    """Add ``w̃_u(t)`` to the drift slot; remember the zone findings for :func:`verify`."""
    g = ctx.grid
    uniform = wind_series(cfg.uniform, g) if cfg.uniform is not None else None
    zone_wind = {z.id: wind_series(z.wind, g) for z in cfg.zones}
    zones = _zone_flags(ctx, cfg, count=False)
    for uid, u in ctx.uavs.items():
        bands = band_winds(cfg, u.params, g)
        for t in g.T_f_minus:
            k, mu = g.coarse(t), g.mu(t)
            if not u.airborne(k):
                continue
            wx, wy = _blend(uniform, k, mu) if uniform is not None else (0.0, 0.0)
            for kk, weight in ((k, 1 - mu), (k + 1, mu)):
                if weight <= 0 or not u.airborne(kk):
                    continue
                band = u.bands[kk]
                series: list[list[Vec] | None] = [bands[band[0]] if band is not None else None]
                series += [zone_wind[p] for p in zone_wind if zones.flags[uid][p][kk]]
                for s in series:
                    if s is not None:
                        wx += weight * s[kk][0]
                        wy += weight * s[kk][1]
            ctx.add_drift(uid, t, wx, wy)


def verify(ctx: VerifyContext, cfg: WindConfig) -> list[Violation]:
    """Zone flags against the true positions; the solution's drift series against the
    recomputed drift (an edited series fails even if the motion was not touched)."""
    out = list(_zone_flags(ctx, cfg, count=True).violations)
    for u in ctx.uavs.values():
        out += _check_reported_drift(ctx, u)
    return out


def _check_reported_drift(ctx: VerifyContext, u: ReplayUav) -> list[Violation]:
    g, out = ctx.grid, list[Violation]()
    series = [u.traj.series.get("wind.drift_x"), u.traj.series.get("wind.drift_y")]
    if series[0] is None and series[1] is None:
        ctx.skip("wind_drift", "the solution reports no drift series")
        return out
    drift = ctx.drift[u.id]
    for t in range(g.n_fine):
        ctx.count("wind_drift")
        for axis, values in enumerate(series):
            reported = _number(values, t)
            if reported is None:
                continue
            if abs(reported - drift[t][axis]) > SERIES_TOL:
                out.append(
                    ctx.violation(
                        "wind_drift",
                        u.id,
                        t,
                        f"reported drift_{'xy'[axis]} {fmt_v(reported)} km/h, the wind gives "
                        f"{fmt_v(drift[t][axis])} km/h",
                        abs(reported - drift[t][axis]),
                    )
                )
    return out


def _number(values: list[object] | None, t: int) -> float | None:
    if values is None or t >= len(values):
        return None
    v = values[t]
    return float(v) if isinstance(v, int | float) and not isinstance(v, bool) else None


def _zone_flags(ctx: VerifyContext, cfg: WindConfig, count: bool) -> _Zones:
    g = ctx.grid
    shapes = _zone_shapes(cfg, g)
    flags: dict[str, dict[str, list[bool]]] = {}
    out: list[Violation] = []
    for uid, u in ctx.uavs.items():
        flags[uid] = {}
        taken = [False] * (g.steps + 1)
        for zone in cfg.zones:
            claimed = u.traj.series.get(f"wind.zone_{zone.id}")
            row: list[bool] = []
            for k in g.K:
                if count:
                    ctx.count("wind_zones")
                flag, problem = _decide(u, g.fine_in(k), shapes[zone.id][k], claimed, k)
                if problem:
                    out.append(
                        ctx.violation(
                            "wind_zones", uid, g.fine_of(k), f"zone {zone.id}: {problem}", 1.0
                        )
                    )
                if flag and not u.airborne(k):
                    flag = False
                if flag and taken[k]:
                    out.append(
                        ctx.violation(
                            "wind_zones",
                            uid,
                            g.fine_of(k),
                            f"in zone {zone.id} and another one",
                            1.0,
                        )
                    )
                taken[k] = taken[k] or flag
                row.append(flag)
            flags[uid][zone.id] = row
    return _Zones(flags, out)


def _decide(
    u: ReplayUav,
    points: range,
    hs: list[HalfSpace3] | None,
    claimed: list[object] | None,
    k: int,
) -> tuple[bool, str]:
    """The zone flag of one (UAV, zone, step) and what is wrong with the claimed one."""
    said = None if claimed is None or k >= len(claimed) else claimed[k]
    said_in = None if said is None else bool(said)
    if hs is None or not u.airborne(k):
        return False, (
            "flagged inside while the zone is absent or the UAV on the ground" if said_in else ""
        )
    pos = [u.position(t) for t in points]
    inside = all(signed_depth(hs, p) <= ZONE_TOL for p in pos)
    outside = any(
        all(sum(n[a] * p[a] for a in range(3)) >= o - ZONE_TOL for p in pos) for n, o in hs
    )
    if inside and outside:  # on a face: the model may choose either
        return (said_in if said_in is not None else True), ""
    if inside:
        return True, (
            "inside at every fine point but flagged outside (no wind taken)"
            if said_in is False
            else ""
        )
    if outside:
        depth = min(signed_depth(hs, p) for p in pos)
        return False, (f"flagged inside but {fmt_v(depth)} km outside" if said_in else "")
    return (
        bool(said_in),
        "partly inside on one coarse step (the model puts every fine point of a step inside a "
        "zone or outside one face)",
    )
