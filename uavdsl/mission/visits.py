"""What a visit of a waypoint requires, resolved once for the model, the checks and the verifier.

A visit (2.13) of waypoint ``w`` by UAV ``u`` at coarse step ``k`` puts ``u`` within
``δ_{u,w}`` of ``p_w``. A survey needs more, and a waypoint may say so:

* ``visit_altitude: [low, high]``: the UAV flies within that altitude band (AMSL by default in a
  mission with an origin, ``AGL`` above the waypoint's own position, ``above origin`` the local
  ``z``) on every fine point of the visit;
* ``dwell``: the visit lasts — the UAV stays within ``δ_{u,w}`` (and the band) on the fine points
  of ``k`` and the next ones, for at least that long: :func:`dwell_steps` fine steps after the
  visit's coarse point.
"""

from __future__ import annotations

import math

from uavdsl.mission.model import CoreMission, Waypoint
from uavdsl.timegrid import TimeGrid


def visit_band(spec: CoreMission, w: Waypoint) -> tuple[float, float] | None:
    """The visit's altitude band as local ``z`` (km above the origin), ``None`` without one;
    raises ``ValueError`` for an ``AMSL`` band in a mission without an origin."""
    if w.visit_altitude is None:
        return None
    origin = spec.origin.alt if spec.origin is not None else None
    low, high = w.visit_altitude
    return low.z(origin, w.position[2]), high.z(origin, w.position[2])


def dwell_steps(w: Waypoint, grid: TimeGrid) -> int:
    """Fine steps after the visit's coarse point that the UAV must stay in view (0: none)."""
    if w.dwell is None:
        return 0
    return max(1, math.ceil(w.dwell / grid.dt_fine - 1e-9))


def visit_points(w: Waypoint, grid: TimeGrid, k: int) -> range:
    """Fine points a visit at coarse step ``k`` holds: ``k``'s and the dwell's."""
    start = grid.fine_of(k)
    return range(start, start + dwell_steps(w, grid) + 1)
