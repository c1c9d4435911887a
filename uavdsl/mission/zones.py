"""Regions a feature puts on maps and into exports: the one zone type the core, the exports and
the plugins exchange (``map_zones``), so that no exporter knows an airspace or a wind zone by
name."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class MapZone:
    """A region a feature puts on maps and into exports (``map_zones``): a convex footprint
    (local ``x, y`` corners in km, counter-clockwise) between two altitudes above the origin's.
    GeoJSON, KML, CZML and the geofence of a QGroundControl plan draw these; the core knows
    no airspace or wind zone by name."""

    id: str
    kind: str
    """What it is, e.g. ``airspace`` (a no-fly zone: geofence exclusion) or ``wind``."""
    footprint: list[tuple[float, float]]
    floor: float
    ceiling: float
    label: str = ""
    """Short text for maps, e.g. ``"R-1 (0.5–1.2 h)"``."""
    exclusion: bool = False
    """A UAV must never enter it (restricted airspace): ground stations get it as a geofence."""
    properties: dict[str, Any] = field(default_factory=dict)
    """Plain JSON values for GIS attributes (a wind vector, a time window, ...)."""
