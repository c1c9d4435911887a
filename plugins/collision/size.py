"""Collision avoidance's share of the model size (the ``size`` hook)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from uavdsl.plugin import LoadedMission, ModelSize

if TYPE_CHECKING:
    from uavdsl_plugins.collision.plugin import CollisionConfig


def collision_size(mission: LoadedMission, cfg: CollisionConfig) -> ModelSize:
    """(2.17)–(2.18): per pair six rows per fine point, six binaries and a row per coarse step."""
    t = ModelSize()
    ids = list(mission.uavs)
    count = len(ids) * (len(ids) - 1) // 2 if cfg.pairs is None else len(cfg.pairs)
    n = mission.grid
    t.add(count * 6 * (n.n_fine + 1), 3)
    t.add(count * (n.steps + 1), 7)
    t.add(binaries=count * 6 * (n.steps + 1))
    return t
