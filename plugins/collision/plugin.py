"""Plugin ``collision``: safety distances between UAVs while both are airborne, (2.17)–(2.18).

Two UAVs ``u < u'`` (in mission order) are *separated* at a fine point when, on at least one
axis ``a``, ``|r^a_u(t) − r^a_{u'}(t)| ≥ ε^a``: the paper's safety box ``ε = (ε^x, ε^y, ε^z)``.
The paper's binaries ``ē, e̲`` of (2.17) are 1 when a side is *relaxed*; this plugin uses their
complements, which read better and give the same LP relaxation:

* ``above[u,u',a,k] = 1 − ē^a_{u,u'}(k)``: ``r^a_u(t) ≥ r^a_{u'}(t) + ε^a`` for the fine ``t``
  with ``⟦t⟧ = k`` (row ``safety_above[u,u',a,t]``, (2.17) left);
* ``below[u,u',a,k] = 1 − e̲^a_{u,u'}(k)``: ``r^a_u(t) ≤ r^a_{u'}(t) − ε^a``
  (row ``safety_below[u,u',a,t]``, (2.17) right);
* (2.18) ``Σ e̲ + Σ ē ≤ 7 − b_u(k) − b_{u'}(k)`` becomes ``Σ above + Σ below ≥ b_u(k) +
  b_{u'}(k) − 1`` (row ``separated[u,u',k]``): one side must hold when both are airborne, none
  when either is on the ground.

Big-M per row from the two reach boxes at ``t`` (lower corners ``lo``, upper ``hi``):
``above``: ``M = ε^a − (lo^a_u − hi^a_{u'})``; ``below``: ``M = ε^a + hi^a_u − lo^a_{u'}`` — the
least ``M`` that makes the row vacuous anywhere in the boxes.

Index pruning: only coarse steps on which both UAVs may be airborne (the core's flyable steps);
fine points whose boxes are already ``ε`` apart on some axis get no rows (every row there would
have ``M ≤ 0`` on that side: it can never bind); a (pair, step) whose fine points are all apart
gets no binaries at all; a side that cannot hold at some remaining fine point (``hi^a_u −
lo^a_{u'} < ε^a`` for ``above``) gets no binary. With no usable side left the row reads
``b_u(k) + b_{u'}(k) ≤ 1``. Dropping the rows of already-separated points admits slightly more
than the paper's formulation (the side is only held where the boxes do not decide), but every
admitted trajectory still keeps the safety box at every fine point.

**Between samples** (like ``inter_sample`` of ``airspaces``, but not enforced): separation holds
at the fine points only. Per fine step the relative position moves by at most
``D = Δt_f (v̄_u + v̄_{u'})`` (per horizontal axis), so it can jump across the whole box — two UAVs
passing through each other — only if ``D > 2 max(ε^x, ε^y)``; ``check`` warns then, the paper's
condition (15) for two equal UAVs. Even below that bound the box may be clipped between samples,
by at most ``D/2`` (recorded as ``inter_sample_depth_bound_km``): the intermediate position is
within ``D/2`` of a sample, which is outside the box.

Components: ``collision.above``, ``collision.below`` (binaries), ``collision.safety_above``,
``collision.safety_below`` (2.17), ``collision.separated`` (2.18).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import combinations
from typing import Annotated, Any

import pyomo.environ as pyo
from pydantic import Field

from uavdsl.assembly.context import Box, BuildContext
from uavdsl.contract.plugin import Plugin, family
from uavdsl.mission.base import Km, Section
from uavdsl.mission.loader import LoadedMission
from uavdsl.mission.model import Identifier
from uavdsl.mission.problems import Problem, error, warning
from uavdsl.verify.context import VerifyContext
from uavdsl.verify.report import Violation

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


def apart(bu: Box, bv: Box, eps: tuple[float, ...]) -> bool:
    """True when every point of box ``bu`` is ``ε`` apart from every point of ``bv`` on an axis."""
    return any(bu[0][a] - bv[1][a] >= eps[a] or bv[0][a] - bu[1][a] >= eps[a] for a in range(3))


@dataclass
class _Index:
    """What ``declare`` prepared for the families."""

    eps: tuple[float, float, float]
    groups: dict[tuple[str, str, int], list[tuple[str, str]]] = field(default_factory=dict)
    """(u, u', k) → usable sides (axis name, ``above`` | ``below``) of (2.18)."""
    rows: dict[str, dict[tuple[str, str, str, int], float]] = field(
        default_factory=lambda: {"above": {}, "below": {}}
    )
    """side → (u, u', axis, t) → big-M of the (2.17) row."""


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
        eps = cfg.safety
        uavs, dt = mission.uavs, mission.grid.dt_fine
        index = {u.id: i for i, u in enumerate(mission.spec.uavs)}
        fast: list[tuple[float, str, str]] = []
        for u, v in pair_list(cfg, ids):
            pu, pv = uavs[u], uavs[v]
            given = mission.spec.uavs[index[v]].end is not None
            for key in ("start", "end"):
                p, q = getattr(pu, key), getattr(pv, key)
                if not all(abs(p[a] - q[a]) < eps[a] for a in range(3)):
                    continue
                if p[2] > 0 and q[2] > 0:  # both airborne at t = 0 (or N): (2.18) must hold
                    msg = (
                        f"{u} and {v} {key} within the safety box {_fmt(eps)} km, both in the "
                        "air: the mission is infeasible"
                    )
                    out.append(error(("uavs", index[v], key if given else "start"), msg))
                else:
                    msg = (
                        f"{u} and {v} {key} within the safety box {_fmt(eps)} km; allowed on the "
                        "ground (separation binds only while both are airborne, (2.18)), but they "
                        "cannot be in the air there together: one waits until the other is ε away"
                    )
                    out.append(warning(("uavs", index[v], key if given else "start"), msg))
            fast.append((dt * (pu.max_speed + pv.max_speed), u, v))
        limit = 2 * max(eps[0], eps[1])
        worst = max(fast, default=None)
        if worst is not None and worst[0] > limit:
            n = sum(1 for d, _, _ in fast if d > limit)
            need = limit / (worst[0] / dt)
            out.append(
                warning(
                    ("time",),
                    f"{n} pair(s) can pass through each other between fine points: e.g. "
                    f"{worst[1]}/{worst[2]} move up to Δt_f(v̄+v̄') = {worst[0]:.4g} km apart per "
                    f"fine step > 2·max(εx, εy) = {limit:.4g} km (the paper's condition (15)); "
                    f"separation is enforced at fine points only — use Δt_f ≤ {need:.4g} h",
                )
            )
        return out

    def declare(self, ctx: BuildContext, block: Any, cfg: CollisionConfig) -> None:
        eps = (float(cfg.safety[0]), float(cfg.safety[1]), float(cfg.safety[2]))
        index = _Index(eps)
        ctx.state[self.name] = index
        flyable = ctx.index.flyable
        grid, dt = ctx.grid, ctx.grid.dt_fine
        binaries: dict[str, list[tuple[str, str, str, int]]] = {"above": [], "below": []}
        for u, v in pair_list(cfg, list(ctx.uavs)):
            n_bin = n_rows = 0
            big_m = 0.0
            for k in sorted(flyable[u] & flyable[v]):
                boxes = {t: (ctx.reach[u][t], ctx.reach[v][t]) for t in grid.fine_in(k)}
                pts = [t for t, (bu, bv) in boxes.items() if not apart(bu, bv, eps)]
                if not pts:
                    continue
                sides: list[tuple[str, str]] = []
                for a, axis in enumerate(AXES):
                    # above: r_u − r_{u'} ≥ ε must be possible at every remaining point, etc.
                    if all(boxes[t][0][1][a] - boxes[t][1][0][a] >= eps[a] for t in pts):
                        sides.append((axis, "above"))
                    if all(boxes[t][1][1][a] - boxes[t][0][0][a] >= eps[a] for t in pts):
                        sides.append((axis, "below"))
                index.groups[(u, v, k)] = sides
                for axis, side in sides:
                    a = AXES.index(axis)
                    binaries[side].append((u, v, axis, k))
                    for t in pts:
                        (ulo, uhi), (vlo, vhi) = boxes[t]
                        bigm = eps[a] + (vhi[a] - ulo[a] if side == "above" else uhi[a] - vlo[a])
                        index.rows[side][(u, v, axis, t)] = bigm
                        big_m = max(big_m, bigm)
                        n_rows += 1
                n_bin += len(sides)
            gu, gv = ctx.envelopes[u].max_ground_speed, ctx.envelopes[v].max_ground_speed
            values = {
                "binaries": n_bin,
                "rows_2_17": n_rows,
                "max_big_m_km": big_m,
                "fine_step_relative_km (dt_f(v+v'))": dt * (gu + gv),
                "inter_sample_depth_bound_km": dt * (gu + gv) / 2,
            }
            for me, other in ((u, v), (v, u)):
                ctx.record(self.name, me, safety_km=list(eps))
                ctx.record(self.name, me, **{f"{other}: {k}": x for k, x in values.items()})
        block.above = pyo.Var(
            binaries["above"], domain=pyo.Binary, doc="(2.17) 1 - ē: r_u ≥ r_u' + ε on this axis"
        )
        block.below = pyo.Var(
            binaries["below"], domain=pyo.Binary, doc="(2.17) 1 - e̲: r_u ≤ r_u' - ε on this axis"
        )

    @family("(2.17)")
    def safety(self, ctx: BuildContext, m: Any, cfg: CollisionConfig) -> None:
        """r_u ≥ r_u' + ε − M(1 − above), r_u ≤ r_u' − ε + M(1 − below) at the fine points."""
        index: _Index = ctx.state[self.name]
        core, grid = ctx.block("core"), ctx.grid
        pos = dict(zip(AXES, (core.x, core.y, core.z), strict=True))
        eps = dict(zip(AXES, index.eps, strict=True))
        rows = index.rows

        def above(_m: Any, u: str, v: str, axis: str, t: int) -> Any:
            relax = rows["above"][(u, v, axis, t)] * (1 - m.above[u, v, axis, grid.coarse(t)])
            return pos[axis][u, t] >= pos[axis][v, t] + eps[axis] - relax

        def below(_m: Any, u: str, v: str, axis: str, t: int) -> Any:
            relax = rows["below"][(u, v, axis, t)] * (1 - m.below[u, v, axis, grid.coarse(t)])
            return pos[axis][u, t] <= pos[axis][v, t] - eps[axis] + relax

        m.safety_above = pyo.Constraint(
            list(rows["above"]), rule=above, doc="(2.17) u at least ε above u' on this axis"
        )
        m.safety_below = pyo.Constraint(
            list(rows["below"]), rule=below, doc="(2.17) u at least ε below u' on this axis"
        )

    @family("(2.18)")
    def separated(self, ctx: BuildContext, m: Any, cfg: CollisionConfig) -> None:
        """Σ above + Σ below ≥ b_u(k) + b_u'(k) − 1: one side holds while both are airborne."""
        groups = ctx.state[self.name].groups
        core = ctx.block("core")

        def rule(_m: Any, u: str, v: str, k: int) -> Any:
            chosen = sum(getattr(m, side)[u, v, axis, k] for axis, side in groups[(u, v, k)])
            return chosen >= core.b[u, k] + core.b[v, k] - 1

        m.separated = pyo.Constraint(
            list(groups), rule=rule, doc="(2.18) separated on one side while both are airborne"
        )

    # --- verification ------------------------------------------------------------------------
    def verify(self, vctx: VerifyContext, cfg: CollisionConfig) -> list[Violation]:
        from uavdsl_plugins.collision import verify as checks

        return checks.verify(vctx, cfg)


def _fmt(p: tuple[float, ...]) -> str:
    return "[" + ", ".join(f"{c:g}" for c in p) + "]"
