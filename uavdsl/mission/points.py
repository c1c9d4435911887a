"""Positions in the mission language: ``[x, y(, z)]`` in km, or latitude/longitude (and
altitude) in a mission with an ``origin``, converted to the local frame as they validate.

Apart from :mod:`uavdsl.mission.base` because the conversion needs the frame of
:mod:`uavdsl.mission.geo`, which itself builds on ``base``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated, TypeAlias

from pydantic import BeforeValidator

from uavdsl.mission import geo
from uavdsl.mission.base import GeoPoint, GeoPoint2, Km

if TYPE_CHECKING:
    Vec3: TypeAlias = tuple[float, float, float]
    Vec2: TypeAlias = tuple[float, float]
else:
    #: A point ``[x, y, z]`` in km, or ``{lat, lon, alt}`` in a mission with an ``origin``.
    Vec3 = Annotated[
        tuple[Km, Km, Km],
        BeforeValidator(geo.point3, json_schema_input_type=tuple[Km, Km, Km] | GeoPoint),
    ]
    #: A horizontal point ``[x, y]`` in km, or ``{lat, lon}`` in a mission with an ``origin``.
    Vec2 = Annotated[
        tuple[Km, Km], BeforeValidator(geo.point2, json_schema_input_type=tuple[Km, Km] | GeoPoint2)
    ]
