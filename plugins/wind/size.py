"""The wind's share of the model size (the ``size`` hook): the drift per fine step, and per UAV
and zone the coarse steps at which the UAV may come near it."""

from __future__ import annotations

from typing import TYPE_CHECKING

from uavdsl.plugin import LoadedMission, ModelSize, size_grid, zone_faces, zone_steps

if TYPE_CHECKING:
    from uavdsl_plugins.wind.plugin import WindConfig


def wind_size(mission: LoadedMission, cfg: WindConfig) -> ModelSize:
    """The drift rows and columns; per near step of a zone its inside / outside rows and
    binaries; the zones' airborne rows."""
    t = ModelSize()
    for u in mission.uavs.values():
        n, B = size_grid(mission, u), len(u.bands)
        t.add(2 * n.M, 3 + B * bool(cfg.bands))
        t.add(columns=2 * n.M)
        for zone in cfg.zones:
            steps = len(zone_steps(mission, u, zone))
            faces = zone_faces(zone)
            t.add(steps * (faces * n.C + 2), 2.5)
            t.add(binaries=steps * (faces + 1))
        if cfg.zones:
            t.add(n.Kf, 3)
    return t
