"""Semantic checks of the core sections (after the schema has accepted the file)."""

from __future__ import annotations

import math
from collections.abc import Sequence

from uavdsl.plugin import (
    LoadedMission,
    LocalFrame,
    Problem,
    YamlPath,
    directions_for,
    error,
    warning,
)
from uavdsl_plugins.core.reach import horizontal_distance


def check_core(mission: LoadedMission) -> list[Problem]:
    spec, grid = mission.spec, mission.grid
    out: list[Problem] = []
    out += _unique([u.id for u in spec.uavs], "uavs", "UAV")
    out += _unique([w.id for w in spec.waypoints], "waypoints", "waypoint")
    lo, hi = spec.area.min, spec.area.max
    area = _area_text(mission)

    def inside(p: Sequence[float], path: YamlPath, what: str) -> bool:
        if all(lo[i] - 1e-9 <= p[i] <= hi[i] + 1e-9 for i in range(3)):
            return True
        out.append(error(path, f"{what} {_point_text(mission, p)} lies outside the area {area}"))
        return False

    for idx, u in enumerate(spec.uavs):
        params = mission.uavs.get(u.id)
        for key in ("start", "end", "ground_station"):
            p = getattr(u, key)
            if p is not None:
                inside(p, ("uavs", idx, key), key.replace("_", " "))
        if params is None:
            continue
        for key in ("start", "end") if u.end is not None else ("start",):
            z = getattr(params, key)[2]
            if 0 < z < params.min_altitude or z > params.max_altitude:
                out.append(
                    error(
                        ("uavs", idx, key),
                        f"altitude {z:g} km: a UAV is on the ground (0) or flies within "
                        f"[{params.min_altitude:g}, {params.max_altitude:g}] km",
                    )
                )
        factor = math.cos(math.pi / spec.linearization.directions)
        if params.min_speed / factor > params.max_speed:
            out.append(
                error(
                    ("linearization", "directions"),
                    f"with {spec.linearization.directions} directions the speed polygon cannot "
                    f"keep UAV {u.id}'s true speed in [{params.min_speed:g}, "
                    f"{params.max_speed:g}] km/h; use at least "
                    f"{directions_for(params.min_speed, params.max_speed)} directions",
                )
            )
        reach = params.max_acceleration * grid.dt_fine
        slowest = min(
            min(max(s, params.min_speed / factor), params.max_speed) for s in params.throttle_speeds
        )  # the radius of the slowest band's speed polygon (boundary_radius)
        if u.start[2] == 0 and reach < slowest * 0.999:
            out.append(
                warning(
                    ("uavs", idx),
                    f"UAV {u.id} cannot reach its slowest band speed {slowest:.4g} km/h in one "
                    f"fine step (ā·Δt_f = {reach:.1f} km/h) and will never take off; use fewer "
                    "fine steps, a larger dt, or the flight_dynamics plugin",
                )
            )
        trip = horizontal_distance(params.start, params.end)
        if trip > params.max_speed * grid.horizon:
            out.append(
                error(
                    ("uavs", idx, "end"),
                    f"end is {trip:.1f} km from the start, more than {params.max_speed:g} km/h can "
                    f"cover in the horizon of {grid.horizon:g} h",
                )
            )

    uav_ids = {u.id for u in spec.uavs}
    type_names = {u.type for u in spec.uavs}
    fleet_known = uav_ids <= set(mission.uavs)  # reachability needs every UAV's parameters
    for idx, w in enumerate(spec.waypoints):
        in_area = inside(w.position, ("waypoints", idx, "position"), "position")
        if isinstance(w.radius, dict):
            for key in w.radius:
                if key not in uav_ids and key not in type_names:
                    message = f"{key!r} is neither a UAV id nor a type in use"
                    out.append(error(("waypoints", idx, "radius", key), message))
        if w.window is not None:
            opens, closes = w.window
            where = ("waypoints", idx, "window")
            if opens < -1e-9 or closes > grid.horizon + 1e-9:
                message = (
                    f"window [{opens:g}, {closes:g}] h leaves the horizon [0, {grid.horizon:g}] h"
                )
                out.append(error(where, message))
                continue
            if not grid.coarse_in_window(opens, closes):
                message = (
                    f"window [{opens:g}, {closes:g}] h holds no coarse step (one every "
                    f"{grid.dt:g} h): the waypoint can never be visited"
                )
                out.append(warning(where, message))
                continue
        if in_area and fleet_known and not _reachable(mission, idx):
            out.append(
                warning(
                    ("waypoints", idx),
                    f"waypoint {w.id} cannot be reached by any UAV within its window, even at "
                    "maximum airspeed in calm air"
                    + (" (a tailwind may still make it)" if "wind" in mission.active else ""),
                )
            )
    return out


def _unique(ids: list[str], section: str, what: str) -> list[Problem]:
    seen: dict[str, int] = {}
    out = []
    for i, name in enumerate(ids):
        if name in seen:
            message = f"{what} id {name!r} is already used by {section}[{seen[name]}]"
            out.append(error((section, i, "id"), message))
        else:
            seen[name] = i
    return out


def _vec(p: Sequence[float]) -> str:
    return "[" + ", ".join(f"{x:g}" for x in p) + "]"


def _frame(mission: LoadedMission) -> LocalFrame | None:
    origin = mission.spec.origin
    return None if origin is None else LocalFrame.of(origin)


def _point_text(mission: LoadedMission, p: Sequence[float]) -> str:
    """A position as the mission speaks: latitude, longitude and altitude AMSL with an
    origin, ``[x, y, z]`` km without."""
    frame = _frame(mission)
    return _vec(p) if frame is None else frame.describe_point((p[0], p[1], p[2]))


def _area_text(mission: LoadedMission) -> str:
    """The area in the mission's terms, and where it comes from: its line in the file, or
    that it was derived from the positions."""
    lo, hi = mission.spec.area.min, mission.spec.area.max
    frame = _frame(mission)
    box = f"{_vec(lo)}–{_vec(hi)}" if frame is None else frame.describe_box(lo, hi)
    if mission.area_derived:
        return f"{box} (derived from the positions)"
    if ("area",) in mission.source.marks:
        return f"{box} (area: line {mission.source.marks[('area',)][0]})"
    return box


def _reachable(mission: LoadedMission, w_index: int) -> bool:
    """Some UAV, flying straight at v̄ from its start and back to its end, gets within δ in time."""
    from uavdsl_plugins.core.plugin import sensor_radius

    grid = mission.grid
    w = mission.spec.waypoints[w_index]
    opens, closes = w.window or (0.0, grid.horizon)
    for u in mission.uavs.values():
        delta = sensor_radius(mission, w_index, u)
        dz = max(0.0, w.position[2] - u.max_altitude)  # altitudes 0 and [h_min, h_max] are open
        if dz > delta:
            continue
        flat = math.sqrt(max(delta**2 - dz**2, 0.0))
        go = max(0.0, horizontal_distance(u.start, w.position) - flat)
        back = max(0.0, horizontal_distance(w.position, u.end) - flat)
        earliest, latest = (
            go / u.max_speed,
            grid.horizon - back / u.max_speed,
        )  # there by, back from
        if grid.coarse_in_window(max(opens, earliest), min(closes, latest)):
            return True
    return False
