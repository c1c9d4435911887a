"""Plots of a solution: ground track with waypoints, altitude, speed and fuel, and every active
plugin's layers (airspaces, wind zones, …) through its ``draw`` hook.

The core's own layers (flown tracks, fine points, waypoints, visits, the profiles) are drawn here;
plugins get the axes as :class:`uavdsl.contract.plugin.Views`, so this module names no plugin.
Needs the optional dependency matplotlib (``pip install uavdsl[plot]``). The figure is a bare
``matplotlib.figure.Figure`` (not pyplot's): no backend is selected or changed, and nothing is
shown or kept open behind the caller's back.
"""

from __future__ import annotations

import io
import math
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from uavdsl.results.files import write_bytes_atomic
from uavdsl.results.solution import Solution

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from uavdsl.contract.plugin import Views
    from uavdsl.contract.registry import Registry
    from uavdsl.mission.shapes import ShapeSpec


def plot_solution(sol: Solution, path: Path, registry: Registry | None = None) -> Path:
    """Write a PNG with the ground track (left) and altitude / speed / fuel profiles (right)."""
    fig = solution_figure(sol, registry=registry)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_bytes_atomic(path, buf.getvalue())  # temp file + rename; never through a link
    return path


def solution_figure(sol: Solution, ax: Any = None, registry: Registry | None = None) -> Figure:
    """The plot as a figure: with ``ax`` (a matplotlib ``Axes``) only the top view, drawn into
    it (its figure is returned); else a new figure with the top view and the three profiles.

    The mission embedded in the solution is loaded with ``registry`` (default: the installed
    plugins) and every active plugin's ``draw`` hook runs in build order after the core's
    layers, so the tracks keep their colours whatever the plugins draw.
    """
    from matplotlib.figure import Figure

    from uavdsl.contract.plugin import Views, call
    from uavdsl.contract.registry import discover
    from uavdsl.mission.loader import load_mission_data

    if ax is None:
        fig = Figure(figsize=(13, 7))
        grid = fig.add_gridspec(3, 2, width_ratios=(1.3, 1))
        ax_map = fig.add_subplot(grid[:, 0])  # first: fig.axes lists map, altitude, speed, fuel
        ax_alt = fig.add_subplot(grid[0, 1])
        views = Views(
            map=ax_map,
            altitude=ax_alt,
            speed=fig.add_subplot(grid[1, 1], sharex=ax_alt),
            fuel=fig.add_subplot(grid[2, 1], sharex=ax_alt),
        )
    else:
        views = Views(map=ax)
        fig = ax.figure
    registry = registry or discover()
    mission = load_mission_data(sol.mission, registry=registry)
    _core_layers(sol, views)
    for plugin in registry.ordered(mission.active):
        call(plugin, "draw", mission, sol, mission.configs[plugin.name], views)
    _labels(sol, views)
    if ax is None:
        fig.tight_layout()
    return fig


def _core_layers(sol: Solution, views: Views) -> None:
    """Waypoints (green: visited, red: not), flown tracks with their fine points, visit rings,
    and the altitude / speed / fuel profiles on the panels that exist."""
    ax_map = views.map
    visited = sol.visited()
    for w in sol.mission.get("waypoints", []):
        wid, x, y = w["id"], w["position"][0], w["position"][1]
        ax_map.plot(x, y, "s", color="tab:green" if wid in visited else "tab:red", ms=7)
        ax_map.annotate(wid, (x, y), textcoords="offset points", xytext=(5, 5), fontsize=8)
    for u in sol.uavs:
        xs, ys = flown_track(u, sol.time_grid.dt_fine)
        (line,) = ax_map.plot(xs, ys, "-", lw=1.2, label=f"{u.id} ({u.type})")
        c = line.get_color()
        ax_map.plot(u.x, u.y, ".", color=c, ms=3)  # the fine points
        for v in u.visits:
            t = v.step * (sol.time_grid.fine_steps + 1)
            ax_map.plot(u.x[t], u.y[t], "o", mfc="none", mec=c, ms=10)
        if views.altitude is not None:
            views.altitude.plot(u.t, u.z, color=c, label=u.id)
        if views.speed is not None:
            speeds = [math.hypot(a, b) for a, b in zip(u.vx, u.vy, strict=True)]
            views.speed.plot(u.t, speeds, color=c)
            views.speed.plot(u.t, u.speed, color=c, ls=":", lw=0.8)
        if views.fuel is not None:
            views.fuel.plot(u.t, u.fuel, color=c)


def _labels(sol: Solution, views: Views) -> None:
    """Axis labels, legend and title, after every layer (so plugins' labelled layers show)."""
    ax_map = views.map
    ax_map.set_aspect("equal", adjustable="datalim")
    ax_map.set_xlabel("x (km)")
    ax_map.set_ylabel("y (km)")
    ax_map.legend(loc="best", fontsize=8)
    title = (
        f"{sol.mission_name}: {sol.status}, objective {sol.objective:.5g}"
        if sol.objective
        else sol.mission_name
    )
    ax_map.set_title(title)
    panels = (
        (views.altitude, "altitude (km)"),
        (views.speed, "|v| (km/h)\n(dotted: band θ)"),
        (views.fuel, "fuel (kg)"),
    )
    for ax, label in panels:
        if ax is not None:
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
    if views.fuel is not None:
        views.fuel.set_xlabel("time (h)")


def flown_track(u: Any, dt: float, samples: int = 8) -> tuple[list[float], list[float]]:
    """The ground track as flown: between fine points the parabola ``r_t + (v_t + w̃_t) τ +
    a_t τ²/2`` (the wind drift from the plan's drift series), not the chord."""
    n = len(u.t)

    def drift(axis: str) -> list[float]:
        total = [0.0] * n
        for name, values in u.series.items():
            if name.endswith(f"drift_{axis}"):
                for t, w in enumerate(values[:n]):
                    total[t] += float(w or 0.0)
        return total

    wx, wy = drift("x"), drift("y")
    xs, ys = [u.x[0]], [u.y[0]]
    for t in range(n - 1):
        for i in range(1, samples + 1):
            tau = dt * i / samples
            xs.append(u.x[t] + (u.vx[t] + wx[t]) * tau + u.ax[t] * tau * tau / 2)
            ys.append(u.y[t] + (u.vy[t] + wy[t]) * tau + u.ay[t] * tau * tau / 2)
    return xs, ys


# --- helpers for plugins' draw hooks ----------------------------------------------------------


def shape_label(zone_id: str, shape: ShapeSpec) -> str:
    """The shape's id, marked ``(moves)`` / ``(temporary)``: the plot shows it as given at
    ``t = 0``, which is not where or when it always is."""
    moving = " (moves)" if shape.velocity else ""
    timed = " (temporary)" if shape.active else ""
    return f"{zone_id}{moving}{timed}"


def shape_footprint(
    shape: ShapeSpec, lo: Sequence[float], hi: Sequence[float]
) -> tuple[list[tuple[float, float]], tuple[float, float]] | None:
    """The shape's footprint as given at ``t = 0``: its half-spaces clipped to the box
    ``[lo, hi]`` (e.g. the mission area) and seen from above (:func:`uavdsl.mission.shapes.
    footprint`) — the convex hull's corners and their centre, or ``None`` when nothing of it
    shows from above."""
    from uavdsl.mission.shapes import footprint

    hull, _, _ = footprint(shape.halfspaces_list(), lo, hi)
    if len(hull) < 3:
        return None
    cx = sum(p[0] for p in hull) / len(hull)
    cy = sum(p[1] for p in hull) / len(hull)
    return hull, (cx, cy)
