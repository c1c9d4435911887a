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
from typing import Any

from uavdsl.solver.routes import PlanningUav, Route, Stop

Node = tuple[str, str, int]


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
    import pyomo.environ as pyo

    from uavdsl.solver.highs import SolveSettings, solve_model

    arcs: list[tuple[str, Node, Node]] = []
    visits: list[tuple[str, str, int]] = []
    for u in uavs:
        ids = sorted(w for (uid, w) in candidates if uid == u.id)
        steps: dict[str, list[int]] = {}

        def hours(a: str | None, b: str | None, u: PlanningUav = u) -> float:
            """Leg time between waypoints (``None``: start or end), shortened by ``reach``."""
            pa = u.start if a is None else positions[a]
            pb = u.end if b is None else positions[b]
            cut = near.get((u.id, a), 0.0) if a else 0.0
            cut += near.get((u.id, b), 0.0) if b else 0.0
            return max(0.0, u.hours(pa, pb) - cut / u.speed)

        for w in ids:
            out_h, back_h = hours(None, w), hours(w, None)
            ok = [
                k
                for k in candidates[(u.id, w)]
                if u.first_step + out_h / dt - 1e-9 <= k <= u.last_step - back_h / dt + 1e-9
            ]
            if ok:
                steps[w] = sorted(ok)
        if not steps:
            continue
        src, snk = ("src", u.id, 0), ("snk", u.id, 0)
        arcs.append((u.id, src, snk))
        legs = {
            (a, b): max(1, math.ceil(hours(a, b) / dt - 1e-9))
            for a in steps
            for b in steps
            if a != b
        }
        for w, ks in steps.items():
            back = hours(w, None)
            for k in ks:
                visits.append((u.id, w, k))
                arcs.append((u.id, src, ("v", w, k)))
                arcs.append((u.id, ("v", w, k), ("s", w, k)))
            for k in range(ks[0], u.last_step + 1):
                here = ("s", w, k)
                if k < u.last_step:
                    arcs.append((u.id, here, ("s", w, k + 1)))
                if back <= (u.last_step - k) * dt + 1e-9:
                    arcs.append((u.id, here, snk))
                for w2, ks2 in steps.items():
                    if w2 != w and k + legs[(w, w2)] in ks2:
                        arcs.append((u.id, here, ("v", w2, k + legs[(w, w2)])))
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
    m.obj = pyo.Objective(expr=sum(scores[w] * m.d[u, w, k] for u, w, k in visits), sense=-1)
    outcome = solve_model(m, SolveSettings(time_limit=max(1.0, time_limit), gap=1e-6))
    if not outcome.has_solution:
        return None
    routes = {u.id: Route(u.id) for u in uavs}
    for uid, w, k in visits:
        if (m.d[uid, w, k].value or 0.0) > 0.5:
            routes[uid].stops.append(Stop(w, k))
    for r in routes.values():
        r.stops.sort(key=lambda s: s.step)
    return [routes[u.id] for u in uavs]
