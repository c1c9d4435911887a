"""Plugin ``collision``: pairwise collision avoidance (2.17)-(2.18)."""

from __future__ import annotations

from uavdsl.build.plugin import Plugin


class CollisionPlugin(Plugin):
    """Pairwise collision avoidance (2.17)-(2.18)."""

    name = "collision"
    summary = "Pairwise collision avoidance (2.17)-(2.18)"
