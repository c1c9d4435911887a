"""Flight dynamics of Sect. 2.1: minimum-velocity indicator, band limits."""

from uavdsl_plugins.flight_dynamics.plugin import FlightDynamicsPlugin

__all__ = ["FlightDynamicsPlugin"]
