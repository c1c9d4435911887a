"""Solving with HiGHS through Pyomo, and writing LP/MPS files."""
