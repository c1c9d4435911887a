"""The core sections of the mission language (pydantic v2, strict and immutable).

Plain numbers are model units (km, h, kg, km/h, km/h², kg/h); strings such as ``"8 m/s"`` are
converted once when the file is loaded (:mod:`uavdsl.mission.units`). Plugin sections are added
to :class:`CoreMission` by :func:`uavdsl.loading.schema_model.mission_model` from the registry.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import (
    AwareDatetime,
    BeforeValidator,
    ConfigDict,
    Field,
    field_validator,
    model_validator,
)

from uavdsl.mission.altitude import Altitude, AltitudeField
from uavdsl.mission.base import (
    Acceleration,
    Angle,
    Force,
    FuelFlow,
    FuelPerClimb,
    Hours,
    Km,
    Mass,
    Seconds,
    Section,
    Speed,
)
from uavdsl.mission.geo import GeoBox, Origin, box
from uavdsl.mission.points import Vec3
from uavdsl.mission.units import LIMITS, MemorySize

Identifier = Annotated[str, Field(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.\-]+$")]

#: Largest waypoint score ``S_w``.
MAX_SCORE = 1e6
#: Range of the objective weights ``M``: dividing by less than 1e-6 or more than 1e12 turns a
#: subordinate term into one that swamps the scores or into noise below HiGHS's tolerances.
WEIGHT_RANGE = (1e-6, 1e12)


class TimeSpec(Section):
    """The two-level time grid of Sect. 2."""

    steps: int = Field(ge=1, le=2000)
    """Number of coarse time steps ``T`` (binary decisions happen on these)."""
    dt: Hours = Field(gt=0)
    """Length ``Δt`` of one coarse step (hours, or a string such as ``"6 min"``)."""
    fine_steps: int = Field(default=0, ge=0, le=50)
    """Number ``n_f`` of fine steps between two coarse steps (continuous dynamics only)."""

    @model_validator(mode="after")
    def _horizon(self) -> TimeSpec:
        longest = LIMITS["h"][1]  # each value is bounded, their product must be too
        if self.steps * self.dt > longest:
            raise ValueError(
                f"the horizon steps × dt = {self.steps * self.dt:.3g} h must be at most "
                f"{longest:.3g} h"
            )
        return self


class Area(Section):
    """The mission box; every position must lie inside it. ``{min, max}`` are corners in the
    local frame (km, ``z`` above the origin). In a mission with an ``origin`` it may be written
    ``{south, west, north, east, floor, ceiling}`` (degrees; altitudes above mean sea level
    unless they say ``AGL`` or ``above origin``): the smallest local box that holds that
    latitude/longitude box. Left out in a mission with an ``origin``, it is derived from the
    positions (docs/geography.md)."""

    min: Vec3
    """Lower corner ``[x, y, z]`` (km in the local frame)."""
    max: Vec3
    """Upper corner ``[x, y, z]`` (km in the local frame); ``z`` caps every UAV's altitude."""

    @model_validator(mode="after")
    def _ordered(self) -> Area:
        if any(lo >= hi for lo, hi in zip(self.min, self.max, strict=True)):
            raise ValueError("area.min must be below area.max in every coordinate")
        return self


class ThrottleBand(Section):
    """A throttle band ``j ∈ V_u``: the UAV flies at its velocity ``θ_{u,j}``."""

    name: Identifier
    """Band name, e.g. ``loiter``, ``cruise``, ``military``."""
    speed: Speed = Field(gt=0)
    """Velocity ``θ_{u,j}`` flown in this band (km/h)."""


class AltitudeBand(Section):
    """An altitude band ``i ∈ L_u`` from the previous ceiling (or ``min_altitude``) to ``ceiling``.

    Lists run over the type's throttle bands, in their order.
    """

    name: Identifier | None = None
    """Optional band name."""
    ceiling: Km = Field(gt=0)
    """Altitude limit ``H_{u,i}`` (km): top of the band."""
    fuel_flow: list[FuelFlow]
    """Fuel consumption ``η_{u,i,j}`` per throttle band (kg/h, or e.g. ``"2.08 kg/min"``)."""
    descent_rate: list[Speed] | None = None
    """Maximum descent rate ``v̄^{z,-}_{u,i,j}`` per throttle band (Tables 7–8)."""
    climb_rate: list[Speed] | None = None
    """Maximum climb rate ``v̄^{z,+}_{u,i,j}`` per throttle band (default: initial_climb_rate)."""
    speed: list[Speed] | None = None
    """Velocity ``θ_{u,i,j}`` per throttle band where it differs from the band's ``speed``."""
    max_speed: Speed | None = None
    """Maximum velocity ``v̄_{u,i}`` in this band (default: the fastest ``θ_{u,i,j}``)."""

    @field_validator("fuel_flow", "descent_rate", "climb_rate", "speed")
    @classmethod
    def _non_negative(cls, v: list[float] | None) -> list[float] | None:
        if v is not None and any(x < 0 for x in v):
            raise ValueError("values must be >= 0")
        return v


class UavTypeSpec(Section):
    """A UAV type: technical data of Tables 6–8. With ``base``, only the fields that differ."""

    base: str | None = None
    """Built-in or user type to start from (e.g. ``heron-tp``); the fields below override it."""
    description: str | None = None
    """Free text."""
    min_speed: Speed | None = Field(default=None, gt=0)
    """Minimum (stall) velocity ``v̲_u``."""
    max_speed: Speed | None = Field(default=None, gt=0)
    """Maximum velocity ``v̄_u``."""
    max_acceleration: Acceleration | None = Field(default=None, gt=0)
    """Maximum horizontal acceleration ``ā_u`` (km/h²). Default: eq. (28) from ``static_thrust``."""
    static_thrust: Force | None = Field(default=None, gt=0)
    """Military static thrust at sea level ``F^N_u`` (kp = kgf), used by eq. (28)."""
    acceleration_mass: Literal["gross", "empty"] | None = None
    """Mass in eq. (28): ``gross`` = ``m_u + F_u`` (the paper's ā values) or ``empty`` = ``m_u``."""
    initial_climb_rate: Speed | None = Field(default=None, gt=0)
    """Maximum climb rate at take-off ``v̄^{z,+,0}_u``."""
    max_climb_rate: Speed | None = Field(default=None, gt=0)
    """Maximum climb rate ``v̄^{z,+}_u`` of the core model (default: ``initial_climb_rate``)."""
    max_descent_rate: Speed | None = Field(default=None, gt=0)
    """Maximum descent rate ``v̄^{z,-}_u`` of the core model (default: fastest band descent rate)."""
    fuel_capacity: Mass | None = Field(default=None, gt=0)
    """Maximum fuel ``F_u`` (kg)."""
    empty_mass: Mass | None = Field(default=None, gt=0)
    """Empty weight ``m_u`` including a small fuel reserve (kg)."""
    climb_fuel: FuelPerClimb | None = Field(default=None, ge=0)
    """Fuel surplus for climbing ``ξ_u`` in kg per km climbed; the paper's "0.2 kg/min" reads as
    ``"0.2 kg/min/(m/s)"`` (3.33 kg/km), since (2.20) multiplies it by the climb rate."""
    min_altitude: Km | None = Field(default=None, gt=0)
    """Minimum flight altitude ``h̲_u = H_{u,0}``: floor of the lowest altitude band."""
    sensor_radius: Km | None = Field(default=None, gt=0)
    """Default operational distance ``δ_{u,w}`` to a waypoint (3-D, km)."""
    takeoff_altitude: Km | None = Field(default=None, gt=0, le=3)
    """Height above the airfield to which the exported ``NAV_TAKEOFF`` climbs straight ahead
    before the first planned waypoint (ArduPlane ``TKOFF_ALT``; default 100 m)."""
    glide_slope: Angle | None = Field(default=None, gt=0, le=20)
    """Steepest path angle of the final approach (degrees, e.g. ``"4 deg"``; default 5°): the
    model's last fine steps before a landing descend no steeper, straight in (docs/model.md)."""
    approach_altitude: Km | None = Field(default=None, gt=0, le=5)
    """Height above the airfield at which the final approach on the glide slope begins; sets
    how many fine steps before a landing the glide-slope rows hold (default 300 m)."""
    max_bank: Angle | None = Field(default=None, gt=0, le=60)
    """Steepest bank angle the autopilot flies turns with (degrees; default 30°): the turn radius
    ``v²/(g tan φ)`` the exports are checked against."""
    throttle_bands: list[ThrottleBand] | None = Field(default=None, min_length=1)
    """Throttle bands ``V_u``, slowest first."""
    altitude_bands: list[AltitudeBand] | None = Field(default=None, min_length=1)
    """Altitude bands ``L_u``, lowest first; the top ceiling is the service ceiling ``h̄_u``."""


class UavSpec(Section):
    """One UAV of the fleet."""

    id: Identifier
    """Unique name, used in outputs and per-UAV parameters."""
    type: str
    """A built-in type (``heron-tp``, ``rq-5a-hunter``) or one defined under ``uav_types``."""
    start: Vec3
    """Start location ``R^0_u`` (km)."""
    end: Vec3 | None = None
    """End location ``R^T_u`` (default: ``start``)."""
    ground_station: Vec3 | None = None
    """Ground control station ``G_u`` (default: ``start``)."""
    overrides: UavTypeSpec | None = None
    """Per-UAV changes to the type's data (same fields as ``uav_types``, without ``base``)."""

    @field_validator("overrides")
    @classmethod
    def _no_base(cls, v: UavTypeSpec | None) -> UavTypeSpec | None:
        if v is not None and v.base is not None:
            raise ValueError("overrides cannot name a base; set the UAV's type instead")
        return v


class Waypoint(Section):
    """A scored waypoint with a time window (team orienteering with time windows)."""

    id: Identifier
    """Unique name."""
    position: Vec3
    """Location ``p_w`` (km)."""
    score: float = Field(default=1.0, gt=0, le=MAX_SCORE)
    """Score ``S_w`` gained when some UAV visits it (at most 1e6: only the ratios of the scores
    matter, and HiGHS loses the subordinate terms of (3) next to huge ones)."""
    window: tuple[Hours, Hours] | None = None
    """``[open, close]`` in hours; visits happen on coarse steps inside it (default: horizon)."""
    radius: Km | dict[str, Km] | None = None
    """Operational distance ``δ_{u,w}`` (3-D): one value, or per UAV id / type name. Default: the
    type's ``sensor_radius`` (Heron TP 10 km, RQ-5A Hunter 3 km). A visit counts anywhere in the
    ball of this radius about ``position``: slant range, not ground distance."""
    visit_altitude: tuple[AltitudeField, AltitudeField] | None = None
    """``[low, high]``: the altitude band a visit is flown in, on every fine point of the visit
    (e.g. ``["1500 m AGL", "2500 m AGL"]``: ``AGL`` above this waypoint's position; ``AMSL``
    above mean sea level, which needs an ``origin``; ``above origin`` the local ``z``; without a
    reference AMSL in a mission with an ``origin``, the local ``z`` without one). The band must
    lie within ``radius`` of the position. Default: any altitude within ``radius``."""
    dwell: Hours | None = Field(default=None, gt=0)
    """Minimum time in view (e.g. ``"4 min"``): the visiting UAV stays within ``radius`` (and
    ``visit_altitude``) on the fine points from the visit's coarse step on, at least this long
    (rounded up to whole fine steps). Default: one instant, the coarse step."""

    @field_validator("window")
    @classmethod
    def _ordered(cls, v: tuple[float, float] | None) -> tuple[float, float] | None:
        if v is not None and v[0] > v[1]:
            raise ValueError("window opens after it closes")
        return v

    @field_validator("visit_altitude")
    @classmethod
    def _band_ordered(cls, v: tuple[Altitude, Altitude] | None) -> tuple[Altitude, Altitude] | None:
        if v is not None and v[0].reference == v[1].reference and v[0].km >= v[1].km:
            raise ValueError("the band's low altitude must lie below its high one")
        return v


def _weight(default: float) -> Any:
    return Field(default=default, ge=WEIGHT_RANGE[0], le=WEIGHT_RANGE[1])


class ObjectiveWeights(Section):
    """Weights of the subordinate objective terms of (3)/(3'); defaults are the paper's Sect. 4.
    Each lies in [1e-6, 1e12]."""

    M_air: float = _weight(1.0e2)
    """Divides the airborne-time penalty."""
    M_fuel: float = _weight(1.0e1)
    """Divides the fuel term (fuel is normalised by ``F_u``, as in (3'))."""
    M_alt: float = _weight(1.0e3)
    """Divides the altitude reward."""
    M_vel: float = _weight(1.0e5)
    """Divides the speed penalty."""


class ModelLimits(Section):
    """The largest model ``validate``, ``build`` and ``solve`` accept, compared with an estimate
    made before building (:mod:`uavdsl.loading.size`); ``null`` switches a limit off."""

    rows: int | None = Field(default=None, ge=1)
    """Most constraint rows (default: no limit)."""
    columns: int | None = Field(default=None, ge=1)
    """Most variables (default: no limit)."""
    binaries: int | None = Field(default=None, ge=1)
    """Most binary variables (default: no limit)."""
    memory: MemorySize | None = 4.0
    """Most memory for building and solving (GB, or a string such as ``"16 GB"``)."""


class SolverOptions(Section):
    """HiGHS settings; the command-line flags win over these."""

    time_limit: Seconds | None = Field(default=None, gt=0)
    """Wall-clock limit (seconds, or e.g. ``"10 min"``); the best incumbent is kept."""
    gap: float = Field(default=1.0e-4, ge=0, lt=1)
    """Relative MIP gap at which the search stops (a fraction: ``0.01`` is 1 %; a gap of 1 would
    call any plan optimal)."""
    threads: int | None = Field(default=None, ge=1)
    """HiGHS threads; at most the CPU cores available on the machine that validates the
    mission. With ``options: {parallel: "on"}`` HiGHS ≥ 1.15 runs its tree search on that many
    workers (measured: no gain over one on the Sect. 4.1.1 family, docs/performance.md)."""
    seed: int = Field(default=0, ge=0, le=2**31 - 1)
    """Random seed (HiGHS's ``random_seed``)."""
    start: Literal["routes", "grounded", "none"] = "routes"
    """Starting solution handed to HiGHS: ``routes`` (a greedy route plan flown by the model
    with the visits fixed), ``grounded`` (every UAV stays on the ground) or ``none``; see
    docs/model.md."""
    method: Literal["auto", "direct", "lexicographic"] = "auto"
    """``direct``: one search on (3). ``lexicographic``: prove the highest score first, then
    optimise (3) at that score (the same optimum whenever the subordinate terms cannot outweigh
    a score step, else ``direct``). ``auto``: ``direct`` (measured faster to full proof,
    docs/performance.md)."""
    score_bound: bool = True
    """Bound the score with the route master of :mod:`uavdsl.solver.score_bound` before the
    search: the reported bound is at most ``S̄`` plus the most the other terms can add, and the
    search runs with the score fixed at ``S̄`` once the start flies it. Off under
    ``formulation: paper``."""
    symmetry: bool = False
    """Order identical UAVs (same type, start, end, no per-UAV setting) by their visits while
    the search runs (:mod:`uavdsl.solver.symmetry`): a fleet of k of them has k! copies of
    every plan. Off by default: on four-UAV fleets the rows left HiGHS's bound at 5.1–5.4 %
    where it reached 3.8 % without them (docs/performance.md). Never under ``formulation:
    paper``."""
    race: int = Field(default=1, ge=1, le=64)
    """Racers: that many HiGHS searches with seeds ``seed``, ``seed + 1``, … on as many cores,
    the first to settle the model wins (``uavdsl.solver.race``); 1 solves in this process."""
    options: dict[str, bool | int | float | str] = Field(default_factory=dict)
    """Further raw HiGHS options, e.g. ``{mip_heuristic_effort: 0.2}``, checked against HiGHS's own
    list (name, type, range). ``time_limit``, ``mip_rel_gap``, ``threads`` and ``random_seed``
    are set from the keys above instead."""
    max_model: ModelLimits = Field(default_factory=ModelLimits)
    """Refuse missions whose model would be larger than this (rows, columns, binaries, memory)."""


class Linearization(Section):
    """Polygonal linearisation of the Euclidean norms (:mod:`uavdsl.linear`)."""

    directions: int = Field(default=8, ge=3, le=64)
    """Directions ``K`` of the speed and acceleration polygons (each airborne fine step needs
    one edge binary per direction for the speed equality (2.22)); every band's polygon is sized
    so that the true speed stays within ``[v̲_u, v̄_u]``."""
    heading_encoding: Literal["one-hot", "log"] = "one-hot"
    """Binaries that pick the polygon edge of the speed equality (2.22): ``one-hot`` (K per
    airborne fine step) or ``log`` (⌈log₂K⌉, Gray-coded)."""
    range_directions: int | Literal["auto"] = Field(default="auto")
    """Directions of the range polygon of (2.3)/(2.3') (rows only, no binaries), 3–1024;
    ``auto``: the fewest multiple of 8 that gives away at most 0.1 km of the largest range."""
    sphere_directions: int | Literal["auto"] = Field(default="auto")
    """Equatorial directions of the 3-D polyhedron of the visit distance (2.13) (rows only),
    4–32; ``auto``: the fewest that give away at most 0.85 km of the largest sensor radius
    (with the range's 0.1 km: a waypoint within ``ϱ + δ − 1 km`` stays visitable)."""

    @field_validator("range_directions", "sphere_directions")
    @classmethod
    def _direction_count(cls, v: int | str, info: Any) -> int | str:
        top = 1024 if info.field_name == "range_directions" else 32
        low = 3 if info.field_name == "range_directions" else 4
        if isinstance(v, int) and not low <= v <= top:
            raise ValueError(f"must lie in [{low}, {top}] or be 'auto'; got {v}")
        return v


def _area_optional(schema: dict[str, Any]) -> None:
    """``area`` may be left out of a mission with an ``origin`` (the loader derives it), so the
    schema does not require it; the loader refuses a mission without either."""
    required = schema.get("required")
    if isinstance(required, list) and "area" in required:
        required.remove("area")


class CoreMission(Section):
    """A mission: fleet, waypoints, time grid and settings; plugins add their own sections."""

    model_config = ConfigDict(json_schema_extra=_area_optional)

    name: Identifier
    """Mission name; also the default output folder of ``uavdsl solve``."""
    description: str | None = None
    """Free text."""
    time: TimeSpec
    """Time grid."""
    area: Annotated[Area, BeforeValidator(box, json_schema_input_type=Area | GeoBox)]
    """Mission box. Required without ``origin``; with one, when left out, the box that holds
    every position (UAV start, end and ground station, waypoints) grown horizontally by the
    largest sensor radius plus 10 km, from the ground (0) to the fleet's highest service
    ceiling."""
    origin: Origin | None = None
    """Geodetic origin of the local frame (WGS84): with it, every position may be written
    ``{lat, lon, alt}`` and the plan exports to ground stations and GIS (docs/geography.md)."""
    start_time: AwareDatetime | None = None
    """Date and time of ``t = 0`` (ISO 8601 with a zone, e.g. ``2026-06-01T08:00:00Z``): dates
    the time-tagged exports (GeoJSON, KML, CZML, netCDF); without it they date ``t = 0``
    1970-01-01T00:00Z and say so."""
    uav_types: dict[Identifier, UavTypeSpec] = Field(default_factory=dict)
    """User-defined UAV types, by name."""
    uavs: list[UavSpec] = Field(min_length=1)
    """The fleet ``U``."""
    waypoints: list[Waypoint] = Field(default_factory=list)
    """Waypoints ``W``."""
    objective: ObjectiveWeights = Field(default_factory=ObjectiveWeights)
    """Objective weights."""
    solver: SolverOptions = Field(default_factory=SolverOptions)
    """Solver settings."""
    linearization: Linearization = Field(default_factory=Linearization)
    """Norm linearisation."""
    formulation: Literal["strong", "paper"] = "strong"
    """``strong``: index sets and big-Ms from per-step reach boxes, valid inequalities, a
    starting solution. ``paper``: the paper's model as stated (every reach box is the mission
    box, no valid inequality, no start): the same optimum, the baseline every gain is measured
    against (docs/performance.md)."""
