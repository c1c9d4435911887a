"""Convex polyhedral restricted airspaces, (2.15')–(2.16')."""

from uavdsl_plugins.airspaces.plugin import AirspacesPlugin

__all__ = ["AirspacesPlugin"]
