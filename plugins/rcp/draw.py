"""The ``rcp`` layer of ``uavdsl plot``: the circle, the inner circle of Proposition 4, and each
UAV's name at its end point (the core draws start ▲ and end ▼).

Called by :meth:`RcpPlugin.draw`; matplotlib is imported only here.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from uavdsl_plugins.rcp.instance import Instance, paper_bounds

if TYPE_CHECKING:
    from uavdsl.plugin import LoadedMission, Solution, Views
    from uavdsl_plugins.rcp.plugin import RcpConfig


def draw(mission: LoadedMission, solution: Solution, cfg: RcpConfig, views: Views) -> None:
    """The circle (solid), the circle the construction of Proposition 4 rotates on (dashed), and
    the UAV's name at its end point (the core's ▼)."""
    from matplotlib.patches import Circle

    inst = Instance.from_mission(mission)
    ax = views.map
    ax.add_patch(Circle(inst.center, inst.radius, fill=False, color="black", lw=0.8))
    r_ub = paper_bounds(inst).r_ub
    if r_ub > 0:
        ax.add_patch(Circle(inst.center, r_ub, fill=False, color="gray", lw=0.8, ls="--"))
    for u in mission.uavs.values():
        ax.annotate(u.id, u.end[:2], fontsize=7, xytext=(3, 3), textcoords="offset points")
