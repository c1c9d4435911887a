"""The latitude/longitude graticule of a geographic mission's map (one with an ``origin``).

The map is drawn in the local km frame (azimuthal equidistant about the origin,
:class:`uavdsl.mission.geo.LocalFrame`), where parallels and meridians are curves. Each line is
the frame's exact image of points of one latitude (or longitude), sampled across the map; its
label sits where it meets the map's left edge (parallels) or bottom edge (meridians), found by
bisection so that it lies on the line itself. Steps are round decimal degrees chosen for the
extent (e.g. 0.2°: labels like ``47.2°N`` / ``8.4°E``). Pure computation: the matplotlib figure
(:mod:`.figure`) and the HTML page (:mod:`.html`) draw what this module returns.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial
from typing import Literal

from uavdsl.mission.geo import LocalFrame

#: Graticule steps (degrees), finest first; the first one giving at most ``lines`` lines wins.
STEPS = (0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 15.0)
#: Points per graticule line and per edge when the map's geographic extent is measured.
_SAMPLES = 48


@dataclass(frozen=True)
class GraticuleLine:
    """One parallel (``kind="lat"``) or meridian (``kind="lon"``) in the local frame."""

    kind: Literal["lat", "lon"]
    value: float
    """Its latitude or longitude (degrees)."""
    label: str
    """E.g. ``47.2°N``, ``8.4°E``."""
    xs: tuple[float, ...]
    ys: tuple[float, ...]
    """Its points (km, local frame); they may run past the map, which clips them."""
    anchor: tuple[float, float] | None
    """Where it meets the left edge (parallel) or bottom edge (meridian), on the line; ``None``
    when it does not meet that edge within the map."""


def degrees_label(value: float, kind: Literal["lat", "lon"], step: float) -> str:
    """``47.2°N``, ``8.4°E``, ``0.5°S``, ``0°``: as many decimals as the step has."""
    decimals = next(d for d in range(6) if abs(step * 10**d - round(step * 10**d)) < 1e-6)
    text = f"{abs(value):.{decimals}f}"
    if float(text) == 0:
        return f"{text}°"
    hemisphere = ("N" if value > 0 else "S") if kind == "lat" else ("E" if value > 0 else "W")
    return f"{text}°{hemisphere}"


def choose_step(span: float, lines: int = 6) -> float:
    """The finest step of :data:`STEPS` that cuts ``span`` degrees into at most ``lines``."""
    for step in STEPS:
        if span / step <= lines:
            return step
    return STEPS[-1]


def graticule(
    frame: LocalFrame, lo: tuple[float, float], hi: tuple[float, float], lines: int = 6
) -> list[GraticuleLine]:
    """Parallels and meridians over the map ``[lo, hi]`` (km, local frame): round steps for
    its extent, each line sampled across it, each label anchored on its edge."""
    (x0, y0), (x1, y1) = lo, hi
    lats: list[float] = []
    lons: list[float] = []
    for i in range(_SAMPLES + 1):
        f = i / _SAMPLES
        x, y = x0 + f * (x1 - x0), y0 + f * (y1 - y0)
        for px, py in ((x, y0), (x, y1), (x0, y), (x1, y)):
            lat, lon, _ = frame.to_geodetic(px, py)
            lats.append(lat)
            lons.append(lon)
    # a coordinate function has no extremum inside the map: the edges bound it
    lat_lo, lat_hi, lon_lo, lon_hi = min(lats), max(lats), min(lons), max(lons)
    margin_lat, margin_lon = 0.02 * (lat_hi - lat_lo), 0.02 * (lon_hi - lon_lo)
    out: list[GraticuleLine] = []
    lat_step = choose_step(lat_hi - lat_lo, lines)
    for lat in _values(lat_lo, lat_hi, lat_step):
        lon_a, lon_b = lon_lo - margin_lon, lon_hi + margin_lon
        pts = [
            _local(frame, lat, lon_a + k * (lon_b - lon_a) / _SAMPLES) for k in range(_SAMPLES + 1)
        ]
        found = _bisect(partial(_x_at, frame, lat, x0), lon_a, lon_b)
        anchor = None if found is None else _local(frame, lat, found)
        if anchor is not None and not y0 <= anchor[1] <= y1:
            anchor = None
        out.append(_line("lat", lat, lat_step, pts, anchor))
    lon_step = choose_step(lon_hi - lon_lo, lines)
    for lon in _values(lon_lo, lon_hi, lon_step):
        lat_a, lat_b = lat_lo - margin_lat, lat_hi + margin_lat
        pts = [
            _local(frame, lat_a + k * (lat_b - lat_a) / _SAMPLES, lon) for k in range(_SAMPLES + 1)
        ]
        found = _bisect(partial(_y_at, frame, lon, y0), lat_a, lat_b)
        anchor = None if found is None else _local(frame, found, lon)
        if anchor is not None and not x0 <= anchor[0] <= x1:
            anchor = None
        out.append(_line("lon", lon, lon_step, pts, anchor))
    return out


def _values(lo: float, hi: float, step: float) -> list[float]:
    """The multiples of ``step`` in ``[lo, hi]``, free of float noise."""
    first, last = math.ceil(lo / step - 1e-9), math.floor(hi / step + 1e-9)
    return [round(k * step, 9) for k in range(first, last + 1)]


def _local(frame: LocalFrame, lat: float, lon: float) -> tuple[float, float]:
    x, y, _ = frame.to_local(lat, lon)
    return (x, y)


def _x_at(frame: LocalFrame, lat: float, x0: float, lon: float) -> float:
    """How far east of ``x0`` the parallel ``lat`` runs at ``lon`` (km)."""
    return _local(frame, lat, lon)[0] - x0


def _y_at(frame: LocalFrame, lon: float, y0: float, lat: float) -> float:
    """How far north of ``y0`` the meridian ``lon`` runs at ``lat`` (km)."""
    return _local(frame, lat, lon)[1] - y0


def _line(
    kind: Literal["lat", "lon"],
    value: float,
    step: float,
    pts: list[tuple[float, float]],
    anchor: tuple[float, float] | None,
) -> GraticuleLine:
    return GraticuleLine(
        kind=kind,
        value=value,
        label=degrees_label(value, kind, step),
        xs=tuple(p[0] for p in pts),
        ys=tuple(p[1] for p in pts),
        anchor=anchor,
    )


def _bisect(f: Callable[[float], float], a: float, b: float) -> float | None:
    """A root of ``f`` in ``[a, b]`` (``f`` monotonic there) to 1e-12 degrees, or ``None``
    when ``f`` keeps its sign."""
    fa, fb = f(a), f(b)
    if fa == 0:
        return a
    if fb == 0:
        return b
    if (fa > 0) == (fb > 0):
        return None
    for _ in range(60):
        mid = 0.5 * (a + b)
        fm = f(mid)
        if fm == 0 or b - a < 1e-12:
            return mid
        if (fm > 0) == (fa > 0):
            a, fa = mid, fm
        else:
            b = mid
    return 0.5 * (a + b)
