"""Fuel-dependent flight dynamics of Sect. 2.2."""

from uavdsl_plugins.mass_dynamics.plugin import MassDynamicsPlugin

__all__ = ["MassDynamicsPlugin"]
