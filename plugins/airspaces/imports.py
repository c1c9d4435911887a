"""Airspaces imported from aviation data: GeoJSON, OpenAir (openAIP, SeeYou) and ED-269 JSON.

``airspaces: {import: [{file: zones.geojson}, {file: area.txt, format: openair}]}`` reads each
file (relative to the mission file) at load time and turns every zone into convex prisms of the
local frame, added to the hand-written ``zones``:

* altitudes: ``GND``/``SFC`` (the ground, ``z = 0``), flight levels (``FL95`` = 9500 ft, read as
  above mean sea level), ``UNL``/``UNLIM`` (the top of the mission area), or a number with a
  unit (pint: ``ft``, ``m``, ...) and an optional reference ``MSL``/``AMSL``/``ALT`` (default) or
  ``AGL``/``GND``/``SFC`` (above the model's flat ground at the origin's altitude);
* circles and arcs become circumscribed polylines (every side outside the circle, at most
  :data:`ARC_STEP_DEG` degrees per side, radius grown by :data:`ARC_SLACK` for the local
  frame's scale error), so the prism always holds the real zone;
* a non-convex footprint is split into convex pieces with shapely (a constrained Delaunay
  triangulation, then neighbouring pieces merged while their union stays convex, Hertel and
  Mehlhorn's rule: at most four times the fewest pieces);
* only the part inside the mission area is kept, and zones that miss it are left out.

Every problem names the imported file and, for OpenAir, its line; ED-269 zones marked
``NO_RESTRICTION`` are not no-fly zones and are skipped.
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass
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
#: Pieces smaller than this (km²) are slivers of the clipping, not airspace.
MIN_AREA_KM2 = 1e-6
NM_KM = 1.852

Kind = Literal["auto", "geojson", "openair", "ed269"]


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
    """A zone as read: WGS84 rings (outer boundary, then holes) and altitudes (z, km)."""

    name: str
    rings: list[list[tuple[float, float]]]
    """``(lat, lon)`` rings; the first is the outer boundary."""
    floor: float
    ceiling: float
    where: str
    """``file:line`` or ``file: feature 3``, for messages."""


# --- altitudes --------------------------------------------------------------------------------

_FL = re.compile(r"^\s*FL\s*(\d+(?:\.\d+)?)\s*$", re.IGNORECASE)
_GROUND = {"GND", "SFC", "GROUND", "SURFACE"}
_TOP = {"UNL", "UNLIM", "UNLIMITED"}
_ABOVE_GROUND = {"AGL", "GND", "SFC", "ASFC"}
_ABOVE_SEA = {"MSL", "AMSL", "ALT"}


def altitude(text: Any, frame: LocalFrame, top: float, where: str) -> float:
    """An altitude as ``z`` (km above the origin's altitude); see the module docstring."""
    from uavdsl.mission.units import convert

    if isinstance(text, bool) or not isinstance(text, str | int | float):
        raise ImportFailure(f"{where}: altitude {text!r} is not a text such as '3500 ft MSL'")
    if not isinstance(text, str):
        raise ImportFailure(
            f"{where}: altitude {text!r} has no unit; write e.g. '{text} ft MSL' or '{text} m AGL'"
        )
    value = text.strip()
    word = value.upper()
    if word in _GROUND:
        return 0.0
    if word in _TOP:
        return top
    level = _FL.match(value)
    if level:
        return convert(f"{float(level.group(1)) * 100} ft", "km") - frame.alt
    parts = value.split()
    reference = "MSL"
    if parts and parts[-1].upper() in _ABOVE_GROUND | _ABOVE_SEA:
        reference = parts[-1].upper()
        value = " ".join(parts[:-1])
    if not re.search(r"[A-Za-z]", value):
        raise ImportFailure(f"{where}: altitude {text!r} has no unit; write e.g. '{value} ft MSL'")
    value = re.sub(r"(?<=\d)(?=[A-Za-z])", " ", value)  # '3500ft' as pint reads it
    try:
        km = convert(value, "km")
    except ValueError as exc:
        raise ImportFailure(f"{where}: altitude {text!r}: {exc}") from None
    return km if reference in _ABOVE_GROUND else km - frame.alt


# --- circles and arcs -------------------------------------------------------------------------


def _geod() -> Any:
    from pyproj import Geod

    return Geod(ellps="WGS84")


def arc_points(
    center: tuple[float, float], radius_km: float, start: float, end: float, clockwise: bool
) -> list[tuple[float, float]]:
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
        out.append((lat, lon))
    return out


def circle_points(center: tuple[float, float], radius_km: float) -> list[tuple[float, float]]:
    """A circumscribed polygon of a circle (``(lat, lon)`` corners, not closed)."""
    return arc_points(center, radius_km, 0.0, 360.0, True)[:-1]


# --- readers ----------------------------------------------------------------------------------


def _read_text(path: Path, label: str) -> str:
    try:
        if path.stat().st_size > MAX_IMPORT_BYTES:
            raise ImportFailure(f"{label}: larger than {MAX_IMPORT_BYTES // 2**20} MB")
        return path.read_text(encoding="utf-8", errors="replace")
    except OSError as exc:
        raise ImportFailure(f"{label}: {exc.strerror or exc}") from None


def _json(text: str, label: str) -> Any:
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise ImportFailure(f"{label}:{exc.lineno}: not JSON ({exc.msg})") from None


def _lonlat_ring(coords: Any, where: str) -> list[tuple[float, float]]:
    try:
        ring = [(float(c[1]), float(c[0])) for c in coords]
    except (TypeError, ValueError, IndexError):
        raise ImportFailure(f"{where}: coordinates must be [lon, lat] pairs") from None
    if len(ring) < 3:
        raise ImportFailure(f"{where}: a ring needs at least 3 corners")
    return ring


def read_geojson(text: str, label: str, frame: LocalFrame, top: float) -> list[RawZone]:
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
        name = str(props.get("name") or props.get("id") or f.get("id") or f"zone-{i}")
        polygons = {
            "Polygon": [geom.get("coordinates")],
            "MultiPolygon": geom.get("coordinates"),
        }.get(str(geom.get("type")))
        if polygons is None:
            raise ImportFailure(f"{where}: geometry must be a Polygon or MultiPolygon")
        for key in ("floor", "ceiling"):
            if key not in props:
                raise ImportFailure(f"{where}: property {key!r} is missing (e.g. '3500 ft MSL')")
        floor = altitude(props["floor"], frame, top, where)
        ceiling = altitude(props["ceiling"], frame, top, where)
        for j, poly in enumerate(polygons or []):
            rings = [_lonlat_ring(r, where) for r in poly or []]
            if rings:
                suffix = f"-{j}" if len(polygons) > 1 else ""
                out.append(RawZone(f"{name}{suffix}", rings, floor, ceiling, where))
    return out


def read_openair(
    text: str, label: str, frame: LocalFrame, top: float, classes: set[str] | None
) -> list[RawZone]:
    from aerofiles.openair import LowLevelReader, Reader

    lines = text.splitlines()
    starts: list[dict[str, int]] = []  # per airspace record: the line of each of its keys
    for item, _ in LowLevelReader(lines):
        if item is None:
            continue
        if item.get("type") == "AC":
            starts.append({})
        if starts:
            starts[-1].setdefault(str(item.get("type")), int(item.get("lineno", 0)))
    index = -1
    out: list[RawZone] = []
    for record, problem in Reader(lines):
        if problem is not None:
            line = getattr(problem, "lineno", None)
            raise ImportFailure(f"{label}{f':{line}' if line else ''}: {problem}")
        if record.get("type") != "airspace":
            continue
        index += 1
        keys = starts[index] if index < len(starts) else {}
        where = f"{label}:{keys['AC']}" if "AC" in keys else label
        if classes is not None and str(record.get("class", "")).upper() not in classes:
            continue
        ring: list[tuple[float, float]] = []
        for e in record.get("elements") or []:
            kind = e.get("type")
            if kind == "point":
                ring.append(tuple(e["location"]))  # type: ignore[arg-type]
            elif kind == "circle":
                ring += circle_points(tuple(e["center"]), float(e["radius"]) * NM_KM)  # type: ignore[arg-type]
            elif kind == "arc":
                ring += _openair_arc(e, where)
        if len(ring) < 3:
            raise ImportFailure(f"{where}: airspace {record.get('name')!r} has no area")
        floor = altitude(record.get("floor"), frame, top, _at(label, keys, "AL", where))
        ceiling = altitude(record.get("ceiling"), frame, top, _at(label, keys, "AH", where))
        out.append(RawZone(str(record.get("name") or "zone"), [ring], floor, ceiling, where))
    return out


def _at(label: str, keys: dict[str, int], key: str, fallback: str) -> str:
    return f"{label}:{keys[key]}" if key in keys else fallback


def _openair_arc(e: dict[str, Any], where: str) -> list[tuple[float, float]]:
    center = (float(e["center"][0]), float(e["center"][1]))
    geod = _geod()
    if "radius" in e:  # DA radius, start angle, end angle
        return arc_points(
            center, float(e["radius"]) * NM_KM, float(e["start"]), float(e["end"]), e["clockwise"]
        )
    a, b = e["start"], e["end"]  # DB: between two points, radius from the first
    az1, _, r1 = geod.inv(center[1], center[0], a[1], a[0])
    az2, _, _ = geod.inv(center[1], center[0], b[1], b[0])
    if r1 <= 0:
        raise ImportFailure(f"{where}:{e.get('lineno', '')}: arc of zero radius")
    return arc_points(center, r1 / 1000.0, az1, az2, e["clockwise"])


def read_ed269(
    text: str, label: str, frame: LocalFrame, top: float, classes: set[str] | None
) -> list[RawZone]:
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
        name = str(f.get("identifier") or f.get("name") or f"zone-{i}")
        geometry = f.get("geometry") or []
        if not isinstance(geometry, list) or not all(isinstance(g, dict) for g in geometry):
            raise ImportFailure(f"{where}: geometry must be a list of objects")
        for j, g in enumerate(geometry):
            unit = {"M": "m", "FT": "ft"}.get(str(g.get("uomDimensions", "M")).upper())
            if unit is None:
                raise ImportFailure(f"{where}: uomDimensions must be M or FT")

            def level(
                key: str, g: dict[str, Any] = g, unit: str = unit, where: str = where
            ) -> float:
                value = g.get(f"{key}Limit")
                ref = str(g.get(f"{key}VerticalReference", "AMSL")).upper()
                if value is None:
                    return 0.0 if key == "lower" else top
                ref = "AGL" if ref in ("AGL", "SFC") else "MSL"
                return altitude(f"{value} {unit} {ref}", frame, top, where)

            shape = g.get("horizontalProjection") or {}
            if not isinstance(shape, dict):
                raise ImportFailure(f"{where}: horizontalProjection must be an object")
            if shape.get("type") == "Circle":
                c, radius = shape.get("center"), shape.get("radius")
                if not isinstance(c, list) or len(c) < 2 or not isinstance(radius, int | float):
                    raise ImportFailure(f"{where}: a Circle needs center [lon, lat] and radius (m)")
                rings = [circle_points((float(c[1]), float(c[0])), float(radius) / 1000)]
            elif shape.get("type") == "Polygon":
                rings = [_lonlat_ring(r, where) for r in shape.get("coordinates") or []]
            else:
                raise ImportFailure(f"{where}: horizontalProjection must be a Polygon or Circle")
            suffix = f"-{j}" if len(geometry) > 1 else ""
            out.append(RawZone(f"{name}{suffix}", rings, level("lower"), level("upper"), where))
    return out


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


# --- to convex prisms -------------------------------------------------------------------------


def convex_pieces(polygon: Any) -> list[Any]:
    """Convex shapely polygons whose union is ``polygon`` (holes allowed)."""
    import shapely
    from shapely.geometry import Polygon

    polygon = shapely.make_valid(polygon)
    parts = [g for g in getattr(polygon, "geoms", [polygon]) if isinstance(g, Polygon)]
    out: list[Any] = []
    for part in parts:
        if part.area < MIN_AREA_KM2:
            continue
        if part.convex_hull.area - part.area <= 1e-9 * max(part.area, 1.0):
            out.append(part.convex_hull)
            continue
        triangles = list(shapely.constrained_delaunay_triangles(part).geoms)
        out += _merge_convex(triangles)
    return out


def _merge_convex(pieces: list[Any]) -> list[Any]:
    """Hertel–Mehlhorn: join two pieces sharing an edge while their union is convex."""
    from shapely.ops import unary_union

    pieces = [p for p in pieces if p.area > 0]
    merged = True
    while merged:
        merged = False
        for i in range(len(pieces)):
            for j in range(i + 1, len(pieces)):
                a, b = pieces[i], pieces[j]
                if a.intersection(b).length <= 1e-9:  # must share an edge, not a corner
                    continue
                union = unary_union([a, b])
                if (
                    union.geom_type == "Polygon"
                    and union.convex_hull.area - union.area <= 1e-9 * max(union.area, 1.0)
                ):
                    pieces[i] = union.convex_hull
                    del pieces[j]
                    merged = True
                    break
            if merged:
                break
    return pieces


def to_prisms(
    zones: list[RawZone],
    frame: LocalFrame,
    area: tuple[tuple[float, float, float], tuple[float, float, float]] | None,
) -> list[dict[str, Any]]:
    """Airspace entries (``{id, source, prism}``) of the zones, inside the mission area."""
    from shapely.geometry import Polygon, box

    out: list[dict[str, Any]] = []
    used: set[str] = set()
    for z in zones:
        if z.floor >= z.ceiling:
            raise ImportFailure(f"{z.where}: {z.name}: the floor is not below the ceiling")
        floor, ceiling = z.floor, z.ceiling
        if area is not None:
            floor, ceiling = max(floor, area[0][2]), min(ceiling, area[1][2])
            if floor >= ceiling:
                continue
        rings = []
        for ring in z.rings:
            lats, lons = [p[0] for p in ring], [p[1] for p in ring]
            xy = [frame.to_local(la, lo)[:2] for la, lo in zip(lats, lons, strict=True)]
            rings.append(xy)
        shape = Polygon(rings[0], rings[1:])
        if area is not None:
            shape = shape.buffer(0).intersection(
                box(area[0][0], area[0][1], area[1][0], area[1][1])
            )
        pieces = [p for p in convex_pieces(shape) if p.area >= MIN_AREA_KM2]
        base = _identifier(z.name)
        for k, piece in enumerate(pieces):
            name = base if len(pieces) == 1 else f"{base}.{k + 1}"
            while name in used:
                name += "_"
            used.add(name)
            corners = [(round(x, 9), round(y, 9)) for x, y in list(piece.exterior.coords)[:-1]]
            out.append(
                {
                    "id": name,
                    "source": z.where,
                    "prism": {"footprint": corners, "floor": floor, "ceiling": ceiling},
                }
            )
    return out


def _identifier(name: str) -> str:
    out = re.sub(r"[^A-Za-z0-9_.\-]+", "-", name.strip()).strip("-")[:56]
    return out or "zone"


@lru_cache(maxsize=64)
def _cached(
    path: str,
    mtime: float,
    kind: Kind,
    classes: tuple[str, ...] | None,
    frame: LocalFrame,
    area: tuple[tuple[float, float, float], tuple[float, float, float]] | None,
    label: str,
) -> tuple[dict[str, Any], ...]:
    p = Path(path)
    text = _read_text(p, label)
    top = area[1][2] if area is not None else 1e3
    wanted = {c.upper() for c in classes} if classes is not None else None
    fmt = _kind(p, text, kind)
    if fmt == "geojson":
        raw = read_geojson(text, label, frame, top)
    elif fmt == "openair":
        raw = read_openair(text, label, frame, top, wanted)
    else:
        raw = read_ed269(text, label, frame, top, wanted)
    return tuple(to_prisms(raw, frame, area))


def import_airspaces(
    spec: AirspaceImport,
    base: Path,
    frame: LocalFrame | None,
    area: tuple[tuple[float, float, float], tuple[float, float, float]] | None,
) -> list[dict[str, Any]]:
    """The airspace entries one import gives (cached per file, its time stamp and the frame)."""
    if frame is None:
        raise ImportFailure(
            "importing airspaces needs the mission's top-level `origin: {lat, lon, alt}`"
        )
    path = (base / spec.file).resolve()
    label = spec.file
    try:
        mtime = path.stat().st_mtime
    except OSError as exc:
        raise ImportFailure(f"{label}: {exc.strerror or exc}") from None
    classes = tuple(spec.classes) if spec.classes is not None else None
    try:
        import aerofiles  # noqa: F401
        import shapely  # noqa: F401
    except ImportError:
        raise ImportFailure(
            "importing airspaces needs shapely and aerofiles: pip install 'uavdsl[geo]'"
        ) from None
    try:
        return list(_cached(str(path), mtime, spec.format, classes, frame, area, label))
    except ImportFailure:
        raise
    except (KeyError, TypeError, ValueError, IndexError, AttributeError) as exc:
        raise ImportFailure(f"{label}: cannot read it as {spec.format}: {exc}") from None
