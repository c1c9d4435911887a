"""The ``wind`` layers of ``uavdsl plot``: the polyhedral wind zones (blue, dashed) with an
arrow of their wind at ``t = 0``, their altitude range on the altitude panel and their prism in
the 3-D view.

Called by :meth:`WindPlugin.draw`; the core's plot knows no wind. Matplotlib is imported only
here, when drawing, so the plugin itself works without it. Uniform and altitude-band wind have
no footprint: the map's corner names them.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from uavdsl.plugin import draw_prism, footprint, shape_footprint, shape_label

if TYPE_CHECKING:
    from uavdsl.plugin import LoadedMission, Solution, Views
    from uavdsl_plugins.wind.plugin import WindConfig

COLOUR = "tab:blue"


def draw(mission: LoadedMission, solution: Solution, cfg: WindConfig, views: Views) -> None:
    from matplotlib.patches import Polygon

    from uavdsl_plugins.wind.plugin import wind_series

    area = mission.spec.area
    span = max(area.max[0] - area.min[0], area.max[1] - area.min[1])
    for zone in cfg.zones:
        shown = shape_footprint(zone, area.min, area.max)
        if shown is None:
            continue
        corners, centre = shown
        views.map.add_patch(
            Polygon(corners, closed=True, fill=False, ls="--", ec=COLOUR, alpha=0.7)
        )
        wx, wy = wind_series(zone.wind, mission.grid)[0]
        speed = math.hypot(wx, wy)
        label = f"{shape_label(zone.id, zone)}\n{speed:.0f} km/h"
        if speed > 0:  # an arrow a tenth of the map long, in the wind's direction
            scale = 0.1 * span / speed
            views.map.annotate(
                "",
                xy=(centre[0] + wx * scale / 2, centre[1] + wy * scale / 2),
                xytext=(centre[0] - wx * scale / 2, centre[1] - wy * scale / 2),
                arrowprops={"arrowstyle": "-|>", "color": COLOUR, "lw": 1.5},
            )
        views.map.annotate(
            label, centre, xytext=(0, -12), textcoords="offset points", ha="center",
            va="top", fontsize=7, color=COLOUR,
        )  # fmt: skip
        _, floor, ceiling = footprint(zone.halfspaces_list(), area.min, area.max)
        if views.altitude is not None:
            views.altitude.axhspan(floor, ceiling, color=COLOUR, alpha=0.05, lw=0)
        if views.view3d is not None:
            draw_prism(views.view3d, corners, floor, ceiling, COLOUR)
    named = [f"uniform {_describe(cfg.uniform, mission)}"] if cfg.uniform is not None else []
    named += [f"{b.floor:g}-{b.ceiling:g} km: {_describe(b.wind, mission)}" for b in cfg.bands]
    if named:
        views.map.text(
            0.01, 0.01, "wind " + "; ".join(named), transform=views.map.transAxes,
            fontsize=7, color=COLOUR, va="bottom",
        )  # fmt: skip


def _describe(value: object, mission: LoadedMission) -> str:
    from uavdsl_plugins.wind.plugin import wind_series

    wx, wy = wind_series(value, mission.grid)[0]
    heading = math.degrees(math.atan2(wx, wy)) % 360  # towards, clockwise from north
    return f"{math.hypot(wx, wy):.0f} km/h towards {heading:.0f}°"
