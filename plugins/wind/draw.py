"""The ``wind`` layer of ``uavdsl plot``: the footprints of the polyhedral wind zones.

Called by :meth:`WindPlugin.draw`; the core's plot knows no wind. Matplotlib is imported only
here, when drawing, so the plugin itself works without it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from uavdsl.results.plot import shape_footprint, shape_label

if TYPE_CHECKING:
    from uavdsl.contract.plugin import Views
    from uavdsl.mission.loader import LoadedMission
    from uavdsl.results.solution import Solution
    from uavdsl_plugins.wind.plugin import WindConfig


def draw(mission: LoadedMission, solution: Solution, cfg: WindConfig, views: Views) -> None:
    """Dashed blue outlines of the wind zones on the top view, clipped to the mission area, as
    given at ``t = 0`` (a moving or temporary zone is labelled so); uniform and altitude-band
    wind have no footprint and are not drawn."""
    from matplotlib.patches import Polygon

    area = mission.spec.area
    for zone in cfg.zones:
        footprint = shape_footprint(zone, area.min, area.max)
        if footprint is None:
            continue
        corners, centre = footprint
        views.map.add_patch(
            Polygon(corners, closed=True, fill=False, ls="--", ec="tab:blue", alpha=0.6)
        )
        views.map.annotate(
            shape_label(zone.id, zone), centre, ha="center", fontsize=8, color="tab:blue"
        )
