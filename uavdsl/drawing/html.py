"""The interactive figure (``uavdsl plot -o plan.html``): plotly, one self-contained HTML file.

The map holds the tracks (hover: time, altitude, speed, fuel of every fine point), the waypoints
with their windows and visits, start, home and ground-station markers, every zone a plugin
reports through ``map_zones`` and, for a mission with an ``origin``, a latitude/longitude
graticule; the altitude, speed and fuel panels share the time axis. Needs
``pip install 'uavdsl[html]'``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

from uavdsl.results.files import write_text_atomic

if TYPE_CHECKING:
    from uavdsl.contract.registry import Registry
    from uavdsl.mission.loaded import LoadedMission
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
    _markers(fig, sol, mission)
    _map_extent(fig, mission)
    fig.update_xaxes(title_text="time (h)", row=3, col=2)
    fig.update_yaxes(scaleanchor="x", scaleratio=1, row=1, col=1)
    fig.update_layout(
        title=f"{sol.mission_name}: {sol.status}", height=800, legend={"orientation": "h"}
    )
    return fig


#: Start, home and ground-station markers: plotly symbol and size (pixels) of one alone at its
#: place; the order in which the markers of one place are drawn, the largest first.
MARKERS = {
    "ground station": ("star", 16),
    "start": ("triangle-up", 11),
    "home": ("triangle-down", 7),
}
#: Markers sharing a place (0.5 % of the area, as in the matplotlib figure) nest: the last one
#: drawn is :data:`NEST_SMALLEST` pixels and each one before it :data:`NEST` pixels larger.
NEST = 5
NEST_SMALLEST = 8


def _markers(fig: Any, sol: Solution, mission: LoadedMission) -> None:
    """Every UAV's ground station, start and home (the plan's end) in its colour, each named on
    hover and in the legend (``A start``), grouped with its track. The plotly map cannot shift a
    marker by pixels as the matplotlib figure does, so markers sharing a place nest instead:
    kind by kind in :data:`MARKERS`' order and UAV by UAV, each smaller than the one before and
    drawn over it, so every one shows as a ring round the next."""
    from uavdsl.drawing.places import Mark, clusters, place_tolerance
    from uavdsl.exports.plan import uav_colour

    tol = place_tolerance(mission)
    marks: list[Mark] = []
    for u in sol.uavs:
        params = mission.uavs.get(u.id)
        if params is not None:
            marks.append((*params.ground_station[:2], u.id, "ground station"))
        marks += [(u.x[0], u.y[0], u.id, "start"), (u.x[-1], u.y[-1], u.id, "home")]
    index = {u.id: i for i, u in enumerate(sol.uavs)}
    kinds = list(MARKERS)
    for group in clusters(marks, tol):
        group.sort(key=lambda m: (kinds.index(m[3]), index[m[2]]))
        for j, (x, y, uid, kind) in enumerate(group):
            symbol, size = MARKERS[kind]
            if len(group) > 1:
                size = NEST_SMALLEST + NEST * (len(group) - 1 - j)
            r, g, b = uav_colour(index[uid])
            fig.add_scatter(
                x=[x], y=[y], mode="markers", name=f"{uid} {kind}", legendgroup=uid,
                marker={"symbol": symbol, "size": size, "color": f"rgb({r},{g},{b})",
                        "line": {"color": "black", "width": 1}},
                hovertext=f"{uid} {kind} ({x:.2f}, {y:.2f}) km", hoverinfo="text", row=1, col=1,
            )  # fmt: skip


def _map_extent(fig: Any, mission: LoadedMission) -> None:
    """The map shows the mission area; with an ``origin``, under a latitude/longitude
    graticule (grey dotted lines, labelled in degrees inside the left and bottom edges)."""
    from uavdsl.drawing.graticule import graticule
    from uavdsl.mission.geo import LocalFrame

    (x0, y0, _), (x1, y1, _) = mission.spec.area.min, mission.spec.area.max
    pad = 0.03 * max(x1 - x0, y1 - y0)
    lo, hi = (x0 - pad, y0 - pad), (x1 + pad, y1 + pad)
    fig.update_xaxes(range=[lo[0], hi[0]], row=1, col=1)
    fig.update_yaxes(range=[lo[1], hi[1]], row=1, col=1)
    if mission.spec.origin is None:
        return
    labels: list[tuple[float, float, str]] = []
    for line in graticule(LocalFrame.of(mission.spec.origin), lo, hi):
        fig.add_scatter(
            x=list(line.xs), y=list(line.ys), mode="lines", name=line.label,
            legendgroup="graticule", showlegend=False, hoverinfo="name",
            line={"color": "gray", "width": 0.6, "dash": "dot"}, opacity=0.7, row=1, col=1,
        )  # fmt: skip
        if line.anchor is not None:
            labels.append((line.anchor[0], line.anchor[1], line.label))
    if labels:
        fig.add_scatter(
            x=[p[0] for p in labels], y=[p[1] for p in labels], mode="text",
            text=[p[2] for p in labels], textposition="top right", name="graticule",
            textfont={"size": 9, "color": "dimgray"}, showlegend=False, hoverinfo="skip",
            row=1, col=1,
        )  # fmt: skip


def write_html(sol: Solution, path: Path, registry: Registry | None = None) -> Path:
    """Write the figure as one HTML file with plotly.js inside (works offline)."""
    fig = html_figure(sol, registry)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_text_atomic(path, fig.to_html(include_plotlyjs=True, full_html=True))
    return path
