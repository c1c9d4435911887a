"""The search for ``T^min`` from both sides, within one wall-clock budget.

What is known at any moment is an interval ``[lo + 1, hi]``: every horizon ``T ≤ lo`` is proven
infeasible (below ``T_lower`` by the straight flight at ``v̄``, from there on each horizon by
its own proof), and a verified plan reaches every end point at ``hi``. The model is *not*
monotone in ``T`` in the sense the ends could exploit: a plan for ``T`` passes its end points at
flying speed at step ``T``, and the same flight in a longer horizon must stop there instead
(``b⁻ = 0``, at rest), which it may not be able to. So a proof at ``T`` says nothing about
``T − 1``, ``lo`` only grows through consecutive proofs, and a plan whose UAVs have all stopped
by step ``A`` of its horizon counts as a plan for ``A`` (stopping is one way of arriving), never
the other way round.

1. **The construction** (Propositions 4/5 in this model, :mod:`.construct`) at
   ``t_construction``: its linear completion takes seconds and gives the first plan, so the
   search has a plan to write from its first seconds on (it runs whatever the budget).
   Then the **prioritised plan** (:mod:`.priority`): the UAVs one at a time against those
   before them, completed by a linear programme as well. A plan's upper end is its *latest
   arrival*, which may lie before its horizon.
2. **Rounds of the speed relaxation** (:func:`uavdsl.plugin.solve_relaxed`, the model without
   the heading disjunction). Each round tries the **lower side** ``T = lo + 1`` — infeasible
   there proves ``T`` infeasible — and the **upper side**, the middle of what is open: a relaxed
   plan whose headings and faces complete into a full plan (:func:`uavdsl.plugin.complete`) is a
   plan at its arrival. A round that moves neither end doubles the time slice of the next.
3. **One MIP for the rest**: ``objective: arrival`` (the step at which the last UAV stops) at
   the horizon of the best plan, that plan as its start and ``arrival ≥ lo + 1`` as a bound;
   its incumbents move ``hi`` down. Its bound is one on the latest *stop*, not on ``T^min``
   (see above), so it proves nothing here.
4. **The full model** at ``lo + 1`` with whatever the MIP left (it may end early, optimal for
   stops): a plan there closes the interval, a proof moves ``lo`` up and the next horizon
   follows. It runs once the relaxation has nothing
   left to decide (every open horizon has a relaxed plan that does not complete) or has used its
   share of the budget.

Every attempt is recorded (:class:`Attempt`) so that a run can be checked and compared; the
result keeps the plan of ``hi`` and the interval. A signal (SIGINT, SIGTERM) ends the search
between attempts and inside HiGHS, keeping the best plan.
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Literal

import yaml

from uavdsl.plugin import (
    RELAXATION_PROOF,
    BuiltModel,
    LoadedMission,
    Solution,
    SolveSettings,
    build_model,
    complete,
    current_guard,
    extract_solution,
    load_mission,
    load_mission_data,
    solve_model,
    solve_relaxed,
    solve_with_start,
)
from uavdsl_plugins.rcp import bounds, priority
from uavdsl_plugins.rcp.construct import (
    band_at,
    band_speeds,
    fixings,
    flight_fixings,
    model_steps,
)
from uavdsl_plugins.rcp.instance import Instance, model_speed, paper_bounds

#: The first round's time slice as a share of the budget, and its floor (seconds).
FIRST_SLICE_SHARE = 0.05
MIN_SLICE = 5.0
#: Share of the budget after which the rounds of the relaxation give way to the arrival MIP.
RELAXATION_SHARE = 0.6
#: Seconds kept back from the budget for extracting and writing the plan.
RESERVE = 2.0
#: Share of the construction's budget (at least this many seconds) for its LP completion.
CONSTRUCTION_SECONDS = 30.0
#: The pairs whose own speed relaxation the lower side tries first: those whose prioritised
#: two-UAV plan arrives latest (removing UAVs relaxes the problem, so a pair's proof is one for
#: the fleet, and a two-UAV relaxation is far smaller).
PAIR_PROOFS = 3

Outcome = Literal["plan", "infeasible", "unknown"]
Side = Literal["construction", "lower", "upper", "arrival"]


@dataclass
class Attempt:
    """One solve of the search."""

    t: int
    """The horizon solved."""
    side: Side
    outcome: Outcome
    seconds: float
    how: str
    """``construction``, ``speed relaxation`` (its proof), ``relaxed plan`` (completed),
    ``relaxed plan, no completion``, ``arrival MIP``."""
    arrival: int | None = None
    """The latest arrival of the plan found."""


@dataclass
class SearchResult:
    t_lower: int
    t_upper: int
    """Proposition 4 (2-D) or 5 (3-D) at ``v̄``."""
    t_construction: int
    t_corollary2: int | None
    infeasible_up_to: int
    """Every horizon ``T ≤`` this is proven infeasible (``t_lower − 1`` before any proof)."""
    t_best: int | None = None
    """The latest arrival of the best plan found."""
    attempts: list[Attempt] = field(default_factory=list)
    seconds: float = 0.0
    """Wall clock of the whole search."""
    solution: Solution | None = field(default=None, repr=False)
    log: str | None = field(default=None, repr=False)
    horizon: int | None = None
    """The horizon of the model the best plan was found in (``≥ t_best``)."""
    values: dict[str, float] = field(default_factory=dict, repr=False)
    """The best plan's variable values by name, a start for a model of :attr:`horizon`."""

    @property
    def closed(self) -> bool:
        return self.t_best is not None and self.t_best <= self.infeasible_up_to + 1

    @property
    def t_min(self) -> int | None:
        """``T^min``, when the interval has closed."""
        return self.t_best if self.closed else None

    @property
    def interval(self) -> tuple[int, int | None]:
        """``[T_proven_infeasible + 1, T_best]``: ``T^min`` lies in it."""
        return self.infeasible_up_to + 1, self.t_best

    @property
    def status(self) -> Literal["solved", "feasible", "unknown"]:
        if self.closed:
            return "solved"
        return "feasible" if self.t_best is not None else "unknown"

    @property
    def corollary1(self) -> bool | None:
        """``1 ≤ T^min / T_lower ≤ π/2`` (Corollary 1); ``None`` without ``T^min``."""
        return None if self.t_min is None else bounds.corollary1(self.t_min, self.t_lower)

    def as_dict(self) -> dict[str, Any]:
        lo, hi = self.interval
        return {
            "t_min": self.t_min,
            "t_best": self.t_best,
            "status": self.status,
            "interval": [lo, hi],
            "t_lower": self.t_lower,
            "t_upper": self.t_upper,
            "t_construction": self.t_construction,
            "t_corollary2": self.t_corollary2,
            "corollary1": self.corollary1,
            "seconds": round(self.seconds, 3),
            "attempts": [asdict(a) for a in self.attempts],
        }


class _Clock:
    """The search's wall-clock budget."""

    def __init__(self, budget: float) -> None:
        self.start = time.perf_counter()
        self.budget = budget

    def elapsed(self) -> float:
        return time.perf_counter() - self.start

    def left(self) -> float:
        return self.budget - RESERVE - self.elapsed()


def _stopped() -> bool:
    guard = current_guard()
    return guard is not None and guard.signum is not None


def latest_arrival(built: BuiltModel) -> int:
    """The coarse step at which the last UAV of the loaded plan stops (``Σ_k b⁻_u(k)``)."""
    core, grid = built.core, built.mission.grid
    return max(
        sum(round(float(core.b[u, k].value or 0.0)) for k in grid.K[:-1]) for u in built.ctx.uavs
    )


class _Search:
    def __init__(
        self,
        path: Path,
        budget: float,
        threads: int | None,
        on_attempt: Callable[[Attempt], None] | None,
    ) -> None:
        self.path, self.threads, self.on_attempt = path, threads, on_attempt
        self.clock = _Clock(budget)
        base = load_mission(path)
        paper = paper_bounds(Instance.from_mission(base))
        self.result = SearchResult(
            paper.t_lower,
            paper.t_upper,
            model_steps(base).steps,
            paper.t_corollary2,
            infeasible_up_to=paper.t_lower - 1,
        )
        self.bands: list[int | None] = []
        self.speeds: list[list[float]] = []
        self.relaxed_plans: set[int] = set()
        """Horizons whose relaxation has a plan that did not complete: only a MIP decides."""
        self.proven: set[int] = set()
        """Horizons proven infeasible, each by its own proof."""
        self.data: dict[str, Any] = yaml.safe_load(path.read_text(encoding="utf-8"))
        self.pairs: list[tuple[str, str]] = []
        """The hardest pairs (:data:`PAIR_PROOFS`), hardest first."""
        self.pair_plans: set[tuple[str, str, int]] = set()
        """(pair, horizon) whose relaxation has a plan: no proof there."""

    # --- bookkeeping -------------------------------------------------------------------------
    @property
    def lo(self) -> int:
        return self.result.infeasible_up_to

    @property
    def hi(self) -> int | None:
        return self.result.t_best

    def open(self) -> bool:
        return not self.result.closed and self.clock.left() > 0 and not _stopped()

    def record(self, attempt: Attempt) -> None:
        attempt.seconds = round(attempt.seconds, 3)
        self.result.attempts.append(attempt)
        if attempt.outcome == "infeasible":
            self.proven.add(attempt.t)
            while self.lo + 1 in self.proven:  # only a run of proofs from T_lower on counts
                self.result.infeasible_up_to = self.lo + 1
        if self.on_attempt is not None:
            self.on_attempt(attempt)

    def keep(self, built: BuiltModel, outcome: Any, settings: SolveSettings) -> int:
        """Keep the loaded plan when it arrives before the best one; its arrival."""
        import pyomo.environ as pyo

        arrival = latest_arrival(built)
        if self.hi is None or arrival < self.hi:
            self.result.t_best = arrival
            self.result.solution = extract_solution(built, outcome, settings)
            self.result.log = outcome.log
            self.result.horizon = built.mission.grid.steps
            self.result.values = {
                v.name: float(v.value)
                for v in built.model.component_data_objects(pyo.Var)
                if v.value is not None
            }
        return arrival

    def settings(self, seconds: float) -> SolveSettings:
        return SolveSettings(time_limit=max(1.0, seconds), gap=1.0, threads=self.threads)

    def build(self, t: int, mission: LoadedMission | None = None) -> BuiltModel:
        return build_model(mission if mission is not None else load_mission(self.path, steps=t))

    # --- the steps ---------------------------------------------------------------------------
    def construction(self) -> None:
        """The plan of the construction, completed by a linear programme."""
        t = self.result.t_construction
        t0 = time.perf_counter()
        built = self.build(t)
        found = fixings(built.ctx, built.ctx.separated)
        # whatever the budget: a plan within seconds, so that every exit has one to write
        seconds = max(CONSTRUCTION_SECONDS, 0.2 * self.clock.left())
        if not found:
            self.record(Attempt(t, "construction", "unknown", time.perf_counter() - t0, "none"))
            return
        self.bands = [band_at(built.ctx, uid, u.start[2]) for uid, u in built.ctx.uavs.items()]
        # (2.28) holds the top speed to f(g) v̄ with the fuel aboard: every band as much
        held = model_speed(built.mission, t)
        for uid, b in zip(built.ctx.uavs, self.bands, strict=True):
            speeds = band_speeds(built.ctx, uid, b) if b is not None else []
            factor = min(1.0, held / max(speeds)) if speeds else 1.0
            low = built.ctx.uavs[uid].min_speed
            self.speeds.append([max(factor * v, low) for v in speeds])
        outcome = complete(built, found, seconds, self.threads)
        arrival = None
        if outcome.has_solution:
            arrival = self.keep(built, outcome, self.settings(seconds))
        status: Outcome = "plan" if arrival is not None else "unknown"
        self.record(
            Attempt(t, "construction", status, time.perf_counter() - t0, "construction", arrival)
        )

    def prioritised(self) -> None:
        """The prioritised plan (:mod:`.priority`) below the best arrival, completed by a
        linear programme (2-D: one altitude band per UAV)."""
        if self.hi is None or any(b is None for b in self.bands):
            return
        t0 = time.perf_counter()
        base = load_mission(self.path)
        inst = Instance.from_mission(base)
        if inst.altitude is not None:  # 3-D: the construction's layers are the plan
            return
        uavs = list(base.uavs.values())
        plan = priority.prioritised(
            [tuple(u.start) for u in uavs],  # type: ignore[misc]
            [tuple(u.end) for u in uavs],  # type: ignore[misc]
            inst.center,
            self.speeds,
            self.hi - 1,
            inst.dt,
            inst.safety,
        )
        if plan is None:
            return
        t = max(c.arrival for c in plan)
        built = self.build(t)
        bands = [b for b in self.bands if b is not None]
        planned = dict(zip(base.uavs, priority.flights(plan, bands, t), strict=True))
        found = flight_fixings(built.ctx, built.ctx.separated, inst, planned)
        seconds = min(self.clock.left(), max(CONSTRUCTION_SECONDS, 0.2 * self.clock.left()))
        outcome = complete(built, found, seconds, self.threads)
        arrival = (
            self.keep(built, outcome, self.settings(seconds)) if outcome.has_solution else None
        )
        status: Outcome = "plan" if arrival is not None else "unknown"
        self.record(
            Attempt(t, "upper", status, time.perf_counter() - t0, "prioritised plan", arrival)
        )

    def pair_mission(self, t: int, pair: tuple[str, str]) -> LoadedMission:
        """The mission of two of its UAVs with ``t`` steps: a relaxation of the fleet's."""
        data = dict(self.data)
        data["uavs"] = [u for u in self.data["uavs"] if u.get("id") in pair]
        data["time"] = {**self.data["time"], "steps": t}
        collision = dict(data.get("collision") or {})
        if collision.get("pairs"):
            collision["pairs"] = [p for p in collision["pairs"] if set(p) <= set(pair)]
            data["collision"] = collision
        return load_mission_data(data, f"{self.path} ({pair[0]}, {pair[1]})")

    def hardest_pairs(self) -> None:
        """Rank the pairs by their own prioritised plan's latest arrival (2-D)."""
        base = load_mission(self.path)
        inst = Instance.from_mission(base)
        if inst.altitude is not None or len(base.uavs) < 3 or not self.speeds:
            return
        ids, uavs = list(base.uavs), list(base.uavs.values())
        horizon = self.hi or self.result.t_construction
        ranked = []
        for i, j in itertools.combinations(range(len(ids)), 2):
            plan = priority.prioritised(
                [tuple(uavs[i].start), tuple(uavs[j].start)],  # type: ignore[list-item]
                [tuple(uavs[i].end), tuple(uavs[j].end)],  # type: ignore[list-item]
                inst.center,
                [self.speeds[i], self.speeds[j]],
                horizon,
                inst.dt,
                inst.safety,
            )
            arrival = horizon + 1 if plan is None else max(c.arrival for c in plan)
            ranked.append((arrival, (ids[i], ids[j])))
        ranked.sort(key=lambda r: -r[0])
        self.pairs = [pair for arrival, pair in ranked[:PAIR_PROOFS] if arrival > self.lo + 1]

    def pair_proof(self, t: int, seconds: float) -> bool:
        """A proof at ``t`` from the relaxation of one of the hardest pairs."""
        todo = [p for p in self.pairs if (*p, t) not in self.pair_plans]
        for pair in todo:
            t0 = time.perf_counter()
            built = self.build(t, self.pair_mission(t, pair))
            left = seconds / len(todo) - (time.perf_counter() - t0)
            relaxed = solve_relaxed(built, max(1.0, left), self.threads)
            how = f"speed relaxation of {pair[0]} and {pair[1]}"
            if relaxed.status == "infeasible":
                self.record(Attempt(t, "lower", "infeasible", time.perf_counter() - t0, how))
                return True
            if relaxed.status == "feasible":
                self.pair_plans.add((*pair, t))
            self.record(Attempt(t, "lower", "unknown", time.perf_counter() - t0, how))
        return False

    def relaxed(self, t: int, side: Side, seconds: float) -> bool:
        """One horizon through the speed relaxation; whether it moved an end."""
        t0 = time.perf_counter()
        built = self.build(t)
        left = seconds - (time.perf_counter() - t0)
        relaxed = solve_relaxed(built, max(1.0, 0.7 * left), self.threads)
        if relaxed.status == "infeasible":
            self.record(
                Attempt(t, side, "infeasible", time.perf_counter() - t0, "speed relaxation")
            )
            return True
        if relaxed.status != "feasible":
            self.record(Attempt(t, side, "unknown", time.perf_counter() - t0, "speed relaxation"))
            return False
        left = seconds - (time.perf_counter() - t0)
        outcome = complete(built, relaxed.fixings, max(1.0, left), self.threads)
        if not outcome.has_solution:
            self.relaxed_plans.add(t)
            how = "relaxed plan, no completion"
            self.record(Attempt(t, side, "unknown", time.perf_counter() - t0, how))
            return False
        before = self.hi
        arrival = self.keep(built, outcome, self.settings(seconds))
        self.record(Attempt(t, side, "plan", time.perf_counter() - t0, "relaxed plan", arrival))
        return before is None or arrival < before

    def upper_candidate(self) -> int | None:
        """The middle of the open horizons above ``lo + 1`` that the relaxation may decide."""
        if self.hi is None:
            return None
        open_ = [
            t
            for t in range(self.lo + 2, self.hi)
            if t not in self.relaxed_plans and t not in self.proven
        ]
        return open_[len(open_) // 2] if open_ else None

    def rounds(self) -> None:
        """The relaxation on both sides until nothing is left for it or its share is spent."""
        share = RELAXATION_SHARE * self.clock.budget
        slice_ = max(MIN_SLICE, FIRST_SLICE_SHARE * self.clock.budget)
        while self.open() and self.clock.elapsed() < share:
            moved, tried = False, False
            low = self.lo + 1
            if any((*p, low) not in self.pair_plans for p in self.pairs):
                tried = True
                moved |= self.pair_proof(low, min(slice_, self.clock.left()))
            if not moved and low not in self.relaxed_plans and self.open():
                tried = True
                moved |= self.relaxed(low, "lower", min(slice_, self.clock.left()))
            up = self.upper_candidate()
            if up is not None and self.open():
                tried = True
                moved |= self.relaxed(up, "upper", min(slice_, self.clock.left()))
            if not tried:
                return  # every open horizon has a relaxed plan: the MIP decides
            if not moved:
                slice_ *= 2

    def arrival_mip(self) -> None:
        """``objective: arrival`` at the best plan's horizon, from that plan, for the rest."""
        if self.hi is None or self.result.horizon is None or not self.open():
            return
        import pyomo.environ as pyo

        t0 = time.perf_counter()
        t = self.result.horizon
        mission = load_mission(self.path, steps=t)
        mission.configs["rcp"] = mission.configs["rcp"].model_copy(update={"objective": "arrival"})
        built = self.build(t, mission)
        block = built.ctx.block("rcp")
        block.arrival.setlb(self.lo + 1)
        block.arrival.setub(self.hi)
        start = [
            (v, self.result.values[v.name])
            for v in built.model.component_data_objects(pyo.Var)
            if v.name in self.result.values
        ]
        start.append((block.arrival, float(self.hi)))
        left = self.clock.left() - (time.perf_counter() - t0)
        if left <= 0:
            return
        settings = SolveSettings(time_limit=left, gap=0.0, threads=self.threads)
        outcome = solve_model(built.model, settings, None, None, start)
        arrival = None
        if outcome.has_solution:
            arrival = self.keep(built, outcome, settings)
        status: Outcome = "plan" if arrival is not None else "unknown"
        self.record(Attempt(t, "arrival", status, time.perf_counter() - t0, "arrival MIP", arrival))

    def full_model(self) -> None:
        """The full model at ``lo + 1`` (any feasible plan) with what is left, while it settles
        horizons: what the arrival MIP, bounding stops rather than arrivals, cannot decide."""
        while self.open():
            t = self.lo + 1
            t0 = time.perf_counter()
            built = self.build(t)
            left = self.clock.left() - (time.perf_counter() - t0)
            if left <= 0:
                return
            settings = SolveSettings(time_limit=left, gap=1.0, threads=self.threads, start="routes")
            outcome = solve_with_start(built, settings)
            seconds = time.perf_counter() - t0
            if outcome.has_solution:
                arrival = self.keep(built, outcome, settings)
                self.record(Attempt(t, "lower", "plan", seconds, "model", arrival))
                return
            if outcome.status == "infeasible":
                how = (
                    "speed relaxation"
                    if outcome.termination.endswith(RELAXATION_PROOF)
                    else "model"
                )
                self.record(Attempt(t, "lower", "infeasible", seconds, how))
                continue
            self.record(Attempt(t, "lower", "unknown", seconds, "model"))
            return


def search(
    path: Path,
    time_limit: float,
    threads: int | None = None,
    on_attempt: Callable[[Attempt], None] | None = None,
) -> SearchResult:
    """``T^min`` of the RCP mission in ``path`` within ``time_limit`` seconds of wall clock
    (the whole search); the result holds the best plan and the proven interval."""
    s = _Search(path, time_limit, threads, on_attempt)
    s.construction()
    if s.open():
        s.prioritised()
        s.hardest_pairs()
    if s.open():
        s.rounds()
    if s.open():
        s.arrival_mip()
    if s.open():
        s.full_model()
    s.result.seconds = s.clock.elapsed()
    return s.result
