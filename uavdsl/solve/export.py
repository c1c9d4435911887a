"""Write a built model as LP or MPS with readable (symbolic) names.

The names follow the Pyomo components, e.g. ``core.fuel_balance(UAV_1_12)``, so a row in the
file points straight back to the paper's equation (see docs/equations.md).
"""

from __future__ import annotations

from pathlib import Path

from uavdsl.build.builder import BuiltModel


def write_model(built: BuiltModel, path: Path, fmt: str) -> None:
    """Write ``built`` to ``path`` in format ``lp`` or ``mps`` (objective: maximise)."""
    from pyomo.opt import ProblemFormat

    formats = {"lp": ProblemFormat.cpxlp, "mps": ProblemFormat.mps}
    if fmt not in formats:
        raise ValueError(f"unknown format {fmt!r}")
    path.parent.mkdir(parents=True, exist_ok=True)
    built.model.write(str(path), format=formats[fmt], io_options={"symbolic_solver_labels": True})
