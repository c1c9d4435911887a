"""GeoJSON (RFC 7946) of a plan: tracks, waypoints and zones for GIS tools.

Positions are ``[lon, lat, alt]`` (degrees, metres above mean sea level), polygons wind
counter-clockwise (the right-hand rule) and close. A track is a LineString with per-vertex
arrays in its properties (``coordTimes`` as written by common GPX/KML converters, hours, airspeed,
ground speed, fuel), so one feature per UAV carries the whole time series.
"""

from __future__ import annotations

import json
from typing import Any

from uavdsl.exports.plan import GeoPlan


def _r(v: float, digits: int) -> float:
    return round(float(v), digits)


def geojson_text(plan: GeoPlan) -> str:
    """The plan as a GeoJSON FeatureCollection."""
    plan.need_frame("geojson")
    features: list[dict[str, Any]] = []
    for t in plan.tracks:
        coords = [
            [_r(lo, 8), _r(la, 8), _r(a, 2)]
            for lo, la, a in zip(t.lon, t.lat, t.alt_m, strict=True)
        ]
        features.append(
            _feature(
                {"type": "LineString", "coordinates": coords},
                {
                    "kind": "track",
                    "uav": t.uav,
                    "uav_type": t.type,
                    "coordTimes": [plan.when(h).isoformat() for h in t.t],
                    "t_h": [_r(h, 6) for h in t.t],
                    "alt_m": [_r(a, 2) for a in t.alt_m],
                    "airspeed_kmh": [_r(v, 3) for v in t.airspeed],
                    "ground_speed_kmh": [_r(v, 3) for v in t.ground_speed],
                    "fuel_kg": [_r(f, 4) for f in t.fuel],
                    "fuel_capacity_kg": t.fuel_capacity,
                    "visits": [v["waypoint"] for v in t.visits],
                },
            )
        )
    for w in plan.waypoints:
        assert w.lat is not None and w.lon is not None and w.alt_m is not None
        features.append(
            _feature(
                {"type": "Point", "coordinates": [_r(w.lon, 8), _r(w.lat, 8), _r(w.alt_m, 2)]},
                {
                    "kind": "waypoint",
                    "id": w.id,
                    "score": w.score,
                    "window_h": list(w.window),
                    "window": [plan.when(h).isoformat() for h in w.window],
                    "radius_km": w.radius_km,
                    "visited_by": w.visited_by,
                    "visit_time_h": w.visit_time,
                    "visit_time": None
                    if w.visit_time is None
                    else plan.when(w.visit_time).isoformat(),
                },
            )
        )
    for z in plan.zones:
        ring = [[_r(lon, 8), _r(lat, 8)] for lat, lon in plan.zone_ring(z)]
        features.append(
            _feature(
                {"type": "Polygon", "coordinates": [ring]},
                {
                    "kind": z.kind,
                    "id": z.id,
                    "label": z.label,
                    "no_fly": z.exclusion,
                    "floor_m": _r(plan.alt_msl_m(z.floor), 2),
                    "ceiling_m": _r(plan.alt_msl_m(z.ceiling), 2),
                    "altitude_reference": "MSL",
                    **z.properties,
                },
            )
        )
    collection = {
        "type": "FeatureCollection",
        "name": plan.name,
        "features": features,
    }
    return json.dumps(collection, indent=1, allow_nan=False) + "\n"


def _feature(geometry: dict[str, Any], properties: dict[str, Any]) -> dict[str, Any]:
    return {"type": "Feature", "geometry": geometry, "properties": properties}
