"""Random Circle Problem (Sect. 3): plugin, bounds, generator, sequential method, benchmark."""

from uavdsl_plugins.rcp.plugin import RcpPlugin

__all__ = ["RcpPlugin"]
