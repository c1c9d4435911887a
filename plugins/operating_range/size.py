"""The operating range's share of the model size (the ``size`` hook): the range rows (2.3) or
(2.3') at the fine points where a UAV may leave its range disc."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from uavdsl.plugin import (
    LoadedMission,
    ModelSize,
    UavParams,
    per_uav,
    range_direction_count,
    size_grid,
)

if TYPE_CHECKING:
    from uavdsl_plugins.operating_range.plugin import OperatingRangeConfig


def range_size(mission: LoadedMission, cfg: OperatingRangeConfig) -> ModelSize:
    """A range polygon's rows at every fine point where the UAV may be out of range."""
    t = ModelSize()
    for u in mission.uavs.values():
        reach = float(per_uav(cfg.range, u.id, u.type_name, math.inf))
        if cfg.mode != "constant":  # radio horizon at the ceiling
            reach = math.sqrt(2 * cfg.earth_radius * u.max_altitude)
        t.add(range_direction_count(mission, reach) * _beyond_range(mission, u, cfg, reach), 2.5)
    return t


def _beyond_range(
    mission: LoadedMission, u: UavParams, cfg: OperatingRangeConfig, reach: float
) -> int:
    """Fine points at which the UAV's reach box may leave its range disc ((2.3) rows)."""
    if cfg.mode != "constant":
        return size_grid(mission, u).N  # (2.3') depends on the altitude: assume every point
    g, area, station = mission.grid, mission.spec.area, u.ground_station
    corners = [(x, y) for x in (area.min[0], area.max[0]) for y in (area.min[1], area.max[1])]
    if all(math.dist(c, station[:2]) <= reach for c in corners):
        return 0
    # the box around the start (end) grows by v̄ Δt_f per fine step; its corner leaves the disc
    start = reach - math.dist(u.start[:2], station[:2])
    inside = max(start, 0.0) / (math.sqrt(2) * u.max_speed * g.dt_fine)
    return max(g.n_fine + 1 - 2 * math.floor(inside), 0)
