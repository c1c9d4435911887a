"""The verification engine: ``uavdsl verify``.

The model only ever sees *linearised* norms (inscribed polygons and polyhedra), big-M
disjunctions and a solver that stops at a feasibility tolerance. The verification replays the
plain data of a :class:`~uavdsl.results.solution.Solution` against its mission with **true
Euclidean norms**, exact geometry and the paper's discrete dynamics, so that a modelling bug (a
wrong sign, a missing row, a polygon that is not inscribed) or an edited file shows up as a
violation instead of hiding behind the solver's "optimal". It never touches Pyomo or the built
model: everything is recomputed from the mission and the numbers in ``solution.json``.

The engine checks the file itself (grid, times, finiteness, summary); then every active plugin
``replay``s (fills the replay slots: wind drift, extra fuel flows, band speeds) and ``verify``s
its own rules, skipping members that another plugin replaced — the same plugins, in the same
order, as the build. It names no plugin.

Indices follow the paper: fine step ``t ∈ 0..N`` with ``N = (n_f+1)T``, coarse index
``k = t // (n_f+1)``; controls (``ax, ay, climb, descent``) act on ``[t, t+1)``.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

from uavdsl.contract.plugin import call
from uavdsl.contract.replay import ReplayUav, VerifyContext
from uavdsl.contract.resolved import PluginSet, plugins_of
from uavdsl.loading.loader import EMBEDDED, load_mission_data
from uavdsl.mission.loaded import LoadedMission
from uavdsl.results.objective import relative_gap, within_gap
from uavdsl.results.report import OBJECTIVE_TOL, TIME_TOL, VerifyReport, Violation
from uavdsl.results.solution import DEFAULT_ABS_GAP, RequestedGap, Solution, UavTrajectory

if TYPE_CHECKING:
    from uavdsl.contract.registry import Registry

#: Fine-step series of every trajectory, in the order of ``solution.json``.
FINE_SERIES = ("t", "x", "y", "z", "vx", "vy", "climb", "descent", "ax", "ay", "fuel", "speed")
#: HiGHS also stops when the absolute gap falls below this (its default ``mip_abs_gap``).
ABS_GAP = DEFAULT_ABS_GAP


def verify_solution(
    sol: Solution, mission: LoadedMission | None = None, registry: Registry | None = None
) -> VerifyReport:
    """Replay ``sol`` against ``mission`` (default: the mission embedded in the solution, loaded
    with ``registry``, by default the installed plugins) with the plugins the mission resolved to.

    Raises :class:`~uavdsl.mission.problems.MissionError` when the embedded mission does not
    load any more (e.g. a plugin it used is not installed).
    """
    loaded = mission if mission is not None else load_mission_data(sol.mission, EMBEDDED, registry)
    plugins = plugins_of(loaded)
    replaced = plugins.replaced
    report = VerifyReport()
    uavs = _check_format(sol, loaded, report)
    ctx = VerifyContext(loaded, sol, {u.id: u for u in uavs}, replaced, report)
    if uavs:
        for p in plugins:
            call(p, "replay", ctx, loaded.configs[p.name])
        for p in plugins:
            report.violations += call(p, "verify", ctx, loaded.configs[p.name])
    report.violations += _check_summary(ctx, plugins)
    return report


# --- the file itself -------------------------------------------------------------------------


def _fail(
    report: VerifyReport, uav: str | None, hours: float | None, msg: str, excess: float = 1.0
) -> None:
    report.violations.append(Violation("format", uav, hours, msg, excess))


def _check_format(sol: Solution, mission: LoadedMission, report: VerifyReport) -> list[ReplayUav]:
    """Grid, times, UAV ids, types, series lengths, finite numbers, bands, airborne flags.

    A trajectory that does not fit is not replayed: a NaN compares false with every limit, so a
    check on it would pass silently.
    """
    grid, tg = mission.grid, sol.time_grid
    report.checks["format"] = 1
    embedded = sol.mission.get("name")
    if sol.mission_name != embedded:
        _fail(
            report,
            None,
            None,
            f"mission_name {sol.mission_name!r} is not the embedded mission's name {embedded!r}",
        )
    if (tg.steps, tg.fine_steps) != (grid.steps, grid.fine_steps) or not (
        math.isfinite(tg.dt) and math.isclose(tg.dt, grid.dt, rel_tol=1e-12)
    ):
        _fail(
            report,
            None,
            None,
            f"time grid T={tg.steps}, dt={tg.dt:g} h, n_f={tg.fine_steps} differs from the "
            f"mission's T={grid.steps}, dt={grid.dt:g} h, n_f={grid.fine_steps}",
        )
        return []
    for name, values, expected in (
        ("time_grid.t", tg.t, [grid.time(t) for t in grid.T_f]),
        ("time_grid.coarse_t", tg.coarse_t, [grid.coarse_time(k) for k in grid.K]),
        ("time_grid.dt_fine", [tg.dt_fine], [grid.dt_fine]),
    ):
        bad = _time_mismatch(values, expected)
        if bad is not None:
            _fail(report, None, bad[1], f"{name}: {bad[0]}", bad[2])
    if sol.status in ("optimal", "feasible") and not sol.uavs:
        _fail(report, None, None, f"status {sol.status} but no trajectories to verify")
    if not sol.uavs:
        if sol.status not in ("optimal", "feasible"):
            _fail(report, None, None, f"no trajectories to verify (status {sol.status})")
        return []
    if sol.status not in ("optimal", "feasible"):
        _fail(report, None, None, f"status {sol.status} but the file holds trajectories")
    out: list[ReplayUav] = []
    seen: set[str] = set()
    for traj in sol.uavs:
        report.checks["format"] += 1
        u = _check_trajectory(traj, mission, seen, report)
        if u is not None:
            out.append(u)
    for uid in mission.uavs:
        if uid not in seen:
            _fail(report, uid, None, "UAV of the mission has no trajectory")
    return out


def _time_mismatch(
    values: list[float], expected: list[float]
) -> tuple[str, float | None, float] | None:
    """(message, time in hours, amount) of the first entry off the grid, ``None`` if none."""
    if len(values) != len(expected):
        n = len(expected)
        return f"{len(values)} entries, the mission's grid has {n}", None, abs(len(values) - n)
    for i, (v, e) in enumerate(zip(values, expected, strict=True)):
        if not (math.isfinite(v) and abs(v - e) <= TIME_TOL * max(1.0, abs(e))):
            off = abs(v - e) if math.isfinite(v) else 1.0
            return f"entry {i} is {v!r} h, the mission's grid has {e:.9g} h", e, off
    return None


def _check_trajectory(
    traj: UavTrajectory, mission: LoadedMission, seen: set[str], report: VerifyReport
) -> ReplayUav | None:
    grid = mission.grid
    params = mission.uavs.get(traj.id)
    if params is None:
        _fail(report, traj.id, None, "UAV is not part of the mission")
        return None
    if traj.id in seen:
        _fail(report, traj.id, None, "UAV appears twice in the solution")
        return None
    seen.add(traj.id)
    if traj.type != params.type_name:
        _fail(report, traj.id, None, f"type {traj.type!r} differs from {params.type_name!r}")
        return None
    n_fine, n_coarse = grid.n_fine + 1, grid.steps + 1
    bad = [
        f"{name} has {len(getattr(traj, name))}"
        for name in FINE_SERIES
        if len(getattr(traj, name)) != n_fine
    ] + [
        f"{name} has {len(getattr(traj, name))}"
        for name in ("airborne", "band")
        if len(getattr(traj, name)) != n_coarse
    ]
    if bad:
        _fail(
            report,
            traj.id,
            None,
            f"series lengths do not fit the grid ({n_fine} fine, {n_coarse} coarse steps): "
            + ", ".join(bad),
        )
        return None
    ok = True
    for name in FINE_SERIES:
        for t, value in enumerate(getattr(traj, name)):
            if not math.isfinite(value):
                _fail(report, traj.id, grid.time(t), f"{name} is {value!r}, not a finite number")
                ok = False
                break
    for name, values in traj.series.items():
        owner = name.split(".", 1)[0]
        if owner not in mission.active or "." not in name:
            _fail(report, traj.id, None, f"series {name} belongs to no active plugin")
            ok = False
            continue
        bad_t = next((i for i, v in enumerate(values) if not _finite_or_text(v)), None)
        if bad_t is not None:
            _fail(
                report, traj.id, None, f"series {name}[{bad_t}] = {values[bad_t]!r} is not finite"
            )
            ok = False
    for visit in traj.visits:
        numbers = (visit.time, visit.distance, visit.score)
        if not all(math.isfinite(x) for x in numbers):
            _fail(report, traj.id, None, f"visit of {visit.waypoint} has a non-finite number")
            ok = False
    mismatch = _time_mismatch(traj.t, [grid.time(t) for t in grid.T_f])
    if mismatch is not None:
        _fail(report, traj.id, mismatch[1], f"times t: {mismatch[0]}", mismatch[2])
        ok = False
    for k, flag in enumerate(traj.airborne):
        if flag not in (0, 1):
            _fail(report, traj.id, grid.coarse_time(k), f"airborne flag {flag} is not 0 or 1")
            ok = False
    bands: list[tuple[int, int] | None] = []
    for k, b in enumerate(traj.band):
        if b is None:
            bands.append(None)
        elif b.altitude in params.band_names and b.throttle in params.throttle_names:
            bands.append(
                (params.band_names.index(b.altitude), params.throttle_names.index(b.throttle))
            )
        else:
            bands.append(None)
            _fail(
                report,
                traj.id,
                grid.coarse_time(k),
                f"band {b.altitude}/{b.throttle} is not a band of type {params.type_name}",
            )
            ok = False
    return ReplayUav(traj, params, bands) if ok else None


def _finite_or_text(v: Any) -> bool:
    if isinstance(v, bool) or v is None or isinstance(v, str):
        return True
    if isinstance(v, int | float):
        return math.isfinite(v)
    return True


# --- the summary -----------------------------------------------------------------------------


def _check_summary(ctx: VerifyContext, plugins: PluginSet) -> list[Violation]:
    """Objective = Σ terms (each recomputed by its plugin), the gap from objective and bound,
    a status that the numbers support."""
    sol, out = ctx.solution, list[Violation]()
    ctx.count("summary")
    if sol.status not in ("optimal", "feasible"):
        return out
    values = [sol.objective, sol.bound, sol.gap, *sol.objective_terms.values()]
    if any(v is not None and not math.isfinite(v) for v in values):
        return [ctx.violation("summary", None, None, "objective, bound or gap not finite", 1.0)]
    if sol.objective is None:
        return [ctx.violation("summary", None, None, f"status {sol.status} without objective", 1)]
    expected = {
        m.full_name(p.name)
        for p in plugins
        for m in p.objective_terms
        if ctx.built(m.full_name(p.name))
    }
    for name in sorted(set(sol.objective_terms) - expected):
        out.append(ctx.violation("summary", None, None, f"unknown objective term {name}", 1.0))
    total = sum(sol.objective_terms.values())
    if abs(total - sol.objective) > 1e-6 + OBJECTIVE_TOL * abs(sol.objective):
        out.append(
            ctx.violation(
                "summary",
                None,
                None,
                f"objective {sol.objective:.9g} is not the sum {total:.9g} of its terms",
                abs(total - sol.objective),
            )
        )
    unchecked = sorted(set(sol.objective_terms) & expected - ctx.terms_checked)
    if unchecked:
        ctx.skip("objective", f"not recomputed by their plugins: {', '.join(unchecked)}")
    if sol.bound is not None:
        if sol.bound < sol.objective - 1e-6 - OBJECTIVE_TOL * abs(sol.objective):
            out.append(
                ctx.violation(
                    "summary",
                    None,
                    None,
                    f"bound {sol.bound:.9g} lies below the objective {sol.objective:.9g} of a "
                    "maximisation",
                    sol.objective - sol.bound,
                )
            )
        gap = relative_gap(sol.objective, sol.bound)
        if (gap is None) != (sol.gap is None) or (
            gap is not None and sol.gap is not None and abs(gap - sol.gap) > 1e-6 + 1e-6 * gap
        ):
            out.append(
                ctx.violation(
                    "summary",
                    None,
                    None,
                    f"gap {sol.gap!r} is not |bound − objective|/|objective| = {gap!r}",
                    abs((gap or 0.0) - (sol.gap or 0.0)),
                )
            )
    found, wanted = _requested_gap(ctx)
    out += found
    if sol.status == "optimal":
        out += _check_optimal(ctx, wanted)
    return out


def _check_optimal(ctx: VerifyContext, wanted: tuple[float, float, str]) -> list[Violation]:
    """``optimal`` only when the bound lies within the gap the solve was asked for: the
    mission's own (recomputed from the mission, whatever the file records) unless the file
    says the solve overrode it; then at least the recorded requested gap."""
    sol, out = ctx.solution, list[Violation]()
    relative, absolute, what = wanted
    gap = relative_gap(sol.objective, sol.bound)
    if not within_gap(sol.objective, sol.bound, relative, absolute):
        shown = "undefined" if gap is None else f"{gap:.6g}"
        out.append(
            ctx.violation(
                "summary",
                None,
                None,
                f"status optimal with gap {shown} above {what} {relative:g} "
                f"(absolute {absolute:g})",
                1.0 if gap is None else gap - relative,
            )
        )
    return out


def _requested_gap(ctx: VerifyContext) -> tuple[list[Violation], tuple[float, float, str]]:
    """The checks of ``requested_gap`` and the (relative, absolute, wording) gap that
    ``optimal`` must meet. A version-1 file records none: the gap is unknown (a note), and its
    ``solver.gap`` is all there is to hold it to."""
    sol, out = ctx.solution, list[Violation]()
    section = ctx.mission.spec.solver
    mission_rel, mission_abs = RequestedGap.asked(section.gap, section.options)
    rg = sol.requested_gap
    recorded = sol.solver.get("gap")
    if rg is None:
        if sol.version >= 2:
            msg = f"requested_gap is missing from a version-{sol.version} solution"
            out.append(ctx.violation("summary", None, None, msg, 1.0))
            return out, (mission_rel, mission_abs, "the mission's requested gap")
        ctx.skip(
            "summary",
            "requested gap unknown: a version-1 file records none, so `optimal` is held to its "
            "solver.gap, which may have come from the command line",
        )
        wanted = _number(recorded)
        return out, (1e-4 if wanted is None else wanted, ABS_GAP, "the recorded solver.gap")
    if not all(math.isfinite(x) and x >= 0 for x in (rg.relative, rg.absolute)):
        msg = f"requested gap {rg.relative!r} (absolute {rg.absolute!r}) is not a number >= 0"
        out.append(ctx.violation("summary", None, None, msg, 1.0))
        return out, (mission_rel, mission_abs, "the mission's requested gap")
    if recorded is not None and _number(recorded) != rg.relative:
        msg = f"solver.gap {recorded!r} is not the requested gap {rg.relative:g}"
        value = _number(recorded)
        out.append(
            ctx.violation(
                "summary", None, None, msg, abs(value - rg.relative) if value is not None else 1.0
            )
        )
    if rg.source == "override":
        return out, (rg.relative, rg.absolute, "the requested gap (an override)")
    if not (
        math.isclose(rg.relative, mission_rel, rel_tol=1e-12)
        and math.isclose(rg.absolute, mission_abs, rel_tol=1e-12)
    ):
        out.append(
            ctx.violation(
                "summary",
                None,
                None,
                f"requested gap {rg.relative:g} (absolute {rg.absolute:g}) is not the "
                f"{mission_rel:g} (absolute {mission_abs:g}) that the mission's solver section "
                "asks for",
                max(abs(rg.relative - mission_rel), abs(rg.absolute - mission_abs)),
            )
        )
    return out, (mission_rel, mission_abs, "the mission's requested gap")


def _number(x: object) -> float | None:
    """``x`` as a finite float, ``None`` if it is none (a hostile file may hold anything)."""
    if isinstance(x, bool) or not isinstance(x, int | float) or not math.isfinite(x):
        return None
    return float(x)
