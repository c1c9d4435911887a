"""Write a built model as LP or MPS with readable (symbolic) names.

The names follow the Pyomo components, e.g. ``core.fuel_balance(UAV_1_12)``, so a row in the
file points straight back to the paper's equation (see docs/equations.md).

Pyomo's labels map every character other than letters, digits and ``_`` to ``_``, so legal ids
can collide: UAV ``A`` with waypoint ``B_C`` and UAV ``A_B`` with waypoint ``C`` both give
``core_d(A_B_C_3)``, and Pyomo refuses to write the file ("Duplicate symbol"). Names that
collide are written in a form that keeps the separators instead, ``core.d(A,B_C,3)`` and
``core.d(A_B,C,3)`` (``-`` becomes ``~``); every other name stays as Pyomo writes it.

The file is written to a temporary file in the target's folder and renamed into place, so a
failed or interrupted export never leaves a partial file, and an existing file is replaced only
by a complete one. A target that is a symbolic link is refused.
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path
from typing import Any

from uavdsl.assembly.builder import BuiltModel
from uavdsl.results.files import atomic_file


class ExportTargetError(OSError):
    """The target cannot be written safely (a symbolic link)."""


def write_model(built: BuiltModel, path: Path, fmt: str) -> None:
    """Write ``built`` to ``path`` in format ``lp`` or ``mps`` (objective: maximise)."""
    from pyomo.opt import ProblemFormat

    formats = {"lp": ProblemFormat.cpxlp, "mps": ProblemFormat.mps}
    if fmt not in formats:
        raise ValueError(f"unknown format {fmt!r}")
    path = Path(path)
    if path.is_symlink():
        raise ExportTargetError(f"{path} is a symbolic link; refusing to write through it")
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_file(path) as temp:
        built.model.write(
            str(temp), format=formats[fmt], io_options={"labeler": UniqueLabeler(built.model)}
        )


_PLAIN = str.maketrans({"[": "(", "]": ")", "{": "(", "}": ")"})
#: Characters of names that collide: separators kept (LP and MPS allow ``.`` and ``,``).
_KEEP = set("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_(),.~")


def _plain(name: str) -> str:
    """Pyomo's own LP/MPS label: ``core.d[A,B_C,3]`` → ``core_d(A_B_C_3)``."""
    from pyomo.core.base.label import cpxlp_label_from_name

    return str(cpxlp_label_from_name(name))


def _separated(name: str) -> str:
    """``core.d[A,B_C,3]`` → ``core.d(A,B_C,3)``: injective on names made of identifiers."""
    out = name.translate(_PLAIN).replace("-", "~")
    return "".join(c if c in _KEEP else "_" for c in out)


class UniqueLabeler:
    """Pyomo labeler giving every variable, constraint and objective of ``model`` a distinct
    name: Pyomo's, or where two of those collide, the separated form (plus ``~2``, ``~3``, ...
    should even that collide)."""

    def __init__(self, model: Any) -> None:
        import pyomo.environ as pyo

        names = {
            id(obj): obj.getname(fully_qualified=True)
            for kind in (pyo.Var, pyo.Constraint, pyo.Objective)
            for obj in model.component_data_objects(kind, descend_into=True)
        }
        plain = {key: _plain(name) for key, name in names.items()}
        clashes = {label for label, n in Counter(plain.values()).items() if n > 1}
        self._labels: dict[int, str] = {}
        taken: set[str] = set()
        for key in sorted(names, key=lambda k: (plain[k] in clashes, names[k])):
            label = _separated(names[key]) if plain[key] in clashes else plain[key]
            unique, n = label, 1
            while unique in taken:
                n += 1
                unique = f"{label}~{n}"
            taken.add(unique)
            self._labels[key] = unique

    def __call__(self, obj: Any) -> str:
        label = self._labels.get(id(obj))
        return label if label is not None else _plain(obj.getname(fully_qualified=True))
