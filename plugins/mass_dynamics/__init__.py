"""Fuel-dependent flight dynamics of Sect. 2.2.

What plugins that require it may build on: the mass parameters of a UAV.
"""

from uavdsl_plugins.mass_dynamics.plugin import MassDynamicsPlugin, MassParams

__all__ = ["MassDynamicsPlugin", "MassParams"]
