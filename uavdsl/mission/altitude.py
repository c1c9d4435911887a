"""Altitudes that say what they are measured from.

A geographic altitude in the mission language is a length with an optional reference word:

* ``AMSL`` (or ``MSL``): above mean sea level — the default wherever a mission has an ``origin``;
* ``AGL``: above the ground there. The model's ground is flat at the origin's altitude, so for a
  position, the area or a zone this is the height above the origin; for a waypoint's
  ``visit_altitude`` it is the height above the waypoint's own position (the site);
* ``above origin``: the local frame's ``z`` (what a ``[x, y, z]`` vector in km holds).

``"2500 m"``, ``"8000 ft AMSL"``, ``"1500 m AGL"``, ``"0.3 km above origin"`` and a plain number
(km, default reference) are all altitudes. :func:`parse_altitude` reads them once, at load time;
:meth:`Altitude.z` turns one into the local ``z`` (km above the origin's altitude).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import TYPE_CHECKING, Annotated, Any, Literal, TypeAlias

from pydantic import PlainSerializer, PlainValidator, WithJsonSchema

from uavdsl.mission.units import convert

Reference = Literal["AMSL", "AGL", "above origin"]
#: Reference words as written (any case) → the reference they name.
_WORDS: dict[str, Reference] = {
    "amsl": "AMSL",
    "msl": "AMSL",
    "agl": "AGL",
    "above origin": "above origin",
}
_TAIL = re.compile(r"^(.*?)\s*\b(amsl|msl|agl|above\s+origin)\s*$", re.IGNORECASE)


@dataclass(frozen=True)
class Altitude:
    """A length (km) and what it is measured from (``None``: the place's default)."""

    km: float
    reference: Reference | None = None

    def z(self, origin_km: float | None, ground_z: float = 0.0) -> float:
        """The local ``z`` (km above the origin): ``origin_km`` is the origin's altitude above
        mean sea level (``None`` in a mission without an origin), ``ground_z`` the ``z`` of the
        ground that ``AGL`` is measured from. Unqualified altitudes are AMSL with an origin and
        local ``z`` without one."""
        ref = self.reference or ("AMSL" if origin_km is not None else "above origin")
        if ref == "AMSL":
            if origin_km is None:
                raise ValueError(
                    f"{self.text()}: AMSL needs the mission's top-level `origin: {{lat, lon, alt}}`"
                )
            return self.km - origin_km
        if ref == "AGL":
            return ground_z + self.km
        return self.km

    def text(self) -> str:
        """How this altitude is written (and round-trips through :func:`parse_altitude`)."""
        number = f"{self.km * 1000:.12g} m"
        return number if self.reference is None else f"{number} {self.reference}"


def parse_altitude(value: Any, *, references: tuple[Reference, ...] | None = None) -> Altitude:
    """Read an altitude: a number (km) or a string ``"<length> [AMSL|MSL|AGL|above origin]"``;
    ``references`` limits the words allowed at this place (e.g. the origin: only AMSL)."""
    if isinstance(value, Altitude):
        out = value
    elif isinstance(value, str):
        found = _TAIL.match(value) if len(value) <= 120 else None
        if found is None:
            out = Altitude(convert(value, "km"))
        else:
            word = " ".join(found[2].lower().split())
            length = found[1]
            if not length:
                raise ValueError(f"{value!r} has no length; write e.g. '1500 m {found[2]}'")
            out = Altitude(convert(length, "km"), _WORDS[word])
    else:
        out = Altitude(convert(value, "km"))
    if references is not None and out.reference is not None and out.reference not in references:
        allowed = ", ".join(references)
        raise ValueError(f"{value!r}: this altitude is measured from {allowed} only")
    return out


#: The JSON Schema of an altitude: a number (km) or a length with an optional reference word.
ALTITUDE_SCHEMA: dict[str, Any] = {
    "anyOf": [
        {"type": "number"},
        {
            "type": "string",
            "pattern": r"^\s*[-+0-9.eE]+\s*\S.*$",
            "examples": ["2500 m", "8000 ft AMSL", "1500 m AGL", "0.3 km above origin"],
        },
    ],
    "x-unit": "km",
}


def _field_value(value: Any) -> Altitude:
    return parse_altitude(value)


def amsl_km(value: Any) -> float:
    """An altitude above mean sea level in km (the origin's): a number, a length, or a length
    with ``AMSL``/``MSL``; ``AGL`` and ``above origin`` are refused, they would measure the
    origin from itself."""
    try:
        return parse_altitude(value, references=("AMSL",)).km
    except ValueError as exc:
        if "measured from" in str(exc):
            raise ValueError(
                f"{value!r}: the origin's altitude is above mean sea level (AMSL): write e.g. "
                "'593 m' or '593 m AMSL' (AGL and 'above origin' would measure it from itself)"
            ) from None
        raise


if TYPE_CHECKING:
    AltitudeField: TypeAlias = Altitude
    AmslKm: TypeAlias = float
else:
    #: A pydantic field holding an :class:`Altitude` (written as a number in km or a string).
    AltitudeField = Annotated[
        Altitude,
        PlainValidator(_field_value),
        PlainSerializer(lambda a: a.text(), return_type=str),
        WithJsonSchema(ALTITUDE_SCHEMA),
    ]
    #: A pydantic field of an altitude above mean sea level, kept in km.
    AmslKm = Annotated[
        float,
        PlainValidator(amsl_km),
        WithJsonSchema(
            {
                "anyOf": [
                    {"type": "number"},
                    {"type": "string", "pattern": r"^\s*[-+0-9.eE]+\s*\S.*$"},
                ],
                "x-unit": "km",
            }
        ),
    ]
