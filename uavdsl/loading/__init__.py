"""Loading a mission: from YAML to a validated mission with its plugins resolved (the loader,
plugin activation, the schema model per registry, the weights, solver-option and size checks)."""
