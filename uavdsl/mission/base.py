"""Shared pydantic building blocks for the mission language (core and plugin sections)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Generic, TypeAlias, TypeVar

from pydantic import BaseModel, ConfigDict, Field

from uavdsl.mission.altitude import AltitudeField
from uavdsl.mission.units import Quantity

# Each quantity type also bounds the magnitude after conversion (units.LIMITS, e.g. at most
# 1e5 km or 1e4 km/h), so a plugin section using these types refuses absurd values too.
if TYPE_CHECKING:  # to the type checker these are floats; at run time they convert units
    Km: TypeAlias = float
    Hours: TypeAlias = float
    Seconds: TypeAlias = float
    Speed: TypeAlias = float
    Acceleration: TypeAlias = float
    Mass: TypeAlias = float
    FuelFlow: TypeAlias = float
    FuelPerClimb: TypeAlias = float
    Force: TypeAlias = float
    Angle: TypeAlias = float
else:
    Km = Quantity("km")
    Hours = Quantity("h")
    Seconds = Quantity("s")
    Speed = Quantity("km/h")
    Acceleration = Quantity("km/h^2")
    Mass = Quantity("kg")
    FuelFlow = Quantity("kg/h")
    FuelPerClimb = Quantity("kg/km")
    Force = Quantity("kgf")
    Angle = Quantity("deg")


class Section(BaseModel):
    """Base of every mission-language model: strict, immutable, docstrings as descriptions."""

    model_config = ConfigDict(extra="forbid", frozen=True, use_attribute_docstrings=True)


class GeoPoint(Section):
    """A position in WGS84 (needs the mission's ``origin``)."""

    lat: float = Field(ge=-90.0, le=90.0)
    """Latitude (degrees)."""
    lon: float = Field(ge=-180.0, le=180.0)
    """Longitude (degrees)."""
    alt: AltitudeField | None = None
    """Altitude: above mean sea level (``"1200 ft"``, ``"850 m AMSL"``, a plain number in km)
    unless it says ``AGL`` (``"300 m AGL"``: above the ground, which the model has flat at the
    origin's altitude) or ``above origin`` (the local ``z``); default: on the ground."""


class GeoPoint2(Section):
    """A horizontal position in WGS84 (needs the mission's ``origin``)."""

    lat: float = Field(ge=-90.0, le=90.0)
    """Latitude (degrees)."""
    lon: float = Field(ge=-180.0, le=180.0)
    """Longitude (degrees)."""


T = TypeVar("T")


class PerUav(Section, Generic[T]):
    """A per-UAV parameter: a default, overridden per UAV type, overridden per UAV id."""

    default: T | None = None
    """Value for every UAV not matched below (``null``: the plugin's built-in default)."""
    types: dict[str, T] = Field(default_factory=dict)
    """Value per UAV type name."""
    uavs: dict[str, T] = Field(default_factory=dict)
    """Value per UAV id (wins over ``types``)."""

    def resolve(self, uav_id: str, type_name: str, fallback: T) -> T:
        """The value for one UAV: its id, then its type, then ``default``, then ``fallback``."""
        if uav_id in self.uavs:
            return self.uavs[uav_id]
        if type_name in self.types:
            return self.types[type_name]
        return self.default if self.default is not None else fallback

    def references(self) -> list[tuple[str, str]]:
        """``(kind, name)`` pairs this parameter names, for reference checks."""
        return [("types", t) for t in self.types] + [("uavs", u) for u in self.uavs]


def per_uav(value: T | PerUav[T] | None, uav_id: str, type_name: str, fallback: T) -> T:
    """Resolve a field that is either one value for all UAVs or a :class:`PerUav` table."""
    if value is None:
        return fallback
    if isinstance(value, PerUav):
        return value.resolve(uav_id, type_name, fallback)
    return value
