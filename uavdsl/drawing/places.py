"""Markers that share a place: the static and the interactive figure group start, home and
ground-station markers alike, so that each can lay its group out and every marker shows."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from uavdsl.mission.loaded import LoadedMission

Mark = tuple[float, float, str, str]
"""A marker: x, y (km), UAV, kind."""

#: Markers closer than this share of the mission area's larger side share a place.
PLACE_SHARE = 0.005


def place_tolerance(mission: LoadedMission) -> float:
    """The distance (km) within which two markers share a place."""
    lo, hi = mission.spec.area.min, mission.spec.area.max
    return PLACE_SHARE * max(hi[0] - lo[0], hi[1] - lo[1], 1e-9)


def clusters(marks: list[Mark], tol: float) -> list[list[Mark]]:
    """The markers grouped by place: each joins the first group whose first marker lies within
    ``tol``."""
    groups: list[list[Mark]] = []
    for m in marks:
        for group in groups:
            if math.hypot(m[0] - group[0][0], m[1] - group[0][1]) <= tol:
                group.append(m)
                break
        else:
            groups.append([m])
    return groups
