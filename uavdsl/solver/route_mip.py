"""The best team-orienteering plan at planning speed: a small MIP instead of greedy insertion.

The same notion of a plan as :func:`uavdsl.solver.routes.feasible` (legs at the cautious
planning speed, round the forbidden footprints, one stop per coarse step, take-off and landing
delays), solved exactly on a time-expanded DAG per UAV: visit nodes ``v(w, k)``, state nodes
``s(w, k)`` ("last visit ``w``, now step ``k``") with loiter arcs to ``k + 1`` and travel arcs to
``v(w', k + leg)``, visit binaries, a unit flow per UAV through them, each waypoint at most
once; with integral visits the unit passes every visited node, so the visits are one chain.

With ``reach`` the legs count from part of the sensor radius: the optimistic plans the start
tries first (:data:`uavdsl.solver.start.PLAN_SEQUENCE`). On the Sect. 4.1.1 family greedy
insertion plans 3–5 visits, the cautious exact plan 4–8, the optimistic ones 9–10 that the
model flies.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from uavdsl.solver.routes import PlanningUav, Route, Stop

Node = tuple[str, str, int]


@dataclass(frozen=True)
class RoutePlan:
    """The team-orienteering MIP's answer: its best routes, their score and HiGHS's bound."""

    routes: list[Route]
    score: float
    bound: float
    """No routes of this MIP score more (HiGHS's dual bound, ≥ ``score``)."""
    proven: bool
    """``score`` is the MIP's optimum (within 1e-6)."""


def plan_routes_exact(
    uavs: list[PlanningUav],
    positions: dict[str, tuple[float, float]],
    scores: dict[str, float],
    candidates: dict[tuple[str, str], list[int]],
    dt: float,
    time_limit: float,
    reach: dict[tuple[str, str], float] | None = None,
) -> list[Route] | None:
    """The highest-scoring plan (within ``time_limit``, else the best found); ``None`` when
    HiGHS finds none. ``reach[(uav, waypoint)]`` (km) shortens every leg to or from that
    waypoint: a visit counts from that close (an optimistic plan uses part of the sensor
    radius)."""
    near = reach or {}
    steps: dict[tuple[str, str], list[int]] = {}
    legs: dict[str, dict[tuple[str, str], int]] = {}
    for u in uavs:
        ids = sorted(w for (uid, w) in candidates if uid == u.id)

        def hours(a: str | None, b: str | None, u: PlanningUav = u) -> float:
            """Leg time between waypoints (``None``: start or end), shortened by ``reach``."""
            pa = u.start if a is None else positions[a]
            pb = u.end if b is None else positions[b]
            cut = near.get((u.id, a), 0.0) if a else 0.0
            cut += near.get((u.id, b), 0.0) if b else 0.0
            return max(0.0, u.hours(pa, pb) - cut / u.speed)

        kept = []
        for w in ids:
            out_h, back_h = hours(None, w), hours(w, None)
            ok = [
                k
                for k in candidates[(u.id, w)]
                if u.first_step + out_h / dt - 1e-9 <= k <= u.last_step - back_h / dt + 1e-9
            ]
            if ok:
                steps[(u.id, w)] = sorted(ok)
                kept.append(w)
        legs[u.id] = {
            (a, b): max(1, math.ceil(hours(a, b) / dt - 1e-9)) for a in kept for b in kept if a != b
        }
    plan = best_routes(
        [u.id for u in uavs],
        steps,
        legs,
        {u.id: u.last_step for u in uavs},
        scores,
        time_limit,
        gap=1e-6,
    )
    return None if plan is None else plan.routes


def best_routes(
    uav_ids: Sequence[str],
    steps: Mapping[tuple[str, str], Sequence[int]],
    legs: Mapping[str, Mapping[tuple[str, str], int]],
    last_step: Mapping[str, int],
    scores: Mapping[str, float],
    time_limit: float,
    gap: float = 0.0,
    nogoods: Sequence[Sequence[tuple[str, str, int]]] = (),
) -> RoutePlan | None:
    """The team-orienteering MIP on a time-expanded DAG (see the module doc).

    ``steps[(uav, w)]``: the coarse steps at which ``uav`` may visit ``w`` (its start and end
    already accounted for); ``legs[uav][(a, b)]``: the fewest coarse steps from a visit of
    ``a`` to one of ``b`` (a pair left out cannot follow each other; 0: both at one step,
    ordered by waypoint id so the graph stays acyclic); a route ends after any visit, by step
    ``last_step[uav]``. Each waypoint at most once over all UAVs. ``nogoods``: sets of visits
    ``(uav, waypoint, step)`` that no plan makes all together. ``None`` when there is no visit
    to plan or HiGHS returns nothing within ``time_limit``.
    """
    import pyomo.environ as pyo

    from uavdsl.solver.highs import SolveSettings, solve_model

    arcs: list[tuple[str, Node, Node]] = []
    visits: list[tuple[str, str, int]] = []
    for uid in uav_ids:
        mine = {w: sorted(ks) for (u, w), ks in steps.items() if u == uid and ks}
        if not mine:
            continue
        src, snk = ("src", uid, 0), ("snk", uid, 0)
        arcs.append((uid, src, snk))
        leg = legs.get(uid, {})
        for w, ks in mine.items():
            # state "last visit w, now step k" (up to the last step a next visit can follow):
            # wait, or fly on to the next visit
            follow = [(w2, leg[(w, w2)], set(ks2)) for w2, ks2 in mine.items() if (w, w2) in leg]
            until = min(last_step[uid], max((max(ks2) - n for _, n, ks2 in follow), default=-1))
            for k in ks:
                visits.append((uid, w, k))
                arcs.append((uid, src, ("v", w, k)))
                arcs.append((uid, ("v", w, k), snk))
                if k <= until:
                    arcs.append((uid, ("v", w, k), ("s", w, k)))
            for k in range(ks[0], until + 1):
                here = ("s", w, k)
                if k < until:
                    arcs.append((uid, here, ("s", w, k + 1)))
                for w2, n, ks2 in follow:
                    if k + n in ks2 and (n > 0 or w < w2):
                        arcs.append((uid, here, ("v", w2, k + n)))
    if not visits:
        return None
    m = pyo.ConcreteModel()
    m.d = pyo.Var(visits, domain=pyo.Binary)
    m.f = pyo.Var(range(len(arcs)), bounds=(0, 1))
    into: dict[tuple[str, Node], list[int]] = {}
    out: dict[tuple[str, Node], list[int]] = {}
    for i, (uid, a, b) in enumerate(arcs):
        out.setdefault((uid, a), []).append(i)
        into.setdefault((uid, b), []).append(i)
    inner = [key for key in into.keys() | out.keys() if key[1][0] in ("v", "s")]
    m.balance = pyo.Constraint(
        range(len(inner)),
        rule=lambda _m, i: (
            sum(m.f[j] for j in into.get(inner[i], ()))
            == sum(m.f[j] for j in out.get(inner[i], ()))
        ),
    )
    m.visit = pyo.Constraint(
        visits, rule=lambda _m, u, w, k: sum(m.f[j] for j in into[(u, ("v", w, k))]) == m.d[u, w, k]
    )
    sources = sorted({uid for uid, _, _ in arcs})
    m.source = pyo.Constraint(
        sources, rule=lambda _m, u: sum(m.f[j] for j in out[(u, ("src", u, 0))]) == 1
    )
    by_w: dict[str, list[Any]] = {}
    for key in visits:
        by_w.setdefault(key[1], []).append(m.d[key])
    m.once = pyo.Constraint(sorted(by_w), rule=lambda _m, w: sum(by_w[w]) <= 1)
    known = set(visits)
    cuts = [sorted(set(c)) for c in nogoods if c and set(c) <= known]
    m.nogood = pyo.Constraint(
        range(len(cuts)), rule=lambda _m, i: sum(m.d[key] for key in cuts[i]) <= len(cuts[i]) - 1
    )
    m.obj = pyo.Objective(expr=sum(scores[w] * m.d[u, w, k] for u, w, k in visits), sense=-1)
    outcome = solve_model(m, SolveSettings(time_limit=max(1.0, time_limit), gap=gap))
    if not outcome.has_solution or outcome.objective is None:
        return None
    routes = {uid: Route(uid) for uid in uav_ids}
    for uid, w, k in visits:
        if (m.d[uid, w, k].value or 0.0) > 0.5:
            routes[uid].stops.append(Stop(w, k))
    for r in routes.values():
        r.stops.sort(key=lambda s: (s.step, s.waypoint))
    score = sum(scores[s.waypoint] for r in routes.values() for s in r.stops)
    bound = outcome.bound if outcome.bound is not None else math.inf
    return RoutePlan(
        [routes[uid] for uid in uav_ids],
        score,
        max(score, bound),
        outcome.status == "optimal" and bound <= score + 1e-6 * max(1.0, abs(score)),
    )
