"""Plugin contract, registry and the build phases that turn a mission into a Pyomo model."""
