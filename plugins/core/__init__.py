"""The core model (2) of the paper on the two-level time grid."""

from uavdsl_plugins.core.plugin import CorePlugin

__all__ = ["CorePlugin"]
