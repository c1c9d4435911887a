"""Snapshots of an RCP plan at chosen coarse steps, like the paper's Fig. 14.

One panel per step: the circle, every UAV's track so far (faint) and its position with a square
of side ``ε`` (``ε^x × ε^y``) centred on it. Two squares overlap exactly when the pair is inside
the other's safety box on both horizontal axes, so a plan that keeps the boxes shows squares
that never overlap (in 3-D, squares of UAVs ``ε^z`` or more apart in altitude may overlap; the
panel notes the altitudes). matplotlib is imported only here.
"""

from __future__ import annotations

import io
import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from uavdsl.plugin import uav_colour

if TYPE_CHECKING:
    from uavdsl.plugin import LoadedMission, Solution

#: Panels per row.
COLUMNS = 3


def snapshot_png(sol: Solution, mission: LoadedMission, steps: Sequence[int]) -> bytes:
    """The figure as PNG bytes."""
    fig = snapshot_figure(sol, mission, steps)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    return buf.getvalue()


def snapshot_figure(sol: Solution, mission: LoadedMission, steps: Sequence[int]) -> Any:
    """One panel per coarse step of ``steps`` (each within the plan's horizon)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.patches import Circle, Rectangle

    from uavdsl_plugins.rcp.instance import Instance

    inst = Instance.from_mission(mission)
    per = sol.time_grid.fine_steps + 1
    rows = math.ceil(len(steps) / COLUMNS)
    cols = min(COLUMNS, len(steps))
    fig = Figure(figsize=(4.2 * cols, 4.2 * rows))
    FigureCanvasAgg(fig)
    ex, ey = inst.safety[0], inst.safety[1]
    for n, k in enumerate(steps):
        ax = fig.add_subplot(rows, cols, n + 1)
        ax.add_patch(Circle(inst.center, inst.radius, fill=False, color="black", lw=0.8))
        t = k * per
        for i, u in enumerate(sol.uavs):
            r, g, b = uav_colour(i)
            colour = (r / 255, g / 255, b / 255)
            ax.plot(u.x[: t + 1], u.y[: t + 1], "-", color=colour, lw=0.8, alpha=0.4)
            x, y = u.x[t], u.y[t]
            flying = bool(u.airborne[min(k, len(u.airborne) - 1)])
            ax.add_patch(
                Rectangle(
                    (x - ex / 2, y - ey / 2), ex, ey, fill=flying, alpha=0.35 if flying else 1,
                    fc=colour, ec=colour, lw=0.8, ls="-" if flying else ":",
                )
            )  # fmt: skip
            ax.plot(x, y, "o", color=colour, ms=3)
            label = u.id if inst.altitude is None else f"{u.id} {u.z[t]:.1f} km"
            ax.annotate(label, (x, y), xytext=(3, 3), textcoords="offset points", fontsize=6)
        pad = 0.1 * inst.radius
        cx, cy = inst.center
        ax.set_xlim(cx - inst.radius - pad, cx + inst.radius + pad)
        ax.set_ylim(cy - inst.radius - pad, cy + inst.radius + pad)
        ax.set_aspect("equal")
        ax.set_title(f"step {k} ({k * sol.time_grid.dt:.2f} h)", fontsize=9)
        ax.tick_params(labelsize=7)
    apart = " unless ε^z apart in altitude" if inst.altitude is not None else ""
    fig.suptitle(
        f"{sol.mission_name}: squares of side ε = {ex:g} × {ey:g} km round each UAV "
        f"(dotted: arrived); overlapping squares would be a conflict{apart}",
        fontsize=9,
    )
    fig.tight_layout()
    return fig
