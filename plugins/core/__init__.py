"""The core model (2) of the paper on the two-level time grid.

What other plugins may build on (every plugin requires the core): the band sums and the
acceleration gate of its variables, the speed-equality rows, and its verification checks.
"""

from uavdsl_plugins.core.plugin import CorePlugin, speed_equality
from uavdsl_plugins.core.verify import (
    acceleration_check,
    altitude_band_check,
    band_flow,
    band_speed_check,
    ground_altitude_check,
)

__all__ = [
    "CorePlugin",
    "acceleration_check",
    "altitude_band_check",
    "band_flow",
    "band_speed_check",
    "ground_altitude_check",
    "speed_equality",
]
