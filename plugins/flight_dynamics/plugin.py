"""Plugin ``flight_dynamics``: flight dynamics of Sect. 2.1: minimum-velocity indicator, band limits."""

from __future__ import annotations

from uavdsl.build.plugin import Plugin


class FlightDynamicsPlugin(Plugin):
    """Flight dynamics of Sect. 2.1: minimum-velocity indicator, band limits."""

    name = "flight_dynamics"
    summary = "Flight dynamics of Sect. 2.1: minimum-velocity indicator, band limits"
