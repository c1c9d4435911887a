"""Reading airspace files into zones: GeoJSON, OpenAir (openAIP, SeeYou) and ED-269 JSON.

Each reader gives the file's zones (:class:`.raw_zones.RawZone`: WGS84 rings, altitudes as
``z``) or refuses it with an :class:`.raw_zones.ImportFailure` naming the file, the zone
(OpenAir line, JSON feature, ring and corner) and the value:

* coordinates must be finite WGS84 degrees (latitude in [-90, 90], longitude in [-180, 180];
  OpenAir minutes and seconds below 60); radii finite, positive, at most :data:`MAX_RADIUS_KM`;
* altitudes (:func:`altitude`): ``GND``/``SFC`` (the ground, ``z = 0``), flight levels
  (``FL95`` = 9500 ft, read as above mean sea level), ``UNL``/``UNLIM`` (the top of the mission
  area), or a number (plain or scientific, ``3.5e3 ft``) with a unit (pint: ``ft``, ``m``, ...)
  and an optional reference ``MSL``/``AMSL``/``ALT`` (default) or ``AGL``/``GND``/``SFC`` (above
  the model's flat ground at the origin's altitude); at most :data:`MAX_ALTITUDE_KM` either way;
* circles and arcs become circumscribed polylines (:func:`arc_points`: every side outside the
  circle, at most :data:`ARC_STEP_DEG` degrees per side, radius grown by :data:`ARC_SLACK` for
  the local frame's scale error), so the prism always holds the real zone; an OpenAir ``DB`` arc
  is drawn at the larger distance of its two ends (a warning if they differ) and keeps both ends
  as corners; airways (``DY``) are refused, terrain records (``TO``/``TC``) skipped;
* ED-269 zones marked ``NO_RESTRICTION`` are not no-fly zones and are skipped; their limits must
  refer to ``AGL`` or ``AMSL``, and circle radii are metres.

:func:`detect_format` picks the reader for ``format: auto``; :func:`read_zones` runs it.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Callable
from pathlib import Path
from typing import Any, Literal

from uavdsl.plugin import LocalFrame, quoted
from uavdsl_plugins.airspaces.raw_zones import ImportFailure, LatLon, Notes, RawZone

#: Largest angle (degrees) one side of a circle's or arc's polyline spans.
ARC_STEP_DEG = 10.0
#: Relative growth of every circle and arc (plus 1 m): the local frame's scale error (below
#: 4e-4 at 300 km from the origin) never brings a tangent side inside the real circle.
ARC_SLACK = 1e-3
#: Largest circle or arc radius (km): no airspace is larger, and far beyond it the local frame
#: no longer holds a circle.
MAX_RADIUS_KM = 1000.0
#: Largest altitude magnitude (km) an airspace limit may have: 100 km is the Kármán line.
MAX_ALTITUDE_KM = 100.0
NM_KM = 1.852

Kind = Literal["auto", "geojson", "openair", "ed269"]


# --- values -----------------------------------------------------------------------------------


def _number(value: Any, what: str, where: str) -> float:
    """A finite JSON number (not a boolean, not a text) as a float."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ImportFailure(f"{where}: {what} must be a number, got {quoted(value)}")
    try:
        out = float(value)
    except OverflowError:
        raise ImportFailure(f"{where}: {what} {quoted(value)} is too large a number") from None
    if not math.isfinite(out):
        raise ImportFailure(f"{where}: {what} {value} is not a finite number")
    return out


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
    raise ImportFailure(f"{where}: the name must be a text, got {quoted(value)}")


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
        raise ImportFailure(f"{where}: altitude {quoted(text)} is not a text such as '3500 ft MSL'")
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
    from uavdsl.plugin import convert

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


# --- the formats ------------------------------------------------------------------------------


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
            raise ImportFailure(f"{at}: a position must be [lon, lat], got {quoted(c)}")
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
        written = (quoted(props["floor"]), quoted(props["ceiling"]))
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
    text: str, label: str, frame: LocalFrame, classes: set[str] | None, notes: Notes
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
        written = (quoted(record.get("floor")), quoted(record.get("ceiling")))
        for k, shell in enumerate(shells):
            suffix = f"-{k}" if len(shells) > 1 else ""
            out.append(RawZone(f"{name}{suffix}", [shell], limits[0], limits[1], where, written))
    return out


def _at(label: str, keys: dict[str, int], key: str, fallback: str) -> str:
    return f"{label}:{keys[key]}" if key in keys else fallback


def _openair_arc(e: dict[str, Any], where: str, notes: Notes) -> list[LatLon]:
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
                quoted(f"{g.get(f'{k}Limit')} {unit} {g.get(f'{k}VerticalReference', 'AMSL')}")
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


def detect_format(path: Path, text: str, given: Kind) -> Kind:
    """The format to read the file as: ``given``, or for ``auto`` from the file's suffix
    (``.geojson``, ``.txt``/``.air``/``.openair``) or its content (JSON with
    ``horizontalProjection``: ED-269; other JSON: GeoJSON; anything else: OpenAir)."""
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


def read_zones(
    fmt: Kind,
    text: str,
    label: str,
    frame: LocalFrame,
    classes: tuple[str, ...] | None,
    notes: Notes,
) -> list[RawZone]:
    """The zones of a file's ``text`` read as ``fmt`` (not ``auto``: see :func:`detect_format`),
    of the OpenAir classes or ED-269 restrictions ``classes`` (any case) if given; warnings
    (arcs drawn larger) go to ``notes``."""
    wanted = {c.upper() for c in classes} if classes is not None else None
    readers: dict[str, Callable[[], list[RawZone]]] = {
        "geojson": lambda: read_geojson(text, label, frame),
        "openair": lambda: read_openair(text, label, frame, wanted, notes),
        "ed269": lambda: read_ed269(text, label, frame, wanted),
    }
    return readers[fmt]()
