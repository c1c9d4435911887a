"""Keep points outside a convex polyhedron: the one disjunction every shape needs.

A convex polyhedron ``P = {x : n_i · x ≤ o_i}`` is avoided by a group of points when all of them
lie on the outer side of **one** face: a binary ``side[g, i]`` per usable face, rows

    n_i · p ≥ o_i − M_{p,i} (1 − side[g, i])        for every held point p of the group,

and a cover row ``Σ_i side[g, i] ≥ indicator(g)`` (1 for an airspace; "both airborne" for two
UAVs; "airborne and not in the zone" for a wind zone). Holding several points to one face is
what keeps the convex hull of them outside too — the chord between two fine points, or the
control triangle of the flown arc. Every ``M`` comes from a box known to contain the point,
``M = o_i − min_{box} n_i · p``, the way Pyomo's ``gdp.bigm`` estimates it from variable bounds,
only per point and step; rows with ``M ≤ 0`` hold anyway and are left out.

Pruning, per group: already outside one face everywhere in the boxes (or the polyhedron has no
volume where the points can be) → no decision at all; faces that some point can never be
outside of get no binary; no usable face left → the cover reads ``indicator ≤ 0``. With
``drop_outside_points`` a point that is outside some face anywhere in its box leaves the group
first — valid when each point only has to be outside (collision), not when the group's hull
must be (an arc's control triangle).

Airspaces, wind zones and collision avoidance build on it; so can a plugin's own shapes.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from uavdsl.linear import box_max_dot, box_min_dot
from uavdsl.mission.shapes import HalfSpace3, boxes_outside

if TYPE_CHECKING:
    from uavdsl.contract.build import BuildContext

Box = tuple[Sequence[float], Sequence[float]]
Key = tuple[Any, ...]

#: A row whose ``M`` is at most this holds anywhere in the box (km).
M_FLOOR = 1e-9


@dataclass(frozen=True)
class HeldPoint:
    """A point the chosen face must keep outside: its key within the group (e.g. the fine step),
    its kind (rows of one kind go into one component, e.g. ``"point"`` / ``"arc"``) and a box
    that holds every value it can take."""

    key: Hashable
    box: Box
    kind: str = "point"


@dataclass
class Decision:
    """One group that needs a face chosen: its usable faces and its rows with their ``M``."""

    key: Key
    halfspaces: list[HalfSpace3]
    labels: list[Hashable]
    sides: list[int]
    """Indices of the faces the group can be outside of (each has a binary)."""
    rows: dict[tuple[str, Hashable, int], float] = field(default_factory=dict)
    """(point kind, point key, face) → M."""


@dataclass
class OutsideOneFace:
    """The groups of one family of disjunctions, planned from boxes, then built into a block."""

    drop_outside_points: bool = False
    decisions: dict[Key, Decision] = field(default_factory=dict)
    """Groups that need a decision, by key."""
    impossible: list[Key] = field(default_factory=list)
    """Groups that can be outside no face: their cover says ``indicator ≤ 0``."""

    def add(
        self,
        key: Key,
        halfspaces: Sequence[HalfSpace3],
        points: Sequence[HeldPoint],
        labels: Sequence[Hashable] | None = None,
    ) -> str:
        """Plan one group; returns ``"outside"`` (nothing to decide), ``"decide"`` or
        ``"impossible"``. ``labels`` name the faces in the binaries' index (default 0, 1, …)."""
        hs = list(halfspaces)
        names: list[Hashable] = list(labels) if labels is not None else list(range(len(hs)))
        if self.drop_outside_points:
            points = [p for p in points if not any(box_min_dot(n, *p.box) >= o for n, o in hs)]
        boxes = [p.box for p in points]
        if boxes_outside(hs, boxes):
            return "outside"
        usable = [i for i, (n, o) in enumerate(hs) if all(box_max_dot(n, *b) >= o for b in boxes)]
        if not usable:
            self.impossible.append(key)
            return "impossible"
        decision = Decision(key, hs, names, usable)
        for i in usable:
            n, o = hs[i]
            for p in points:
                big_m = o - box_min_dot(n, *p.box)
                if big_m > M_FLOOR:
                    decision.rows[(p.kind, p.key, i)] = big_m
        self.decisions[key] = decision
        return "decide"

    # --- what the model gets ---------------------------------------------------------------------
    def binary_index(self) -> list[Key]:
        """``(*group key, face label)`` of every side binary."""
        return [(*d.key, d.labels[i]) for d in self.decisions.values() for i in d.sides]

    def big_m(self, kind: str = "point") -> dict[Key, float]:
        """``(*group key, face label, point key) → M`` of the rows of one kind of point."""
        return {
            (*d.key, d.labels[i], pkey): m
            for d in self.decisions.values()
            for (k, pkey, i), m in d.rows.items()
            if k == kind
        }

    def declare(self, block: Any, name: str, doc: str) -> None:
        """The side binaries ``block.<name>[*key, label]``."""
        import pyomo.environ as pyo

        block.add_component(name, pyo.Var(self.binary_index(), domain=pyo.Binary, doc=doc))

    def build_rows(
        self,
        block: Any,
        name: str,
        side: Any,
        point: Callable[[Key, Hashable], Sequence[Any]],
        doc: str,
        kind: str = "point",
    ) -> None:
        """Rows ``block.<name>[*key, label, point key]``: ``n_i · point(key, pkey) ≥ o_i −
        M (1 − side[*key, label])``; ``point`` gives the point's three coordinates as
        expressions (``kind`` selects the points of one kind)."""
        import pyomo.environ as pyo

        faces = {(*d.key, d.labels[i]): (d, i) for d in self.decisions.values() for i in d.sides}
        rows = self.big_m(kind)

        def rule(_m: Any, *index: Any) -> Any:
            *head, pkey = index
            d, i = faces[tuple(head)]
            n, o = d.halfspaces[i]
            p = point(d.key, pkey)
            lhs = sum(c * v for c, v in zip(n, p, strict=True) if abs(c) > 1e-12)
            return lhs >= o - rows[tuple(index)] * (1 - side[tuple(head)])

        block.add_component(name, pyo.Constraint(list(rows), rule=rule, doc=doc))

    def build_cover(
        self, block: Any, name: str, side: Any, indicator: Callable[[Key], Any], doc: str
    ) -> None:
        """``block.<name>[*key]``: ``Σ_i side[*key, i] ≥ indicator(key)`` for every group that
        needs a decision, and ``indicator(key) ≤ 0`` for the impossible ones."""
        import pyomo.environ as pyo

        from uavdsl.contract.plugin import BuildError

        for key in self.impossible:
            if isinstance(indicator(key), int | float) and float(indicator(key)) > 0:
                raise BuildError(f"{name}{list(key)}: no face can keep the points outside")

        def rule(_m: Any, *key: Any) -> Any:
            d = self.decisions.get(tuple(key))
            chosen = 0 if d is None else sum(side[(*d.key, d.labels[i])] for i in d.sides)
            return chosen >= indicator(tuple(key))

        keys = [*self.decisions, *(k for k in self.impossible if not _number(indicator(k)))]
        block.add_component(name, pyo.Constraint(keys, rule=rule, doc=doc))


def _number(x: Any) -> bool:
    return isinstance(x, int | float)


# --- the points a flight must keep outside --------------------------------------------------------


def flight_points(ctx: BuildContext, uid: str, k: int, arcs: bool = True) -> list[HeldPoint]:
    """What a UAV must keep outside a shape on coarse step ``k`` for its *flown path* to stay
    out: the fine points of the step and, with ``arcs``, the next step's first point (so every
    chord ends on the chosen side) and the control point of every arc (kind ``"arc"``), whose
    triangle holds the flown parabola. Boxes from the reach boxes (:func:`control_box`)."""
    grid = ctx.grid
    pts = list(grid.fine_in(k))
    if arcs and k < grid.steps:
        pts.append(grid.fine_of(k + 1))
    out = [HeldPoint(t, ctx.reach[uid][t]) for t in pts]
    if arcs:
        out += [
            HeldPoint(t, control_box(ctx, uid, t), "arc")
            for t in grid.fine_in(k)
            if t < grid.n_fine
        ]
    return out


def control_box(ctx: BuildContext, uid: str, t: int) -> Box:
    """A box holding the control point ``P_t`` of the arc from fine point t to t+1: the reach box
    at t widened by half a fine step at the envelope's ground speed; z between t and t+1."""
    (lo, hi), (lo1, hi1) = ctx.reach[uid][t], ctx.reach[uid][t + 1]
    h = ctx.envelopes[uid].max_ground_speed * ctx.grid.dt_fine / 2
    return (
        [lo[0] - h, lo[1] - h, min(lo[2], lo1[2])],
        [hi[0] + h, hi[1] + h, max(hi[2], hi1[2])],
    )


def position(ctx: BuildContext) -> Callable[[Key, Hashable], tuple[Any, Any, Any]]:
    """For :meth:`OutsideOneFace.build_rows`: the UAV's position at fine step t (the group key
    starts with the UAV id)."""
    core = ctx.core
    return lambda key, t: (core.x[key[0], t], core.y[key[0], t], core.z[key[0], t])


def arc_control(ctx: BuildContext) -> Callable[[Key, Hashable], tuple[Any, Any, Any]]:
    """For :meth:`OutsideOneFace.build_rows` (kind ``"arc"``): the control point
    ``P_t = r_t + (v_t + w̃_t) Δt_f/2`` (altitude: the midpoint) of the arc t → t+1, with the
    drift from the core's slot."""
    core, half, drift = ctx.core, ctx.grid.dt_fine / 2, ctx.slots.drift

    def point(key: Key, t: Any) -> tuple[Any, Any, Any]:
        u = key[0]
        wind = [sum(term[a] for term in drift.get((u, t), ())) for a in (0, 1)]
        return (
            core.x[u, t] + half * (core.vx[u, t] + wind[0]),
            core.y[u, t] + half * (core.vy[u, t] + wind[1]),
            (core.z[u, t] + core.z[u, t + 1]) / 2,
        )

    return point
