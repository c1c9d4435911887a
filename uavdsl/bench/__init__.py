"""Benchmarks: the Sect. 4.1.1 instance family, bench specs, the runner and its report."""
