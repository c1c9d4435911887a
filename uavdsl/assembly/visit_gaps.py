"""The fewest coarse steps between two visits of one UAV: the leg bound of cliques and routes.

A UAV that visits ``w₁`` at coarse step ``k₁`` is within ``δ₁`` of ``p₁`` then, and within
``δ₂`` of ``p₂`` at ``k₂``; in between it moves at most ``v_g |k₂ − k₁| Δt`` horizontally (the
envelope's ground speed bounds every fine step's move: airspeed plus the strongest wind). So
``|k₂ − k₁|`` is at least ``⌈(‖p₁ − p₂‖ − δ₁ − δ₂) / (v_g Δt)⌉`` for every plan the model can
fly. The core's clique rows (``visit_conflicts``) and the score bound's route master
(:mod:`uavdsl.solver.score_bound`) both rest on it; ``tests/test_cuts.py`` checks it against
random flyable plans.
"""

from __future__ import annotations

import math
from collections.abc import Mapping


def pair_gaps(
    positions: Mapping[str, tuple[float, float]],
    radius: Mapping[str, float],
    speed: float,
    dt: float,
) -> dict[tuple[str, str], int]:
    """Per unordered pair (sorted ids) the fewest coarse steps between two visits; pairs that
    may be visited at the same step are left out."""
    ids = sorted(positions)
    out = {}
    for i, a in enumerate(ids):
        for b in ids[i + 1 :]:
            far = math.dist(positions[a], positions[b]) - radius[a] - radius[b]
            if far > 0:
                out[(a, b)] = math.ceil(far / (speed * dt) - 1e-9)
    return out
