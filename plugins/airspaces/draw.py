"""The ``airspaces`` layer of ``uavdsl plot``: every restricted airspace's footprint.

Called by :meth:`AirspacesPlugin.draw`; the core's plot knows no airspace. Matplotlib is imported
only here, when drawing, so the plugin itself works without it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from uavdsl.results.plot import shape_footprint, shape_label

if TYPE_CHECKING:
    from uavdsl.contract.plugin import Views
    from uavdsl.mission.loader import LoadedMission
    from uavdsl.results.solution import Solution
    from uavdsl_plugins.airspaces.plugin import AirspacesConfig


def draw(mission: LoadedMission, solution: Solution, cfg: AirspacesConfig, views: Views) -> None:
    """Grey footprints of the airspaces on the top view, clipped to the mission area, as given at
    ``t = 0`` (a moving or temporary airspace is labelled so)."""
    from matplotlib.patches import Polygon

    area = mission.spec.area
    for zone in cfg.zones:
        footprint = shape_footprint(zone, area.min, area.max)
        if footprint is None:
            continue
        corners, centre = footprint
        views.map.add_patch(Polygon(corners, closed=True, alpha=0.25, color="tab:gray"))
        views.map.annotate(
            shape_label(zone.id, zone), centre, ha="center", fontsize=8, color="dimgray"
        )
