"""MAVLink missions of a plan, one per UAV: QGroundControl ``.plan`` (JSON) and ``QGC WPL 110``.

Both carry the same items (:func:`planned_mission`), the fixed-wing mission that ArduPlane and
PX4 fly in AUTO mode, per flight (a run of airborne coarse steps):

1. **Take-off**: ``NAV_TAKEOFF`` at home, the position the UAV leaves the ground from, to
   ``takeoff_altitude`` above it, with the type's take-off pitch (``param1``);
2. **the planned trajectory**: a ``NAV_WAYPOINT`` at every airborne coarse step, each leg flown at
   the planned band airspeed, averaged over the leg as the model moves (:func:`_airspeed`;
   ``DO_CHANGE_SPEED`` before the leg, wherever it changes). Where the aircraft at that
   airspeed would arrive early (the horizontal chord is shorter than airspeed × planned time,
   e.g. the model loitered), the waypoint is a ``NAV_LOITER_TIME`` that fills the gap, its
   radius the type's turn radius ``v²/(g·tan(max_bank))`` at the set airspeed. Where the
   straight leg between two coarse steps would come within a turn radius of a restricted
   airspace, or its loiter would circle into one, the leg is written as its fine points, the
   path the model planned round it (:mod:`uavdsl.exports.clearance`);
3. **landing**: ``DO_LAND_START`` (at the approach point: ArduPlane and PX4 jump to the
   nearest landing sequence on RTL), the approach waypoint, the trajectory point
   :func:`~uavdsl.mission.landing.approach_steps` fine steps before the first grounded fine
   point (the model's final approach; waypoints from there on are dropped), then ``NAV_LAND`` at
   that grounded point, on the ground. A flight that ends airborne (the horizon ends) ends with
   ``NAV_LOITER_UNLIM`` at its last point instead.

The ``.plan`` writes each landing sequence as QGroundControl's fixed-wing landing pattern
(complex item ``fwLandingPattern``: approach point, landing point, hence the glide slope), which
QGroundControl expands into the same three items; ``.waypoints`` holds simple items only.
Every position item is in ``MAV_FRAME_GLOBAL``, its altitude above mean sea level (the
origin's ``alt`` plus the local ``z``); ``DO_CHANGE_SPEED`` has no position
(``MAV_FRAME_MISSION``). :mod:`uavdsl.exports.kinematics`
flies the items and reports what an autopilot could not fly as planned. The formats cannot hold
the fine-step trajectory between coarse steps, the time windows or the visit times, nor an
airspace's floor and ceiling (a QGroundControl geofence polygon has no altitudes): the notes
say so.
"""

from __future__ import annotations

import itertools
import json
import math
from dataclasses import dataclass
from typing import Any

from uavdsl.exports.clearance import Obstacle, circle_clear, obstacles, refine
from uavdsl.exports.plan import ExportError, GeoPlan, Track
from uavdsl.mission.fleet import G0, UavParams
from uavdsl.mission.landing import approach_steps

# MAVLink enums (common.xml): MAV_FRAME, MAV_CMD, MAV_TYPE, MAV_AUTOPILOT.
MAV_FRAME_GLOBAL = 0
MAV_FRAME_MISSION = 2
MAV_CMD_NAV_WAYPOINT = 16
MAV_CMD_NAV_LOITER_UNLIM = 17
MAV_CMD_NAV_LOITER_TURNS = 18
MAV_CMD_NAV_LOITER_TIME = 19
MAV_CMD_NAV_LAND = 21
MAV_CMD_NAV_TAKEOFF = 22
#: Commands below this one navigate (``MAV_CMD_NAV_LAST``); the others are DO commands.
MAV_CMD_NAV_LAST = 95
MAV_CMD_DO_CHANGE_SPEED = 178
MAV_CMD_DO_LAND_START = 189
MAV_TYPE_FIXED_WING = 1
MAV_AUTOPILOT_GENERIC = 0
#: QGroundControl's altitude mode "AMSL" for items in ``MAV_FRAME_GLOBAL``.
QGC_ALTITUDE_AMSL = 2
#: Largest take-off pitch (degrees), ``param1`` of ``NAV_TAKEOFF``; a type that climbs at a
#: flatter angle at its stall speed gets that angle (:func:`takeoff_pitch`).
TAKEOFF_PITCH = 10.0
#: Airspeed changes smaller than this (m/s) are not written.
SPEED_STEP = 0.05
#: The shortest loiter written (s): an earlier arrival than this is left as it is.
MIN_LOITER_S = 1.0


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
        """A navigation command: it has a position the aircraft flies to."""
        return self.command < MAV_CMD_NAV_LAST


@dataclass(frozen=True)
class PlannedMission:
    """A UAV's mission items (without home) and the plan's time at each navigation item."""

    items: list[Item]
    times: list[float | None]
    """Hours since the mission start at which the plan leaves each navigation item's position
    (``NAV_TAKEOFF``: leaves the ground; ``NAV_LOITER_TIME``: ends the loiter; ``NAV_LAND``:
    touches down); ``None`` for DO commands."""


def turn_radius_m(airspeed_ms: float, max_bank_deg: float) -> float:
    """Radius (m) of a level turn at ``airspeed_ms`` banked ``max_bank_deg``: ``v²/(g·tan φ)``."""
    return airspeed_ms**2 / (G0 * math.tan(math.radians(max_bank_deg)))


def takeoff_pitch(uav: UavParams) -> float:
    """``param1`` of ``NAV_TAKEOFF`` (degrees): :data:`TAKEOFF_PITCH`, or the type's climb angle
    at its stall speed, ``atan(initial_climb_rate / min_speed)``, where that is flatter."""
    angle = math.degrees(math.atan2(uav.initial_climb_rate, uav.min_speed))
    return round(min(TAKEOFF_PITCH, angle), 1)


def home(plan: GeoPlan, track: Track) -> Item:
    """The planned home position: where the UAV starts."""
    return Item(MAV_CMD_NAV_WAYPOINT, (0, 0, 0, 0), track.lat[0], track.lon[0], track.alt_m[0])


def mission_items(plan: GeoPlan, track: Track) -> list[Item]:
    """The UAV's mission (without home); empty when it never takes off."""
    return planned_mission(plan, track).items


def flights(track: Track) -> list[tuple[int, int]]:
    """The fine index ranges ``(first, last)`` of the track's airborne runs: a fine point is
    airborne when its coarse step is."""
    n = len(track.t)
    top = len(track.airborne) - 1
    up = [bool(track.airborne[min(i // track.per_coarse, top)]) for i in range(n)]
    out: list[tuple[int, int]] = []
    for i, a in enumerate(up):
        if a and (i == 0 or not up[i - 1]):
            out.append((i, i))
        elif a:
            out[-1] = (out[-1][0], i)
    return out


def planned_mission(plan: GeoPlan, track: Track) -> PlannedMission:
    """The items of the module docstring and their planned times."""
    uav = plan.mission.uavs.get(track.uav)
    if uav is None:
        raise ExportError(f"UAV {track.uav!r} of the solution is not in its mission")
    steps = approach_steps(uav, plan.solution.time_grid.dt_fine)
    obs = obstacles(plan.zones)
    items: list[Item] = []
    times: list[float | None] = []
    for first, last in flights(track):
        _flight(track, uav, steps, obs, first, last, items, times)
    return PlannedMission(items, times)


def _flight(
    track: Track,
    uav: UavParams,
    steps: int,
    obs: list[Obstacle],
    first: int,
    last: int,
    items: list[Item],
    times: list[float | None],
) -> None:
    """Append one flight's items (fine points ``first``..``last`` airborne)."""
    n = len(track.t)
    ground = first - 1 if first > 0 else None
    touchdown = last + 1 if last + 1 < n else None
    approach = max(first, touchdown - steps) if touchdown is not None else None
    points = [
        i
        for i in range(first, last + 1)
        if i % track.per_coarse == 0 and (approach is None or i < approach)
    ]
    if approach is not None:
        points.append(approach)
    elif not points or points[-1] != last:
        points.append(last)

    def position(i: int) -> tuple[float, float, float]:
        return track.x[i], track.y[i], track.z[i]

    def radius_km(a: int, b: int) -> float:
        return turn_radius_m(_leg(track, uav, a, b)[0], uav.max_bank) / 1000.0

    def loiter_clear(a: int, b: int) -> bool:
        gap = _leg(track, uav, a, b)[1]
        if gap < MIN_LOITER_S:
            return True
        wait = (track.t[b] - gap / 3600.0, track.t[b])
        return circle_clear(obs, position(b), *wait, radius_km(a, b))

    points = refine(
        points,
        ground,
        position,
        lambda i: track.t[i],
        lambda a, b: not loiter_clear(a, b),
        radius_km,
        obs,
    )

    def nav(command: int, i: int, params: tuple[float, float, float, float] = (0, 0, 0, 0)) -> None:
        items.append(Item(command, params, track.lat[i], track.lon[i], track.alt_m[i]))
        times.append(track.t[i])

    speed: float | None = None

    def set_speed(v: float) -> None:
        nonlocal speed
        if speed is None or abs(v - speed) > SPEED_STEP:
            items.append(Item(MAV_CMD_DO_CHANGE_SPEED, (0, v, -1, 0), 0, 0, 0, MAV_FRAME_MISSION))
            times.append(None)
            speed = v

    prev = ground
    if ground is not None:
        alt = track.alt_m[ground] + uav.takeoff_altitude * 1000.0
        items.append(
            Item(
                MAV_CMD_NAV_TAKEOFF,
                (takeoff_pitch(uav), 0, 0, 0),
                track.lat[ground],
                track.lon[ground],
                alt,
            )
        )
        times.append(track.t[ground])
    for i in points:
        # prev None: the flight starts airborne, here, without a take-off
        set_speed(_leg(track, uav, i if prev is None else prev, i)[0])
        assert speed is not None
        gap = 0.0 if prev is None else _early(track, prev, i, speed)
        # a wait that would circle into a zone is left out: the check reports the early arrival
        loiter = prev is not None and gap >= MIN_LOITER_S and loiter_clear(prev, i)
        if loiter:
            radius = math.ceil(turn_radius_m(speed, uav.max_bank))
            nav(MAV_CMD_NAV_LOITER_TIME, i, (float(round(gap)), 0, radius, 0))
        if i == approach:  # at the approach point: the nearest sequence is the one flown
            land_start = (track.lat[i], track.lon[i], track.alt_m[i])
            items.append(Item(MAV_CMD_DO_LAND_START, (0, 0, 0, 0), *land_start))
            times.append(None)
            nav(MAV_CMD_NAV_WAYPOINT, i)
        elif not loiter:
            nav(MAV_CMD_NAV_WAYPOINT, i)
        prev = i
    if touchdown is not None:
        nav(MAV_CMD_NAV_LAND, touchdown)
    elif speed is not None:
        radius = math.ceil(turn_radius_m(speed, uav.max_bank))
        nav(MAV_CMD_NAV_LOITER_UNLIM, points[-1], (0, 0, radius, 0))


def _leg(track: Track, uav: UavParams, a: int, b: int) -> tuple[float, float]:
    """The set airspeed (m/s) of the leg from fine point ``a`` to ``b`` and how early (s) the
    aircraft at that airspeed would arrive: the wait a loiter fills."""
    speed = _airspeed(track, uav, a, b)
    return speed, _early(track, a, b, speed)


def _early(track: Track, a: int, b: int, speed: float) -> float:
    """How early (s) an aircraft flying ``speed`` m/s from fine point ``a`` arrives at ``b``."""
    chord = 1000.0 * math.hypot(track.x[b] - track.x[a], track.y[b] - track.y[a])
    return (track.t[b] - track.t[a]) * 3600.0 - chord / speed


def _airspeed(track: Track, uav: UavParams, a: int, b: int) -> float:
    """The set airspeed (m/s) of the leg from fine point ``a`` to ``b``: the model's mean band
    speed over the leg. The model moves a fine step by the mean of the velocities at its two
    ends, and the end of a coarse step already flies the next step's band, so each fine step
    counts the mean of its two ends' band speeds; a grounded end (the take-off point, speed 0)
    counts at the leg's airborne speed."""
    kmh = track.airspeed[a : b + 1]
    flying = [s for s in kmh if s > 0] or [uav.min_speed]
    filled = [s if s > 0 else sum(flying) / len(flying) for s in kmh]
    if len(filled) == 1:
        return round(filled[0] / 3.6, 2)
    steps = [(p + q) / 2 for p, q in itertools.pairwise(filled)]
    return round(sum(steps) / len(steps) / 3.6, 2)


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
    uav = plan.mission.uavs[track.uav]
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
            "items": _qgc_items(items, uav),
        },
        "geoFence": {"version": 2, "circles": [], "polygons": fence},
        "rallyPoints": {"version": 2, "points": []},
    }
    return json.dumps(document, indent=1, allow_nan=False) + "\n"


def _qgc_items(items: list[Item], uav: UavParams) -> list[dict[str, Any]]:
    """The ``.plan`` items: every landing sequence (``DO_LAND_START``, approach waypoint,
    ``NAV_LAND``) as one fixed-wing landing pattern, the rest as simple items; ``doJumpId``
    counts the items the pattern expands to, so it stays the item's sequence number."""
    out: list[dict[str, Any]] = []
    speed: float | None = None
    n = 0
    while n < len(items):
        item = items[n]
        if item.command == MAV_CMD_DO_CHANGE_SPEED:
            speed = item.params[1]
        landing = [i.command for i in items[n : n + 3]] == [
            MAV_CMD_DO_LAND_START,
            MAV_CMD_NAV_WAYPOINT,
            MAV_CMD_NAV_LAND,
        ]
        if landing:
            out.append(_qgc_landing(items[n + 1], items[n + 2], speed or uav.min_speed / 3.6, uav))
            n += 3
        else:
            out.append(_qgc_item(item, n + 1))
            n += 1
    return out


def _qgc_landing(approach: Item, land: Item, speed: float, uav: UavParams) -> dict[str, Any]:
    """QGroundControl's fixed-wing landing pattern (``fwLandingPattern``, version 2) without a
    loiter: QGroundControl derives the landing heading, distance and glide slope from the two
    points and writes ``DO_LAND_START``, a waypoint at the approach point and ``NAV_LAND``."""
    return {
        "type": "ComplexItem",
        "complexItemType": "fwLandingPattern",
        "version": 2,
        "landingApproachCoordinate": [
            round(approach.lat, 8),
            round(approach.lon, 8),
            round(approach.alt, 3),
        ],
        "landCoordinate": [round(land.lat, 8), round(land.lon, 8), round(land.alt, 3)],
        "loiterRadius": math.ceil(turn_radius_m(speed, uav.max_bank)),
        "loiterClockwise": True,
        "useLoiterToAlt": False,
        "altitudesAreRelative": False,
        "valueSetIsDistance": False,
        "stopTakingPhotos": False,
        "stopVideoPhotos": False,
    }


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
        f"{fmt}: a waypoint (or a loiter that keeps the plan's time) per coarse step at the "
        "planned airspeed, take-off at home, landing on the model's final approach; the "
        "fine-step trajectory, the time windows and the visit times are not part of the format"
    ]
    if fmt == "qgc" and any(z.exclusion for z in plan.zones):
        out.append(
            "qgc: geofence polygons have no floor or ceiling: every airspace is fenced at all "
            "altitudes"
        )
    if fmt == "wpl" and plan.zones:
        out.append("wpl: the format holds no geofence; the airspaces are not in the file")
    return out
