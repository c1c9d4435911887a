"""The version of uavdsl (its own leaf, so that results can record it without importing the
library API)."""

__version__ = "0.1.0"
