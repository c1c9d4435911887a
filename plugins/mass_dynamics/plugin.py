"""Plugin ``mass_dynamics``: fuel-dependent flight dynamics of Sect. 2.2."""

from __future__ import annotations

from uavdsl.build.plugin import Plugin


class MassDynamicsPlugin(Plugin):
    """Fuel-dependent flight dynamics of Sect. 2.2."""

    name = "mass_dynamics"
    summary = "Fuel-dependent flight dynamics of Sect. 2.2"
