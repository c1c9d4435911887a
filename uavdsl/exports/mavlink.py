"""MAVLink missions of a plan, one per UAV: QGroundControl ``.plan`` (JSON) and ``QGC WPL 110``.

Both carry the same items (:func:`mission_items`): a take-off to the altitude of the first
airborne coarse step, an airspeed change wherever the planned band speed changes, a waypoint at
every airborne coarse step, and a landing at the end position. Altitudes are above mean sea level
(``MAV_FRAME_GLOBAL``). The formats cannot hold the fine-step trajectory, the time windows
or the visit times (an autopilot flies waypoint to waypoint at the set airspeed), nor an
airspace's floor and ceiling (a QGroundControl geofence polygon has no altitudes): the notes
say so.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any

from uavdsl.exports.plan import GeoPlan, Track

# MAVLink enums (common.xml): MAV_FRAME, MAV_CMD, MAV_TYPE, MAV_AUTOPILOT.
MAV_FRAME_GLOBAL = 0
MAV_CMD_NAV_WAYPOINT = 16
MAV_CMD_NAV_LAND = 21
MAV_CMD_NAV_TAKEOFF = 22
MAV_CMD_DO_CHANGE_SPEED = 178
MAV_TYPE_FIXED_WING = 1
MAV_AUTOPILOT_GENERIC = 0
#: QGroundControl's altitude mode "AMSL" for items in ``MAV_FRAME_GLOBAL``.
QGC_ALTITUDE_AMSL = 2
#: Take-off pitch (degrees), ``param1`` of ``NAV_TAKEOFF`` for fixed-wing autopilots.
TAKEOFF_PITCH = 10.0
#: Airspeed changes smaller than this (m/s) are not written.
SPEED_STEP = 0.05


@dataclass(frozen=True)
class Item:
    """One MAVLink mission item (``MISSION_ITEM_INT`` fields, degrees and metres)."""

    command: int
    params: tuple[float, float, float, float]
    lat: float
    lon: float
    alt: float
    frame: int = MAV_FRAME_GLOBAL

    @property
    def is_nav(self) -> bool:
        return self.command != MAV_CMD_DO_CHANGE_SPEED


def home(plan: GeoPlan, track: Track) -> Item:
    """The planned home position: where the UAV starts."""
    return Item(MAV_CMD_NAV_WAYPOINT, (0, 0, 0, 0), track.lat[0], track.lon[0], track.alt_m[0])


def mission_items(plan: GeoPlan, track: Track) -> list[Item]:
    """The UAV's mission (without home); empty when it never takes off."""
    flown = [k for k, a in enumerate(track.airborne) if a]
    if not flown:
        return []
    first, last = flown[0], flown[-1]
    n_coarse = len(track.airborne)

    def at(k: int) -> tuple[float, float, float]:
        i = min(track.coarse(k), len(track.t) - 1)
        return track.lat[i], track.lon[i], track.alt_m[i]

    items: list[Item] = []
    climb_to = at(min(first + 1, n_coarse - 1))
    start = at(first)
    items.append(
        Item(MAV_CMD_NAV_TAKEOFF, (TAKEOFF_PITCH, 0, 0, 0), start[0], start[1], climb_to[2])
    )
    speed: float | None = None
    for k in range(first + 1, last + 1):
        airspeed = track.airspeed[track.coarse(k)] / 3.6
        if airspeed > 0 and (speed is None or abs(airspeed - speed) > SPEED_STEP):
            items.append(Item(MAV_CMD_DO_CHANGE_SPEED, (0, round(airspeed, 2), -1, 0), 0, 0, 0))
            speed = airspeed
        lat, lon, alt = at(k)
        items.append(Item(MAV_CMD_NAV_WAYPOINT, (0, 0, 0, 0), lat, lon, alt))
    lat, lon, alt = at(min(last + 1, n_coarse - 1))
    items.append(Item(MAV_CMD_NAV_LAND, (0, 0, 0, 0), lat, lon, alt))
    return items


def wpl_text(plan: GeoPlan, track: Track) -> str:
    """``QGC WPL 110``: tab-separated, item 0 is home (read by pymavlink's ``MAVWPLoader``)."""
    plan.need_frame("wpl")
    rows = ["QGC WPL 110"]
    for seq, item in enumerate([home(plan, track), *mission_items(plan, track)]):
        fields = [
            seq,
            1 if seq == 0 else 0,
            item.frame,
            item.command,
            *(_num(p) for p in item.params),
            f"{item.lat:.8f}",
            f"{item.lon:.8f}",
            f"{item.alt:.3f}",
            1,
        ]
        rows.append("\t".join(str(f) for f in fields))
    return "\n".join(rows) + "\n"


def qgc_text(plan: GeoPlan, track: Track) -> str:
    """A QGroundControl ``.plan``: the mission and every no-fly zone as an exclusion polygon."""
    plan.need_frame("qgc")
    items = mission_items(plan, track)
    speeds = [i.params[1] for i in items if i.command == MAV_CMD_DO_CHANGE_SPEED]
    fence = [
        {
            "inclusion": False,
            "polygon": [[round(lat, 8), round(lon, 8)] for lat, lon in plan.zone_ring(z)[:-1]],
            "version": 1,
        }
        for z in plan.zones
        if z.exclusion
    ]
    h = home(plan, track)
    document = {
        "fileType": "Plan",
        "version": 1,
        "groundStation": "uavdsl",
        "mission": {
            "version": 2,
            "firmwareType": MAV_AUTOPILOT_GENERIC,
            "vehicleType": MAV_TYPE_FIXED_WING,
            "globalPlanAltitudeMode": QGC_ALTITUDE_AMSL,
            "cruiseSpeed": speeds[0] if speeds else 0,
            "hoverSpeed": 0,
            "plannedHomePosition": [round(h.lat, 8), round(h.lon, 8), round(h.alt, 3)],
            "items": [_qgc_item(i, n + 1) for n, i in enumerate(items)],
        },
        "geoFence": {"version": 2, "circles": [], "polygons": fence},
        "rallyPoints": {"version": 2, "points": []},
    }
    return json.dumps(document, indent=1, allow_nan=False) + "\n"


def _qgc_item(item: Item, jump_id: int) -> dict[str, Any]:
    out: dict[str, Any] = {
        "type": "SimpleItem",
        "autoContinue": True,
        "command": item.command,
        "doJumpId": jump_id,
        "frame": item.frame,
        "params": [*item.params, round(item.lat, 8), round(item.lon, 8), round(item.alt, 3)],
    }
    if item.is_nav:
        out |= {"Altitude": round(item.alt, 3), "AltitudeMode": QGC_ALTITUDE_AMSL}
        out["AMSLAltAboveTerrain"] = None
    return out


def _num(v: float) -> str:
    return f"{v:g}" if v == int(v) else f"{v:.6f}"


def notes(plan: GeoPlan, fmt: str) -> list[str]:
    """What the format drops, for the user."""
    out = [
        f"{fmt}: a waypoint per coarse step at the planned airspeed; the fine-step trajectory, "
        "the time windows and the visit times are not part of the format"
    ]
    if fmt == "qgc" and any(z.exclusion for z in plan.zones):
        out.append(
            "qgc: geofence polygons have no floor or ceiling: every airspace is fenced at all "
            "altitudes"
        )
    if fmt == "wpl" and plan.zones:
        out.append("wpl: the format holds no geofence; the airspaces are not in the file")
    return out
