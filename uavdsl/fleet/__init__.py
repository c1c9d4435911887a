"""Built-in UAV types (the paper's Tables 6-8) as YAML data files."""
