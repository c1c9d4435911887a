"""CZML for Cesium: time-tagged 3-D trajectories (with the path trailing behind each UAV),
waypoints with their windows, and zones as extruded polygons from floor to ceiling.

Written and validated with ``czml3`` (``pip install 'uavdsl[export]'``).
"""

from __future__ import annotations

from czml3 import Document, Packet
from czml3.properties import (
    Clock,
    Color,
    Label,
    Material,
    Path,
    Point,
    Polygon,
    PolylineMaterial,
    Position,
    PositionList,
    SolidColorMaterial,
)
from czml3.types import TimeInterval

from uavdsl.exports.plan import GeoPlan, uav_colour

#: Zone colours (RGBA): no-fly zones red, others (wind) blue, both see-through.
_NO_FLY = [214, 39, 40, 80]
_OTHER = [31, 119, 180, 50]


def czml_text(plan: GeoPlan) -> str:
    """The plan as a CZML document (a JSON array of packets)."""
    plan.need_frame("czml")
    end_h = max(t.t[-1] for t in plan.tracks)
    start, end = plan.when(0.0), plan.when(end_h)
    packets = [
        Packet(
            id="document",
            name=plan.name,
            version="1.0",
            clock=Clock(
                interval=TimeInterval(start=start, end=end), currentTime=start, multiplier=60
            ),
        )
    ]
    for i, t in enumerate(plan.tracks):
        samples: list[float] = []
        for h, lon, lat, alt in zip(t.t, t.lon, t.lat, t.alt_m, strict=True):
            samples += [round(h * 3600.0, 3), round(lon, 8), round(lat, 8), round(alt, 2)]
        rgba = [*uav_colour(i), 255]
        packets.append(
            Packet(
                id=f"uav/{t.uav}",
                name=t.uav,
                description=f"{t.type}: visits {', '.join(v['waypoint'] for v in t.visits) or '-'}",
                availability=TimeInterval(start=start, end=plan.when(t.t[-1])),
                position=Position(epoch=start, cartographicDegrees=samples),  # type: ignore[call-arg]
                point=Point(pixelSize=9, color=Color(rgba=rgba)),
                path=Path(
                    width=2,
                    leadTime=0,
                    trailTime=end_h * 3600.0,
                    resolution=60,
                    material=PolylineMaterial(
                        solidColor=SolidColorMaterial(color=Color(rgba=rgba))
                    ),
                ),
                label=Label(text=t.uav, font="12px sans-serif"),
            )
        )
    for w in plan.waypoints:
        assert w.lat is not None and w.lon is not None and w.alt_m is not None
        packets.append(
            Packet(
                id=f"waypoint/{w.id}",
                name=w.id,
                description=(
                    f"score {w.score:g}, window {w.window[0]:g}–{w.window[1]:g} h, "
                    + (
                        f"visited by {w.visited_by} at {w.visit_time:g} h"
                        if w.visited_by
                        else "not visited"
                    )
                ),
                position=Position(cartographicDegrees=[w.lon, w.lat, w.alt_m]),
                point=Point(
                    pixelSize=7,
                    color=Color(rgba=[44, 160, 44, 255] if w.visited_by else [214, 39, 40, 255]),
                ),
                label=Label(text=w.id, font="11px sans-serif"),
            )
        )
    for z in plan.zones:
        ring: list[float] = []
        for lat, lon in plan.zone_ring(z)[:-1]:
            ring += [round(lon, 8), round(lat, 8), round(plan.alt_msl_m(z.floor), 2)]
        colour = _NO_FLY if z.exclusion else _OTHER
        packets.append(
            Packet(
                id=f"{z.kind}/{z.id}",
                name=z.label or z.id,
                polygon=Polygon(
                    positions=PositionList(cartographicDegrees=ring),
                    height=plan.alt_msl_m(z.floor),
                    extrudedHeight=plan.alt_msl_m(z.ceiling),
                    material=Material(solidColor=SolidColorMaterial(color=Color(rgba=colour))),
                    outline=True,
                ),
            )
        )
    return Document(packets=packets).dumps() + "\n"
