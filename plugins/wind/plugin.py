"""Plugin ``wind``: wind: uniform (2.5), altitude-band (12) and polyhedral zones (2.30)-(2.34)."""

from __future__ import annotations

from uavdsl.build.plugin import Plugin


class WindPlugin(Plugin):
    """Wind: uniform (2.5), altitude-band (12) and polyhedral zones (2.30)-(2.34)."""

    name = "wind"
    summary = "Wind: uniform (2.5), altitude-band (12) and polyhedral zones (2.30)-(2.34)"
