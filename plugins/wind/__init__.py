"""Wind: uniform (2.5), altitude-band (12) and polyhedral zones (2.30)-(2.34)."""

from uavdsl_plugins.wind.plugin import WindPlugin

__all__ = ["WindPlugin"]
