"""Airspaces imported from aviation data: GeoJSON, OpenAir (openAIP, SeeYou) and ED-269 JSON.

``airspaces: {import: [{file: zones.geojson}, {file: area.txt, format: openair}]}`` reads each
file (relative to the mission file, through :func:`uavdsl.safe_read.read_text_limited`: regular
files of at most :data:`MAX_IMPORT_BYTES`) at load time and turns every zone into convex prisms
of the local frame, added to the hand-written ``zones``. The rule: **a zone is never lost**. The
prisms cover every square metre the file restricts inside the mission area, or the import is
refused with the file, the zone (OpenAir line, JSON feature) and the reason.

* coordinates must be finite WGS84 degrees (latitude in [-90, 90], longitude in [-180, 180];
  OpenAir minutes and seconds below 60); radii finite, positive, at most :data:`MAX_RADIUS_KM`;
* altitudes: ``GND``/``SFC`` (the ground, ``z = 0``), flight levels (``FL95`` = 9500 ft, read as
  above mean sea level), ``UNL``/``UNLIM`` (the top of the mission area), or a number (plain or
  scientific, ``3.5e3 ft``) with a unit (pint: ``ft``, ``m``, ...) and an optional reference
  ``MSL``/``AMSL``/``ALT`` (default) or ``AGL``/``GND``/``SFC`` (above the model's flat ground at
  the origin's altitude); at most :data:`MAX_ALTITUDE_KM` either way;
* circles and arcs become circumscribed polylines (every side outside the circle, at most
  :data:`ARC_STEP_DEG` degrees per side, radius grown by :data:`ARC_SLACK` for the local
  frame's scale error), so the prism always holds the real zone; an OpenAir ``DB`` arc is drawn
  at the larger distance of its two ends (a warning if they differ) and keeps both ends as
  corners; airways (``DY``) are refused, terrain records (``TO``/``TC``) skipped;
* an invalid polygon (a self-intersecting "bow-tie", a hole outside its shell) is repaired only
  by what cannot lose area: the union of the polygonal parts of shapely's ``make_valid`` under
  both of its readings (``linework``: regions the rings enclose an odd number of times;
  ``structure``: shells, each made valid in both orientations, less the holes), never
  ``buffer(0)``; the repair is a warning with the area before and after;
* only the part inside the mission area is kept: a zone partly cut off is a warning with the
  area cut off, zones entirely outside are left out with one warning per file;
* a non-convex footprint is split exactly into convex pieces (:func:`convex_pieces`: GEOS's
  constrained Delaunay triangulation, then one greedy Hertel–Mehlhorn pass over its dual graph
  in O(n log n), at most four times the fewest pieces; 20 000 corners take about a second,
  where merging all pairs took minutes for 500); the pieces keep the polygon's own
  corners, unrounded, so their union is the polygon and nothing is dropped as a sliver (only
  corners that turn inward by float noise, within :data:`STRAIGHT_KM` of their neighbours'
  chord, are straightened outward); a zone of more than :data:`MAX_CORNERS` corners inside the
  area, or a file of more than :data:`MAX_PRISMS` prisms, is refused.

Warnings reach the user through :func:`uavdsl.mission.geo.note_warning` (validators can only
raise errors); results and their warnings are cached per file version. ED-269 zones marked
``NO_RESTRICTION`` are not no-fly zones and are skipped; their limits must refer to ``AGL`` or
``AMSL``, and circle radii are metres.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from functools import lru_cache
from pathlib import Path
from typing import Any, Literal

from pydantic import Field

from uavdsl.mission.base import Section
from uavdsl.mission.geo import LocalFrame

#: Largest angle (degrees) one side of a circle's or arc's polyline spans.
ARC_STEP_DEG = 10.0
#: Relative growth of every circle and arc (plus 1 m): the local frame's scale error (below
#: 4e-4 at 300 km from the origin) never brings a tangent side inside the real circle.
ARC_SLACK = 1e-3
#: Largest import file read (bytes): airspace files of a whole country are a few MB.
MAX_IMPORT_BYTES = 64 * 1024 * 1024
#: Most corners one zone may have inside the mission area: the decomposition is O(n log n), but
#: every convex piece becomes a prism with binaries in the MILP.
MAX_CORNERS = 20_000
#: Most prisms one file may give: beyond, the MILP could not be built, let alone solved.
MAX_PRISMS = 20_000
#: Largest circle or arc radius (km): no airspace is larger, and far beyond it the local frame
#: no longer holds a circle.
MAX_RADIUS_KM = 1000.0
#: Largest altitude magnitude (km) an airspace limit may have: 100 km is the Kármán line.
MAX_ALTITUDE_KM = 100.0
#: Detailed warnings of one kind per file; the rest are counted.
MAX_DETAILED = 10
#: A corner that turns inward by less than this (km) off the chord of its neighbours is float
#: noise: it is straightened outward (the zone grows by a sliver) instead of costing a prism.
STRAIGHT_KM = 1e-6
#: Relative area difference below which two areas are the same (float noise of GEOS overlays).
AREA_RTOL = 1e-9
NM_KM = 1.852

Kind = Literal["auto", "geojson", "openair", "ed269"]
LatLon = tuple[float, float]
XY = tuple[float, float]
Box3 = tuple[tuple[float, float, float], tuple[float, float, float]]


class AirspaceImport(Section):
    """One airspace file to import."""

    file: str = Field(min_length=1)
    """Path, relative to the mission file."""
    format: Kind = "auto"
    """``geojson`` (Polygon/MultiPolygon features with ``floor`` and ``ceiling`` properties),
    ``openair`` (openAIP, SeeYou) or ``ed269`` (EUROCAE ED-269 UAS geographical zones JSON);
    ``auto``: from the file's suffix (``.geojson``, ``.txt``/``.air``/``.openair``) or content."""
    classes: list[str] | None = None
    """Keep only these OpenAir classes (``AC``, e.g. ``[R, P, Q]``) or ED-269 restrictions
    (e.g. ``[PROHIBITED]``); default: every zone."""


class ImportFailure(ValueError):
    """A file that cannot be imported; the message names the file and, if known, its line."""


@dataclass(frozen=True)
class RawZone:
    """A zone as read: one WGS84 polygon (outer boundary, then holes) and altitudes (z, km)."""

    name: str
    rings: list[list[LatLon]]
    """``(lat, lon)`` rings, checked to be WGS84; the first is the outer boundary."""
    floor: float
    ceiling: float
    """``math.inf`` for ``UNL``: the top of the mission area, whatever it is."""
    where: str
    """``file:line`` or ``file: feature 3``, for messages."""
    limits: tuple[str, str] = ("", "")
    """Floor and ceiling as written, for messages."""


@dataclass(frozen=True)
class Imported:
    """What one file gives: airspace entries (``{id, source, prism}``) and warnings."""

    entries: tuple[dict[str, Any], ...]
    warnings: tuple[str, ...]


@dataclass
class _Notes:
    """Warnings collected while importing one file, detailed up to :data:`MAX_DETAILED` per
    kind and counted beyond."""

    label: str
    lines: list[str] = field(default_factory=list)
    counts: dict[str, int] = field(default_factory=dict)
    outside: list[str] = field(default_factory=list)

    def add(self, kind: str, message: str) -> None:
        self.counts[kind] = self.counts.get(kind, 0) + 1
        if self.counts[kind] <= MAX_DETAILED:
            self.lines.append(message)

    def done(self) -> tuple[str, ...]:
        out = list(self.lines)
        for kind, n in self.counts.items():
            if n > MAX_DETAILED:
                out.append(f"{self.label}: {n - MAX_DETAILED} more zone(s) {kind}")
        if self.outside:
            shown = ", ".join(self.outside[:MAX_DETAILED])
            more = len(self.outside) - MAX_DETAILED
            out.append(
                f"{self.label}: {len(self.outside)} zone(s) lie outside the mission area and "
                f"are left out: {shown}{f' and {more} more' if more > 0 else ''}"
            )
        return tuple(out)


# --- values -----------------------------------------------------------------------------------


def _number(value: Any, what: str, where: str) -> float:
    """A finite JSON number (not a boolean, not a text) as a float."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ImportFailure(f"{where}: {what} must be a number, got {_short(value)}")
    try:
        out = float(value)
    except OverflowError:
        raise ImportFailure(f"{where}: {what} {_short(value)} is too large a number") from None
    if not math.isfinite(out):
        raise ImportFailure(f"{where}: {what} {value} is not a finite number")
    return out


def _short(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def _latlon(lat: float, lon: float, where: str) -> LatLon:
    """``(lat, lon)`` if both are WGS84 degrees, else a failure naming the value."""
    if not math.isfinite(lat) or not -90.0 <= lat <= 90.0:
        raise ImportFailure(f"{where}: latitude {lat} is outside [-90, 90]")
    if not math.isfinite(lon) or not -180.0 <= lon <= 180.0:
        raise ImportFailure(f"{where}: longitude {lon} is outside [-180, 180]")
    return (lat, lon)


def _radius(km: float, where: str, given: str) -> float:
    """``km`` if it is a usable radius; ``given`` is the radius as written (``'-5 NM'``)."""
    if not math.isfinite(km) or km <= 0:
        raise ImportFailure(f"{where}: the radius {given} must be a positive finite number")
    if km > MAX_RADIUS_KM:
        raise ImportFailure(
            f"{where}: the radius {given} = {km:g} km is larger than {MAX_RADIUS_KM:g} km, "
            "more than any airspace"
        )
    return km


def _name(value: Any, fallback: str, where: str) -> str:
    if value is None or value == "":
        return fallback
    if isinstance(value, str):
        return value
    if isinstance(value, int | float) and not isinstance(value, bool):
        return str(value)
    raise ImportFailure(f"{where}: the name must be a text, got {_short(value)}")


# --- altitudes --------------------------------------------------------------------------------

_FL = re.compile(r"\s*FL\s*(\d+(?:\.\d+)?)\s*", re.IGNORECASE)
_NUMBER = re.compile(r"\s*([-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*")
_GROUND = {"GND", "SFC", "GROUND", "SURFACE"}
_TOP = {"UNL", "UNLIM", "UNLIMITED"}
_ABOVE_GROUND = {"AGL", "GND", "SFC", "ASFC"}
_ABOVE_SEA = {"MSL", "AMSL", "ALT"}


def altitude(text: Any, frame: LocalFrame, where: str) -> float:
    """An altitude as ``z`` (km above the origin's altitude; ``math.inf`` for ``UNL``); see the
    module docstring."""
    if isinstance(text, bool) or not isinstance(text, str | int | float):
        raise ImportFailure(f"{where}: altitude {_short(text)} is not a text such as '3500 ft MSL'")
    if not isinstance(text, str):
        raise ImportFailure(
            f"{where}: altitude {text!r} has no unit; write e.g. '{text} ft MSL' or '{text} m AGL'"
        )
    value = text.strip()
    word = value.upper()
    if word in _GROUND:
        return 0.0
    if word in _TOP:
        return math.inf
    level = _FL.fullmatch(value)
    if level:
        return _limit(float(level.group(1)) * 100, "ft", "MSL", text, frame, where)
    parts = value.split()
    reference = "MSL"
    if len(parts) > 1 and parts[-1].upper() in _ABOVE_GROUND | _ABOVE_SEA:
        reference = parts[-1].upper()
        value = " ".join(parts[:-1])
    number = _NUMBER.fullmatch(value)
    if number is None:
        raise ImportFailure(
            f"{where}: altitude {text!r} is not a number with a unit such as '3500 ft MSL'"
        )
    if not number.group(2):
        raise ImportFailure(f"{where}: altitude {text!r} has no unit; write e.g. '{value} ft MSL'")
    return _limit(float(number.group(1)), number.group(2), reference, text, frame, where)


def _limit(
    magnitude: float, unit: str, reference: str, text: Any, frame: LocalFrame, where: str
) -> float:
    """``magnitude unit`` above the ground or the sea as ``z``, refused if not finite or beyond
    :data:`MAX_ALTITUDE_KM` (1e400 ft overflows to infinity)."""
    from uavdsl.mission.units import convert

    if not math.isfinite(magnitude):
        raise ImportFailure(f"{where}: altitude {text!r} is not a finite number")
    try:
        km = magnitude * convert(f"1 {unit}", "km")
    except ValueError as exc:
        raise ImportFailure(f"{where}: altitude {text!r}: {exc}") from None
    if not abs(km) <= MAX_ALTITUDE_KM:
        raise ImportFailure(
            f"{where}: altitude {text!r} is {km:.3g} km, beyond ±{MAX_ALTITUDE_KM:g} km: "
            "no airspace limit lies there"
        )
    return km if reference in _ABOVE_GROUND else km - frame.alt


# --- circles and arcs -------------------------------------------------------------------------


def _geod() -> Any:
    from pyproj import Geod

    return Geod(ellps="WGS84")


def arc_points(
    center: LatLon, radius_km: float, start: float, end: float, clockwise: bool
) -> list[LatLon]:
    """``(lat, lon)`` corners of a polyline outside the arc from bearing ``start`` to ``end``
    (degrees): its corners lie at ``r / cos(Δ/2)``, so every side touches the circle at most."""
    sweep = (end - start) % 360.0 if clockwise else -((start - end) % 360.0)
    if sweep == 0:
        sweep = 360.0 if clockwise else -360.0
    n = max(1, math.ceil(abs(sweep) / ARC_STEP_DEG))
    step = sweep / n
    outer = radius_km / math.cos(math.radians(abs(step)) / 2) * (1 + ARC_SLACK) + 1e-3
    geod = _geod()
    out = []
    for i in range(n + 1):
        lon, lat, _ = geod.fwd(center[1], center[0], start + i * step, outer * 1000.0)
        out.append((float(lat), float(lon)))
    return out


def circle_points(center: LatLon, radius_km: float) -> list[LatLon]:
    """A circumscribed polygon of a circle (``(lat, lon)`` corners, not closed)."""
    return arc_points(center, radius_km, 0.0, 360.0, True)[:-1]


# --- readers ----------------------------------------------------------------------------------


def _json(text: str, label: str) -> Any:
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise ImportFailure(f"{label}:{exc.lineno}: not JSON ({exc.msg})") from None
    except RecursionError:
        raise ImportFailure(f"{label}: not JSON this program can read: nested too deeply") from None
    except ValueError as exc:  # e.g. an integer of more than 4300 digits
        raise ImportFailure(f"{label}: not JSON this program can read: {exc}") from None


def _lonlat_ring(coords: Any, where: str) -> list[LatLon]:
    """A GeoJSON ring (``[lon, lat]`` positions), every corner checked."""
    if not isinstance(coords, list):
        raise ImportFailure(f"{where}: a ring must be a list of [lon, lat] positions")
    ring: list[LatLon] = []
    for k, c in enumerate(coords):
        at = f"{where}, corner {k}"
        if not isinstance(c, list) or len(c) < 2:
            raise ImportFailure(f"{at}: a position must be [lon, lat], got {_short(c)}")
        lon, lat = _number(c[0], "longitude", at), _number(c[1], "latitude", at)
        ring.append(_latlon(lat, lon, at))
    return ring


def _polygon_rings(poly: Any, where: str) -> list[list[LatLon]]:
    """The rings of one GeoJSON polygon: ``[shell, *holes]``."""
    if not isinstance(poly, list) or not poly:
        raise ImportFailure(f"{where}: a polygon must be a non-empty list of rings")
    return [_lonlat_ring(r, f"{where}, ring {k}") for k, r in enumerate(poly)]


def read_geojson(text: str, label: str, frame: LocalFrame) -> list[RawZone]:
    data = _json(text, label)
    if not isinstance(data, dict):
        raise ImportFailure(f"{label}: expected a GeoJSON FeatureCollection")
    features = [data] if data.get("type") == "Feature" else data.get("features")
    if not isinstance(features, list):
        raise ImportFailure(f"{label}: expected a GeoJSON FeatureCollection")
    out: list[RawZone] = []
    for i, f in enumerate(features):
        where = f"{label}: feature {i}"
        if not isinstance(f, dict):
            raise ImportFailure(f"{where}: not a GeoJSON Feature")
        geom = f.get("geometry") or {}
        props = f.get("properties") or {}
        if not isinstance(geom, dict) or not isinstance(props, dict):
            raise ImportFailure(f"{where}: geometry and properties must be objects")
        name = _name(props.get("name") or props.get("id") or f.get("id"), f"zone-{i}", where)
        kind = geom.get("type")
        coords = geom.get("coordinates")
        if kind == "Polygon":
            polygons = [(where, _polygon_rings(coords, where))]
        elif kind == "MultiPolygon":
            if not isinstance(coords, list) or not coords:
                raise ImportFailure(f"{where}: the MultiPolygon holds no polygon")
            polygons = [
                (f"{where}, polygon {j}", _polygon_rings(p, f"{where}, polygon {j}"))
                for j, p in enumerate(coords)
            ]
        else:
            raise ImportFailure(f"{where}: geometry must be a Polygon or MultiPolygon")
        for key in ("floor", "ceiling"):
            if key not in props:
                raise ImportFailure(f"{where}: property {key!r} is missing (e.g. '3500 ft MSL')")
        floor = altitude(props["floor"], frame, where)
        ceiling = altitude(props["ceiling"], frame, where)
        written = (_short(props["floor"]), _short(props["ceiling"]))
        for j, (at, rings) in enumerate(polygons):
            suffix = f"-{j}" if len(polygons) > 1 else ""
            out.append(RawZone(f"{name}{suffix}", rings, floor, ceiling, at, written))
    return out


_DMS = re.compile(r"(\d+):(\d+(?:\.\d*)?)(?::(\d+(?:\.\d*)?))?")


def _check_openair_line(item: dict[str, Any], line: str, where: str) -> None:
    """What aerofiles reads without complaint: latitudes beyond 90°, minutes or seconds of 60
    and more, radii that are negative, zero or not numbers, airways it cannot widen."""
    kind = item.get("type")
    coords: list[Any] = []
    if kind in ("DP", "DY") or (kind == "V" and item.get("name") == "X"):
        coords = [item.get("value")]
    elif kind == "DB":
        coords = [item.get("start"), item.get("end")]
    if kind == "DY":
        raise ImportFailure(f"{where}: airways (DY) are not supported; give the zone as a polygon")
    for c in coords:
        _latlon(float(c[0]), float(c[1]), where)
    if coords:
        body = line.split("*", 1)[0]
        for m in _DMS.finditer(body):
            for part, unit in ((m.group(2), "minutes"), (m.group(3), "seconds")):
                if part is not None and float(part) >= 60:
                    raise ImportFailure(
                        f"{where}: {unit} {part} in {m.group(0)!r} must be below 60"
                    )
    if kind == "DC":
        _radius(float(item["value"]) * NM_KM, where, f"{item['value']} NM")
    if kind == "DA":
        _radius(float(item["radius"]) * NM_KM, where, f"{item['radius']} NM")
        for key in ("start", "end"):
            if not math.isfinite(float(item[key])):
                raise ImportFailure(f"{where}: the arc's {key} angle {item[key]} is not finite")


def _openair_blocks(lines: list[str], label: str) -> list[dict[str, int]]:
    """Per AC record, the line of each of its keys; every line checked first (aerofiles would
    skip elements outside a record and merge a record without a class into the next)."""
    from aerofiles.openair import LowLevelReader

    blocks: list[dict[str, int]] = []
    record: str | None = None  # the type of the record being read: AC, TO or TC
    for item, problem in LowLevelReader(lines):
        if problem is not None:
            raise _openair_problem(problem, lines, label)
        if item is None:
            continue
        kind = str(item.get("type"))
        lineno = int(item.get("lineno", 0))
        where = f"{label}:{lineno}"
        if kind == "AC":
            if not item.get("value"):
                raise ImportFailure(f"{where}: AC needs a class (e.g. 'AC R')")
            blocks.append({})
        if kind in ("AC", "TO", "TC"):
            record = kind
        elif kind in ("DP", "DA", "DB", "DC", "DY") and record is None:
            raise ImportFailure(f"{where}: {kind} belongs to no airspace: no AC line before it")
        _check_openair_line(item, lines[lineno - 1] if 0 < lineno <= len(lines) else "", where)
        if record == "AC":
            blocks[-1].setdefault(kind, lineno)
    return blocks


def _openair_problem(problem: Exception, lines: list[str], label: str) -> ImportFailure:
    line = getattr(problem, "lineno", None)
    text = lines[line - 1].strip() if isinstance(line, int) and 0 < line <= len(lines) else ""
    unreadable = f"cannot read {text[:60]!r}" if text else "cannot read the line"
    # aerofiles' own ValueErrors say what is wrong; anything else is its crash on a bad line
    reason = str(problem) if isinstance(problem, ValueError) and str(problem) else unreadable
    return ImportFailure(f"{label}{f':{line}' if line else ''}: {reason}")


def read_openair(
    text: str, label: str, frame: LocalFrame, classes: set[str] | None, notes: _Notes
) -> list[RawZone]:
    from aerofiles.openair import Reader

    lines = text.replace("\r\n", "\n").replace("\r", "\n").split("\n")
    blocks = _openair_blocks(lines, label)
    index = -1
    out: list[RawZone] = []
    for record, problem in Reader(lines):
        if problem is not None:
            raise _openair_problem(problem, lines, label)
        if record.get("type") != "airspace":
            continue
        index += 1
        keys = blocks[index] if index < len(blocks) else {}
        where = f"{label}:{keys['AC']}" if "AC" in keys else label
        if classes is not None and str(record.get("class", "")).upper() not in classes:
            continue
        name = _name(record.get("name"), "zone", where)
        ring: list[LatLon] = []
        circles: list[list[LatLon]] = []
        for e in record.get("elements") or []:
            at = f"{label}:{e.get('lineno', '?')}"
            kind = e.get("type")
            if kind == "point":
                ring.append((float(e["location"][0]), float(e["location"][1])))
            elif kind == "circle":
                center = (float(e["center"][0]), float(e["center"][1]))
                circles.append(circle_points(center, float(e["radius"]) * NM_KM))
            elif kind == "arc":
                ring += _openair_arc(e, at, notes)
        limits = []
        for key, value in (("AL", record.get("floor")), ("AH", record.get("ceiling"))):
            at = _at(label, keys, key, where)
            if value is None:
                raise ImportFailure(f"{at}: airspace {name!r} has no {key} line (its altitude)")
            limits.append(altitude(value, frame, at))
        shells = ([ring] if ring else []) + circles
        if not shells:
            raise ImportFailure(f"{where}: airspace {name!r} has no area (no DP, DA, DB or DC)")
        written = (_short(record.get("floor")), _short(record.get("ceiling")))
        for k, shell in enumerate(shells):
            suffix = f"-{k}" if len(shells) > 1 else ""
            out.append(RawZone(f"{name}{suffix}", [shell], limits[0], limits[1], where, written))
    return out


def _at(label: str, keys: dict[str, int], key: str, fallback: str) -> str:
    return f"{label}:{keys[key]}" if key in keys else fallback


def _openair_arc(e: dict[str, Any], where: str, notes: _Notes) -> list[LatLon]:
    if e.get("center") is None:
        raise ImportFailure(f"{where}: the arc needs a centre: give 'V X=' before it")
    center = (float(e["center"][0]), float(e["center"][1]))
    if "radius" in e:  # DA radius, start angle, end angle
        return arc_points(
            center, float(e["radius"]) * NM_KM, float(e["start"]), float(e["end"]), e["clockwise"]
        )
    a, b = e["start"], e["end"]  # DB: between two points
    geod = _geod()
    az1, _, r1 = geod.inv(center[1], center[0], a[1], a[0])
    az2, _, r2 = geod.inv(center[1], center[0], b[1], b[0])
    if min(r1, r2) <= 0:
        raise ImportFailure(f"{where}: an end of the arc lies on its centre (zero radius)")
    radius = max(r1, r2) / 1000.0
    if abs(r1 - r2) > 1e-3 * radius * 1000 + 100:
        notes.add(
            "with arcs drawn at the larger radius of their ends",
            f"{where}: the arc's ends lie {r1 / 1000:.4g} and {r2 / 1000:.4g} km from its "
            f"centre; it is drawn at the larger radius, {radius:.4g} km, so it holds both",
        )
    points = arc_points(center, _radius(radius, where, f"{radius:g} km"), az1, az2, e["clockwise"])
    return [(float(a[0]), float(a[1])), *points, (float(b[0]), float(b[1]))]


def read_ed269(text: str, label: str, frame: LocalFrame, classes: set[str] | None) -> list[RawZone]:
    data = _json(text, label)
    features = data.get("features") if isinstance(data, dict) else data
    if not isinstance(features, list):
        raise ImportFailure(f"{label}: expected an ED-269 document with 'features'")
    out: list[RawZone] = []
    for i, f in enumerate(features):
        where = f"{label}: feature {i}"
        if not isinstance(f, dict):
            raise ImportFailure(f"{where}: not an object")
        restriction = str(f.get("restriction", "PROHIBITED")).upper()
        if restriction == "NO_RESTRICTION" or (classes is not None and restriction not in classes):
            continue
        name = _name(f.get("identifier") or f.get("name"), f"zone-{i}", where)
        geometry = f.get("geometry") or []
        if not isinstance(geometry, list) or not all(isinstance(g, dict) for g in geometry):
            raise ImportFailure(f"{where}: geometry must be a list of objects")
        if not geometry:
            raise ImportFailure(f"{where}: geometry is empty: the zone has no volume")
        for j, g in enumerate(geometry):
            at = f"{where}, geometry {j}" if len(geometry) > 1 else where
            unit = {"M": "m", "FT": "ft"}.get(str(g.get("uomDimensions", "M")).upper())
            if unit is None:
                raise ImportFailure(f"{at}: uomDimensions must be M or FT")
            limits = [_ed269_level(g, key, unit, frame, at) for key in ("lower", "upper")]
            shape = g.get("horizontalProjection") or {}
            if not isinstance(shape, dict):
                raise ImportFailure(f"{at}: horizontalProjection must be an object")
            if shape.get("type") == "Circle":
                c, radius = shape.get("center"), shape.get("radius")
                if not isinstance(c, list) or len(c) < 2 or radius is None:
                    raise ImportFailure(f"{at}: a Circle needs center [lon, lat] and radius (m)")
                center = _latlon(
                    _number(c[1], "latitude", at), _number(c[0], "longitude", at), f"{at}, center"
                )
                metres = _number(radius, "the radius", at)
                km = _radius(metres / 1000, at, f"{metres:g} m")
                rings = [circle_points(center, km)]
            elif shape.get("type") == "Polygon":
                rings = _polygon_rings(shape.get("coordinates"), at)
            else:
                raise ImportFailure(f"{at}: horizontalProjection must be a Polygon or Circle")
            suffix = f"-{j}" if len(geometry) > 1 else ""
            written = tuple(
                _short(f"{g.get(f'{k}Limit')} {unit} {g.get(f'{k}VerticalReference', 'AMSL')}")
                for k in ("lower", "upper")
            )
            out.append(
                RawZone(
                    f"{name}{suffix}", rings, limits[0], limits[1], at, (written[0], written[1])
                )
            )
    return out


def _ed269_level(g: dict[str, Any], key: str, unit: str, frame: LocalFrame, where: str) -> float:
    """``lowerLimit``/``upperLimit`` with its vertical reference (AGL or AMSL) as ``z``."""
    value = g.get(f"{key}Limit")
    if value is None:
        return 0.0 if key == "lower" else math.inf
    number = _number(value, f"{key}Limit", where)
    ref = str(g.get(f"{key}VerticalReference", "AMSL")).upper()
    if ref not in ("AGL", "SFC", "AMSL", "MSL"):
        raise ImportFailure(f"{where}: {key}VerticalReference must be AGL or AMSL, got {ref!r}")
    reference = "AGL" if ref in ("AGL", "SFC") else "MSL"
    return _limit(number, unit, reference, f"{value} {unit} {ref}", frame, where)


def _kind(path: Path, text: str, given: Kind) -> Kind:
    if given != "auto":
        return given
    suffix = path.suffix.lower()
    if suffix in (".txt", ".air", ".openair"):
        return "openair"
    if suffix == ".geojson":
        return "geojson"
    head = text.lstrip()[:2000]
    if head.startswith("{") or head.startswith("["):
        return "ed269" if "horizontalProjection" in text[:200_000] else "geojson"
    return "openair"


# --- exact convex decomposition ---------------------------------------------------------------


def _orient(a: XY, b: XY, c: XY) -> int:
    """The exact sign of the turn ``a → b → c`` (1 left, -1 right, 0 straight): a float filter,
    and exact rationals when the float result is too close to zero to trust."""
    dx1, dy1, dx2, dy2 = b[0] - a[0], b[1] - a[1], c[0] - b[0], c[1] - b[1]
    det = dx1 * dy2 - dy1 * dx2
    if abs(det) > 1e-12 * (abs(dx1 * dy2) + abs(dy1 * dx2)):
        return 1 if det > 0 else -1
    fa, fb, fc = [(Fraction(p[0]), Fraction(p[1])) for p in (a, b, c)]
    exact = (fb[0] - fa[0]) * (fc[1] - fb[1]) - (fb[1] - fa[1]) * (fc[0] - fb[0])
    return (exact > 0) - (exact < 0)


def _clean(ring: list[XY]) -> list[XY]:
    """A ring without repeated and exactly collinear corners: the same point set, fewer
    half-spaces (and binaries) in the MILP."""
    out: list[XY] = []
    for p in ring:
        if out and out[-1] == p:
            continue
        while len(out) >= 2 and _orient(out[-2], out[-1], p) == 0:
            out.pop()
        out.append(p)
    while len(out) >= 3:
        if out[-1] == out[0] or _orient(out[-2], out[-1], out[0]) == 0:
            out.pop()
        elif _orient(out[-1], out[0], out[1]) == 0:
            out.pop(0)
        else:
            break
    return out if len(out) >= 3 else []


def _straighten(ring: list[XY]) -> list[XY]:
    """The ring (polygon on its left) without the corners that turn inward (right) by float
    noise: within :data:`STRAIGHT_KM` of the chord of their neighbours. Each corner dropped
    adds a sliver to the polygon as it is then, so the result holds the ring's polygon (the
    caller checks it); the DB arc's ends and corners rounded to the micrometre would each
    otherwise split the zone into one more prism."""
    out = list(ring)
    for _ in range(3):  # one pass nearly always does it; a dent left costs a prism, no area
        kept: list[XY] = []
        n = len(out)
        for i, b in enumerate(out):
            a = kept[-1] if kept else out[-1]
            c = out[i + 1] if i + 1 < n else (kept[0] if kept else out[0])
            if len(kept) + n - i > 3 and _dent(a, b, c):
                continue
            kept.append(b)
        if len(kept) == n:
            break
        out = kept
    return out


def _dent(a: XY, b: XY, c: XY) -> bool:
    """Whether ``b`` turns right within :data:`STRAIGHT_KM` of the line ``a → c``."""
    chord = math.dist(a, c)
    if chord == 0 or _orient(a, b, c) >= 0:
        return False
    height = abs((c[0] - a[0]) * (b[1] - a[1]) - (c[1] - a[1]) * (b[0] - a[0])) / chord
    return height <= STRAIGHT_KM


def _shoelace(ring: Sequence[XY]) -> float:
    n = len(ring)
    return 0.5 * sum(
        ring[i][0] * ring[(i + 1) % n][1] - ring[(i + 1) % n][0] * ring[i][1] for i in range(n)
    )


def _convex_ring(ring: list[XY]) -> bool:
    """Whether a counter-clockwise ring turns left (or goes straight) at every corner."""
    n = len(ring)
    return all(_orient(ring[i - 1], ring[i], ring[(i + 1) % n]) >= 0 for i in range(n))


def hertel_mehlhorn(points: list[XY], triangles: list[tuple[int, int, int]]) -> list[list[int]]:
    """Convex pieces (corner indices, counter-clockwise) of a triangulated polygon.

    One greedy pass over the interior edges of the triangulation (its dual graph): an edge is
    removed when the two pieces it separates stay convex at both its ends (Hertel and
    Mehlhorn: at most four times the fewest convex pieces). Pieces are half-edge cycles, so a
    removal is O(1) and the pass O(n α(n)) after the edge map: no all-pairs scan. Triangles
    must be counter-clockwise.
    """
    m = len(triangles)
    org = [0] * (3 * m)
    nxt = [0] * (3 * m)
    prv = [0] * (3 * m)
    edge: dict[tuple[int, int], int] = {}
    shared: set[tuple[int, int]] = set()
    for t, (a, b, c) in enumerate(triangles):
        for k, (u, v) in enumerate(((a, b), (b, c), (c, a))):
            h = 3 * t + k
            org[h], nxt[h], prv[h] = u, 3 * t + (k + 1) % 3, 3 * t + (k + 2) % 3
            if (u, v) in edge:
                shared.add((u, v))  # a degenerate triangulation: never merge across it
            edge[(u, v)] = h
    diagonals = [
        (h, g)
        for (u, v), h in edge.items()
        if (g := edge.get((v, u))) is not None
        and h < g
        and (u, v) not in shared
        and (v, u) not in shared
    ]
    # longest first: the edges most worth removing are the ones least likely to stay
    diagonals.sort(key=lambda hg: -_length2(points[org[hg[0]]], points[org[hg[1]]]))
    parent = list(range(m))

    def find(t: int) -> int:
        while parent[t] != t:
            parent[t] = parent[parent[t]]
            t = parent[t]
        return t

    for h, g in diagonals:
        fa, fb = find(h // 3), find(g // 3)
        if fa == fb:
            continue
        u, v = org[h], org[g]
        a, b = org[prv[h]], org[nxt[nxt[g]]]  # a → u → b once h is gone
        c, d = org[prv[g]], org[nxt[nxt[h]]]  # c → v → d
        pu, pv = points[u], points[v]
        if _orient(points[a], pu, points[b]) < 0 or _orient(points[c], pv, points[d]) < 0:
            continue
        ph, nh, pg, ng = prv[h], nxt[h], prv[g], nxt[g]
        nxt[ph], prv[ng] = ng, ph
        nxt[pg], prv[nh] = nh, pg
        org[h] = org[g] = -1  # removed
        parent[fb] = fa
    pieces: list[list[int]] = []
    seen = [False] * (3 * m)
    for start in range(3 * m):
        if seen[start] or org[start] < 0:
            continue
        cycle: list[int] = []
        h = start
        while not seen[h]:
            seen[h] = True
            cycle.append(org[h])
            h = nxt[h]
        pieces.append(cycle)
    return pieces


def _length2(p: XY, q: XY) -> float:
    return (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2


@dataclass
class Decomposition:
    """Convex pieces of a polygon and the work it took (for tests that bound it)."""

    pieces: list[list[XY]]
    """Counter-clockwise corners, the polygon's own coordinates."""
    triangles: int = 0
    """Triangles of the constrained Delaunay triangulation (0: the polygon was convex)."""


def convex_pieces(polygon: Any) -> Decomposition:
    """Convex pieces whose union holds ``polygon`` (a valid shapely Polygon, holes allowed) and
    is exactly it but for the float-noise dents :func:`_straighten` fills: the pieces' corners
    are the polygon's own, so nothing is lost to rounding or slivers. Raises
    :class:`ValueError` if the pieces do not add up to the polygon's area."""
    import shapely
    from shapely.geometry import Polygon
    from shapely.geometry.polygon import orient

    polygon = orient(polygon, 1.0)  # shell counter-clockwise, holes clockwise: inside on the left
    rings = [[(float(x), float(y)) for x, y in polygon.exterior.coords[:-1]]]
    rings += [[(float(x), float(y)) for x, y in r.coords[:-1]] for r in polygon.interiors]
    straight = [_straighten(r) for r in rings]
    if any(len(a) != len(b) for a, b in zip(straight, rings, strict=True)):
        filled = Polygon(straight[0], straight[1:])
        lost = shapely.difference(polygon, filled).area if filled.is_valid else math.inf
        if lost <= AREA_RTOL * polygon.area:
            polygon, rings = filled, straight
    if not polygon.interiors and _convex_ring(rings[0]):
        cleaned = _clean(rings[0])
        return Decomposition([cleaned] if cleaned else [])
    parts = shapely.get_parts(shapely.constrained_delaunay_triangles(polygon))
    corners = shapely.get_coordinates(parts).reshape(len(parts), 4, 2)[:, :3, :].tolist()
    index: dict[XY, int] = {}
    points: list[XY] = []
    triangles: list[tuple[int, int, int]] = []
    for tri in corners:
        ids = []
        for x, y in tri:
            key = (x, y)
            if key not in index:
                index[key] = len(points)
                points.append(key)
            ids.append(index[key])
        a, b, c = ids
        turn = _orient(points[a], points[b], points[c])
        if turn > 0:
            triangles.append((a, b, c))
        elif turn < 0:
            triangles.append((a, c, b))
        # a flat triangle has no area: leaving it out loses nothing
    pieces = [_clean([points[i] for i in p]) for p in hertel_mehlhorn(points, triangles)]
    pieces = [p for p in pieces if p]
    total = sum(_shoelace(p) for p in pieces)
    if not math.isclose(total, polygon.area, rel_tol=AREA_RTOL, abs_tol=1e-12):
        raise ValueError(f"its convex pieces cover {total:.9g} km², not its {polygon.area:.9g} km²")
    return Decomposition(pieces, len(triangles))


def _ccw(ring: list[XY]) -> list[XY]:
    return ring if _shoelace(ring) >= 0 else ring[::-1]


# --- to convex prisms -------------------------------------------------------------------------


def _polygonal(geom: Any) -> list[Any]:
    """The polygons in a geometry (a repair or a clip may also give lines and points)."""
    from shapely.geometry import Polygon

    if isinstance(geom, Polygon):
        return [] if geom.is_empty else [geom]
    return [p for g in getattr(geom, "geoms", []) for p in _polygonal(g)]


def _repair(shape: Any) -> Any:
    """A valid polygonal geometry holding every point either reading of ``make_valid`` keeps
    (see the module docstring): no step that can drop a lobe, such as ``buffer(0)``."""
    import shapely

    parts = _polygonal(shapely.make_valid(shape, method="linework"))
    parts += _polygonal(shapely.make_valid(shape, method="structure", keep_collapsed=False))
    return shapely.union_all(parts)


def _local_rings(z: RawZone, frame: LocalFrame) -> list[list[XY]]:
    """The zone's rings in the local frame; the outer boundary must enclose an area, holes that
    enclose none are left out (they cut nothing)."""
    out: list[list[XY]] = []
    for k, ring in enumerate(z.rings):
        xy: list[XY] = []
        for lat, lon in ring:
            x, y, _ = frame.to_local(lat, lon)
            if not (math.isfinite(x) and math.isfinite(y)):
                raise ImportFailure(f"{z.where}: corner ({lat}, {lon}) has no local position")
            xy.append((x, y))
        distinct = len(set(xy))
        if distinct < 3:
            if k == 0:
                raise ImportFailure(
                    f"{z.where}: {z.name}: the outer boundary has {distinct} distinct "
                    "corner(s): it encloses no area"
                )
            continue
        out.append(xy)
    return out


def _footprint(z: RawZone, frame: LocalFrame, notes: _Notes) -> Any:
    """The zone's horizontal shape, valid, in the local frame (repairs are warnings)."""
    import shapely
    from shapely.geometry import Polygon

    rings = _local_rings(z, frame)
    shape = Polygon(rings[0], rings[1:])
    if shape.is_valid:
        return shape
    reason = shapely.is_valid_reason(shape)
    at = re.search(r"\[(\S+) (\S+)\]", reason)
    if at is not None:
        lat, lon, _ = frame.to_geodetic(float(at.group(1)), float(at.group(2)))
        reason = f"{reason[: at.start()]} near {lat:.5f}, {lon:.5f}"
    repaired = _repair(shape)
    if repaired.area <= 0:
        raise ImportFailure(f"{z.where}: {z.name}: the polygon encloses no area ({reason})")
    notes.add(
        "repaired",
        f"{z.where}: {z.name}: invalid polygon ({reason}), repaired without losing area "
        f"(make_valid): {shape.area:.6g} km² as written (shoelace), "
        f"{repaired.area:.6g} km² repaired",
    )
    return repaired


def to_prisms(
    zones: list[RawZone], frame: LocalFrame, area: Box3 | None, label: str = "file"
) -> Imported:
    """Airspace entries (``{id, source, prism}``) of the zones, inside the mission area, and the
    warnings of every step that changed their area."""
    from shapely.errors import ShapelyError
    from shapely.geometry import box

    notes = _Notes(label)
    out: list[dict[str, Any]] = []
    used: dict[str, int] = {}  # id → the next number to try for a repeat of it
    top = area[1][2] if area is not None else 1e3
    clip = box(area[0][0], area[0][1], area[1][0], area[1][1]) if area is not None else None
    for z in zones:
        if z.floor >= z.ceiling:
            raise ImportFailure(
                f"{z.where}: {z.name}: the floor {z.limits[0]} ({_z(z.floor)}) is not below "
                f"the ceiling {z.limits[1]} ({_z(z.ceiling)}): the zone has no volume"
            )
        floor, ceiling = z.floor, min(z.ceiling, top)
        shape = _footprint(z, frame, notes)
        if area is not None:
            floor = max(floor, area[0][2])
            if floor >= ceiling:
                notes.outside.append(f"{z.name} ({z.where}, above or below it)")
                continue
        parts = _polygonal(shape)
        if clip is not None:
            parts = _polygonal(shape.intersection(clip))
            inside = sum(p.area for p in parts)
            if inside <= 0:
                notes.outside.append(f"{z.name} ({z.where})")
                continue
            if inside < shape.area * (1 - AREA_RTOL):
                notes.add(
                    "cut off by the mission area",
                    f"{z.where}: {z.name}: {shape.area - inside:.6g} km² of its "
                    f"{shape.area:.6g} km² lie outside the mission area and are cut off "
                    f"({inside:.6g} km² kept)",
                )
        pieces: list[list[XY]] = []
        for part in parts:
            corners = len(part.exterior.coords) - 1 + sum(len(r.coords) - 1 for r in part.interiors)
            if corners > MAX_CORNERS:
                raise ImportFailure(
                    f"{z.where}: {z.name}: {corners} corners inside the mission area, more than "
                    f"the {MAX_CORNERS} a zone may have (each convex piece becomes a prism with "
                    "binaries in the MILP); simplify it"
                )
            try:
                pieces += convex_pieces(part).pieces
            except (ValueError, ShapelyError) as exc:
                raise ImportFailure(
                    f"{z.where}: {z.name}: cannot split it into convex pieces exactly: {exc}"
                ) from None
        if len(out) + len(pieces) > MAX_PRISMS:
            raise ImportFailure(
                f"{label}: more than {MAX_PRISMS} convex prisms inside the mission area (each "
                "adds binaries to the MILP); keep fewer zones with `classes` or a smaller area"
            )
        base = _identifier(z.name)
        for k, piece in enumerate(pieces):
            name = _unique(base if len(pieces) == 1 else f"{base}.{k + 1}", used)
            out.append(
                {
                    "id": name,
                    "source": z.where,
                    "prism": {"footprint": piece, "floor": floor, "ceiling": ceiling},
                }
            )
    return Imported(tuple(out), notes.done())


def _z(value: float) -> str:
    return "unlimited" if value == math.inf else f"z = {value:.6g} km"


def _identifier(name: str) -> str:
    """An airspace id from a zone's name: 48 characters leave room for ``.12345_678``."""
    out = re.sub(r"[^A-Za-z0-9_.\-]+", "-", name.strip()).strip("-")[:48]
    return out or "zone"


def _unique(name: str, used: dict[str, int]) -> str:
    """``name``, or ``name_2``, ``name_3``, ... if it is taken (zones of the same name)."""
    if name not in used:
        used[name] = 2
        return name
    k = used[name]
    while f"{name}_{k}" in used:
        k += 1
    used[name] = k + 1
    used[f"{name}_{k}"] = 2
    return f"{name}_{k}"


# --- the cache and the entry point ------------------------------------------------------------


def _read(path: Path, label: str) -> str:
    """The file's text: a regular file of at most :data:`MAX_IMPORT_BYTES` (a FIFO, a device
    or ``/dev/zero`` behind a link is refused at once, never read)."""
    from uavdsl.safe_read import UnreadableFile, read_text_limited

    try:
        return read_text_limited(path, MAX_IMPORT_BYTES, "an airspace file")
    except UnreadableFile as exc:
        raise ImportFailure(f"{label}: {exc.reason}") from None


@lru_cache(maxsize=64)
def _cached(
    path: str,
    version: tuple[int, ...],
    kind: Kind,
    classes: tuple[str, ...] | None,
    frame: LocalFrame,
    area: Box3 | None,
    label: str,
) -> Imported:
    """One file's import, with its warnings, per file version (``version``: the stat key)."""
    p = Path(path)
    text = _read(p, label)
    wanted = {c.upper() for c in classes} if classes is not None else None
    fmt = _kind(p, text, kind)
    notes = _Notes(label)
    readers: dict[str, Callable[[], list[RawZone]]] = {
        "geojson": lambda: read_geojson(text, label, frame),
        "openair": lambda: read_openair(text, label, frame, wanted, notes),
        "ed269": lambda: read_ed269(text, label, frame, wanted),
    }
    try:
        raw = readers[fmt]()
        if not raw:
            of = f" of the classes {', '.join(classes)}" if classes is not None else ""
            notes.lines.append(f"{label}: holds no airspace zone{of}; nothing is imported")
        result = to_prisms(raw, frame, area, label)
    except ImportFailure:
        raise
    except RecursionError:
        raise ImportFailure(f"{label}: cannot read it as {fmt}: nested too deeply") from None
    except Exception as exc:  # the last resort: a message naming the file, never a traceback
        reason = f"{type(exc).__name__}: {exc}"
        raise ImportFailure(f"{label}: cannot read it as {fmt}: {reason}") from None
    return Imported(result.entries, (*notes.done(), *result.warnings))


def import_airspaces(
    spec: AirspaceImport, base: Path, frame: LocalFrame | None, area: Box3 | None
) -> Imported:
    """The airspace entries one import gives and its warnings (cached per file, its version,
    the frame and the area: a second load reports the same warnings)."""
    if frame is None:
        raise ImportFailure(
            "importing airspaces needs the mission's top-level `origin: {lat, lon, alt}`"
        )
    label = spec.file
    try:
        path = (base / spec.file).resolve()
        info = path.stat()  # a stat never blocks, not even on a FIFO
    except FileNotFoundError:
        raise ImportFailure(f"{label}: no such file") from None
    except (OSError, RuntimeError, ValueError) as exc:  # RuntimeError: a symbolic link loop
        raise ImportFailure(f"{label}: {getattr(exc, 'strerror', None) or exc}") from None
    version = (info.st_mtime_ns, info.st_size, info.st_ino, info.st_dev)
    classes = tuple(spec.classes) if spec.classes is not None else None
    try:
        import aerofiles  # noqa: F401
        import shapely  # noqa: F401
    except ImportError:
        raise ImportFailure(
            "importing airspaces needs shapely and aerofiles: pip install 'uavdsl[geo]'"
        ) from None
    return _cached(str(path), version, spec.format, classes, frame, area, label)
