"""Solutions as plain data, and their JSON/CSV files."""
