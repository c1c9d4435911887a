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

from uavdsl.drawing.graticule import GraticuleLine, graticule
from uavdsl.mission.geo import LocalFrame
from uavdsl.results.files import write_bytes_atomic
from uavdsl.results.solution import Solution

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from uavdsl.contract.plugin import Views
    from uavdsl.contract.registry import Registry
    from uavdsl.mission.loaded import LoadedMission
    from uavdsl.mission.shapes import ShapeSpec


#: Output formats by file suffix; ``.html`` is the interactive plotly figure (``plot_html``).
FORMATS = {".png": "png", ".pdf": "pdf", ".svg": "svg"}


def plot_solution(
    sol: Solution, path: Path, registry: Registry | None = None, basemap: bool = False
) -> Path:
    """Write the figure to ``path``: PNG, PDF or SVG by its suffix (``.html``: interactive, see
    :func:`uavdsl.drawing.html.write_html`); ``basemap``: map tiles under the top view
    (:func:`add_basemap`; not for ``.html``, :class:`BasemapError`)."""
    suffix = path.suffix.lower()
    if basemap and suffix == ".html":
        raise BasemapError(f"{path}: a basemap lies under the .png, .pdf or .svg figure only")
    if suffix == ".html":
        from uavdsl.drawing.html import write_html

        return write_html(sol, path, registry)
    if suffix not in FORMATS:
        raise ValueError(f"{path}: use .png, .pdf, .svg or .html")
    fig = solution_figure(sol, registry=registry, figsize=FILE_SIZE)
    if basemap:
        add_basemap(sol, fig.axes[0])
    buf = io.BytesIO()
    fig.savefig(buf, format=FORMATS[suffix], dpi=110, bbox_inches="tight")
    path.parent.mkdir(parents=True, exist_ok=True)
    write_bytes_atomic(path, buf.getvalue())  # temp file + rename; never through a link
    return path


#: The size (inches, at :data:`DPI` dots per inch) of the figure ``uavdsl.plot`` returns in a
#: notebook, ``Figure(1300x700)`` (docs/notebook.md), and of the files ``uavdsl plot`` writes.
NOTEBOOK_SIZE = (13.0, 7.0)
FILE_SIZE = (19.0, 10.0)
DPI = 100


def solution_figure(
    sol: Solution,
    ax: Any = None,
    registry: Registry | None = None,
    figsize: tuple[float, float] = NOTEBOOK_SIZE,
) -> Figure:
    """The plot as a figure: with ``ax`` (a matplotlib ``Axes``) only the top view, drawn into
    it (its figure is returned); else a new figure like the paper's Figs. 7-11: the map (left),
    the 3-D view and the waypoints' time windows (middle), altitude, speed and fuel (right),
    one colour per UAV throughout and the legend below, off the map; ``figsize`` in inches at
    :data:`DPI` (default :data:`NOTEBOOK_SIZE`, the notebook's).

    The mission embedded in the solution is loaded with ``registry`` (default: the installed
    plugins) and every active plugin's ``draw`` hook runs in build order after the core's
    layers, so the tracks keep their colours whatever the plugins draw.
    """
    from matplotlib.figure import Figure

    from uavdsl.contract.plugin import Views, call
    from uavdsl.contract.resolved import plugins_of
    from uavdsl.loading.loader import EMBEDDED, load_mission_data

    mission = load_mission_data(sol.mission, EMBEDDED, registry)
    if ax is None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        # no waypoints (a Random Circle Problem): no time-window panel, the 3-D view is taller
        sites = bool(mission.spec.waypoints)
        fig = Figure(figsize=figsize, dpi=DPI)
        FigureCanvasAgg(fig)  # a renderer for placing labels; no pyplot backend is touched
        grid = fig.add_gridspec(4, 3, width_ratios=(1.35, 1.0, 1.0), hspace=0.35, wspace=0.38)
        ax_map = fig.add_subplot(grid[:, 0])  # first: fig.axes lists map, altitude, speed, fuel
        ax_alt = fig.add_subplot(grid[0, 2])
        views = Views(
            map=ax_map,
            altitude=ax_alt,
            speed=fig.add_subplot(grid[1, 2], sharex=ax_alt),
            fuel=fig.add_subplot(grid[2, 2], sharex=ax_alt),
            windows=fig.add_subplot(grid[2:, 1]) if sites else None,
            view3d=fig.add_subplot(grid[:2, 1] if sites else grid[:, 1], projection="3d"),
        )
    else:
        views = Views(map=ax)
        fig = ax.figure
    texts = _core_layers(sol, mission, views)
    for plugin in plugins_of(mission):
        call(plugin, "draw", mission, sol, mission.configs[plugin.name], views)
    _labels(sol, mission, views, legend_below=ax is None)
    _spread(texts, views.map)  # last: it needs the final axis limits
    return fig


def _core_layers(sol: Solution, mission: LoadedMission, views: Views) -> list[Any]:
    """Start, home and ground-station markers, waypoints with their sensor radius (green:
    visited, red: not), flown tracks with fine points and heading arrows, visit times, and the
    panels that exist (altitude, speed with the UAV's limits, fuel share, time windows, 3-D)."""
    from matplotlib.patches import Circle

    from uavdsl.exports.plan import uav_colour

    ax_map = views.map
    colours = {u.id: _rgb(uav_colour(i)) for i, u in enumerate(sol.uavs)}
    visits = {v.waypoint: (u.id, v.time) for u in sol.uavs for v in u.visits}
    texts: list[Any] = []
    for i, w in enumerate(mission.spec.waypoints):
        x, y, z = w.position
        by = visits.get(w.id)
        colour = colours[by[0]] if by else "tab:red"
        radius = max((mission.sensor_radius(i, u) for u in mission.uavs.values()), default=0.0)
        ax_map.add_patch(Circle((x, y), radius, fill=False, ls=":", lw=0.8, ec=colour, alpha=0.8))
        ax_map.plot(x, y, "s", color="tab:green" if by else "tab:red", ms=6, zorder=4)
        label = f"{w.id}\n{by[1]:.2g} h" if by else f"{w.id}\n(not visited)"
        texts.append(
            ax_map.annotate(
                label,
                (x, y),
                xytext=(5, 5),
                textcoords="offset points",
                fontsize=7,
                color=colour if by else "dimgray",
            )
        )
        if views.view3d is not None:
            views.view3d.scatter([x], [y], [z], marker="s", color="tab:green" if by else "tab:red")
    dt_f = sol.time_grid.dt_fine
    for u in sol.uavs:
        c = colours[u.id]
        params = mission.uavs.get(u.id)
        xs, ys = flown_track(u, dt_f)
        ax_map.plot(xs, ys, "-", lw=1.3, color=c, label=f"{u.id} ({u.type})")
        ax_map.plot(u.x, u.y, ".", color=c, ms=3)  # the fine points
        moving = [t for t in range(len(u.t)) if math.hypot(u.vx[t], u.vy[t]) > 1e-6]
        if moving:  # heading arrows: the airspeed direction on every fine step, one length
            norms = [math.hypot(u.vx[t], u.vy[t]) for t in moving]
            ax_map.quiver(
                [u.x[t] for t in moving], [u.y[t] for t in moving],
                [u.vx[t] / n for t, n in zip(moving, norms, strict=True)],
                [u.vy[t] / n for t, n in zip(moving, norms, strict=True)],
                color=c, angles="xy", scale_units="width", scale=70, width=0.002,
                headwidth=4, headlength=4, headaxislength=3.5, alpha=0.7,
            )  # fmt: skip
        for v in u.visits:
            t = v.step * (sol.time_grid.fine_steps + 1)
            ax_map.plot(u.x[t], u.y[t], "o", mfc="none", mec=c, ms=10)
        if views.altitude is not None:
            views.altitude.plot(u.t, u.z, color=c, label=u.id)
        if views.speed is not None:
            speeds = [math.hypot(a, b) for a, b in zip(u.vx, u.vy, strict=True)]
            views.speed.plot(u.t, speeds, color=c)
            views.speed.plot(u.t, u.speed, color=c, ls=":", lw=0.8)
            if params is not None:
                for kind, limit in (("v̲", params.min_speed), ("v̄", params.max_speed)):
                    views.speed.axhline(
                        limit, color=c, ls="--", lw=0.6, alpha=0.6, label=f"_{u.id} {kind}"
                    )
        if views.fuel is not None:
            capacity = params.fuel_capacity if params is not None else max(u.fuel) or 1.0
            views.fuel.plot(u.t, [100.0 * f / capacity for f in u.fuel], color=c)
        if views.view3d is not None:
            views.view3d.plot(u.x, u.y, u.z, color=c, lw=1.2)
    _markers(sol, mission, ax_map, colours)
    if views.speed is not None:
        _speed_limits(sol, mission, views.speed, colours)
    if views.windows is not None:
        _windows(sol, mission, views.windows, colours)
    return texts


#: The markers of start, home (the plan's end) and ground station: shape, size (points) and
#: stacking order, in the order of their rows at a shared place (top to bottom).
MARKERS = {
    "start": ("^", 9.0, 5.1),
    "ground station": ("*", 13.0, 5.0),
    "home": ("v", 8.0, 5.2),
}
#: Where several markers share a place they are laid out round it as a small badge: one row
#: per kind (:data:`MARKERS`' order), the UAVs side by side in it; spacing in points.
ROW_POINTS = 10.0
COL_POINTS = 11.0


def _markers(sol: Solution, mission: LoadedMission, ax: Any, colours: dict[str, Any]) -> None:
    """Start, home (where the plan ends, unless that is its start) and ground-station markers
    of every UAV, in its colour. Markers closer than 0.5 % of the mission area share a place:
    there they are laid out round it (a black dot marks the place itself), a row per kind and
    the UAVs side by side, :data:`ROW_POINTS` and :data:`COL_POINTS` apart on the screen
    whatever the zoom, so every one of them shows. Each marker's ``gid`` is ``kind:UAV``, each
    shared place's dot (a scatter, not a line) ``place``."""
    from matplotlib.transforms import ScaledTranslation

    from uavdsl.drawing.places import Mark, clusters, place_tolerance

    tol = place_tolerance(mission)
    marks: list[Mark] = []
    for u in sol.uavs:
        params = mission.uavs.get(u.id)
        marks.append((u.x[0], u.y[0], u.id, "start"))
        if params is not None:
            g = params.ground_station
            marks.append((g[0], g[1], u.id, "ground station"))
        if math.hypot(u.x[-1] - u.x[0], u.y[-1] - u.y[0]) > tol:  # else the start says it
            marks.append((u.x[-1], u.y[-1], u.id, "home"))
    dpi = ax.figure.dpi_scale_trans
    for group in clusters(marks, tol):
        rows = [kind for kind in MARKERS if any(m[3] == kind for m in group)]
        if len(group) > 1:
            gx = sum(m[0] for m in group) / len(group)
            gy = sum(m[1] for m in group) / len(group)
            ax.scatter([gx], [gy], s=6, color="black", zorder=5.3, gid="place")
        for row, kind in enumerate(rows):
            marker, size, zorder = MARKERS[kind]
            members = [m for m in group if m[3] == kind]
            for col, (x, y, uid, _) in enumerate(members):
                transform = ax.transData
                if len(group) > 1:
                    dx = (col - (len(members) - 1) / 2) * COL_POINTS
                    dy = ((len(rows) - 1) / 2 - row) * ROW_POINTS
                    transform = ax.transData + ScaledTranslation(dx / 72, dy / 72, dpi)
                ax.plot(
                    x, y, marker, color=colours[uid], ms=size, mec="black", mew=0.7,
                    zorder=zorder, transform=transform, gid=f"{kind}:{uid}",
                    label=f"_{uid} {kind}",
                )  # fmt: skip


def _speed_limits(sol: Solution, mission: LoadedMission, ax: Any, colours: dict[str, Any]) -> None:
    """Each UAV's stall and top speed (the dashed lines) named at the panel's right end in the
    UAV's colour, ``A v̲ 110``: top speeds below their line, stall speeds above it, and the
    names of UAVs sharing a limit stacked, one line each."""
    from matplotlib.transforms import blended_transform_factory

    transform = blended_transform_factory(ax.transAxes, ax.transData)
    stacked: dict[tuple[str, float], int] = {}
    for u in sol.uavs:
        params = mission.uavs.get(u.id)
        if params is None:
            continue
        for kind, limit in (("v̲", params.min_speed), ("v̄", params.max_speed)):
            key = (kind, round(limit, 6))
            row = stacked.get(key, 0)
            stacked[key] = row + 1
            below = kind == "v̄"
            ax.annotate(
                f"{u.id} {kind} {limit:.0f}",
                (0.995, limit),
                xycoords=transform,
                xytext=(0, -(1 + 7 * row) if below else 1 + 7 * row),
                textcoords="offset points",
                ha="right",
                va="top" if below else "bottom",
                fontsize=6,
                color=colours[u.id],
                gid=f"speed limit:{u.id}",
            )


def _windows(sol: Solution, mission: LoadedMission, ax: Any, colours: dict[str, Any]) -> None:
    """One row per waypoint: its time window as a bar, its visit as a marker in the UAV's
    colour."""
    horizon = mission.spec.time.steps * mission.spec.time.dt
    names = [w.id for w in mission.spec.waypoints]
    for row, w in enumerate(mission.spec.waypoints):
        start, end = w.window or (0.0, horizon)
        ax.broken_barh([(start, end - start)], (row - 0.3, 0.6), color="lightgray")
    for u in sol.uavs:
        for v in u.visits:
            if v.waypoint in names:
                ax.plot(v.time, names.index(v.waypoint), "o", color=colours[u.id], ms=7)
    ax.set_yticks(range(len(names)), names, fontsize=7)
    ax.set_xlim(0, horizon)
    ax.set_ylim(-0.7, max(len(names) - 0.3, 0.7))
    ax.invert_yaxis()


class BasemapError(RuntimeError):
    """No tiles: the extra is missing, the mission has no origin, or the tile server failed."""


def add_basemap(sol: Solution, ax: Any, source: Any = None) -> None:
    """OpenStreetMap tiles (or ``source``, a contextily/xyzservices provider) under the top
    view, reprojected into the mission's local frame (km east/north of ``origin``). Needs the
    ``basemap`` extra (contextily) and network access to the tile server."""
    origin = sol.mission.get("origin")
    if not origin:
        raise BasemapError("a basemap needs the mission's `origin: {lat, lon, alt}`")
    try:
        import contextily
    except ImportError:
        raise BasemapError("a basemap needs contextily: pip install 'uavdsl[basemap]'") from None
    crs = (
        f"+proj=aeqd +lat_0={origin['lat']!r} +lon_0={origin['lon']!r} +x_0=0 +y_0=0 "
        "+ellps=WGS84 +units=km +no_defs"
    )
    try:
        contextily.add_basemap(
            ax,
            crs=crs,
            source=source or contextily.providers.OpenStreetMap.Mapnik,
            zorder=0,
            attribution_size=6,
        )
    except Exception as exc:  # network, tile server, reprojection: all end the same way
        raise BasemapError(f"no basemap tiles: {exc}") from None


#: Label offsets (points) tried in turn: right-up first, then round the point.
_OFFSETS = (
    (6, 6), (6, -14), (-6, 6), (-6, -14), (0, 12), (0, -20), (14, -4), (-14, -4),
    (10, 22), (-10, 22), (10, -30), (-10, -30), (28, 6), (-28, 6), (28, -14), (-28, -14),
)  # fmt: skip


def _spread(texts: list[Any], ax: Any) -> None:
    """Place the waypoint labels so they overlap neither each other nor the labels the plugins
    drew (zone names): each takes the first of :data:`_OFFSETS` whose box (measured by the
    figure's renderer) meets no label placed so far. A label that fits nowhere keeps its first
    place."""
    canvas = ax.figure.canvas
    if not texts or not hasattr(canvas, "get_renderer"):
        return
    canvas.draw()  # lay out every artist once, so the boxes below are where they are drawn
    renderer = canvas.get_renderer()
    ours = {id(t) for t in texts}
    placed: list[Any] = [
        t.get_window_extent(renderer)
        for t in ax.texts
        if id(t) not in ours and t.get_text().strip()
    ]
    for text in texts:
        for dx, dy in _OFFSETS:
            text.set_position((dx, dy))
            text.set_ha("left" if dx >= 0 else "right")
            box = text.get_window_extent(renderer).expanded(1.05, 1.1)
            if not any(box.overlaps(other) for other in placed):
                break
        else:
            text.set_position(_OFFSETS[0])
            text.set_ha("left")
            box = text.get_window_extent(renderer)
        placed.append(box)


#: The graticule's look: thin grey dashes over tiles and under every layer, small grey labels.
GRATICULE_STYLE = {"color": "0.4", "lw": 0.5, "ls": (0, (4, 3)), "alpha": 0.7, "zorder": 0.8}


def draw_graticule(ax: Any, frame: LocalFrame) -> list[GraticuleLine]:
    """Parallels and meridians over the map's current limits (:func:`uavdsl.drawing.graticule.
    graticule`), labelled in degrees inside its left and bottom edges; every artist's ``gid``
    is ``graticule``, each line's label ``_47.2°N`` (hidden from the legend)."""
    from matplotlib import patheffects

    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    lines = graticule(frame, (min(x0, x1), min(y0, y1)), (max(x0, x1), max(y0, y1)))
    halo = [patheffects.withStroke(linewidth=2, foreground="white", alpha=0.8)]
    for line in lines:
        ax.plot(line.xs, line.ys, label=f"_{line.label}", gid="graticule", scalex=False,
                scaley=False, **GRATICULE_STYLE)  # fmt: skip
        if line.anchor is not None:
            parallel = line.kind == "lat"
            ax.annotate(
                line.label, line.anchor, xytext=(2, 1) if parallel else (1, 2),
                textcoords="offset points", ha="left", va="bottom", fontsize=6.5,
                color="0.3", rotation=0 if parallel else 90, gid="graticule",
                path_effects=halo, zorder=0.9, annotation_clip=True,
            )  # fmt: skip
    return lines


def _rgb(colour: tuple[int, int, int]) -> tuple[float, float, float]:
    return (colour[0] / 255.0, colour[1] / 255.0, colour[2] / 255.0)


def _labels(sol: Solution, mission: LoadedMission, views: Views, legend_below: bool = True) -> None:
    """Axis limits (the mission box, not every range circle's extent), the graticule of a
    mission with an origin, axis labels, legend and title, after every layer (so plugins'
    labelled layers show)."""
    from matplotlib.lines import Line2D

    ax_map = views.map
    (x0, y0, _), (x1, y1, _) = mission.spec.area.min, mission.spec.area.max
    pad = 0.03 * max(x1 - x0, y1 - y0)
    ax_map.set_xlim(x0 - pad, x1 + pad)
    ax_map.set_ylim(y0 - pad, y1 + pad)
    ax_map.set_aspect("equal", adjustable="box")
    if mission.spec.origin is not None:
        draw_graticule(ax_map, LocalFrame.of(mission.spec.origin))
    ax_map.set_xlabel("x (km east)")
    ax_map.set_ylabel("y (km north)")
    handles, _ = ax_map.get_legend_handles_labels()
    marks = [
        Line2D([], [], marker=MARKERS[kind][0], ls="", color="gray", mec="black",
               ms=MARKERS[kind][1] * 0.8, label=text)
        for kind, text in (("start", "start"), ("home", "home (end of plan, if not the start)"),
                           ("ground station", "ground station"))
    ]  # fmt: skip
    if any(dot.get_gid() == "place" for dot in ax_map.collections):
        marks.append(
            Line2D([], [], marker=".", ls="", color="black", ms=4,
                   label="shared place (its markers laid out round it)")
        )  # fmt: skip
    if mission.spec.waypoints:
        marks += [
            Line2D([], [], marker="s", ls="", color="tab:green", label="waypoint, visited"),
            Line2D([], [], marker="s", ls="", color="tab:red", label="waypoint, not visited"),
        ]
    if legend_below:
        ax_map.figure.legend(
            handles=[*handles, *marks],
            loc="lower center",
            ncol=min(6, len(handles) + len(marks)),
            fontsize=8,
            frameon=False,
        )
    else:
        ax_map.legend(handles=[*handles, *marks], loc="best", fontsize=7)
    title = (
        f"{sol.mission_name}: {sol.status}, objective {sol.objective:.5g}"
        if sol.objective
        else sol.mission_name
    )
    ax_map.set_title(title)
    panels = (
        (views.altitude, "altitude (km)"),
        (views.speed, "|v| (km/h)\n(dotted: band θ)"),
        (views.fuel, "fuel (% of capacity)"),
    )
    for ax, label in panels:
        if ax is not None:
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
    if views.fuel is not None:
        views.fuel.set_xlabel("time (h)")
    if views.windows is not None:
        views.windows.set_xlabel("time (h)")
        views.windows.set_title("time windows and visits", fontsize=9)
        views.windows.grid(alpha=0.3, axis="x")
    if views.view3d is not None:
        views.view3d.set_xlabel("x (km)", fontsize=8, labelpad=0)
        views.view3d.set_ylabel("y (km)", fontsize=8, labelpad=0)
        views.view3d.set_zlabel("z (km)", fontsize=8, labelpad=0)
        views.view3d.tick_params(labelsize=7, pad=0)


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


def draw_prism(
    ax: object, corners: list[tuple[float, float]], floor: float, ceiling: float, colour: str
) -> None:
    """A wireframe prism on a 3-D ``ax``: the footprint at floor and ceiling and the vertical
    edges (zones of ``draw`` hooks)."""
    ring = [*corners, corners[0]]
    xs, ys = [p[0] for p in ring], [p[1] for p in ring]
    for z in (floor, ceiling):
        ax.plot(xs, ys, [z] * len(ring), color=colour, lw=0.6, alpha=0.6)  # type: ignore[attr-defined]
    for x, y in corners:
        ax.plot([x, x], [y, y], [floor, ceiling], color=colour, lw=0.4, alpha=0.5)  # type: ignore[attr-defined]
