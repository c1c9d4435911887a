"""What a fixed-wing autopilot makes of an exported mission: the items flown with simple kinematics.

:func:`check` is a pure function of the mission items (:class:`~uavdsl.exports.mavlink.Item`, as
:func:`~uavdsl.exports.mavlink.planned_mission` writes them into ``.plan`` and ``.waypoints``,
or as a reader gets them back), the plan's time at each navigation item, the UAV's type
(:class:`~uavdsl.mission.fleet.UavParams`) and the mission's number of speed-polygon directions
``K``. It flies the items in still air, leg by leg (from one navigation item to the next, within
a flight: ``NAV_TAKEOFF`` … ``NAV_LAND``), at the airspeed ``v`` of the last
``DO_CHANGE_SPEED`` before the leg, and returns a :class:`Finding` for every criterion that
fails, with the item's sequence number (1: the first item after home, as in ``.waypoints`` and
the ``.plan``'s ``doJumpId``) and its margin. :func:`measure` returns every margin.

Distances are geodesic (WGS84). A leg's run ``D`` is its horizontal chord plus ``v·t`` of a
``NAV_LOITER_TIME`` of ``t`` seconds at its end (the aircraft arrives early and circles there).

(a) **Path angles**: a leg climbing or descending ``Δh`` needs ``atan(|Δh|/D)``, at most
    ``atan(r/v)`` for the type's ``max_climb_rate`` or ``max_descent_rate`` ``r`` (what the core
    model bounds, and what the autopilot is tuned with: ArduPlane's ``TECS_CLMB_MAX`` /
    ``TECS_SINK_MAX``, PX4's ``FW_T_CLMB_MAX`` / ``FW_T_SINK_MAX``). The **take-off** leg climbs
    from the ground at home (``NAV_TAKEOFF``'s altitude less ``takeoff_altitude``) to the higher
    of its two items at ``initial_climb_rate``. The **final approach** (the leg into ``NAV_LAND``)
    descends no steeper than ``glide_slope`` and follows a ``DO_LAND_START``.
(b) **Turns** at ``R = v²/(g·tan(max_bank))`` (``v`` the faster leg): a heading change ``α``
    is an arc ``R·α``, which must fit in half of each adjacent leg (the other halves are the
    neighbours' turns) plus the distance loitered there. A turn sharper than a fly-by can take
    is flown over the item and back in that room, up to ``2R`` off the line. Every
    ``NAV_LOITER_*`` radius is at least ``R``.
(c) **Timing**: a leg takes ``T = chord/v + t``; the plan gives it ``Δτ``. The model lets the
    true speed of a band of speed ``θ`` reach ``θ/cos(π/K)`` (the slowest band's polygon radius is
    ``v̲/cos(π/K)``, :func:`~uavdsl.linear.norms.boundary_radius`), so at ``v = θ`` an aircraft
    may arrive up to that factor late without any error of the export: ``T ≤ Δτ/cos(π/K)``. It
    must not arrive early (``T ≥ Δτ``: the loiters fill the plan's waits), except on the final
    approach, which ends by touching down.

Tolerances (:data:`ANGLE_TOL_DEG`, :data:`DIST_TOL_M`, :data:`TIME_TOL_S`) cover the rounding of
the files: whole loiter seconds, centimetres per second, millimetres. The model is simple on
purpose (no wind, no acceleration, straight legs joined by arcs): it finds items an autopilot
cannot fly at the planned times, not how it would fly them instead.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache
from typing import TYPE_CHECKING, Any

from uavdsl.exports.mavlink import (
    MAV_CMD_DO_CHANGE_SPEED,
    MAV_CMD_DO_LAND_START,
    MAV_CMD_NAV_LAND,
    MAV_CMD_NAV_LOITER_TIME,
    MAV_CMD_NAV_LOITER_TURNS,
    MAV_CMD_NAV_LOITER_UNLIM,
    MAV_CMD_NAV_TAKEOFF,
    Item,
    planned_mission,
    turn_radius_m,
)
from uavdsl.mission.fleet import UavParams

if TYPE_CHECKING:
    from uavdsl.exports.plan import GeoPlan, Track

#: Tolerance of the angle criteria (degrees).
ANGLE_TOL_DEG = 0.1
#: Tolerance of the turn and loiter-radius criteria (m).
DIST_TOL_M = 1.0
#: Tolerance of the timing criteria (s).
TIME_TOL_S = 2.0
#: Items closer than this (m) are one point for the turns.
SAME_POINT_M = 1.0

CLIMB = "climb"
DESCENT = "descent"
TAKEOFF_CLIMB = "take-off climb"
GLIDE_SLOPE = "glide slope"
LAND_START = "land start"
TURN = "turn"
LOITER_RADIUS = "loiter radius"
EARLY = "early"
LATE = "late"
#: Every criterion, in the order of the module docstring.
CRITERIA = (
    CLIMB,
    DESCENT,
    TAKEOFF_CLIMB,
    GLIDE_SLOPE,
    LAND_START,
    TURN,
    LOITER_RADIUS,
    EARLY,
    LATE,
)
_LOITERS = (MAV_CMD_NAV_LOITER_UNLIM, MAV_CMD_NAV_LOITER_TURNS, MAV_CMD_NAV_LOITER_TIME)


@dataclass(frozen=True)
class Finding:
    """One criterion at one item: its margin (``>= 0`` passes) and what was measured."""

    item: int
    """Sequence number of the item (1: the first after home)."""
    criterion: str
    margin: float
    unit: str
    detail: str

    @property
    def ok(self) -> bool:
        return self.margin >= 0

    def __str__(self) -> str:
        margin = f"{self.margin:+.2f} {self.unit}".rstrip()
        return f"item {self.item}: {self.criterion}: {self.detail} (margin {margin})"


@dataclass(frozen=True)
class _Leg:
    a: int
    b: int
    """Indices (0-based) of the leg's two navigation items."""
    v: float
    """Set airspeed (m/s)."""
    chord: float
    """Horizontal chord (m)."""
    course: tuple[float, float]
    """Azimuth (degrees) leaving ``a`` and arriving at ``b``."""
    loiter: float
    """Seconds of ``NAV_LOITER_TIME`` at ``b``."""

    @property
    def run(self) -> float:
        """Horizontal distance flown on the leg (m): chord plus loiter."""
        return self.chord + self.v * self.loiter


def check(
    items: Sequence[Item], times: Sequence[float | None], uav: UavParams, *, directions: int
) -> list[Finding]:
    """The criteria of the module docstring that ``items`` fail (``times``: hours since the
    mission start at which the plan leaves each navigation item, ``None`` for DO commands)."""
    return [f for f in measure(items, times, uav, directions=directions) if not f.ok]


def measure(
    items: Sequence[Item], times: Sequence[float | None], uav: UavParams, *, directions: int
) -> list[Finding]:
    """Every criterion of the module docstring at every item it applies to, passed or not."""
    if len(times) != len(items):
        raise ValueError(f"{len(items)} items but {len(times)} times")
    out: list[Finding] = []
    for legs in _flights(items, uav):
        for leg in legs:
            out += _vertical(items, leg, uav)
            out += _timing(items, times, leg, directions)
        out += _land_start(items, legs)
        out += _turns(items, legs, uav)
    out += _loiter_radii(items, uav)
    return out


def worst(findings: Sequence[Finding]) -> dict[str, Finding]:
    """The smallest margin of each criterion measured, in :data:`CRITERIA` order."""
    out: dict[str, Finding] = {}
    for f in findings:
        if f.criterion not in out or f.margin < out[f.criterion].margin:
            out[f.criterion] = f
    return {c: out[c] for c in CRITERIA if c in out}


def track_findings(plan: GeoPlan, track: Track) -> list[Finding]:
    """:func:`check` of the mission exported for ``track`` (empty when it never takes off)."""
    return [f for f in track_margins(plan, track) if not f.ok]


def track_margins(plan: GeoPlan, track: Track) -> list[Finding]:
    """:func:`measure` of the mission exported for ``track``."""
    mission = planned_mission(plan, track)
    return measure(
        mission.items,
        mission.times,
        plan.mission.uavs[track.uav],
        directions=plan.mission.spec.linearization.directions,
    )


@cache
def _geod() -> Any:
    from pyproj import Geod

    return Geod(ellps="WGS84")


def _inverse(a: Item, b: Item) -> tuple[float, float, float]:
    """Azimuth leaving ``a``, azimuth arriving at ``b`` (degrees) and distance (m)."""
    fwd, back, dist = _geod().inv(a.lon, a.lat, b.lon, b.lat)
    return float(fwd), (float(back) + 180.0) % 360.0, float(dist)


def _flights(items: Sequence[Item], uav: UavParams) -> list[list[_Leg]]:
    """The legs of every flight: a ``NAV_LAND`` ends one (the aircraft is on the ground until
    the next ``NAV_TAKEOFF``)."""
    speed = uav.min_speed / 3.6
    flights: list[list[_Leg]] = [[]]
    prev: int | None = None
    for n, item in enumerate(items):
        if item.command == MAV_CMD_DO_CHANGE_SPEED:
            speed = item.params[1]
        if not item.is_nav:
            continue
        if item.command == MAV_CMD_NAV_TAKEOFF and flights[-1]:
            flights.append([])
        if prev is not None and items[prev].command != MAV_CMD_NAV_LAND:
            fwd, arrive, dist = _inverse(items[prev], item)
            loiter = item.params[0] if item.command == MAV_CMD_NAV_LOITER_TIME else 0.0
            flights[-1].append(_Leg(prev, n, speed, dist, (fwd, arrive), loiter))
        prev = n
    return [legs for legs in flights if legs]


def _angle(rise: float, run: float) -> float:
    return math.degrees(math.atan2(rise, run))


def _vertical(items: Sequence[Item], leg: _Leg, uav: UavParams) -> list[Finding]:
    a, b = items[leg.a], items[leg.b]
    v_kmh = leg.v * 3.6
    if a.command == MAV_CMD_NAV_TAKEOFF:
        rise = max(a.alt, b.alt) - (a.alt - uav.takeoff_altitude * 1000.0)
        need, limit = _angle(rise, leg.run), _angle(uav.initial_climb_rate, v_kmh)
        criterion, what = TAKEOFF_CLIMB, f"climbs {rise:.0f} m from the ground at home"
        rate = uav.initial_climb_rate
    elif b.command == MAV_CMD_NAV_LAND:
        rise = a.alt - b.alt
        need, limit = _angle(rise, leg.run), uav.glide_slope
        detail = (
            f"final approach descends {rise:.0f} m in {leg.run:.0f} m from item {leg.a + 1}: "
            f"{need:.2f}° against the glide slope {uav.glide_slope:g}°"
        )
        return [Finding(leg.b + 1, GLIDE_SLOPE, limit + ANGLE_TOL_DEG - need, "deg", detail)]
    else:
        rise = b.alt - a.alt
        if abs(rise) < 1e-6:
            return []
        rate = uav.max_climb_rate if rise > 0 else uav.max_descent_rate
        need, limit = _angle(abs(rise), leg.run), _angle(rate, v_kmh)
        criterion = CLIMB if rise > 0 else DESCENT
        what = f"{'climbs' if rise > 0 else 'descends'} {abs(rise):.0f} m"
    detail = (
        f"{what} in {leg.run:.0f} m from item {leg.a + 1}: {need:.2f}° against {limit:.2f}° "
        f"at {rate / 3.6:.3g} m/s and {leg.v:g} m/s"
    )
    return [Finding(leg.b + 1, criterion, limit + ANGLE_TOL_DEG - need, "deg", detail)]


def _land_start(items: Sequence[Item], legs: Sequence[_Leg]) -> list[Finding]:
    """A final approach follows a ``DO_LAND_START`` after the flight's previous navigation item
    (ArduPlane and PX4 jump there to land, e.g. on RTL)."""
    out: list[Finding] = []
    for k, leg in enumerate(legs):
        if items[leg.b].command != MAV_CMD_NAV_LAND:
            continue
        start = legs[k - 1].a if k > 0 else leg.a
        marked = any(i.command == MAV_CMD_DO_LAND_START for i in items[start : leg.a])
        detail = f"DO_LAND_START {'before' if marked else 'missing before'} item {leg.a + 1}"
        out.append(Finding(leg.b + 1, LAND_START, 0.0 if marked else -1.0, "", detail))
    return out


def _turns(items: Sequence[Item], legs: Sequence[_Leg], uav: UavParams) -> list[Finding]:
    """Criterion (b) wherever two legs of non-zero length meet (legs shorter than
    :data:`SAME_POINT_M` join their ends into one point, loiters added up)."""
    # A point: (item index, metres loitered there); a step: a leg of non-zero length.
    points: list[tuple[int, float]] = [(legs[0].a, 0.0)] if legs else []
    steps: list[_Leg] = []
    for leg in legs:
        n, loitered = points[-1]
        if leg.chord < SAME_POINT_M:
            points[-1] = (n, loitered + leg.v * leg.loiter)
            continue
        steps.append(leg)
        points.append((leg.b, leg.v * leg.loiter))
    out: list[Finding] = []
    for k in range(1, len(points) - 1):
        n, loitered = points[k]
        before, after = steps[k - 1], steps[k]
        alpha = abs((after.course[0] - before.course[1] + 180.0) % 360.0 - 180.0)
        v = max(before.v, after.v)
        radius = turn_radius_m(v, uav.max_bank)
        arc = radius * math.radians(alpha)
        room = (before.chord + after.chord) / 2 + loitered
        loiter = " and the loiter" if loitered else ""
        how = f"an arc of {arc:.0f} m, the half legs{loiter} give {room:.0f} m"
        detail = f"turns {alpha:.0f}° on a {radius:.0f} m radius at {v:g} m/s: {how}"
        out.append(Finding(n + 1, TURN, room + DIST_TOL_M - arc, "m", detail))
    return out


def _loiter_radii(items: Sequence[Item], uav: UavParams) -> list[Finding]:
    out: list[Finding] = []
    speed = uav.min_speed / 3.6
    for n, item in enumerate(items):
        if item.command == MAV_CMD_DO_CHANGE_SPEED:
            speed = item.params[1]
        if item.command not in _LOITERS:
            continue
        radius = turn_radius_m(speed, uav.max_bank)
        got = abs(item.params[2])  # param3 of every loiter; negative: counter-clockwise
        detail = (
            f"loiter radius {got:.0f} m against the turn radius {radius:.0f} m at {speed:g} m/s"
        )
        out.append(Finding(n + 1, LOITER_RADIUS, got + DIST_TOL_M - radius, "m", detail))
    return out


def _timing(
    items: Sequence[Item], times: Sequence[float | None], leg: _Leg, directions: int
) -> list[Finding]:
    ta, tb = times[leg.a], times[leg.b]
    if ta is None or tb is None:
        raise ValueError(f"navigation items {leg.a + 1} and {leg.b + 1} need planned times")
    planned = (tb - ta) * 3600.0
    flown = leg.chord / leg.v + leg.loiter
    slack = 1.0 / math.cos(math.pi / directions)
    loiter = f" + {leg.loiter:g} s loiter" if leg.loiter else ""
    detail = (
        f"from item {leg.a + 1}: {leg.chord:.0f} m at {leg.v:g} m/s{loiter} take {flown:.1f} s, "
        f"planned {planned:.1f} s"
    )
    out = [Finding(leg.b + 1, LATE, planned * slack + TIME_TOL_S - flown, "s", detail)]
    if items[leg.b].command != MAV_CMD_NAV_LAND:
        out.append(Finding(leg.b + 1, EARLY, flown - planned + TIME_TOL_S, "s", detail))
    return out
