"""Starting solutions for HiGHS.

On paper-sized missions HiGHS's own heuristics may find no feasible point for minutes: its
dives head for the many-waypoint region of the LP bound, where the speed equalities and band
choices rarely fit. Two starts help:

* a plugin's ``warm_start`` (first, when one offers it): its fixings completed by HiGHS, e.g.
  the construction of Proposition 4 for a Random Circle Problem;
* ``grounded``: nobody takes off — feasible whenever every UAV may stay at its start; an
  incumbent from the first second, so a time limit always returns a valid plan.
* ``relaxed`` (after ``routes``, for missions without waypoints): the speed relaxation's plan
  completed (:mod:`uavdsl.solver.relaxed`); when the relaxation is infeasible so is the model,
  and the solve ends there;
* ``routes`` (default): a greedy team-orienteering plan (:mod:`uavdsl.solver.routes`) fixes which
  UAV visits which waypoint around which step; with the assignment given, HiGHS finds the
  trajectories in seconds. Waypoints the plan cannot fly are dropped one by one; if nothing
  works, the grounded start is used.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pyomo.environ as pyo

from uavdsl.assembly.builder import BuiltModel
from uavdsl.contract.build import CoreVars
from uavdsl.contract.plugin import PlanningHints, call
from uavdsl.solver.backend import SolverBackend
from uavdsl.solver.highs import Progress, SolveOutcome, SolveSettings, reusable_highs, solve_model
from uavdsl.solver.lexicographic import solve_prepared
from uavdsl.solver.relaxed import complete, solve_relaxed
from uavdsl.solver.route_mip import plan_routes_exact
from uavdsl.solver.routes import PLANNING_SPEED_SHARE, PlanningUav, Route, plan_routes
from uavdsl.solver.score_bound import (
    bound_budget,
    clamp,
    progress_with,
    score_bound,
    score_rows,
    start_score,
)
from uavdsl.solver.symmetry import order_routes, symmetry_rows
from uavdsl.timegrid import TimeGrid

#: Share of the route start's time left that one exact route plan may take (usually < 5 s).
EXACT_PLAN_SHARE = 0.2
#: Route plans the start tries, in order: (speed share of the polygon-reduced top speed or
#: ``None`` for greedy insertion, share of the sensor radius a visit may count from, whether a
#: plan that cannot be flown loses stops until it can). Measured on the Sect. 4.1.1 family:
#: the cautious plan alone flies 4 visits where the model flies 7 (docs/model.md); greedy
#: insertion before the cautious exact plan, because its looser plans fly within the time left
#: on the full-size wind mission where the exact one kept losing stops.
#: Seconds HiGHS may try to fly one UAV's optimistic plan, and the share of the start's budget
#: that the optimistic plans together may take (planning and flying).
OPTIMISTIC_ATTEMPT = 12.0
OPTIMISTIC_SHARE = 0.35
PLAN_SEQUENCE: tuple[tuple[float | None, float, bool], ...] = (
    (0.9, 0.75, False),
    (None, 0.0, True),
    (PLANNING_SPEED_SHARE, 0.0, True),
)
#: HiGHS options of the start's solves: any plan will do, stop at the first.
ATTEMPT_OPTIONS: dict[str, int] = {"mip_max_improving_sols": 1}
#: Share of the time limit still left that the grounded start may take when the others have
#: used up the start's budget: on a loaded machine the route start can overrun its share, and
#: loading a full-size model into HiGHS for the grounded plan alone takes 2-6 s.
GROUNDED_SHARE = 0.5
#: Appended to the termination of a solve the speed relaxation proved infeasible.
RELAXATION_PROOF = " (speed relaxation)"


def grounded_start(
    built: BuiltModel, time_limit: float = 30.0, solver: SolverBackend | None = None
) -> list[tuple[Any, float]] | None:
    """A feasible solution with every UAV on the ground all the time, or ``None``.

    Fixes every free airborne binary ``b`` of the core to 0 and solves what is left (presolve does
    most of it), then unfixes them. ``None`` when grounding is infeasible (e.g. a UAV must
    reach a distant end point) or takes longer than ``time_limit``. ``solver``: the route
    start's instance (:func:`reusable_highs`), which has the model loaded already.
    """
    model = built.model
    free = [v for v in built.core.b.values() if not v.fixed]
    for v in free:
        v.fix(0)
    try:
        outcome = solve_model(
            model,
            SolveSettings(time_limit=time_limit, gap=1.0, options=ATTEMPT_OPTIONS),
            solver=solver,
        )
    finally:
        for v in free:
            v.unfix()
    if not outcome.has_solution:
        return None
    return _values(model)


def plugin_start(built: BuiltModel, time_limit: float) -> list[tuple[Any, float]] | None:
    """The plugins' ``warm_start`` fixings completed into a solution, or ``None``.

    Every active plugin may name variables with values a known plan gives them (``rcp``: the
    construction of Proposition 4); they are fixed, HiGHS finds any solution of what is left
    (stopping at the first), and the complete assignment is returned. ``None`` when no plugin
    offers one or the completion fails within ``time_limit``.
    """
    model, mission = built.model, built.mission
    fixings: list[tuple[Any, float]] = []
    for p in built.plugins:
        cfg = mission.configs[p.name]
        fixings += call(p, "warm_start", built.ctx, built.ctx.block(p.name), cfg)
    if not fixings:
        return None
    outcome = complete(built, fixings, time_limit, None)
    return _values(model) if outcome.has_solution else None


def relaxed_start(
    built: BuiltModel, time_limit: float
) -> tuple[list[tuple[Any, float]] | None, SolveOutcome | None]:
    """The speed relaxation's plan completed into a solution (:mod:`uavdsl.solver.relaxed`):
    ``(values, None)``; ``(None, outcome)`` when the relaxation proves the model infeasible;
    ``(None, None)`` when it finds nothing usable within ``time_limit``."""
    deadline = time.perf_counter() + time_limit
    relaxed = solve_relaxed(built, 0.8 * time_limit)
    if relaxed.status == "infeasible":
        return None, relaxed.outcome
    if relaxed.status != "feasible":
        return None, None
    left = max(1.0, deadline - time.perf_counter())
    outcome = complete(built, relaxed.fixings, left, None)
    return (_values(built.model) if outcome.has_solution else None), None


def planning_hints(built: BuiltModel) -> dict[str, PlanningHints]:
    """Per UAV the merged ``planning_hints`` of every active plugin (no plugin named here)."""
    mission = built.mission
    hints = {uid: PlanningHints() for uid in mission.uavs}
    for p in built.plugins:
        for uid, h in call(p, "planning_hints", mission, mission.configs[p.name]).items():
            if uid in hints:
                hints[uid] = hints[uid].merge(h)
    return hints


def _planning_uavs(built: BuiltModel) -> list[PlanningUav]:
    ctx = built.ctx
    grid, factor = ctx.grid, ctx.polygon.inner_factor
    hints = planning_hints(built)
    out = []
    for uid, u in ctx.uavs.items():
        h = hints[uid]
        on_ground_start = u.start[2] < u.min_altitude
        on_ground_end = u.end[2] < u.min_altitude
        out.append(
            PlanningUav(
                id=uid,
                start=(u.start[0], u.start[1]),
                end=(u.end[0], u.end[1]),
                # wind is left out: the model rides tail- and avoids headwinds by itself, and a
                # leg it cannot fly only costs that route its last visit
                speed=u.max_speed * factor * PLANNING_SPEED_SHARE * h.speed_share,
                first_step=(1 + h.takeoff_steps) if on_ground_start else 0,
                last_step=(grid.steps - 1 - h.landing_steps) if on_ground_end else grid.steps,
                forbidden=tuple(tuple(poly) for poly in h.forbidden),
            )
        )
    return out


def _in_range(h: PlanningHints, p: tuple[float, float]) -> bool:
    if h.max_range is None or h.range_center is None:
        return True
    return math.dist(p, h.range_center) <= h.max_range


def route_start(
    built: BuiltModel, time_limit: float, solver: SolverBackend | None = None
) -> list[tuple[Any, float]] | None:
    """Plan routes, let HiGHS (``solver``, from :func:`reusable_highs`, a new one if not given)
    fly them one UAV after the other, return the solution; ``None`` when no UAV's plan can be
    flown within ``time_limit``.

    Plans come in the order of :data:`PLAN_SEQUENCE`, optimistic first (exact team-orienteering
    plans that count a visit from part of the sensor radius), the best flown plan wins; a plan
    that cannot beat it is not flown. UAVs are handled in order of planned score, the others on
    the ground (not yet planned) or fixed to the trajectory found for them (already planned),
    so each solve is a one-UAV
    problem that respects everything already decided (airspaces, collisions). An attempt fixes
    the UAV's visit binaries to its plan and first also its airborne block (take off just in
    time, land as soon as the way home allows), which HiGHS completes in seconds; failing that
    the block is freed; failing that too, the route loses its last visit.
    """

    ctx = built.ctx
    wps = ctx.mission.spec.waypoints
    positions = {w.id: (w.position[0], w.position[1]) for w in wps}
    hints = planning_hints(built)
    candidates: dict[tuple[str, str], list[int]] = {}
    for u, w, k in ctx.index.visits:
        if _in_range(hints[u], positions[w]):
            candidates.setdefault((u, w), []).append(k)
    scores = {w.id: w.score for w in wps}
    uavs = {u.id: u for u in _planning_uavs(built)}
    deadline = time.perf_counter() + time_limit
    steps = {key: sorted(ks) for key, ks in candidates.items()}
    radius = {
        (uid, w.id): ctx.mission.sensor_radius(i, ctx.uavs[uid])
        for i, w in enumerate(wps)
        for uid in uavs
    }

    def plan_score(rs: list[Route] | None) -> float:
        return -1.0 if rs is None else sum(scores[s.waypoint] for r in rs for s in r.stops)

    best: tuple[float, list[tuple[Any, float]]] | None = None
    tried: list[list[tuple[str, str, int]]] = []
    if solver is None:  # every attempt solves the same rows: load them into HiGHS once
        solver = reusable_highs()
    # optimistic plans first (visits counted from part of the sensor radius, closer to top
    # speed), flown as planned or not at all; the cautious exact plan and greedy insertion last,
    # losing stops until they fly
    # the optimistic plans together may take a share of the budget; the cautious ones the rest
    optimistic_end = time.perf_counter() + OPTIMISTIC_SHARE * time_limit
    for share, slack, drop in PLAN_SEQUENCE:
        until = deadline if drop else optimistic_end
        left = until - time.perf_counter()
        if left < 2.0:
            continue
        if share is None:
            routes: list[Route] | None = plan_routes(
                list(uavs.values()), positions, scores, steps, ctx.grid.dt
            )
        else:
            fast = [
                dataclasses.replace(u, speed=u.speed * share / PLANNING_SPEED_SHARE)
                for u in uavs.values()
            ]
            reach = {key: slack * r for key, r in radius.items()}
            routes = plan_routes_exact(
                fast, positions, scores, steps, ctx.grid.dt, EXACT_PLAN_SHARE * left, reach
            )
        if routes is None or not any(r.stops for r in routes):
            continue
        routes = order_routes(built, routes)  # identical UAVs in key order: the symmetry rows
        key = sorted((r.uav, s.waypoint, s.step) for r in routes for s in r.stops)
        if key in tried or (best is not None and plan_score(routes) <= best[0]):
            continue
        tried.append(key)
        flown = _fly_routes(built, routes, uavs, positions, scores, until, drop, solver)
        if flown is not None and (best is None or flown[0] > best[0]):
            best = flown
    return None if best is None else best[1]


def _fly_routes(
    built: BuiltModel,
    routes: list[Route],
    uavs: dict[str, PlanningUav],
    positions: dict[str, tuple[float, float]],
    scores: dict[str, float],
    deadline: float,
    drop: bool,
    solver: SolverBackend,
) -> tuple[float, list[tuple[Any, float]]] | None:
    """Let HiGHS (``solver``, from :func:`reusable_highs`) fly ``routes`` one UAV after the
    other; ``(flown score, solution)`` or ``None``. With ``drop``, a route that cannot be flown
    loses its last stop until it can; without, the whole plan fails."""
    ctx, m, core = built.ctx, built.model, built.core
    time_limit = max(1.0, deadline - time.perf_counter())
    per_attempt = max(3.0, time_limit / (2 * len(routes)))
    if not drop:  # an optimistic plan: HiGHS proves most unflyable ones within seconds
        per_attempt = min(per_attempt, OPTIMISTIC_ATTEMPT)
    owners = _owners(m, set(uavs))
    fixed_here: list[Any] = []  # everything this function fixes, to be released at the end

    def fix(var: Any, value: float) -> None:
        """Fix at the solver's value, rounded into the variable's domain (solver noise)."""
        if var.fixed:
            return
        if var.is_integer():
            value = round(value)
        lo, hi = var.bounds
        value = min(max(value, lo if lo is not None else value), hi if hi is not None else value)
        var.fix(value)
        fixed_here.append(var)

    def ground(uav: str) -> list[Any]:
        out = [v for v in (*core.b.values(), *core.d.values()) if not v.fixed]
        out = [v for v in out if v.index()[0] == uav]
        for v in out:
            v.fix(0)
        return out

    grounded = {r.uav: ground(r.uav) for r in routes}
    done: set[str] = set()
    flown = 0
    try:
        for route in sorted(routes, key=lambda r: -sum(scores[s.waypoint] for s in r.stops)):
            for v in grounded.pop(route.uav):
                v.unfix()
            ok = False
            while not ok and time.perf_counter() < deadline - 1:
                planned = {(route.uav, s.waypoint): s.step for s in route.stops}
                block = _airborne_block(uavs[route.uav], route, positions, ctx.grid)
                for fix_block in (True, False) if route.stops else (True,):
                    if deadline - time.perf_counter() < 1.0:
                        break  # out of time for this plan
                    attempt = _fix_plan(core, route.uav, planned, block if fix_block else None)
                    try:
                        outcome = solve_model(
                            m,
                            SolveSettings(
                                time_limit=min(deadline - time.perf_counter(), per_attempt),
                                gap=0.05,
                                options=ATTEMPT_OPTIONS,
                            ),
                            solver=solver,
                        )
                    finally:
                        for v in attempt:
                            v.unfix()
                    ok = outcome.has_solution
                    if ok:
                        break
                if not ok:
                    if not route.stops or not drop:
                        return None
                    route.stops = route.stops[:-1]
            if not ok:
                return None
            flown += bool(route.stops)
            done.add(route.uav)
            for v, who in owners:  # keep what is decided for the UAVs handled so far
                if who <= done and v.value is not None:
                    fix(v, v.value)
        if not flown:
            return None
        score = sum(scores[w] for (_, w, _), v in core.d.items() if (v.value or 0.0) > 0.5)
        return score, _values(m)
    finally:
        for v in fixed_here:
            v.unfix()
        for rest in grounded.values():
            for v in rest:
                v.unfix()


def _owners(m: Any, uav_ids: set[str]) -> list[tuple[Any, frozenset[str]]]:
    """Every free variable with the UAVs its index names (a pair for collision binaries)."""
    out = []
    for v in m.component_data_objects(pyo.Var):
        if v.fixed:
            continue
        key = v.index()
        parts = key if isinstance(key, tuple) else (key,)
        who = frozenset(x for x in parts if isinstance(x, str) and x in uav_ids)
        if who:
            out.append((v, who))
    return out


def _airborne_block(
    uav: PlanningUav, route: Route, positions: dict[str, tuple[float, float]], grid: TimeGrid
) -> tuple[int, int] | None:
    """Coarse steps (first, last) the plan is airborne; ``None`` for an empty route."""
    if not route.stops:
        return None
    first, last = route.stops[0], route.stops[-1]
    out_steps = math.ceil(uav.hours(uav.start, positions[first.waypoint]) / grid.dt)
    back_steps = math.ceil(uav.hours(positions[last.waypoint], uav.end) / grid.dt)
    lead = uav.first_step - (1 if uav.first_step else 0)  # take-off roll and acceleration
    take_off = max(1 if uav.first_step else 0, first.step - out_steps - lead - 1)
    land = min(uav.last_step + lead, last.step + back_steps + lead)
    return take_off, land


def _fix_plan(
    core: CoreVars, uav: str, planned: dict[tuple[str, str], int], block: tuple[int, int] | None
) -> list[Any]:
    """Fix ``uav``'s visits to the plan (and, if given, its airborne block); returns them."""
    fixed = []
    for (u, w, k), var in core.d.items():
        if u == uav and not var.fixed:
            var.fix(1 if planned.get((u, w)) == k else 0)
            fixed.append(var)
    for (u, k), var in core.b.items():
        if u == uav and not var.fixed and (block is not None or not planned):
            on = block is not None and block[0] <= k <= block[1]
            var.fix(1 if on else 0)
            fixed.append(var)
    return fixed


def _values(model: Any) -> list[tuple[Any, float]]:
    """Every variable with its current value (a loaded solution)."""
    return [
        (v, float(v.value)) for v in model.component_data_objects(pyo.Var) if v.value is not None
    ]


def solve_with_start(
    built: BuiltModel,
    settings: SolveSettings,
    log_path: Path | None = None,
    on_progress: Callable[[Progress], None] | None = None,
) -> SolveOutcome:
    """:func:`solve_model` from the starting solution ``settings.start`` asks for.

    The time spent on the start counts against the time limit, and the reported seconds
    include it.
    """
    model = built.model
    t0 = time.perf_counter()
    start, used, solver = None, None, None
    bound = (
        score_bound(built, bound_budget(settings.time_limit))
        if settings.score_bound and built.mission.spec.waypoints
        else None
    )
    if settings.start in ("routes", "grounded"):
        # without waypoints the start is the speed relaxation, which also settles infeasibility:
        # most of the time goes there
        share = 0.2 if settings.start == "grounded" else 0.5
        if settings.start == "routes" and not built.mission.spec.waypoints:
            share = 0.9
        budget = 60.0 if settings.time_limit is None else max(1.0, share * settings.time_limit)
        t1 = time.perf_counter()
        start, used = plugin_start(built, budget), "plugin"
        if start is None and built.mission.spec.waypoints:
            # the route and grounded starts share one instance, whose load is no part of their
            # budget; the main search gets a fresh one: with the fixed variables as columns, as
            # the shared instance keeps them, HiGHS's root LP of altitude-range was unfinished
            # after 465 s, where a fresh instance (fixed variables as parameters) solves it in
            # 40 s (docs/performance.md)
            solver = reusable_highs(model)
            t1 = time.perf_counter()
            if settings.time_limit is not None:
                budget = max(1.0, share * (settings.time_limit - (t1 - t0)))
        if start is None and settings.start == "routes":
            left = max(1.0, budget - (time.perf_counter() - t1))
            start, used = route_start(built, left, solver), "routes"
        if start is None and settings.start == "routes" and not built.mission.spec.waypoints:
            left = max(1.0, budget - (time.perf_counter() - t1))
            start, proof = relaxed_start(built, left)
            used = "relaxed"
            if proof is not None:  # infeasible already without the speed disjunction
                proof.seconds = time.perf_counter() - t0
                proof.termination += RELAXATION_PROOF
                proof.start_seconds = proof.seconds
                return proof
        if start is None:  # the safety net: up to half of what is left of the whole limit
            left = budget - (time.perf_counter() - t1)
            if settings.time_limit is not None:
                rest = settings.time_limit - (time.perf_counter() - t0)
                left = max(left, GROUNDED_SHARE * rest)
            start, used = grounded_start(built, max(1.0, left), solver), "grounded"
    spent = time.perf_counter() - t0
    if settings.time_limit is not None:
        settings = dataclasses.replace(settings, time_limit=max(1.0, settings.time_limit - spent))
    flown = start_score(built, start)
    if settings.race > 1:
        from uavdsl.solver.race import race

        outcome = race(
            built.mission.normalised(), model, settings, start, settings.race, built.seconds
        )
    else:
        solver = None  # free the start's instance before the main search loads its own
        ordered = symmetry_rows(built, start) if settings.symmetry else contextlib.nullcontext()
        with score_rows(built, bound, flown), ordered:
            outcome = solve_prepared(
                built, settings, log_path, progress_with(on_progress, built, bound), start
            )
    if bound is not None:
        clamp(outcome, built, bound, settings.gap)
        if flown is not None and flown >= bound.score - 1e-6:
            outcome.score_proof_seconds = spent
        elif outcome.has_solution and start_score(built, _values(model) or None) == bound.score:
            # the search flew S̄: proven by its end at the latest
            outcome.score_proof_seconds = outcome.seconds + spent
    outcome.seconds += spent
    outcome.start = used if start is not None else None
    outcome.start_seconds = spent
    if start is not None:
        outcome.first_plan_seconds = spent
    elif outcome.first_plan_seconds is not None:
        outcome.first_plan_seconds += spent
    return outcome
