"""Flight dynamics of Sect. 2.1: minimum-velocity indicator, band limits.

What plugins that require it may build on: the band radius and the band-speed rows.
"""

from uavdsl_plugins.flight_dynamics.plugin import (
    FlightDynamicsPlugin,
    band_radius,
    band_speed_rows,
)

__all__ = ["FlightDynamicsPlugin", "band_radius", "band_speed_rows"]
