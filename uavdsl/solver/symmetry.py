"""Ordering rows for identical UAVs: a fleet of k identical UAVs has k! copies of every plan.

Two UAVs are identical when every parameter but the id is the same (type, start, end, ground
station, limits, bands) and the mission names neither of them anywhere but in its ``uavs``
entry (no per-UAV value of a plugin, no per-UAV sensor radius). Swapping the trajectories of
two identical UAVs then maps every plan of the model to a plan with the same objective, so
ordering them by a key loses no optimum: for each group ``u₁, u₂, …`` (mission order)
``key(u₁) ≥ key(u₂) ≥ …`` with ``key(u) = Σ_{w,k} c_w d_{u,w}(k)`` and ``c_w`` the waypoint's
position in the list (1, 2, …): UAVs with different visit sets rarely tie.

The rows hold only while the main search runs, and only where the start satisfies them (the
route start hands its routes to identical UAVs in key order, :func:`order_routes`); otherwise
the search runs without them.
"""

from __future__ import annotations

import contextlib
import dataclasses
import itertools
from collections.abc import Iterator, Sequence
from typing import Any

import pyomo.environ as pyo

from uavdsl.assembly.builder import BuiltModel
from uavdsl.solver.routes import Route


def identical_groups(built: BuiltModel) -> list[list[str]]:
    """Groups (two or more, mission order) of interchangeable UAVs."""
    mission = built.mission
    named = _named_elsewhere(mission.normalised(), set(built.ctx.uavs))
    groups: dict[Any, list[str]] = {}
    for uid, p in built.ctx.uavs.items():
        if uid in named:
            continue
        groups.setdefault(dataclasses.replace(p, id=""), []).append(uid)
    return [g for g in groups.values() if len(g) > 1]


def _named_elsewhere(normalised: dict[str, Any], ids: set[str]) -> set[str]:
    """UAV ids that appear in the mission outside their own ``uavs`` entry's ``id``."""
    found: set[str] = set()

    def walk(node: Any) -> None:
        if isinstance(node, dict):
            for key, value in node.items():
                if isinstance(key, str) and key in ids:
                    found.add(key)
                walk(value)
        elif isinstance(node, list | tuple):
            for item in node:
                walk(item)
        elif isinstance(node, str) and node in ids:
            found.add(node)

    for key, value in normalised.items():
        if key in ("uavs", "resolved_uavs"):
            for entry in value if isinstance(value, list) else []:
                walk(
                    {k: v for k, v in entry.items() if k != "id"}
                    if isinstance(entry, dict)
                    else entry
                )
        else:
            walk(value)
    return found


def _weights(built: BuiltModel) -> dict[str, int]:
    return {w.id: i + 1 for i, w in enumerate(built.mission.spec.waypoints)}


def route_key(route: Route, weights: dict[str, int]) -> int:
    return sum(weights[s.waypoint] for s in route.stops)


def order_routes(built: BuiltModel, routes: Sequence[Route]) -> list[Route]:
    """The routes with those of each identical group handed out in descending key order, so a
    start flown from them satisfies the ordering rows."""
    weights = _weights(built)
    by_uav = {r.uav: r for r in routes}
    out = dict(by_uav)
    for group in identical_groups(built):
        present = [u for u in group if u in by_uav]
        ranked = sorted((by_uav[u] for u in present), key=lambda r: -route_key(r, weights))
        for uid, r in zip(present, ranked, strict=True):
            out[uid] = Route(uid, list(r.stops))
    return [out[r.uav] for r in routes]


def _keys(built: BuiltModel, values: dict[int, float]) -> dict[str, float]:
    weights = _weights(built)
    keys = dict.fromkeys(built.ctx.uavs, 0.0)
    for (u, w, _k), v in built.core.d.items():
        keys[u] += weights[w] * values.get(id(v), 0.0)
    return keys


@contextlib.contextmanager
def symmetry_rows(built: BuiltModel, start: list[tuple[Any, float]] | None) -> Iterator[int]:
    """While the search runs: the ordering rows of every identical group that the start
    satisfies (all of them without a start). Yields the number of rows."""
    model = built.model
    groups = identical_groups(built)
    if not groups:
        yield 0
        return
    keys = _keys(built, {id(v): x for v, x in start}) if start is not None else None
    pairs = [
        (a, b)
        for g in groups
        for a, b in itertools.pairwise(g)
        if keys is None or keys[a] >= keys[b] - 1e-6
    ]
    weights = _weights(built)
    parts: dict[str, list[Any]] = {u: [] for pair in pairs for u in pair}
    for (u, w, _k), v in built.core.d.items():
        if u in parts:
            parts[u].append(weights[w] * v)
    pairs = [(a, b) for a, b in pairs if parts[a] and parts[b]]
    terms = {u: sum(p) for u, p in parts.items() if p}
    model.uav_order = pyo.Constraint(
        range(len(pairs)),
        rule=lambda _m, i: terms[pairs[i][0]] >= terms[pairs[i][1]],
        doc="identical UAVs in descending visit key (uavdsl.solver.symmetry)",
    )
    try:
        yield len(pairs)
    finally:
        model.del_component("uav_order")
