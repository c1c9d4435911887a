"""Plots of a solution: ground track with waypoints and airspaces, altitude, speed and fuel.

Needs the optional dependency matplotlib (``pip install uavdsl[plot]``).
"""

from __future__ import annotations

import io
import math
from pathlib import Path
from typing import Any

from uavdsl.results.files import write_bytes_atomic
from uavdsl.results.solution import Solution


def plot_solution(sol: Solution, path: Path) -> Path:
    """Write a PNG with the ground track (left) and altitude / speed / fuel profiles (right)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(13, 7))
    grid = fig.add_gridspec(3, 2, width_ratios=(1.3, 1))
    ax_map = fig.add_subplot(grid[:, 0])
    ax_alt = fig.add_subplot(grid[0, 1])
    ax_spd = fig.add_subplot(grid[1, 1], sharex=ax_alt)
    ax_fuel = fig.add_subplot(grid[2, 1], sharex=ax_alt)

    _airspaces(ax_map, sol.mission)
    wps = {w["id"]: w for w in sol.mission.get("waypoints", [])}
    visited = sol.visited()
    for wid, w in wps.items():
        x, y = w["position"][0], w["position"][1]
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
        ax_alt.plot(u.t, u.z, color=c, label=u.id)
        ax_spd.plot(u.t, [math.hypot(a, b) for a, b in zip(u.vx, u.vy, strict=True)], color=c)
        ax_spd.plot(u.t, u.speed, color=c, ls=":", lw=0.8)
        ax_fuel.plot(u.t, u.fuel, color=c)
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
    ax_alt.set_ylabel("altitude (km)")
    ax_spd.set_ylabel("|v| (km/h)\n(dotted: band θ)")
    ax_fuel.set_ylabel("fuel (kg)")
    ax_fuel.set_xlabel("time (h)")
    for ax in (ax_alt, ax_spd, ax_fuel):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    plt.close(fig)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_bytes_atomic(path, buf.getvalue())  # temp file + rename; never through a link
    return path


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


def _airspaces(ax: Any, mission: dict[str, Any]) -> None:
    """Draw airspace footprints (grey) and wind-zone footprints (dashed blue) as they are at
    t = 0 (a moving or temporary shape is marked so); half-space shapes are clipped to the area."""
    from matplotlib.patches import Polygon

    area = mission["area"]
    for zone in (mission.get("airspaces") or {}).get("zones", []):
        footprint = _footprint(zone, area)
        if footprint:
            ax.add_patch(Polygon(footprint[0], closed=True, alpha=0.25, color="tab:gray"))
            ax.annotate(_label(zone), footprint[1], ha="center", fontsize=8, color="dimgray")
    for zone in (mission.get("wind") or {}).get("zones", []):
        footprint = _footprint(zone, area)
        if footprint:
            ax.add_patch(
                Polygon(footprint[0], closed=True, fill=False, ls="--", ec="tab:blue", alpha=0.6)
            )
            ax.annotate(_label(zone), footprint[1], ha="center", fontsize=8, color="tab:blue")


def _label(zone: dict[str, Any]) -> str:
    moving = " (moves)" if zone.get("velocity") else ""
    timed = " (temporary)" if zone.get("active") else ""
    return f"{zone['id']}{moving}{timed}"


def _footprint(
    zone: dict[str, Any], area: dict[str, Any]
) -> tuple[list[tuple[float, float]], tuple[float, float]] | None:
    from uavdsl.mission.shapes import ShapeSpec, clip_to_box

    keys = ("halfspaces", "box", "prism")
    shape = ShapeSpec.model_validate({k: v for k, v in zone.items() if k in keys})
    verts = clip_to_box(shape.halfspaces_list(), area["min"], area["max"])
    if len(verts) < 3:
        return None
    pts = sorted({(round(float(v[0]), 6), round(float(v[1]), 6)) for v in verts})
    cx = sum(p[0] for p in pts) / len(pts)
    cy = sum(p[1] for p in pts) / len(pts)
    pts.sort(key=lambda p: math.atan2(p[1] - cy, p[0] - cx))
    return pts, (cx, cy)
