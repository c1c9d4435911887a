"""A solved plan in geographic terms: what every export format writes.

:func:`geo_plan` reads a :class:`~uavdsl.results.solution.Solution`, loads the mission embedded
in it again (so the exports use what was solved, not what the file says today) and converts
every track, waypoint and zone back to WGS84 with the mission's :class:`LocalFrame`. A mission
without ``origin`` gets no geodetic coordinates (``frame is None``); formats that need them
refuse it with :class:`ExportError`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from datetime import datetime, timedelta
from typing import TYPE_CHECKING, Any

from uavdsl.contract.plugin import call
from uavdsl.mission.geo import LocalFrame
from uavdsl.mission.model import CoreMission
from uavdsl.mission.zones import MapZone

if TYPE_CHECKING:
    from uavdsl.contract.registry import Registry
    from uavdsl.mission.loaded import LoadedMission
    from uavdsl.results.solution import Solution, UavTrajectory


class ExportError(Exception):
    """A plan cannot be written in the asked format (exit 2 with this message)."""


@dataclass(frozen=True)
class Track:
    """One UAV's flight on the fine grid; geodetic columns are empty without an origin."""

    uav: str
    type: str
    t: list[float]
    """Hours since the mission start."""
    x: list[float]
    y: list[float]
    z: list[float]
    """Local position (km); ``z`` above the origin's altitude."""
    lat: list[float]
    lon: list[float]
    alt_m: list[float]
    """WGS84 latitude, longitude (degrees) and altitude above mean sea level (m)."""
    airspeed: list[float]
    """Planned airspeed ``θ`` of the band flown (km/h)."""
    ground_speed: list[float]
    """True ground speed over the fine step that starts here (km/h; 0 at the end)."""
    fuel: list[float]
    """Remaining fuel (kg)."""
    fuel_capacity: float
    airborne: list[int]
    """Per coarse step."""
    bands: list[tuple[str, str] | None]
    """``(altitude band, throttle band)`` per coarse step, ``None`` on the ground."""
    visits: list[dict[str, Any]]
    """``{waypoint, step, time, distance}`` in time order."""
    per_coarse: int
    """Fine points per coarse step, ``n_f + 1``."""

    def coarse(self, k: int) -> int:
        """Index of coarse step ``k`` in the fine series."""
        return k * self.per_coarse


@dataclass(frozen=True)
class WaypointInfo:
    id: str
    x: float
    y: float
    z: float
    lat: float | None
    lon: float | None
    alt_m: float | None
    score: float
    window: tuple[float, float]
    radius_km: dict[str, float]
    """Operational distance per UAV id."""
    visited_by: str | None
    visit_time: float | None


@dataclass(frozen=True)
class GeoPlan:
    """Everything an export writes, in local and (with an origin) geodetic coordinates."""

    mission: LoadedMission
    solution: Solution
    frame: LocalFrame | None
    start_time: datetime | None
    tracks: list[Track]
    waypoints: list[WaypointInfo]
    zones: list[MapZone]
    notes: list[str] = field(default_factory=list)
    """What an export could not hold, for the user (printed as warnings)."""

    @property
    def name(self) -> str:
        return self.solution.mission_name

    def need_frame(self, fmt: str) -> LocalFrame:
        """The frame, or a clear refusal for formats that only speak WGS84."""
        if self.frame is None:
            raise ExportError(
                f"--format {fmt} needs geographic coordinates: the mission has no `origin: "
                "{lat, lon, alt}` (add one and solve again, or export --format netcdf, which "
                "keeps the local km frame)"
            )
        return self.frame

    def when(self, hours: float) -> datetime:
        """The wall-clock time of ``hours`` after the start (``start_time``, else 1970-01-01
        UTC: formats that need a date get one, and the notes say it is not real)."""
        base = self.start_time or datetime(1970, 1, 1, tzinfo=_utc())
        return base + timedelta(seconds=round(hours * 3600.0, 3))  # no 06:02:59.999999

    def zone_ring(self, zone: MapZone) -> list[tuple[float, float]]:
        """A zone's footprint as closed ``(lat, lon)`` ring, counter-clockwise."""
        frame = self.need_frame("this format")
        lats, lons = frame.to_geodetic_many(
            [p[0] for p in zone.footprint], [p[1] for p in zone.footprint]
        )
        ring = list(zip(lats, lons, strict=True))
        return [*ring, ring[0]]

    def alt_msl_m(self, z_km: float) -> float:
        """Altitude above mean sea level (m) of a local ``z`` (km)."""
        base = self.frame.alt if self.frame is not None else 0.0
        return (z_km + base) * 1000.0


def _utc() -> Any:
    from datetime import UTC

    return UTC


def geo_plan(solution: Solution, registry: Registry | None = None) -> GeoPlan:
    """The plan of ``solution`` against the mission embedded in it, with the ``registry``'s
    plugins (default: the installed ones) contributing their zones."""
    from uavdsl.contract.resolved import plugins_of
    from uavdsl.loading.loader import EMBEDDED, load_mission_data

    mission = load_mission_data(solution.mission, EMBEDDED, registry)
    if not solution.uavs:
        raise ExportError(
            f"the solution holds no plan to export (status {solution.status}: "
            f"{solution.termination})"
        )
    spec: CoreMission = mission.spec
    frame = LocalFrame.of(spec.origin) if spec.origin is not None else None
    tracks = [_track(u, mission, frame, solution) for u in solution.uavs]
    visited = {v["waypoint"]: (t.uav, v["time"]) for t in tracks for v in t.visits}
    waypoints = []
    for i, w in enumerate(spec.waypoints):
        x, y, z = w.position
        lat, lon, alt = frame.to_geodetic(x, y, z) if frame else (None, None, None)
        window = w.window or (0.0, spec.time.steps * spec.time.dt)
        by, when = visited.get(w.id, (None, None))
        waypoints.append(
            WaypointInfo(
                w.id,
                x,
                y,
                z,
                lat,
                lon,
                None if alt is None else alt * 1000.0,
                w.score,
                (float(window[0]), float(window[1])),
                {uid: mission.sensor_radius(i, u) for uid, u in mission.uavs.items()},
                by,
                when,
            )
        )
    zones: list[MapZone] = []
    for plugin in plugins_of(mission):
        zones += call(plugin, "map_zones", mission, mission.configs[plugin.name])
    notes = [] if spec.start_time else ["no start_time: times count from 1970-01-01T00:00Z"]
    return GeoPlan(mission, solution, frame, spec.start_time, tracks, waypoints, zones, notes)


def _track(
    u: UavTrajectory, mission: LoadedMission, frame: LocalFrame | None, sol: Solution
) -> Track:
    per = sol.time_grid.fine_steps + 1
    dt_f = sol.time_grid.dt_fine
    n = len(u.t)
    ground = [
        math.dist((u.x[i], u.y[i], u.z[i]), (u.x[i + 1], u.y[i + 1], u.z[i + 1])) / dt_f
        for i in range(n - 1)
    ]
    lat: list[float] = []
    lon: list[float] = []
    alt: list[float] = []
    if frame is not None:
        lat, lon = frame.to_geodetic_many(u.x, u.y)
        alt = [(z + frame.alt) * 1000.0 for z in u.z]
    params = mission.uavs.get(u.id)
    return Track(
        u.id,
        u.type,
        list(u.t),
        list(u.x),
        list(u.y),
        list(u.z),
        lat,
        lon,
        alt,
        list(u.speed),
        [*ground, 0.0],
        list(u.fuel),
        params.fuel_capacity if params is not None else max(u.fuel, default=0.0),
        list(u.airborne),
        [(b.altitude, b.throttle) if b else None for b in u.band],
        [v.model_dump() for v in u.visits],
        per,
    )


#: One colour per UAV (matplotlib's ``tab10``), in fleet order, for every map and export.
UAV_COLOURS = (
    (31, 119, 180),
    (255, 127, 14),
    (44, 160, 44),
    (214, 39, 40),
    (148, 103, 189),
    (140, 86, 75),
    (227, 119, 194),
    (127, 127, 127),
    (188, 189, 34),
    (23, 190, 207),
)


def uav_colour(index: int) -> tuple[int, int, int]:
    """The RGB colour of the ``index``-th UAV of the fleet."""
    return UAV_COLOURS[index % len(UAV_COLOURS)]
