"""Unit handling at load time.

Inside the model everything is km, h, kg (speeds km/h, accelerations km/h², fuel flow kg/h).
A mission may write a plain number (already in model units) or a string with a unit such as
``"8 m/s"``, ``"2.08 kg/min"`` or ``"6 min"``; strings are converted exactly once, here, with
pint. A unit of the wrong dimension is a validation error.

``Quantity("km/h")`` is an ``Annotated[float, ...]`` type for pydantic fields.
"""

from __future__ import annotations

import math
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


@cache
def _registry() -> Any:
    import pint  # imported lazily: ~0.3 s, only needed when a mission uses unit strings

    ureg = pint.UnitRegistry()
    ureg.define("kp = kilogram_force")  # kilopond, the unit of the paper's Table 6 thrust
    return ureg


def convert(value: Any, unit: str) -> float:
    """Return ``value`` in ``unit``: numbers pass through, strings are parsed with their unit."""
    if isinstance(value, bool):
        raise ValueError("expected a number or a string with a unit, got a boolean")
    if isinstance(value, int | float):
        out = float(value)
    elif isinstance(value, str):
        out = _parse(value, unit)
    else:
        raise ValueError(f"expected a number or a string with a unit such as '1 {unit}'")
    if not math.isfinite(out):
        raise ValueError("value must be finite")
    return out


def _parse(text: str, unit: str) -> float:
    import pint

    ureg = _registry()
    try:
        q = ureg.Quantity(text.strip())
    except (pint.errors.PintError, ValueError, AttributeError, TypeError, SyntaxError) as exc:
        raise ValueError(f"cannot read {text!r} as a quantity ({exc})") from None
    target = ureg.Quantity(1.0, unit)
    if not isinstance(q, ureg.Quantity) or q.dimensionless and not target.dimensionless:
        raise ValueError(f"{text!r} has no unit; write a plain number for {unit} or add a unit")
    if q.dimensionality != target.dimensionality:
        raise ValueError(
            f"{text!r} is a {_describe(q.dimensionality)}, expected a "
            f"{MODEL_UNITS.get(unit, unit)} (model unit {unit})"
        )
    return float(q.to(unit).magnitude)


def _describe(dim: Any) -> str:
    ureg = _registry()
    for unit, name in MODEL_UNITS.items():
        if ureg.Quantity(1.0, unit).dimensionality == dim:
            return name
    return f"quantity of dimension {dim}"


def Quantity(unit: str) -> Any:  # noqa: N802 - reads like a type in annotations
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
