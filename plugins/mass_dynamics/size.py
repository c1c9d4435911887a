"""Mass dynamics' share of the model size (the ``size`` hook)."""

from __future__ import annotations

from uavdsl.plugin import LoadedMission, ModelSize, size_grid


def mass_size(mission: LoadedMission) -> ModelSize:
    """The fuel balance in four parts, the mass-dependent ceiling and the band fuel limit."""
    t = ModelSize()
    for u in mission.uavs.values():
        n, B = size_grid(mission, u), len(u.bands)
        t.add(3 * n.M + 2 * n.F, 5 + B)
    return t
