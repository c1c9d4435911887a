"""The interactive figure (``uavdsl plot -o plan.html``): plotly, one self-contained HTML file.

The map holds the tracks (hover: time, altitude, speed, fuel of every fine point), the waypoints
with their windows and visits, and every zone a plugin reports through ``map_zones``; the
altitude, speed and fuel panels share the time axis. Needs ``pip install 'uavdsl[html]'``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

from uavdsl.results.files import write_text_atomic

if TYPE_CHECKING:
    from uavdsl.contract.registry import Registry
    from uavdsl.results.solution import Solution


def html_figure(sol: Solution, registry: Registry | None = None) -> Any:
    """The plotly figure of a solution."""
    from plotly.subplots import make_subplots

    from uavdsl.contract.plugin import call
    from uavdsl.contract.resolved import plugins_of
    from uavdsl.exports.plan import uav_colour
    from uavdsl.loading.loader import EMBEDDED, load_mission_data

    mission = load_mission_data(sol.mission, EMBEDDED, registry)
    fig = make_subplots(
        rows=3,
        cols=2,
        column_widths=[0.58, 0.42],
        specs=[[{"rowspan": 3}, {}], [None, {}], [None, {}]],
        subplot_titles=("map (km)", "altitude (km)", "speed (km/h)", "fuel (% of capacity)"),
        shared_xaxes=False,
    )
    for plugin in plugins_of(mission):
        for z in call(plugin, "map_zones", mission, mission.configs[plugin.name]):
            ring = [*z.footprint, z.footprint[0]]
            fig.add_scatter(
                x=[p[0] for p in ring], y=[p[1] for p in ring], fill="toself", mode="lines",
                name=z.label or z.id, legendgroup=z.kind,
                line={"color": "firebrick" if z.exclusion else "royalblue", "width": 1},
                opacity=0.35, hoverinfo="name", row=1, col=1,
            )  # fmt: skip
    visits = {v.waypoint: (u.id, v.time) for u in sol.uavs for v in u.visits}
    wps = mission.spec.waypoints
    fig.add_scatter(
        x=[w.position[0] for w in wps], y=[w.position[1] for w in wps], mode="markers+text",
        text=[w.id for w in wps], textposition="top right", name="waypoints",
        marker={"symbol": "square", "size": 9,
                "color": ["seagreen" if w.id in visits else "crimson" for w in wps]},
        hovertext=[
            f"{w.id}: window {w.window or 'horizon'}; "
            + (f"visited by {visits[w.id][0]} at {visits[w.id][1]:g} h" if w.id in visits
               else "not visited")
            for w in wps
        ],
        hoverinfo="text", row=1, col=1,
    )  # fmt: skip
    for i, u in enumerate(sol.uavs):
        r, g, b = uav_colour(i)
        colour = f"rgb({r},{g},{b})"
        params = mission.uavs.get(u.id)
        capacity = params.fuel_capacity if params is not None else max(u.fuel) or 1.0
        hover = [
            f"{u.id} t={t:.3f} h<br>z={z:.2f} km, |v|={math.hypot(vx, vy):.0f} km/h"
            f"<br>fuel {f:.1f} kg"
            for t, z, vx, vy, f in zip(u.t, u.z, u.vx, u.vy, u.fuel, strict=True)
        ]
        common = {"legendgroup": u.id, "line": {"color": colour}}
        fig.add_scatter(x=u.x, y=u.y, mode="lines+markers", name=f"{u.id} ({u.type})",
                        hovertext=hover, hoverinfo="text", marker={"size": 4}, row=1, col=1,
                        **common)  # fmt: skip
        fig.add_scatter(x=u.t, y=u.z, mode="lines", showlegend=False, row=1, col=2, **common)
        speed = [math.hypot(a, b) for a, b in zip(u.vx, u.vy, strict=True)]
        fig.add_scatter(x=u.t, y=speed, mode="lines", showlegend=False, row=2, col=2, **common)
        share = [100.0 * f / capacity for f in u.fuel]
        fig.add_scatter(x=u.t, y=share, mode="lines", showlegend=False, row=3, col=2, **common)
    fig.update_xaxes(title_text="time (h)", row=3, col=2)
    fig.update_yaxes(scaleanchor="x", scaleratio=1, row=1, col=1)
    fig.update_layout(
        title=f"{sol.mission_name}: {sol.status}", height=800, legend={"orientation": "h"}
    )
    return fig


def write_html(sol: Solution, path: Path, registry: Registry | None = None) -> Path:
    """Write the figure as one HTML file with plotly.js inside (works offline)."""
    fig = html_figure(sol, registry)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_text_atomic(path, fig.to_html(include_plotlyjs=True, full_html=True))
    return path
