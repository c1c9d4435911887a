"""The mission language: YAML with positions, pydantic models, units, semantic checks."""
