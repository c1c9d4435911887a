"""Unit handling at load time.

Inside the model everything is km, h, kg (speeds km/h, accelerations km/h², fuel flow kg/h).
A mission may write a plain number (already in model units) or a string with a unit such as
``"8 m/s"``, ``"2.08 kg/min"`` or ``"6 min"``; strings are converted exactly once, here, with
pint. A unit of the wrong dimension is a validation error.

``Quantity("km/h")`` is an ``Annotated[float, ...]`` type for pydantic fields.
"""

from __future__ import annotations

import math
import re
from functools import cache
from typing import Annotated, Any

from pydantic import BeforeValidator, WithJsonSchema

#: Model unit per physical dimension, used in messages and the schema.
MODEL_UNITS = {
    "km": "length",
    "h": "time",
    "kg": "mass",
    "km/h": "speed",
    "km/h^2": "acceleration",
    "kg/h": "fuel flow",
    "kg/km": "fuel per climbed distance",
    "kgf": "force",
}

#: What pint may see: one number, then names, ``*``, ``/``, brackets and small exponents. Pint
#: evaluates its input, so ``"9**9**9 h"`` would otherwise compute for ever.
_QUANTITY = re.compile(
    r"\s*[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?"  # the magnitude
    r"(?:[\s*/()]|[^\W\d]+(?:\s*(?:\^|\*\*)\s*[-+]?\d{1,2}(?:\.\d+)?|⁻?[⁰¹²³⁴-⁹]{1,2})?)*"
)
_MAX_TEXT = 100


@cache
def _registry() -> Any:
    import pint  # imported lazily: ~0.3 s, only needed when a mission uses unit strings

    ureg: Any = pint.UnitRegistry()
    ureg.define("kp = kilogram_force")  # kilopond, the unit of the paper's Table 6 thrust
    return ureg


def convert(value: Any, unit: str) -> float:
    """Return ``value`` in ``unit``: numbers pass through, strings are parsed with their unit."""
    if isinstance(value, bool):
        raise ValueError(f"expected a number (in {unit}), not a boolean")
    if isinstance(value, int | float):
        out = float(value)
    elif isinstance(value, str):
        out = _parse(value, unit)
    else:
        kind = (
            "a list"
            if isinstance(value, list | tuple)
            else (
                "a mapping"
                if isinstance(value, dict)
                else "null"
                if value is None
                else "another type"
            )
        )
        raise ValueError(
            f"expected a number (in {unit}) or a string with a unit such as '1 {unit}', got {kind}"
        )
    if not math.isfinite(out):
        raise ValueError(f"must be a finite number, got {out}")
    return out


def _parse(text: str, unit: str) -> float:
    import pint

    ureg = _registry()
    example = f"e.g. '1.5 {unit}'"
    if len(text) > _MAX_TEXT or not _QUANTITY.fullmatch(text):
        raise ValueError(f"cannot read {_short(text)} as a number with a unit; write {example}")
    try:
        q = ureg.Quantity(text.strip())
    except pint.errors.UndefinedUnitError as exc:
        names = ", ".join(repr(n) for n in exc.unit_names)
        raise ValueError(f"unknown unit {names} in {text!r}; write {example}") from None
    except Exception:  # pint's parser raises many kinds (tokenize, syntax, offset units, ...)
        raise ValueError(f"cannot read {text!r} as a number with a unit; write {example}") from None
    target = _dimensionality(unit)
    if not isinstance(q, ureg.Quantity) or (q.dimensionless and target != q.dimensionality):
        raise ValueError(
            f"{text!r} has no unit; write a plain number (in {unit}) or add a unit, {example}"
        )
    if q.dimensionality != target:
        raise ValueError(
            f"{text!r} is {_describe(q.dimensionality)}, expected "
            f"{_article(MODEL_UNITS.get(unit, unit))} (in {unit} or a compatible unit)"
        )
    return float(q.to(unit).magnitude)


def _short(text: str) -> str:
    return repr(text if len(text) <= 40 else text[:37] + "...")


@cache
def _dimensionality(unit: str) -> Any:
    return _registry().Quantity(1.0, unit).dimensionality


def _article(name: str) -> str:
    return f"{'an' if name[0] in 'aeiou' else 'a'} {name}"


def _describe(dim: Any) -> str:
    for unit, name in MODEL_UNITS.items():
        if _dimensionality(unit) == dim:
            return _article(name)
    return f"a quantity of dimension {dim}"


def Quantity(unit: str) -> Any:  # reads like a type in annotations
    """``Annotated[float, ...]`` accepting a number in ``unit`` or a string with any unit."""
    return Annotated[
        float,
        BeforeValidator(lambda v: convert(v, unit)),
        WithJsonSchema(
            {
                "anyOf": [
                    {"type": "number"},
                    {"type": "string", "pattern": r"^\s*[-+0-9.eE]+\s*\S.*$"},
                ],
                "x-unit": unit,
            }
        ),
    ]
