"""Flight dynamics' share of the model size (the ``size`` hook)."""

from __future__ import annotations

from uavdsl.plugin import LoadedMission, ModelSize, size_grid


def dynamics_size(mission: LoadedMission) -> ModelSize:
    """Its members replace core rows by as many; it adds ``b̄``, its indicator and the band
    limits."""
    t = ModelSize()
    for u in mission.uavs.values():
        n, B = size_grid(mission, u), len(u.bands)
        t.add(2 * n.K + n.F, 6 + B)
        t.add(columns=n.K)
    return t
