"""What the ``size`` hook returns: a plugin's share of a mission's model size, estimated before
building it (summed by :mod:`uavdsl.loading.size` for the ``solver.max_model`` guard).

A leaf module: it imports nothing but the standard library.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class ModelSize:
    """Estimated rows, columns, binaries and nonzeros (floats: per-row nonzeros may be
    averages; the engine rounds the sum up)."""

    rows: float = 0.0
    columns: float = 0.0
    """Every variable, the binaries included."""
    binaries: float = 0.0
    nonzeros: float = 0.0

    def add(
        self, rows: float = 0.0, per_row: float = 0.0, columns: float = 0.0, binaries: float = 0.0
    ) -> None:
        """Count ``rows`` rows of ``per_row`` nonzeros each and ``columns`` continuous and
        ``binaries`` binary variables (the binaries are counted in ``columns`` too)."""
        self.rows += rows
        self.nonzeros += rows * per_row
        self.columns += columns + binaries
        self.binaries += binaries

    def __add__(self, other: ModelSize) -> ModelSize:
        if not isinstance(other, ModelSize):
            return NotImplemented
        return ModelSize(
            self.rows + other.rows,
            self.columns + other.columns,
            self.binaries + other.binaries,
            self.nonzeros + other.nonzeros,
        )
