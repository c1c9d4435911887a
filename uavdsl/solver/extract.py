"""Read a solved Pyomo model back into a plain :class:`Solution`."""

from __future__ import annotations

import datetime as _dt
import math
from typing import Any, Literal

import pyomo.environ as pyo

from uavdsl.assembly.builder import BuiltModel
from uavdsl.contract.plugin import call
from uavdsl.mission.loaded import LoadedMission
from uavdsl.results.solution import (
    Band,
    RequestedGap,
    Solution,
    TimeGridData,
    UavTrajectory,
    Visit,
)
from uavdsl.solver.highs import SolveOutcome, SolveSettings
from uavdsl.version import __version__


def _val(v: Any) -> float:
    x = pyo.value(v, exception=False)
    return 0.0 if x is None else float(x)


def _clean(x: float) -> float:
    """Round solver noise (1e-12 and friends) away so files stay readable."""
    r = round(x, 9)
    return 0.0 if r == 0 else r


def model_size(built: BuiltModel) -> dict[str, int]:
    m = built.model
    rows = sum(1 for _ in m.component_data_objects(pyo.Constraint, active=True))
    cols = 0
    binaries = 0
    for v in m.component_data_objects(pyo.Var):
        if v.fixed:
            continue
        cols += 1
        binaries += int(v.is_binary())
    return {"rows": rows, "columns": cols, "binaries": binaries}


def requested_gap(mission: LoadedMission, settings: SolveSettings) -> RequestedGap:
    """The gap ``settings`` ask HiGHS for, and whether that is the mission's own (so that
    ``uavdsl verify`` can hold an ``optimal`` to the gap the mission asks for)."""
    asked = mission.spec.solver
    used = RequestedGap.asked(settings.gap, settings.options)
    own = used == RequestedGap.asked(asked.gap, asked.options)
    source: Literal["mission", "override"] = "mission" if own else "override"
    return RequestedGap(relative=used[0], absolute=used[1], source=source)


def extract_solution(built: BuiltModel, outcome: SolveOutcome, settings: SolveSettings) -> Solution:
    mission, grid = built.mission, built.mission.grid
    core = built.core
    uavs: list[UavTrajectory] = []
    plugin_series: dict[str, dict[str, list[Any]]] = {}
    if outcome.has_solution:
        for plugin in built.plugins:
            block = built.ctx.block(plugin.name)
            extra = call(plugin, "series", built.ctx, block, mission.config(plugin.name))
            for uid, named in extra.items():
                for name, values in named.items():
                    plugin_series.setdefault(uid, {})[f"{plugin.name}.{name}"] = values
    waypoints = {w.id: w for w in mission.spec.waypoints}
    for uid, u in mission.uavs.items():
        if not outcome.has_solution:
            continue
        fine = grid.T_f

        def series(var: Any, ts: Any = fine, uid: str = uid) -> list[float]:
            return [_clean(_val(var[uid, t])) if (uid, t) in var else 0.0 for t in ts]

        airborne = [round(_val(core.b[uid, k])) for k in grid.K]
        bands: list[Band | None] = []
        for k in grid.K:
            chosen = [
                Band(altitude=u.band_names[i], throttle=u.throttle_names[j])
                for i, j in u.bands
                if _val(core.s[uid, u.band_names[i], u.throttle_names[j], k]) > 0.5
            ]
            bands.append(chosen[0] if chosen else None)
        x, y, z = series(core.x), series(core.y), series(core.z)
        visits = []
        for key in core.d:
            if key[0] != uid or _val(core.d[key]) < 0.5:
                continue
            _, w, k = key
            t = grid.fine_of(k)
            visits.append(
                Visit(
                    waypoint=w,
                    step=k,
                    time=grid.coarse_time(k),
                    distance=math.dist((x[t], y[t], z[t]), waypoints[w].position),
                    score=waypoints[w].score,
                )
            )
        visits.sort(key=lambda v: (v.step, v.waypoint))
        uavs.append(
            UavTrajectory(
                id=uid,
                type=u.type_name,
                t=[grid.time(t) for t in fine],
                x=x,
                y=y,
                z=z,
                vx=series(core.vx),
                vy=series(core.vy),
                climb=series(core.climb),
                descent=series(core.descent),
                ax=series(core.ax),
                ay=series(core.ay),
                fuel=series(core.fuel),
                speed=[_clean(_val(core.speed[uid, t])) for t in fine],
                airborne=airborne,
                band=bands,
                visits=visits,
                series=plugin_series.get(uid, {}),
            )
        )
    terms = (
        {n: _clean(_val(e)) for n, e in built.objective_terms.items()}
        if outcome.has_solution
        else {}
    )
    return Solution(
        mission_name=mission.name,
        status=outcome.status,
        termination=outcome.termination,
        objective=outcome.objective,
        bound=outcome.bound,
        gap=outcome.gap,
        objective_terms=terms,
        build_seconds=round(built.seconds, 3),
        solve_seconds=round(outcome.seconds, 3),
        solver={
            "name": "highs",
            "version": outcome.solver_version,
            **settings.as_dict(),
            "start_used": outcome.start,
            "start_seconds": round(outcome.start_seconds, 3),
            "first_plan_seconds": (
                None if outcome.first_plan_seconds is None else round(outcome.first_plan_seconds, 3)
            ),
            "formulation": mission.spec.formulation,
            "method_used": outcome.method,
            "score_proof_seconds": (
                None
                if outcome.score_proof_seconds is None
                else round(outcome.score_proof_seconds, 3)
            ),
            "score_ceiling": outcome.score_ceiling,
            "score_ceiling_seconds": (
                None
                if outcome.score_ceiling_seconds is None
                else round(outcome.score_ceiling_seconds, 3)
            ),
        },
        requested_gap=requested_gap(mission, settings),
        model_size=model_size(built),
        time_grid=TimeGridData(
            steps=grid.steps,
            dt=grid.dt,
            fine_steps=grid.fine_steps,
            dt_fine=grid.dt_fine,
            t=[grid.time(t) for t in grid.T_f],
            coarse_t=[grid.coarse_time(k) for k in grid.K],
        ),
        uavs=uavs,
        mission=mission.normalised(),
        uavdsl_version=__version__,
        created=_dt.datetime.now(_dt.UTC).isoformat(timespec="seconds"),
    )
