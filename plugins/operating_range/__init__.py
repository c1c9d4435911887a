"""Operating range of the radio link to the ground station, (2.3)."""

from uavdsl_plugins.operating_range.plugin import OperatingRangePlugin

__all__ = ["OperatingRangePlugin"]
