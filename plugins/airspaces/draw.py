"""The ``airspaces`` layers of ``uavdsl plot``: every restricted airspace on the map (red,
labelled), its floor and ceiling on the altitude panel and its prism in the 3-D view.

Called by :meth:`AirspacesPlugin.draw`; the core's plot knows no airspace. Matplotlib is imported
only here, when drawing, so the plugin itself works without it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from uavdsl.plugin import draw_prism, footprint, shape_footprint, shape_label

if TYPE_CHECKING:
    from uavdsl.plugin import LoadedMission, Solution, Views
    from uavdsl_plugins.airspaces.plugin import AirspacesConfig

COLOUR = "tab:red"


def draw(mission: LoadedMission, solution: Solution, cfg: AirspacesConfig, views: Views) -> None:
    """Footprints clipped to the mission area, as given at ``t = 0`` (a moving or temporary
    airspace is labelled so)."""
    from matplotlib.patches import Polygon

    area = mission.spec.area
    for zone in cfg.zones:
        shown = shape_footprint(zone, area.min, area.max)
        if shown is None:
            continue
        corners, centre = shown
        views.map.add_patch(
            Polygon(corners, closed=True, alpha=0.18, fc=COLOUR, ec=COLOUR, lw=0.8, hatch="//")
        )
        views.map.annotate(
            shape_label(zone.id, zone), centre, ha="center", fontsize=7, color="darkred"
        )
        _, floor, ceiling = footprint(zone.halfspaces_list(), area.min, area.max)
        if views.altitude is not None:
            views.altitude.axhspan(floor, ceiling, color=COLOUR, alpha=0.06, lw=0)
            for level in (floor, ceiling):
                views.altitude.axhline(level, color=COLOUR, lw=0.5, ls="--", alpha=0.5)
        if views.view3d is not None:
            draw_prism(views.view3d, corners, floor, ceiling, COLOUR)
