"""Solutions as plain data: the solution, the verification report and its tolerances, the
trajectory table, the objective rules, and their JSON/CSV files."""
