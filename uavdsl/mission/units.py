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
    "deg": "angle",
}

#: Plausible magnitudes per model unit: ``(smallest non-zero, largest)`` absolute value, checked
#: after conversion. Generous for real aircraft and missions, but far from what HiGHS treats as
#: infinite (1e20) or as zero (1e-9), and small enough that products of them (a horizon of
#: ``steps × dt``, a reach of ``speed × time``, ``ā`` from thrust and mass) stay finite.
LIMITS = {
    "km": (1e-6, 1e5),  # 1 mm to 2.5 times around the earth
    "h": (1e-6, 1e4),  # 3.6 ms to 14 months
    "s": (1e-3, 3.6e7),  # the same 1e4 h
    "kg": (1e-6, 1e7),
    "km/h": (1e-6, 1e4),  # Mach 8
    "km/h^2": (1e-6, 1e7),  # 79 g
    "kg/h": (1e-6, 1e6),
    "kg/km": (1e-6, 1e6),
    "kgf": (1e-6, 1e7),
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
    return bounded(out, unit, value)


def bounded(value: float, unit: str, given: Any = None) -> float:
    """``value`` if its magnitude is plausible for ``unit`` (:data:`LIMITS`), else a ValueError.

    Absurd magnitudes are refused rather than passed on: HiGHS reads 1e20 as infinite and drops
    coefficients below 1e-9, so they would give a plan that teleports or ignores a constraint.
    """
    if unit not in LIMITS or value == 0:
        return value
    low, high = LIMITS[unit]
    got = f"{value:.3g}" if not isinstance(given, str) else f"{given!r} = {value:.3g} {unit}"
    if abs(value) > high:
        side = f"at most {high:.3g}" if value > 0 else f"at least {-high:.3g}"
        raise ValueError(f"must be {side} {unit}; got {got}")
    if abs(value) < low:
        raise ValueError(f"must be 0 or at least {low:.3g} {unit} in magnitude; got {got}")
    return value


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


#: Bytes per memory unit (any case). Pint counts bits as dimensionless, so memory sizes have
#: their own small parser.
_BYTES = {
    "B": 1.0,
    "KB": 1e3,
    "MB": 1e6,
    "GB": 1e9,
    "TB": 1e12,
    "KiB": 2.0**10,
    "MiB": 2.0**20,
    "GiB": 2.0**30,
    "TiB": 2.0**40,
}
_BYTES_ANY_CASE = {k.lower(): v for k, v in _BYTES.items()}
_MEMORY = re.compile(r"\s*((?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?)\s*([A-Za-z]+)?\s*")
MAX_MEMORY_GB = 1e6


def memory_gb(value: Any) -> float:
    """A memory size in GB: a number (GB) or a string such as ``"4 GB"``, ``"512 MB"``."""
    if isinstance(value, str):
        m = _MEMORY.fullmatch(value) if len(value) <= _MAX_TEXT else None
        if m is None or (m[2] is not None and m[2].lower() not in _BYTES_ANY_CASE):
            raise ValueError(
                f"cannot read {_short(value)} as a memory size; write e.g. '4 GB' or '512 MB' "
                f"(units: {', '.join(_BYTES)})"
            )
        out = float(m[1]) * _BYTES_ANY_CASE[(m[2] or "GB").lower()] / 1e9
    elif isinstance(value, int | float) and not isinstance(value, bool):
        out = float(value)
    else:
        raise ValueError("expected a number (in GB) or a string such as '4 GB'")
    if not (math.isfinite(out) and 0 < out <= MAX_MEMORY_GB):
        raise ValueError(f"must be > 0 and at most {MAX_MEMORY_GB:.3g} GB; got {out:.3g} GB")
    return out


#: A memory size in GB (number or string such as ``"4 GB"``).
MemorySize = Annotated[
    float,
    BeforeValidator(memory_gb),
    WithJsonSchema(
        {
            "anyOf": [
                {"type": "number", "exclusiveMinimum": 0, "maximum": MAX_MEMORY_GB},
                {"type": "string", "pattern": r"^\s*[0-9.eE+-]+\s*[A-Za-z]*\s*$"},
            ],
            "x-unit": "GB",
        }
    ),
]
