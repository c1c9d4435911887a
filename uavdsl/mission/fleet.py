"""UAV types: built-in data files, inheritance by ``base``, per-UAV overrides, resolved parameters.

The resolved :class:`UavParams` of one UAV are plain numbers in model units; everything the
model derives from the tables (``ā_u`` by eq. (28), the service ceiling ``h̄_u``, band floors)
is computed here once.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from importlib import resources
from typing import Any

from pydantic import ValidationError

from uavdsl.mission.model import UavSpec, UavTypeSpec
from uavdsl.mission.problems import Problem, YamlPath, error, quoted
from uavdsl.mission.units import LIMITS

#: km/h² per m/s²: (3600 s/h)² / (1000 m/km).
KMH2_PER_MS2 = 12960.0
#: Standard gravity (m/s²), the kp → N factor of eq. (28).
G0 = 9.807


def acceleration_from_thrust(thrust_kgf: float, mass_kg: float) -> float:
    """Eq. (28): ``ā_u = 12960 · 9.807 F^N_u / mass`` in km/h² (thrust in kp, mass in kg).

    The paper writes ``m_u`` but its values (26478.9 and 11788.87 km/h²) follow with the gross
    mass ``m_u + F_u``; which mass is used is the type's ``acceleration_mass`` setting.
    """
    return KMH2_PER_MS2 * G0 * thrust_kgf / mass_kg


@cache
def builtin_type_data() -> dict[str, dict[str, Any]]:
    """The shipped types (``uavdsl/fleet/*.yaml``) as validated, unit-converted field dicts."""
    from uavdsl.mission.source import parse_yaml

    out: dict[str, dict[str, Any]] = {}
    for entry in sorted(resources.files("uavdsl.fleet").iterdir(), key=lambda e: e.name):
        if not entry.name.endswith(".yaml"):
            continue
        doc = parse_yaml(entry.read_text(encoding="utf-8"), entry.name)
        spec = UavTypeSpec.model_validate(doc.data)
        out[entry.name.removesuffix(".yaml")] = spec.model_dump(exclude_none=True)
    return out


def builtin_type_names() -> list[str]:
    return sorted(builtin_type_data())


@dataclass(frozen=True)
class UavParams:
    """Every core parameter of one UAV (Tables 2, 4, 6–8), in km, h, kg."""

    id: str
    type_name: str
    start: tuple[float, float, float]
    end: tuple[float, float, float]
    ground_station: tuple[float, float, float]
    min_speed: float
    max_speed: float
    max_acceleration: float
    static_thrust: float | None
    initial_climb_rate: float
    max_climb_rate: float
    max_descent_rate: float
    fuel_capacity: float
    empty_mass: float
    climb_fuel: float
    min_altitude: float
    sensor_radius: float
    throttle_names: tuple[str, ...]
    throttle_speeds: tuple[float, ...]  # θ_{u,j}
    band_names: tuple[str, ...]
    band_floors: tuple[float, ...]  # H_{u,i-1}
    band_ceilings: tuple[float, ...]  # H_{u,i}
    fuel_flow: tuple[tuple[float, ...], ...]  # η_{u,i,j}
    descent_rates: tuple[tuple[float, ...], ...]  # v̄^{z,-}_{u,i,j}
    climb_rates: tuple[tuple[float, ...], ...]  # v̄^{z,+}_{u,i,j}
    band_speeds: tuple[tuple[float, ...], ...]  # θ_{u,i,j}
    band_max_speeds: tuple[float, ...]  # v̄_{u,i}
    takeoff_altitude: float = 0.1  # km above the airfield
    glide_slope: float = 5.0  # degrees
    approach_altitude: float = 0.3  # km above the airfield
    max_bank: float = 30.0  # degrees

    @property
    def max_altitude(self) -> float:
        """Service ceiling ``h̄_u``: top of the highest altitude band."""
        return self.band_ceilings[-1]

    @property
    def bands(self) -> list[tuple[int, int]]:
        """All (altitude band, throttle band) index pairs ``(i, j)``."""
        return [
            (i, j) for i in range(len(self.band_ceilings)) for j in range(len(self.throttle_speeds))
        ]


def given_endpoints(spec: UavSpec) -> list[tuple[str, tuple[float, float, float]]]:
    """``("start", p)`` and, when the mission gives one, ``("end", p)`` (it defaults to start),
    so checks report a problem once, at the key the user wrote."""
    out = [("start", spec.start)]
    if spec.end is not None:
        out.append(("end", spec.end))
    return out


_REQUIRED = (
    "min_speed",
    "max_speed",
    "initial_climb_rate",
    "fuel_capacity",
    "empty_mass",
    "climb_fuel",
    "min_altitude",
    "sensor_radius",
    "throttle_bands",
    "altitude_bands",
)


def resolve_type_specs(
    user_types: dict[str, UavTypeSpec],
) -> tuple[dict[str, dict[str, Any]], list[Problem]]:
    """Flatten ``base`` chains: every type name → its complete field dict (built-ins included)."""
    builtins = builtin_type_data()
    done: dict[str, dict[str, Any]] = dict(builtins)
    problems: list[Problem] = []

    def flatten(name: str, trail: tuple[str, ...]) -> dict[str, Any] | None:
        if name in done and name not in user_types:
            return done[name]
        if name in trail:
            problems.append(
                error(
                    ("uav_types", name, "base"),
                    f"types inherit in a cycle: {' -> '.join((*trail, name))}",
                )
            )
            return None
        spec = user_types[name]
        base: dict[str, Any] = {}
        if spec.base is not None:
            if spec.base not in user_types and spec.base not in builtins:
                problems.append(
                    error(("uav_types", name, "base"), _unknown_type(spec.base, user_types))
                )
                return None
            parent = (
                builtins[name]
                if spec.base == name and name in builtins
                else flatten(spec.base, (*trail, name))
            )
            if parent is None:
                return None
            base = parent
        merged = {**base, **spec.model_dump(exclude_unset=True, exclude={"base"})}
        done[name] = merged
        return merged

    for name in user_types:
        flatten(name, ())
    return done, problems


def _unknown_type(name: str, user_types: dict[str, UavTypeSpec]) -> str:
    import difflib

    known = sorted({*user_types, *builtin_type_names()})
    hint = difflib.get_close_matches(name, known, n=1) if len(name) <= 200 else []
    tail = f"; did you mean {hint[0]!r}?" if hint else f"; known types: {', '.join(known)}"
    return f"unknown UAV type {quoted(name)}{tail}"


def resolve_uav(
    spec: UavSpec,
    types: dict[str, dict[str, Any]],
    user_types: dict[str, UavTypeSpec],
    path: YamlPath,
) -> tuple[UavParams | None, list[Problem]]:
    """Merge type data and overrides of one UAV and check that they describe a flyable aircraft."""
    if spec.type not in types:
        return None, [error((*path, "type"), _unknown_type(spec.type, user_types))]
    fields = dict(types[spec.type])
    where: YamlPath = ("uav_types", spec.type) if spec.type in user_types else (*path, "type")
    if spec.overrides is not None:
        fields.update(spec.overrides.model_dump(exclude_unset=True, exclude={"base"}))
        where = (*path, "overrides")
    try:
        t = UavTypeSpec.model_validate(fields)
    except ValidationError as exc:
        return None, [
            error(where, f"{e['msg']} ({'.'.join(map(str, e['loc']))})") for e in exc.errors()
        ]
    missing = [f for f in _REQUIRED if getattr(t, f) is None]
    if t.max_acceleration is None and t.static_thrust is None:
        missing.append("max_acceleration (or static_thrust)")
    if missing:
        return None, [error(where, f"type {spec.type!r} lacks {', '.join(missing)}")]
    problems = _check_type(t, where)
    if problems:
        return None, problems
    assert t.throttle_bands is not None and t.altitude_bands is not None
    assert t.min_speed is not None and t.max_speed is not None and t.fuel_capacity is not None
    assert t.empty_mass is not None and t.initial_climb_rate is not None
    assert t.min_altitude is not None and t.climb_fuel is not None and t.sensor_radius is not None

    n_thr = len(t.throttle_bands)
    theta = tuple(b.speed for b in t.throttle_bands)
    bands = t.altitude_bands
    descent = tuple(
        tuple(b.descent_rate) if b.descent_rate else (t.max_descent_rate or 0.0,) * n_thr
        for b in bands
    )
    max_descent = t.max_descent_rate or max(max(r) for r in descent)
    climb = tuple(
        tuple(b.climb_rate) if b.climb_rate else (t.initial_climb_rate,) * n_thr for b in bands
    )
    band_speeds = tuple(tuple(b.speed) if b.speed else theta for b in bands)
    if t.max_acceleration is not None:
        acc = t.max_acceleration
    else:
        assert t.static_thrust is not None
        mass = t.empty_mass + (
            t.fuel_capacity if (t.acceleration_mass or "gross") == "gross" else 0.0
        )
        acc = acceleration_from_thrust(t.static_thrust, mass)
        most = LIMITS["km/h^2"][1]
        if not acc <= most:  # each input is bounded, their ratio need not be
            return None, [
                error(
                    where,
                    f"eq. (28) gives max_acceleration {acc:.3g} km/h² from static_thrust "
                    f"{t.static_thrust:g} kgf and mass {mass:g} kg; it must be at most "
                    f"{most:.3g} km/h²",
                )
            ]
    ceilings = tuple(b.ceiling for b in bands)
    return (
        UavParams(
            id=spec.id,
            type_name=spec.type,
            start=spec.start,
            end=spec.end or spec.start,
            ground_station=spec.ground_station or spec.start,
            min_speed=t.min_speed,
            max_speed=t.max_speed,
            max_acceleration=acc,
            static_thrust=t.static_thrust,
            initial_climb_rate=t.initial_climb_rate,
            max_climb_rate=t.max_climb_rate or t.initial_climb_rate,
            max_descent_rate=max_descent,
            fuel_capacity=t.fuel_capacity,
            empty_mass=t.empty_mass,
            climb_fuel=t.climb_fuel,
            min_altitude=t.min_altitude,
            sensor_radius=t.sensor_radius,
            throttle_names=tuple(b.name for b in t.throttle_bands),
            throttle_speeds=theta,
            band_names=tuple(b.name or f"band-{i + 1}" for i, b in enumerate(bands)),
            band_floors=(t.min_altitude, *ceilings[:-1]),
            band_ceilings=ceilings,
            fuel_flow=tuple(tuple(b.fuel_flow) for b in bands),
            descent_rates=descent,
            climb_rates=climb,
            band_speeds=band_speeds,
            band_max_speeds=tuple(
                b.max_speed or max(s) for b, s in zip(bands, band_speeds, strict=True)
            ),
            takeoff_altitude=_or(t.takeoff_altitude, UavParams.takeoff_altitude),
            glide_slope=_or(t.glide_slope, UavParams.glide_slope),
            approach_altitude=_or(t.approach_altitude, UavParams.approach_altitude),
            max_bank=_or(t.max_bank, UavParams.max_bank),
        ),
        [],
    )


def _or(value: float | None, default: float) -> float:
    return default if value is None else value


def _check_type(t: UavTypeSpec, where: YamlPath) -> list[Problem]:
    assert t.throttle_bands is not None and t.altitude_bands is not None
    assert t.min_speed is not None and t.max_speed is not None and t.min_altitude is not None
    out: list[Problem] = []
    if t.min_speed > t.max_speed:
        out.append(
            error(where, f"min_speed {t.min_speed:g} exceeds max_speed {t.max_speed:g} km/h")
        )
    n_thr = len(t.throttle_bands)
    names = [b.name for b in t.throttle_bands]
    if len(set(names)) != len(names):
        out.append(error((*where, "throttle_bands"), "throttle band names must be unique"))
    for j, b in enumerate(t.throttle_bands):
        if not t.min_speed - 1e-9 <= b.speed <= t.max_speed + 1e-9:
            out.append(
                error(
                    (*where, "throttle_bands", j, "speed"),
                    f"{b.speed:g} km/h lies outside [min_speed, max_speed] = "
                    f"[{t.min_speed:g}, {t.max_speed:g}]",
                )
            )
    floor = t.min_altitude
    for i, band in enumerate(t.altitude_bands):
        bp = (*where, "altitude_bands", i)
        if band.ceiling <= floor:
            out.append(
                error((*bp, "ceiling"), f"ceiling {band.ceiling:g} km must lie above {floor:g} km")
            )
        floor = band.ceiling
        for name in ("fuel_flow", "descent_rate", "climb_rate", "speed"):
            values = getattr(band, name)
            if values is not None and len(values) != n_thr:
                out.append(
                    error(
                        (*bp, name),
                        f"needs one value per throttle band ({n_thr}), got {len(values)}",
                    )
                )
        if band.descent_rate is None and t.max_descent_rate is None:
            out.append(
                error((*bp, "descent_rate"), "give descent rates per band or max_descent_rate")
            )
    return out
