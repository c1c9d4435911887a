"""uavdsl: mission and flight planning of inhomogeneous UAV fleets by mixed-integer optimisation.

Implements Schmidt & Fügenschuh, "A two-time-level model for mission and flight planning of an
inhomogeneous fleet of unmanned aerial vehicles", Comput. Optim. Appl. (2023).
"""

__version__ = "0.1.0"
