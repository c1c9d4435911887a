"""The floor and ceiling of a hand-written zone's prism: altitudes that say what they are
measured from (``uavdsl.plugin.parse_altitude``).

* ``"3926 m AMSL"`` (or ``MSL``): above mean sea level; needs the mission's ``origin``;
* ``"3500 m AGL"``: above the ground, which the model has flat at the origin's altitude;
* ``"3.5 km above origin"``: the local ``z``, as before;
* a value without a reference (``3.5``, ``"3.5 km"``): the local ``z`` in a mission without an
  ``origin``. With an origin, where every other altitude is AMSL, it used to mean ``z`` too:
  a restricted zone is safety data, so it is read the way that keeps the zone largest — a
  ceiling at the higher, a floor at the lower of its AMSL and above-origin readings — and a
  warning says so and how to write it explicitly (not for a floor at or below the ground in
  both readings, such as ``floor: 0``: the zone starts at the ground either way).

After validation a prism's limits are the local ``z`` (km); the mission embedded in
``solution.json`` writes them ``"… km above origin"``, so a reload reads them unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

from uavdsl.plugin import Altitude, LocalFrame, parse_altitude

Limit = Literal["floor", "ceiling"]
LIMITS: tuple[Limit, ...] = ("floor", "ceiling")


@dataclass(frozen=True)
class ZoneLimit:
    """A zone limit read: its local ``z`` (km) and, when it named no reference in a mission
    with an origin, the warning that says how it was read."""

    z: float
    warning: str | None = None


def zone_limit(value: Any, key: Limit, frame: LocalFrame | None) -> ZoneLimit:
    """Read a prism's ``floor`` or ``ceiling`` (a ``ValueError`` names what is wrong)."""
    try:
        altitude = parse_altitude(value)
    except ValueError as exc:
        raise ValueError(f"{key}: {exc}") from None
    if frame is None or altitude.reference is not None:
        try:
            return ZoneLimit(_tidy(altitude.z(None if frame is None else frame.alt)))
        except ValueError as exc:  # AMSL without an origin
            raise ValueError(f"{key}: {exc}") from None
    amsl, local = _tidy(altitude.km - frame.alt), _tidy(altitude.km)
    z = max(amsl, local) if key == "ceiling" else min(amsl, local)
    if key == "floor" and max(amsl, local) <= 0:  # from the ground in either reading
        return ZoneLimit(z)
    which = "higher" if key == "ceiling" else "lower"
    read = f"{_m(z)} above the origin ({_m(z + frame.alt)} AMSL)"
    message = (
        f"{key} {_written(value)} does not say what it is measured from: read as {read}, the "
        f"{which} of its readings AMSL and above the origin, so that the restricted zone is "
        "no smaller than either (an unqualified zone limit used to be above the origin; "
        f"altitudes are AMSL now); write '{_m(z + frame.alt)} AMSL' or '{_m(z)} above origin'"
    )
    return ZoneLimit(z, message)


def prism_limits(value: Any, frame: LocalFrame | None) -> Any:
    """A prism's data with ``floor`` and ``ceiling`` as local ``z`` (km); other data unchanged
    (the prism's own validation reports it)."""
    if not isinstance(value, dict):
        return value
    out = dict(value)
    for key in LIMITS:
        if key in out:
            out[key] = zone_limit(out[key], key, frame).z
    return out


def limit_warnings(prism: Any, frame: LocalFrame | None) -> list[tuple[Limit, str]]:
    """The warnings of a prism's limits that name no reference (``(key, message)``); a limit
    that cannot be read is left to the prism's validation."""
    if not isinstance(prism, dict) or frame is None:
        return []
    out: list[tuple[Limit, str]] = []
    for key in LIMITS:
        if key not in prism:
            continue
        try:
            found = zone_limit(prism[key], key, frame)
        except ValueError:
            continue
        if found.warning is not None:
            out.append((key, found.warning))
    return out


def explicit(z: float) -> Altitude:
    """A local ``z`` (km) as an altitude that says so (imported prisms, the embedded mission)."""
    return Altitude(z, "above origin")


def explicit_text(z: float) -> str:
    """``"3.5 km above origin"``: a local ``z`` as written into the embedded mission, exact
    (``repr``) so that a reload gives the same float."""
    return f"{z!r} km above origin"


def _written(value: Any) -> str:
    return repr(value) if isinstance(value, str) else f"{value!r} (km)"


def _m(km: float) -> str:
    return f"{round(km * 1000.0, 3):g} m"


def _tidy(v: float) -> float:
    """Rounded to 1e-9 km: no float noise such as 4e-17 where a limit meets the origin."""
    out = round(v, 9)
    return 0.0 if out == 0 else out
