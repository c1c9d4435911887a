"""``airspaces`` checks for ``uavdsl verify``: the points, the chords and the flown arcs.

Reported separately: ``airspaces`` (a fine point inside), ``airspace_margin`` (inside the
buffer), ``airspace_segments`` (the chord between two fine points through it) and
``airspace_arcs`` (the flown parabola through it, replayed from position, airspeed, the
recomputed wind and the acceleration). Fine point ``t`` and the path to ``t+1`` are held to the
shape of coarse step ``⌊t⌋``, as in the model. Chords and arcs are checked with
``inter_sample: false`` too: the paper's formulation does not keep them out, and the verifier
says so.
"""

from __future__ import annotations

from uavdsl.plugin import (
    DISTANCE_TOL,
    HalfSpace3,
    ReplayUav,
    VerifyContext,
    Violation,
    arc_depth,
    arc_interior,
    fmt_pt,
    fmt_v,
    halfspaces_per_step,
    segment_depth,
    segment_interior,
    signed_depth,
)
from uavdsl_plugins.airspaces.plugin import AirspacesConfig, margin_for

Steps = list[list[HalfSpace3] | None]


def verify(ctx: VerifyContext, cfg: AirspacesConfig) -> list[Violation]:
    g = ctx.grid
    zones = [(q.id, halfspaces_per_step(q, g)) for q in cfg.zones]
    note = "" if cfg.inter_sample else " (inter_sample is off: the model holds the samples only)"
    out: list[Violation] = []
    for u in ctx.uavs.values():
        pad = float(margin_for(cfg, u.params.max_acceleration, g.dt_fine))
        if pad <= 0:
            ctx.skip("airspace_margin", "no margin configured")
        for qid, steps in zones:
            out += _points(ctx, u, qid, steps, pad)
            out += _paths(ctx, u, qid, steps, note)
    return out


def _points(
    ctx: VerifyContext, u: ReplayUav, qid: str, steps: Steps, pad: float
) -> list[Violation]:
    out = []
    for t in range(ctx.grid.n_fine + 1):
        hs = steps[ctx.grid.coarse(t)]
        if hs is None:
            continue
        ctx.count("airspaces")
        pos = u.position(t)
        depth = signed_depth(hs, pos)
        if depth < -DISTANCE_TOL:
            msg = f"position {fmt_pt(pos)} lies {fmt_v(-depth)} km inside airspace {qid}"
            out.append(ctx.violation("airspaces", u.id, t, msg, -depth))
        elif pad > 0:
            ctx.count("airspace_margin")
            if depth < pad - DISTANCE_TOL:
                msg = (
                    f"position {fmt_pt(pos)} is {fmt_v(depth)} km from airspace {qid}, within "
                    f"its margin {fmt_v(pad)} km"
                )
                out.append(ctx.violation("airspace_margin", u.id, t, msg, pad - depth))
    return out


def control_point(ctx: VerifyContext, u: ReplayUav, t: int) -> tuple[float, float, float]:
    """The middle control point of the flown arc from fine point t to t+1: ``r_t + (v_t +
    w̃_t) Δt_f/2`` horizontally (the replayed wind), the altitude midpoint vertically."""
    tr, half = u.traj, ctx.grid.dt_fine / 2
    wx, wy = ctx.drift[u.id][t]
    return (
        tr.x[t] + half * (tr.vx[t] + wx),
        tr.y[t] + half * (tr.vy[t] + wy),
        (tr.z[t] + tr.z[t + 1]) / 2,
    )


def _paths(ctx: VerifyContext, u: ReplayUav, qid: str, steps: Steps, note: str) -> list[Violation]:
    g, out = ctx.grid, []
    for t in range(g.n_fine):
        hs = steps[g.coarse(t)]
        if hs is None:
            continue
        p0, p2 = u.position(t), u.position(t + 1)
        ctx.count("airspace_segments")
        if segment_interior(hs, p0, p2, shrink=DISTANCE_TOL) is not None:
            depth = -segment_depth(hs, p0, p2)
            msg = (
                f"straight segment to t={g.time(t + 1):.3f} h passes {fmt_v(depth)} km deep "
                f"through airspace {qid}{note}"
            )
            out.append(ctx.violation("airspace_segments", u.id, t, msg, depth))
        ctx.count("airspace_arcs")
        p1 = control_point(ctx, u, t)
        inside = arc_interior(hs, p0, p1, p2, shrink=DISTANCE_TOL)
        if inside is not None:
            depth = arc_depth(hs, p0, p1, p2, inside)
            msg = (
                f"the flown arc to t={g.time(t + 1):.3f} h cuts {fmt_v(depth)} km into "
                f"airspace {qid}{note}"
            )
            out.append(ctx.violation("airspace_arcs", u.id, t, msg, depth))
    return out
