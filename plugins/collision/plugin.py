"""Plugin ``collision``: safety distances between UAVs while both are airborne, (2.17)–(2.18).

Two UAVs ``u < u'`` (in mission order) are *separated* at a fine point when, on at least one
axis ``a``, ``|r^a_u(t) − r^a_{u'}(t)| ≥ ε^a``: the relative position ``Δ = r_u − r_{u'}`` lies
outside the paper's safety box ``{|Δ_a| < ε^a}`` — the shared disjunction
:class:`uavdsl.assembly.outside.OutsideOneFace` with the box's six faces. The paper's binaries
``ē, e̲`` of (2.17) are 1 when a side is *relaxed*; this plugin uses their complements, which
read better and give the same LP relaxation:

* ``apart[u,u',k,"x+"] = 1 − ē^x_{u,u'}(k)``: ``r^x_u(t) − r^x_{u'}(t) ≥ ε^x`` for the fine ``t``
  with ``⟦t⟧ = k``; ``apart[u,u',k,"x-"] = 1 − e̲^x_{u,u'}(k)``: ``r^x_{u'}(t) − r^x_u(t) ≥ ε^x``
  (rows ``safety[u,u',k,face,t]``, (2.17)); likewise for y and z;
* (2.18) ``Σ e̲ + Σ ē ≤ 7 − b_u(k) − b_{u'}(k)`` becomes ``Σ apart ≥ b_u(k) + b_{u'}(k) − 1``
  (row ``separated[u,u',k]``): one face must hold when both are airborne, none when either is on
  the ground.

Big-M per row from the two reach boxes at ``t``: the relative position lies in ``[lo_u − hi_{u'},
hi_u − lo_{u'}]``, so ``x+`` gets ``M = ε^x − (lo^x_u − hi^x_{u'})`` and ``x-`` ``M = ε^x + hi^x_u −
lo^x_{u'}`` — the least ``M`` that makes the row vacuous anywhere in the boxes.

Index pruning: only coarse steps on which both UAVs may be airborne (the core's flyable steps);
fine points whose boxes are already ``ε`` apart on some axis get no rows; a (pair, step) whose
fine points are all apart gets no binaries at all; a face that cannot hold at some remaining fine
point gets no binary. With no usable face left the row reads ``b_u(k) + b_{u'}(k) ≤ 1``.
Dropping the rows of already-separated points admits slightly more than the paper's formulation
(the face is only held where the boxes do not decide), but every admitted trajectory still keeps
the safety box at every fine point.

**Between samples** (like ``inter_sample`` of ``airspaces``, but not enforced): separation holds
at the fine points only. Per fine step the relative position moves by at most
``D = Δt_f (v̄_u + v̄_{u'})`` (per horizontal axis), so it can jump across the whole box — two UAVs
passing through each other — only if ``D > 2 max(ε^x, ε^y)``; ``check`` warns then, the paper's
condition (15) for two equal UAVs. Even below that bound the box may be clipped between samples,
by at most ``D/2`` (recorded as ``inter_sample_depth_bound_km``): the intermediate position is
within ``D/2`` of a sample, which is outside the box.

Components: ``collision.apart`` (binaries), ``collision.safety`` (2.17), ``collision.separated``
(2.18).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from itertools import combinations
from typing import Annotated, Any

from pydantic import Field

from uavdsl.plugin import (
    Box,
    BuildContext,
    HeldPoint,
    Identifier,
    Km,
    LoadedMission,
    ModelSize,
    OutsideOneFace,
    Plugin,
    Problem,
    Section,
    VerifyContext,
    Violation,
    error,
    family,
    warning,
)
from uavdsl_plugins.collision.size import collision_size

#: ICAO radar separation minimum, 5 NM = 9.26 km horizontally (the paper's Sect. 4 value), and
#: ICAO's 1000 ft = 0.3048 km vertical separation minimum (reduced vertical separation, RVSM).
DEFAULT_SAFETY_KM = (9.26, 9.26, 0.3048)
AXES = ("x", "y", "z")

PositiveKm = Annotated[Km, Field(gt=0)]


class CollisionConfig(Section):
    """Safety distances between UAVs while both are airborne, (2.17)–(2.18)."""

    safety: tuple[PositiveKm, PositiveKm, PositiveKm] = DEFAULT_SAFETY_KM
    """Safety box ``[ε^x, ε^y, ε^z]`` (km): two airborne UAVs are apart on at least one axis by
    this much. Default: ICAO radar minimum 9.26 km (5 NM) horizontally, 0.3048 km (1000 ft)
    vertically."""
    pairs: list[tuple[Identifier, Identifier]] | None = None
    """Pairs ``[uid, uid]`` that must keep the safety box (default: every pair of UAVs)."""


def pair_list(cfg: CollisionConfig, order: list[str]) -> list[tuple[str, str]]:
    """The pairs to separate, each in mission order, without repeats (ids assumed valid)."""
    if cfg.pairs is None:
        return list(combinations(order, 2))
    rank = {u: i for i, u in enumerate(order)}
    out = {tuple(sorted(p, key=rank.__getitem__)) for p in cfg.pairs if p[0] != p[1]}
    return sorted(((a, b) for a, b in out), key=lambda p: (rank[p[0]], rank[p[1]]))


#: The faces of the safety box around the other UAV, as half-spaces of the relative position
#: ``Δ = r_u − r_{u'}`` (``±Δ_a ≤ ε_a`` inside) and their labels: ``x+`` is "u at least ε^x east of
#: u'" (the paper's ``1 − ē^x``), ``x-`` "at least ε^x west" (``1 − e̲^x``).
FACES = tuple((axis, sign) for axis in AXES for sign in ("+", "-"))


def safety_box(eps: tuple[float, float, float]) -> list[tuple[tuple[float, float, float], float]]:
    """The safety box ``{Δ : |Δ_a| ≤ ε_a}`` as half-spaces in the order of :data:`FACES`."""
    out = []
    for axis, sign in FACES:
        a = AXES.index(axis)
        n = [0.0, 0.0, 0.0]
        n[a] = 1.0 if sign == "+" else -1.0
        out.append(((n[0], n[1], n[2]), eps[a]))
    return out


def relative_box(bu: Box, bv: Box) -> Box:
    """A box holding ``r_u − r_{u'}`` when ``r_u ∈ bu`` and ``r_{u'} ∈ bv``."""
    (ulo, uhi), (vlo, vhi) = bu, bv
    lo = (ulo[0] - vhi[0], ulo[1] - vhi[1], ulo[2] - vhi[2])
    hi = (uhi[0] - vlo[0], uhi[1] - vlo[1], uhi[2] - vlo[2])
    return (lo, hi)


@dataclass
class CollisionState:
    """What ``declare`` prepared for the families (``ctx.state_of``)."""

    plan: OutsideOneFace = field(default_factory=lambda: OutsideOneFace(drop_outside_points=True))
    """(2.17)–(2.18) as the shared disjunction: per pair and coarse step both may fly, the
    relative position outside one face of the safety box at the fine points."""


class CollisionPlugin(Plugin):
    """Pairwise collision avoidance (2.17)–(2.18)."""

    name = "collision"
    Config = CollisionConfig
    summary = "pairwise safety distances while both UAVs are airborne, (2.17)-(2.18)"

    def check(self, mission: LoadedMission, cfg: CollisionConfig) -> list[Problem]:
        out: list[Problem] = []
        ids = [u.id for u in mission.spec.uavs]
        seen: set[frozenset[str]] = set()
        for i, (a, b) in enumerate(cfg.pairs or []):
            path = ("collision", "pairs", i)
            bad = [(j, x) for j, x in enumerate((a, b)) if x not in ids]
            for j, x in bad:
                out.append(error((*path, j), f"unknown UAV {x!r}"))
            if a == b:
                out.append(error(path, f"a pair needs two different UAVs, got {a!r} twice"))
            elif not bad and frozenset((a, b)) in seen:
                out.append(warning(path, f"pair {a}/{b} is listed twice"))
            seen.add(frozenset((a, b)))
        if any(p.is_error for p in out):
            return out
        out += _close_endpoints(mission, cfg)
        fast = _passing_pairs(mission, cfg)
        if fast is not None:
            n, worst, u, v, limit = fast
            need = limit / (worst / mission.grid.dt_fine)
            out.append(
                warning(
                    ("time",),
                    f"{n} pair(s) can pass through each other between fine points: e.g. "
                    f"{u}/{v} move up to Δt_f(v̄+v̄') = {worst:.4g} km apart per "
                    f"fine step > 2·max(εx, εy) = {limit:.4g} km (the paper's condition (15)); "
                    f"separation is enforced at fine points only — use Δt_f ≤ {need:.4g} h",
                )
            )
        return out

    def size(self, mission: LoadedMission, cfg: CollisionConfig) -> ModelSize:
        """(2.17)–(2.18) per pair of UAVs."""
        return collision_size(mission, cfg)

    def derive(self, ctx: BuildContext, cfg: CollisionConfig) -> None:
        """Publish the pairs kept apart (``ctx.separated``) for starting solutions."""
        ctx.separated = pair_list(cfg, list(ctx.uavs))

    def declare(self, ctx: BuildContext, block: Any, cfg: CollisionConfig) -> None:
        """One disjunction per pair and coarse step both may fly: the relative position outside
        the safety box by one face, at every fine point of the step whose boxes overlap."""
        eps = (float(cfg.safety[0]), float(cfg.safety[1]), float(cfg.safety[2]))
        plan = ctx.state_of(self.name, CollisionState).plan
        flyable = ctx.index.flyable
        grid, dt = ctx.grid, ctx.grid.dt_fine
        box = safety_box(eps)
        labels = [f"{axis}{sign}" for axis, sign in FACES]
        for u, v in pair_list(cfg, list(ctx.uavs)):
            for k in sorted(flyable[u] & flyable[v]):
                points = [
                    HeldPoint(t, relative_box(ctx.reach[u][t], ctx.reach[v][t]))
                    for t in grid.fine_in(k)
                ]
                plan.add((u, v, k), box, points, labels)
            n_bin = sum(1 for key in plan.binary_index() if key[:2] == (u, v))
            rows = [m for key, m in plan.big_m().items() if key[:2] == (u, v)]
            gu, gv = ctx.envelopes[u].max_ground_speed, ctx.envelopes[v].max_ground_speed
            values = {
                "binaries": n_bin,
                "rows_2_17": len(rows),
                "max_big_m_km": max(rows, default=0.0),
                "fine_step_relative_km (dt_f(v+v'))": dt * (gu + gv),
                "inter_sample_depth_bound_km": dt * (gu + gv) / 2,
            }
            for me, other in ((u, v), (v, u)):
                ctx.record(self.name, me, safety_km=list(eps))
                ctx.record(self.name, me, **{f"{other}: {k}": x for k, x in values.items()})
        plan.declare(block, "apart", "(2.17) 1 - ē / 1 - e̲: u at least ε from u' on this face")

    @family("(2.17)")
    def safety(self, ctx: BuildContext, m: Any, cfg: CollisionConfig) -> None:
        """±(r_u − r_u')_a ≥ ε_a − M(1 − apart) at the fine points: the chosen face holds."""
        core = ctx.core

        def relative(key: tuple[Any, ...], t: Any) -> tuple[Any, Any, Any]:
            u, v = key[0], key[1]
            return (
                core.x[u, t] - core.x[v, t],
                core.y[u, t] - core.y[v, t],
                core.z[u, t] - core.z[v, t],
            )

        plan = ctx.state_of(self.name, CollisionState).plan
        plan.build_rows(
            m, "safety", m.apart, relative, "(2.17) u at least ε from u' beyond the chosen face"
        )

    @family("(2.18)")
    def separated(self, ctx: BuildContext, m: Any, cfg: CollisionConfig) -> None:
        """Σ apart ≥ b_u(k) + b_u'(k) − 1: one face holds while both are airborne."""
        core = ctx.core
        plan = ctx.state_of(self.name, CollisionState).plan
        plan.build_cover(
            m,
            "separated",
            m.apart,
            lambda key: core.b[key[0], key[2]] + core.b[key[1], key[2]] - 1,
            "(2.18) separated on one side while both are airborne",
        )

    # --- verification ------------------------------------------------------------------------
    def verify(self, vctx: VerifyContext, cfg: CollisionConfig) -> list[Violation]:
        from uavdsl_plugins.collision import verify as checks

        return checks.verify(vctx, cfg)


#: Problems of one kind that :func:`_close_endpoints` spells out before it sums up the rest.
SHOWN_PAIRS = 5


@dataclass
class ClosePairs:
    """Pairs ``i < j`` of points inside each other's safety box, by whether both are airborne:
    how many, and the first :data:`SHOWN_PAIRS` of each in mission order."""

    counts: dict[bool, int] = field(default_factory=lambda: {True: 0, False: 0})
    first: dict[bool, list[tuple[int, int]]] = field(default_factory=lambda: {True: [], False: []})

    def add(self, i: int, j: int, airborne: bool) -> None:
        self.counts[airborne] += 1
        if len(self.first[airborne]) < SHOWN_PAIRS:
            self.first[airborne].append((i, j))


def close_pairs(
    points: Sequence[tuple[float, float, float]],
    eps: tuple[float, float, float],
    pairs: Sequence[tuple[int, int]] | None = None,
) -> ClosePairs:
    """The pairs of ``points`` (all pairs, or the index ``pairs`` given) strictly inside each
    other's safety box ``eps``. All pairs are swept along x (a sorted window per point, the
    rest compared with numpy): a fleet of 3000 UAVs at one spot takes milliseconds, where a
    loop over its 4.5 million pairs took seconds."""
    import numpy as np

    found = ClosePairs()
    if pairs is not None:
        for i, j in pairs:
            p, q = points[i], points[j]
            if all(abs(p[a] - q[a]) < eps[a] for a in range(3)):
                found.add(i, j, p[2] > 0 and q[2] > 0)
        return found
    xyz = np.asarray(points, dtype=float).reshape(-1, 3)
    order = np.argsort(xyz[:, 0], kind="stable")
    xs = xyz[order, 0]
    for i in range(len(xyz)):
        lo = int(np.searchsorted(xs, xyz[i, 0] - eps[0], side="right"))
        hi = int(np.searchsorted(xs, xyz[i, 0] + eps[0], side="left"))
        js = order[lo:hi]
        js = js[js > i]
        if not len(js):
            continue
        near = (np.abs(xyz[js, 1] - xyz[i, 1]) < eps[1]) & (np.abs(xyz[js, 2] - xyz[i, 2]) < eps[2])
        near &= np.abs(xyz[js, 0] - xyz[i, 0]) < eps[0]
        js = np.sort(js[near])
        if not len(js):
            continue
        both = xyz[js, 2] > 0 if xyz[i, 2] > 0 else np.zeros(len(js), dtype=bool)
        for airborne in (True, False):
            chosen = js[both] if airborne else js[~both]
            room = SHOWN_PAIRS - len(found.first[airborne])
            found.first[airborne] += [(i, int(j)) for j in chosen[:room]]
            found.counts[airborne] += len(chosen)
    return found


def _close_endpoints(mission: LoadedMission, cfg: CollisionConfig) -> list[Problem]:
    """Pairs that start (or end) inside each other's safety box: an error when both are in the
    air there (the mission is infeasible), a warning on the ground; after
    :data:`SHOWN_PAIRS` of a kind, one problem sums up the rest."""
    eps = (float(cfg.safety[0]), float(cfg.safety[1]), float(cfg.safety[2]))
    specs = mission.spec.uavs
    ids = [u.id for u in specs]
    rank = {u: i for i, u in enumerate(ids)}
    chosen = None if cfg.pairs is None else [(rank[a], rank[b]) for a, b in pair_list(cfg, ids)]
    out: list[Problem] = []
    for key in ("start", "end"):
        found = close_pairs([getattr(mission.uavs[i], key) for i in ids], eps, chosen)
        for airborne in (True, False):
            for i, j in found.first[airborne]:
                u, v = ids[i], ids[j]
                where = key if specs[j].end is not None else "start"
                if airborne:
                    msg = (
                        f"{u} and {v} {key} within the safety box {_fmt(eps)} km, both in the "
                        "air: the mission is infeasible"
                    )
                    out.append(error(("uavs", j, where), msg))
                else:
                    msg = (
                        f"{u} and {v} {key} within the safety box {_fmt(eps)} km; allowed on the "
                        "ground (separation binds only while both are airborne, (2.18)), but they "
                        "cannot be in the air there together: one waits until the other is ε away"
                    )
                    out.append(warning(("uavs", j, where), msg))
            rest = found.counts[airborne] - len(found.first[airborne])
            if rest > 0:
                what = "in the air" if airborne else "on the ground"
                msg = f"… and {rest} more pair(s) {key} within the safety box {what}"
                out.append((error if airborne else warning)(("collision",), msg))
    return out


def _passing_pairs(
    mission: LoadedMission, cfg: CollisionConfig
) -> tuple[int, float, str, str, float] | None:
    """Condition (15): how many pairs move more than ``2 max(εx, εy)`` relative to each other
    per fine step, the largest such move and its pair, and the bound; ``None`` if no pair does.
    Counted from the sorted top speeds, without listing every pair of a large fleet."""
    dt = mission.grid.dt_fine
    limit = 2 * max(float(cfg.safety[0]), float(cfg.safety[1]))
    ids = [u.id for u in mission.spec.uavs]
    speed = {u: mission.uavs[u].max_speed for u in ids}
    if cfg.pairs is not None:
        moves = [(dt * (speed[u] + speed[v]), u, v) for u, v in pair_list(cfg, ids)]
        over = [m for m in moves if m[0] > limit]
        if not over:
            return None
        top, u, v = max(over, key=lambda m: m[0])
        return len(over), top, u, v, limit
    if len(ids) < 2:
        return None
    ranked = sorted(ids, key=lambda u: -speed[u])
    a, b = sorted(ranked[:2], key=ids.index)
    worst = dt * (speed[a] + speed[b])
    if worst <= limit:
        return None
    values = sorted(speed[u] for u in ids)
    n, lo = 0, 0
    for hi in range(len(values) - 1, 0, -1):  # pairs (lo', hi) with lo' < hi and a fast sum
        while lo < hi and dt * (values[lo] + values[hi]) <= limit:
            lo += 1
        if lo >= hi:
            break
        n += hi - lo
    return n, worst, a, b, limit


def _fmt(p: tuple[float, ...]) -> str:
    return "[" + ", ".join(f"{c:g}" for c in p) + "]"
