"""The final approach of a landing UAV: how long it is and how steep it may be.

One definition for the model's glide-slope rows (plugin ``core``), ``uavdsl verify`` and the
MAVLink exports (``DO_LAND_START`` and the approach waypoint), so that the three agree on which
fine steps are the approach. docs/model.md derives the rows.
"""

from __future__ import annotations

import math

from uavdsl.mission.fleet import UavParams


def lands(u: UavParams) -> bool:
    """The UAV ends on the ground (at ``end``), so its flight ends with a landing."""
    return u.end[2] < u.min_altitude


def glide_ratio(u: UavParams) -> float:
    """Largest descent per horizontal distance on the final approach, ``tan γ_u``."""
    return math.tan(math.radians(u.glide_slope))


def approach_steps(u: UavParams, dt_fine: float) -> int:
    """Fine steps of the final approach: enough to descend from ``approach_altitude`` on the
    glide slope at the stall speed ``v̲_u``, at least one."""
    per_step = glide_ratio(u) * u.min_speed * dt_fine  # km of descent per fine step
    return max(1, math.ceil(u.approach_altitude / per_step - 1e-9))
