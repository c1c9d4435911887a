"""Geographic positions: WGS84 latitude/longitude/altitude ↔ the model's local km frame.

A mission with a top-level ``origin: {lat, lon, alt}`` may write any position as
``{lat, lon, alt}`` (degrees, altitude above mean sea level with a unit; default: the origin's
altitude, i.e. on the ground of the mission). Positions are converted once, at load time:

* horizontally by the azimuthal equidistant projection about the origin on the WGS84 ellipsoid
  (pyproj/PROJ ``aeqd``): ``x`` east, ``y`` north, distance and bearing from the origin exact,
  other distances within 1e-4 of the geodesic at 150 km (scale error ≈ (d/R)²/6);
* vertically as altitude above the origin's altitude, ``z = alt − origin.alt``, so altitude
  bands and ceilings keep their meaning (a tangent-plane "up" would sink 1.8 km at 150 km).

Every geographic altitude says what it is measured from (:mod:`uavdsl.mission.altitude`):
above mean sea level unless written ``AGL`` or ``above origin`` (both the local ``z``: the
model's ground is flat at the origin's altitude); the origin's own altitude is AMSL only.

The inverse, :meth:`LocalFrame.to_geodetic`, gives every export its coordinates back; the round
trip is exact to well below a millimetre (tested within 1 m).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Any, TypeVar

from pydantic import Field, ValidationError, ValidationInfo

from uavdsl.mission.altitude import Altitude, AltitudeField, AmslKm
from uavdsl.mission.base import GeoPoint, GeoPoint2, Section
from uavdsl.mission.problems import YamlPath, warning

_M = TypeVar("_M", bound=Section)

#: Keys of the validation context: the mission's :class:`LocalFrame`, its area's corners (km),
#: the folder its file lies in (for files a section names) and a list that collects warnings
#: found while validating (:func:`note_warning`).
FRAME_KEY = "uavdsl_frame"
AREA_KEY = "uavdsl_area"
BASE_KEY = "uavdsl_base"
NOTES_KEY = "uavdsl_notes"
#: Points per edge when a latitude/longitude box is wrapped in a local box.
_EDGE_SAMPLES = 64


def note_warning(context: Any, path: YamlPath, message: str) -> None:
    """Report a warning from inside a validator (an imported file's repaired polygon, say):
    validators can only raise errors, so warnings go into the context's list, and the loader
    reports them with the mission's other warnings, placed at ``path``."""
    notes = context.get(NOTES_KEY) if isinstance(context, dict) else None
    if isinstance(notes, list):
        notes.append(warning(path, message))


class Origin(Section):
    """The geodetic origin of the local frame: ``x`` east, ``y`` north, ``z`` up from here."""

    lat: float = Field(ge=-89.0, le=89.0)
    """Latitude (degrees, WGS84); the poles are outside what a local frame can serve."""
    lon: float = Field(ge=-180.0, le=180.0)
    """Longitude (degrees, WGS84)."""
    alt: AmslKm = 0.0
    """Altitude above mean sea level (km, or e.g. ``"430 m"``, ``"1410 ft AMSL"``; never AGL):
    ``z = 0`` of the mission, usually the elevation of the airfield."""


class GeoBox(Section):
    """A latitude/longitude box; the mission area becomes the smallest local box holding it."""

    south: float = Field(ge=-89.0, le=89.0)
    """Southern edge (degrees latitude)."""
    west: float = Field(ge=-180.0, le=180.0)
    """Western edge (degrees longitude)."""
    north: float = Field(ge=-89.0, le=89.0)
    """Northern edge (degrees latitude)."""
    east: float = Field(ge=-180.0, le=180.0)
    """Eastern edge (degrees longitude); a box across the antimeridian is not supported."""
    floor: AltitudeField = Field(
        default=Altitude(0.0, "AGL"), json_schema_extra={"default": "0 m AGL"}
    )
    """Lowest altitude: above mean sea level unless it says ``AGL`` or ``above origin``
    (e.g. ``"300 m AGL"``); default: the ground."""
    ceiling: AltitudeField
    """Highest altitude, caps every UAV's altitude: above mean sea level unless it says ``AGL``
    or ``above origin`` (``"6000 m"`` is 6 km AMSL, ``"14 km AGL"`` 14 km above the ground,
    which the model has flat at the origin's altitude)."""


@dataclass(frozen=True)
class LocalFrame:
    """The mission's local frame about an origin (see the module docstring)."""

    lat: float
    lon: float
    alt: float
    """Origin altitude above mean sea level (km)."""

    @classmethod
    def of(cls, origin: Origin) -> LocalFrame:
        return cls(origin.lat, origin.lon, origin.alt)

    @cached_property
    def _transformer(self) -> Any:
        try:
            from pyproj import CRS, Transformer
        except ImportError as exc:  # pragma: no cover - pyproj is a dependency
            raise ImportError(
                "geographic positions need pyproj, a dependency of uavdsl: pip install pyproj"
            ) from exc
        local = CRS.from_proj4(
            f"+proj=aeqd +lat_0={self.lat!r} +lon_0={self.lon!r} +x_0=0 +y_0=0 "
            "+ellps=WGS84 +units=m +no_defs"
        )
        return Transformer.from_crs("EPSG:4326", local, always_xy=True)

    def to_local(
        self, lat: float, lon: float, alt: float | None = None
    ) -> tuple[float, float, float]:
        """``(x, y, z)`` in km of a WGS84 point (``alt`` km above mean sea level)."""
        x, y = self._transformer.transform(lon, lat)
        z = 0.0 if alt is None else alt - self.alt
        return (_tidy(x / 1000.0), _tidy(y / 1000.0), _tidy(z))

    def to_geodetic(self, x: float, y: float, z: float = 0.0) -> tuple[float, float, float]:
        """``(lat, lon, alt)`` (degrees, km above mean sea level) of a local point in km."""
        lon, lat = self._transformer.transform(x * 1000.0, y * 1000.0, direction="INVERSE")
        return (float(lat), float(lon), z + self.alt)

    def to_geodetic_many(self, xs: list[float], ys: list[float]) -> tuple[list[float], list[float]]:
        """Latitudes and longitudes of many local points at once (exports of long tracks)."""
        lon, lat = self._transformer.transform(
            [x * 1000.0 for x in xs], [y * 1000.0 for y in ys], direction="INVERSE"
        )
        return [float(v) for v in lat], [float(v) for v in lon]

    def wrap_box(
        self, box: GeoBox
    ) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
        """The smallest local box holding a latitude/longitude box (its edges are curves in the
        local frame, so every edge is sampled)."""
        xs: list[float] = []
        ys: list[float] = []
        for i in range(_EDGE_SAMPLES + 1):
            f = i / _EDGE_SAMPLES
            lat = box.south + f * (box.north - box.south)
            lon = box.west + f * (box.east - box.west)
            for la, lo in ((lat, box.west), (lat, box.east), (box.south, lon), (box.north, lon)):
                x, y, _ = self.to_local(la, lo)
                xs.append(x)
                ys.append(y)
        floor, ceiling = self.z_of(box.floor), self.z_of(box.ceiling)
        return (min(xs), min(ys), floor), (max(xs), max(ys), ceiling)

    def z_of(self, altitude: Altitude) -> float:
        """The local ``z`` (km) of a geographic altitude: AMSL unless it says otherwise."""
        return _tidy(altitude.z(self.alt))

    def describe_point(self, p: Sequence[float]) -> str:
        """A local point as people read it: ``48.0814 N, 11.2831 E, 593 m AMSL``."""
        lat, lon, alt = self.to_geodetic(p[0], p[1], p[2])
        return f"{_degrees(lat, 'N', 'S')}, {_degrees(lon, 'E', 'W')}, {_metres(alt)} AMSL"

    def describe_box(self, lo: Sequence[float], hi: Sequence[float]) -> str:
        """A local box in latitude, longitude and altitude:
        ``47.1000–47.9000 N, 10.8000–11.9000 E, 593–14593 m AMSL`` (the extremes of its edges,
        which are curves in latitude and longitude)."""
        xs: list[float] = []
        ys: list[float] = []
        for i in range(_EDGE_SAMPLES + 1):
            f = i / _EDGE_SAMPLES
            x = lo[0] + f * (hi[0] - lo[0])
            y = lo[1] + f * (hi[1] - lo[1])
            xs += [x, x, lo[0], hi[0]]
            ys += [lo[1], hi[1], y, y]
        lats, lons = self.to_geodetic_many(xs, ys)
        floor, ceiling = (z + self.alt for z in (lo[2], hi[2]))
        return (
            f"{_span(min(lats), max(lats), 'N', 'S')}, {_span(min(lons), max(lons), 'E', 'W')}, "
            f"{_metres(floor, unit=False)}–{_metres(ceiling)} AMSL"
        )


def _degrees(value: float, positive: str, negative: str, hemisphere: bool = True) -> str:
    text = f"{abs(value):.4f}"
    return f"{text} {positive if value >= 0 else negative}" if hemisphere else text


def _span(low: float, high: float, positive: str, negative: str) -> str:
    """``47.1000–47.9000 N``, or ``0.5000 S–0.5000 N`` across the equator (or meridian)."""
    if (low >= 0) == (high >= 0):
        first = _degrees(low, positive, negative, hemisphere=False)
        return f"{first}–{_degrees(high, positive, negative)}"
    return f"{_degrees(low, positive, negative)}–{_degrees(high, positive, negative)}"


def _metres(km: float, unit: bool = True) -> str:
    text = f"{round(km * 1000.0, 1):g}"
    return f"{text} m" if unit else text


def _tidy(v: float) -> float:
    """Round to 1e-9 km (a micrometre): no float noise like 1e-13 for the origin itself."""
    out = round(v, 9)
    return 0.0 if out == 0 else out


def frame_of(info: ValidationInfo) -> LocalFrame | None:
    """The mission's frame from the validation context (set by the loader)."""
    context = info.context if isinstance(info.context, dict) else {}
    frame = context.get(FRAME_KEY)
    return frame if isinstance(frame, LocalFrame) else None


#: How the error that a geographic value needs an ``origin`` ends (the loader drops it where
#: the mission has an origin that is itself invalid: one error at the origin says it all).
NEEDS_ORIGIN = "needs the mission's top-level `origin: {lat, lon, alt}`"


def _needs_origin(what: str = "a {lat, lon} position") -> ValueError:
    return ValueError(f"{what} {NEEDS_ORIGIN}")


def point3(value: Any, info: ValidationInfo) -> Any:
    """Before-validator of ``Vec3``: ``{lat, lon, alt}`` → ``[x, y, z]`` km; else unchanged."""
    if not _is_geo(value):
        return _as_tuple(value)
    point = _parse(GeoPoint, value, info)
    frame = _required_frame(info)
    x, y, _ = frame.to_local(point.lat, point.lon)
    return (x, y, 0.0 if point.alt is None else frame.z_of(point.alt))


def point2(value: Any, info: ValidationInfo) -> Any:
    """Before-validator of ``Vec2``: ``{lat, lon}`` → ``[x, y]`` km; else unchanged."""
    if not _is_geo(value):
        return _as_tuple(value)
    point = _parse(GeoPoint2, value, info)
    return _required_frame(info).to_local(point.lat, point.lon)[:2]


def _required_frame(info: ValidationInfo) -> LocalFrame:
    """The mission's frame, or the error that a geographic position needs an origin."""
    frame = frame_of(info)
    if frame is None:
        raise _needs_origin()
    return frame


def box(value: Any, info: ValidationInfo) -> Any:
    """Before-validator of ``area``: a ``{south, west, north, east, ceiling}`` box → min/max."""
    return box_data(value, frame_of(info), info.context)


def box_data(value: Any, frame: LocalFrame | None, context: Any = None) -> Any:
    """``area`` data with a latitude/longitude box replaced by the local box holding it."""
    if not (isinstance(value, dict) and {"south", "north"} & set(value)):
        return value
    try:
        geo = GeoBox.model_validate(value, strict=True, context=context)
    except ValidationError as exc:
        raise ValueError(_one_line(exc)) from None
    if geo.south >= geo.north or geo.west >= geo.east:
        raise ValueError("south must lie below north and west below east")
    if frame is None:
        raise _needs_origin("a {south, west, north, east} area")
    if frame.z_of(geo.floor) >= frame.z_of(geo.ceiling):
        raise ValueError(
            f"floor {geo.floor.text()} must lie below ceiling {geo.ceiling.text()} "
            f"(the origin lies at {_metres(frame.alt)} AMSL)"
        )
    low, high = frame.wrap_box(geo)
    return {"min": low, "max": high}


def _parse(model: type[_M], value: Any, info: ValidationInfo) -> _M:
    """Validate a geographic mapping, with its errors as one line each (``lat: ...``)."""
    try:
        return model.model_validate(value, strict=True, context=info.context)
    except ValidationError as exc:
        raise ValueError(_one_line(exc)) from None


def _one_line(exc: ValidationError) -> str:
    return "; ".join(
        f"{'.'.join(str(p) for p in e['loc']) or 'value'}: {e['msg']}" for e in exc.errors()
    )


def _as_tuple(value: Any) -> Any:
    """A list as a tuple: strict validation takes JSON arrays for tuples only before a
    validator has seen them."""
    return tuple(value) if isinstance(value, list) else value


def _is_geo(value: Any) -> bool:
    return isinstance(value, dict) and ("lat" in value or "lon" in value)


def frame_for(data: Any) -> LocalFrame | None:
    """The frame of raw mission data whose ``origin`` is valid, else ``None`` (an invalid
    origin is reported where it stands by the mission's own validation)."""
    if not isinstance(data, dict) or not isinstance(data.get("origin"), dict):
        return None
    try:
        return LocalFrame.of(Origin.model_validate(data["origin"], strict=True))
    except ValueError:
        return None


def distance_m(a: tuple[float, float], b: tuple[float, float]) -> float:
    """Geodesic distance in metres between two ``(lat, lon)`` points (WGS84), for tests and
    checks of the round trip."""
    from pyproj import Geod

    _, _, d = Geod(ellps="WGS84").inv(a[1], a[0], b[1], b[0])
    return float(d) if math.isfinite(d) else math.inf
