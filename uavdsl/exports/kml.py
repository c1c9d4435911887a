"""KML 2.2 for Google Earth: one time-tagged ``gx:Track`` per UAV (plays back on the time
slider), waypoints as placemarks, zones as polygons at their ceiling, extruded to the ground.

Written with ``fastkml`` (``pip install 'uavdsl[export]'``), which produces KML that validates
against the OGC schema. KML extrudes polygons down to the ground only, so a zone with a floor
above the ground is drawn from the ground: the notes say so.
"""

from __future__ import annotations

from typing import Any

import pygeoif
from fastkml import (
    KML,
    Document,
    Folder,
    LineStyle,
    Placemark,
    Point,
    Polygon,
    PolyStyle,
    Style,
    StyleUrl,
)
from fastkml.enums import AltitudeMode
from fastkml.geometry import OuterBoundaryIs
from fastkml.gx import Track
from fastkml.times import KmlDateTime

from uavdsl.exports.plan import GeoPlan, uav_colour


def _colour(rgb: tuple[int, int, int], alpha: int = 255) -> str:
    """KML's ``aabbggrr`` hex colour."""
    return f"{alpha:02x}{rgb[2]:02x}{rgb[1]:02x}{rgb[0]:02x}"


def _style(style_id: str, rgb: tuple[int, int, int], fill_alpha: int | None = None) -> Style:
    parts: list[Any] = [LineStyle(color=_colour(rgb), width=3)]
    if fill_alpha is not None:
        parts.append(PolyStyle(color=_colour(rgb, fill_alpha)))
    return Style(id=style_id, styles=parts)


def kml_text(plan: GeoPlan) -> str:
    """The plan as a KML document."""
    plan.need_frame("kml")
    styles = [_style(f"uav-{i}", uav_colour(i)) for i in range(len(plan.tracks))]
    styles += [_style("no-fly", (214, 39, 40), 80), _style("zone", (31, 119, 180), 50)]
    tracks = [
        Placemark(
            name=t.uav,
            description=f"{t.type}; visits {', '.join(v['waypoint'] for v in t.visits) or '-'}",
            style_url=StyleUrl(url=f"#uav-{i}"),
            kml_geometry=Track(
                altitude_mode=AltitudeMode.absolute,
                whens=[KmlDateTime(plan.when(h)) for h in t.t],
                coords=[
                    (round(lo, 8), round(la, 8), round(a, 2))
                    for lo, la, a in zip(t.lon, t.lat, t.alt_m, strict=True)
                ],
            ),
        )
        for i, t in enumerate(plan.tracks)
    ]
    points = []
    for w in plan.waypoints:
        assert w.lat is not None and w.lon is not None and w.alt_m is not None
        visit = (
            f"visited by {w.visited_by} at {plan.when(w.visit_time or 0.0).isoformat()}"
            if w.visited_by
            else "not visited"
        )
        points.append(
            Placemark(
                name=w.id,
                description=(
                    f"score {w.score:g}; window {plan.when(w.window[0]).isoformat()} to "
                    f"{plan.when(w.window[1]).isoformat()}; {visit}"
                ),
                kml_geometry=Point(
                    altitude_mode=AltitudeMode.absolute,
                    geometry=pygeoif.Point(round(w.lon, 8), round(w.lat, 8), round(w.alt_m, 2)),
                ),
            )
        )
    zones = []
    for z in plan.zones:
        ceiling = round(plan.alt_msl_m(z.ceiling), 2)
        ring = [(round(lon, 8), round(lat, 8), ceiling) for lat, lon in plan.zone_ring(z)]
        zones.append(
            Placemark(
                name=z.label or z.id,
                description=(
                    f"{z.kind}; floor {plan.alt_msl_m(z.floor):.0f} m, ceiling {ceiling:.0f} m MSL"
                ),
                style_url=StyleUrl(url="#no-fly" if z.exclusion else "#zone"),
                kml_geometry=Polygon(
                    extrude=True,
                    altitude_mode=AltitudeMode.absolute,
                    outer_boundary=OuterBoundaryIs(geometry=pygeoif.LinearRing(ring)),
                ),
            )
        )
    document = Document(
        name=plan.name,
        styles=styles,
        features=[
            Folder(name="UAVs", features=tracks),
            Folder(name="Waypoints", features=points),
            Folder(name="Zones", features=zones),
        ],
    )
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + KML(features=[document]).to_string(
        prettyprint=True
    )
