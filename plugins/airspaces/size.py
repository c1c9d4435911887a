"""The airspaces' share of the model size (the ``size`` hook): per UAV and zone, the coarse
steps at which the UAV may come near it."""

from __future__ import annotations

from typing import TYPE_CHECKING

from uavdsl.plugin import LoadedMission, ModelSize, size_grid, zone_faces, zone_steps

if TYPE_CHECKING:
    from uavdsl_plugins.airspaces.plugin import AirspacesConfig


def airspaces_size(mission: LoadedMission, cfg: AirspacesConfig) -> ModelSize:
    """(2.15') at every sample point of a near step, (2.16') and a binary per face and step."""
    t = ModelSize()
    for u in mission.uavs.values():
        points = size_grid(mission, u).C + int(bool(cfg.inter_sample))
        for zone in cfg.zones:
            steps = len(zone_steps(mission, u, zone))
            faces = zone_faces(zone)
            t.add(steps * faces * points, 3.5)  # (2.15')
            t.add(steps, faces)  # (2.16')
            t.add(binaries=steps * faces)
    return t
