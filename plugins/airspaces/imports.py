"""Airspaces imported from aviation data: GeoJSON, OpenAir (openAIP, SeeYou) and ED-269 JSON.

``airspaces: {import: [{file: zones.geojson}, {file: area.txt, format: openair}]}`` reads each
file (relative to the mission file, through :func:`uavdsl.safe_read.read_text_limited`: regular
files of at most :data:`MAX_IMPORT_BYTES`) at load time and turns every zone into convex prisms
of the local frame, added to the hand-written ``zones``. The rule: **a zone is never lost**. The
prisms cover every square metre the file restricts inside the mission area, or the import is
refused with the file, the zone (OpenAir line, JSON feature) and the reason.

One module per step, in the order they run:

* :mod:`.readers`: each format into zones as read (WGS84 rings, altitudes as ``z``), every value
  checked; its docstring has the rules for coordinates, altitudes, circles and arcs;
* this module: each zone's footprint in the local frame, repaired, clipped to the mission area
  and split into convex prisms (:func:`to_prisms`); the cache and :func:`import_airspaces`, the
  entry point;
* :mod:`.decompose`: the exact split of a footprint into convex pieces;
* :mod:`.raw_zones`: what the readers and this module share (:class:`~.raw_zones.RawZone`,
  :class:`~.raw_zones.ImportFailure`, the warnings :class:`~.raw_zones.Notes`): the readers
  import it, never this module; :mod:`.decompose` imports neither (plain geometry).

The rules of this module:

* an invalid polygon (a self-intersecting "bow-tie", a hole outside its shell) is repaired only
  by what cannot lose area: the union of the polygonal parts of shapely's ``make_valid`` under
  both of its readings (``linework``: regions the rings enclose an odd number of times;
  ``structure``: shells, each made valid in both orientations, less the holes), never
  ``buffer(0)``; the repair is a warning with the area before and after;
* only the part inside the mission area is kept: a zone partly cut off is a warning with the
  area cut off, zones entirely outside are left out with one warning per file;
* a non-convex footprint is split exactly into convex pieces
  (:func:`.decompose.convex_pieces`: the polygon's own corners, nothing dropped as a sliver,
  20 000 corners in about a second); a zone of more than :data:`MAX_CORNERS` corners inside the
  area, or a file of more than :data:`MAX_PRISMS` prisms, is refused.

The section's validator (``AirspacesConfig`` in ``plugin.py``) imports each entry as it is
validated, so an import's error is placed at its entry, ``airspaces.import[i]``; warnings reach
the user through :func:`uavdsl.mission.geo.note_warning` (validators can only raise errors),
placed there too. Results and their warnings are cached per file version.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from pydantic import Field, PrivateAttr

from uavdsl.plugin import LocalFrame, Section, ShapeSpec
from uavdsl_plugins.airspaces.decompose import AREA_RTOL, XY, convex_pieces
from uavdsl_plugins.airspaces.raw_zones import ImportFailure, Notes, RawZone
from uavdsl_plugins.airspaces.readers import Kind, detect_format, read_zones

#: Largest import file read (bytes): airspace files of a whole country are a few MB.
MAX_IMPORT_BYTES = 64 * 1024 * 1024
#: Most corners one zone may have inside the mission area: the decomposition is O(n log n), but
#: every convex piece becomes a prism with binaries in the MILP.
MAX_CORNERS = 20_000
#: Most prisms one file may give: beyond, the MILP could not be built, let alone solved.
MAX_PRISMS = 20_000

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

    _airspaces: tuple[ShapeSpec, ...] = PrivateAttr(default=())
    _warnings: tuple[str, ...] = PrivateAttr(default=())

    def with_result(
        self, airspaces: Sequence[ShapeSpec], warnings: Sequence[str]
    ) -> AirspaceImport:
        """This entry, holding what its file gave: the section's item validator imports the
        file and its model validator merges the airspaces into ``zones``."""
        out = self.model_copy()
        out._airspaces, out._warnings = tuple(airspaces), tuple(warnings)
        return out

    @property
    def airspaces(self) -> tuple[ShapeSpec, ...]:
        """The airspaces the file gave (empty before :meth:`with_result`)."""
        return self._airspaces

    @property
    def warnings(self) -> tuple[str, ...]:
        """The import's warnings (repairs, clipping), to report once per load."""
        return self._warnings


@dataclass(frozen=True)
class Imported:
    """What one file gives: airspace entries (``{id, source, prism}``) and warnings."""

    entries: tuple[dict[str, Any], ...]
    warnings: tuple[str, ...]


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


def _footprint(z: RawZone, frame: LocalFrame, notes: Notes) -> Any:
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

    notes = Notes(label)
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
    from uavdsl.plugin import UnreadableFile, read_text_limited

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
    fmt = detect_format(p, text, kind)
    notes = Notes(label)
    try:
        raw = read_zones(fmt, text, label, frame, classes, notes)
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
