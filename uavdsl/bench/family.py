"""The benchmark family of the paper's Sect. 4.1.1 as ordinary mission files.

The paper fixes one UAV, 15 waypoints, 40 coarse steps of Δt = 0.1 h, two restricted airspaces
and n_f = 0..9 fine steps, and leaves the rest open. Our choices (docs/performance.md):

* a 300 × 300 km box (Table 9's), 14 km high; the hub (start = end = ground station) at its
  centre, every UAV a ``heron-tp`` (UAV-1) unless ``types`` says otherwise;
* waypoints uniform in the ring 20–140 km around the hub: inside the default constant
  operating range (185 km) and reachable out and back within the horizon, score 1 (the paper's
  ``S_w = 1``);
* windows of 0.6–1.6 h (uniform), opening uniformly between 0.2 h and the latest time that
  leaves the window inside the horizon minus 0.3 h for the way home; rounded to the coarse
  step, so every window holds at least six visit steps;
* two airspaces from the ground to the top of the box over convex polygons (5–7 corners on a
  circle of radius 12–25 km around a centre 35–115 km from the hub): pairwise apart, hub and
  every waypoint more than the sensor radius outside — the UAV must fly round them, a visit
  never has to happen inside.

Two models (``model``): ``extended`` (the default), the paper's Sect. 4 model — (2.3') with
``C = 15 km``, ``E = 6371 km``, ``A_u = 0.005 km``, the flight dynamics of Sect. 2.1 and the mass
dependencies of Sect. 2.2 with ``φ^{alt,1} = 0.5``, ``φ^{alt,2} = 1``, ``φ^fuel = 0`` and ``φ^acc``
from eq. (4), objective (3'); ``basic``, model (2) with objective (3) and the constant range.

All draws come from one ``random.Random(seed)`` (Mersenne Twister: the same numbers on every
machine and Python version) and coordinates are rounded to 1 m, so a seed gives the same file
everywhere. Fine steps, fleet and horizon do not change the draws of the positions: instances
with the same seed differ only in what was varied.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, field

AREA = (300.0, 300.0, 14.0)
HUB = (150.0, 150.0)
DT = 0.1
RING = (20.0, 140.0)
WINDOW_WIDTH = (0.6, 1.6)
WINDOW_EARLIEST = 0.2
HOME_MARGIN = 0.3
ZONE_RADIUS = (12.0, 25.0)
ZONE_DISTANCE = (35.0, 115.0)
ZONE_CORNERS = (5, 7)
#: Clearance (km) of hub and waypoints from a zone's circumcircle: the largest sensor radius
#: of the built-in types (heron-tp: 10 km) plus a margin.
CLEARANCE = 12.0
MAX_DRAWS = 10_000
#: The models an instance can be written in (``extended`` is the paper's Sect. 4).
MODELS = ("extended", "basic")
#: The sections that turn the basic model into the paper's extended one (Sect. 4 data).
EXTENDED_SECTIONS = (
    "# The paper's extended model (Sect. 4): (2.3') with its C, E and A_u, the flight dynamics",
    "# of Sect. 2.1 (required by mass_dynamics) and the mass dependencies of Sect. 2.2 with the",
    "# paper's phi values (phi_acc from eq. (4)); objective (3').",
    "operating_range: {mode: altitude, antenna_height: 0.005 km, C: 15 km, earth_radius: 6371 km}",
    "mass_dynamics: {phi_fuel: 0, phi_alt1: 0.5, phi_alt2: 1}",
)


class FamilyError(ValueError):
    """The parameters leave no room for the requested instance."""


@dataclass(frozen=True)
class Family:
    """One instance of the Sect. 4.1.1 family (defaults: the paper's)."""

    seed: int
    fine_steps: int = 1
    uavs: int = 1
    steps: int = 40
    waypoints: int = 15
    airspaces: int = 2
    types: tuple[str, ...] = field(default=("heron-tp",))
    model: str = "extended"
    """``extended`` (the paper's Sect. 4) or ``basic`` (model (2), objective (3))."""

    @property
    def name(self) -> str:
        name = f"toptw-s{self.seed}-f{self.fine_steps}-u{self.uavs}-t{self.steps}"
        if self.types != ("heron-tp",):
            name += "-" + "_".join(self.types)
        return name if self.model == "extended" else f"{name}-{self.model}"

    def check(self) -> None:
        for label, value, low in (
            ("seed", self.seed, 0),
            ("fine_steps", self.fine_steps, 0),
            ("uavs", self.uavs, 1),
            ("steps", self.steps, 8),
            ("waypoints", self.waypoints, 0),
            ("airspaces", self.airspaces, 0),
        ):
            if value < low:
                raise FamilyError(f"{label} must be >= {low}, got {value}")
        if not self.types:
            raise FamilyError("at least one UAV type")
        if self.model not in MODELS:
            raise FamilyError(f"model must be one of {', '.join(MODELS)}, got {self.model!r}")


Point = tuple[float, float]


def _round(p: Point) -> Point:
    return (round(p[0], 3), round(p[1], 3))


def _polar(rng: random.Random, lo: float, hi: float) -> Point:
    """Uniform in the ring lo ≤ r ≤ hi around the hub (area-uniform radius)."""
    r = math.sqrt(rng.uniform(lo * lo, hi * hi))
    a = rng.uniform(0.0, 2 * math.pi)
    return _round((HUB[0] + r * math.cos(a), HUB[1] + r * math.sin(a)))


@dataclass(frozen=True)
class Zone:
    center: Point
    radius: float
    corners: tuple[Point, ...]


def _zones(rng: random.Random, count: int) -> list[Zone]:
    zones: list[Zone] = []
    for _ in range(count):
        for _ in range(MAX_DRAWS):
            center = _polar(rng, *ZONE_DISTANCE)
            radius = round(rng.uniform(*ZONE_RADIUS), 3)
            if math.dist(center, HUB) < radius + CLEARANCE:
                continue
            if any(math.dist(center, z.center) < radius + z.radius + CLEARANCE for z in zones):
                continue
            n = rng.randint(*ZONE_CORNERS)
            angles = sorted(rng.uniform(0.0, 2 * math.pi) for _ in range(n))
            corners = tuple(
                _round((center[0] + radius * math.cos(a), center[1] + radius * math.sin(a)))
                for a in angles
            )
            zones.append(Zone(center, radius, corners))
            break
        else:
            raise FamilyError(f"no room for {count} airspaces")
    return zones


def _waypoints(rng: random.Random, count: int, zones: list[Zone]) -> list[Point]:
    out: list[Point] = []
    for _ in range(count):
        for _ in range(MAX_DRAWS):
            p = _polar(rng, *RING)
            if all(math.dist(p, z.center) > z.radius + CLEARANCE for z in zones):
                out.append(p)
                break
        else:
            raise FamilyError(f"no room for {count} waypoints outside the airspaces")
    return out


def _windows(rng: random.Random, count: int, horizon: float) -> list[tuple[float, float]]:
    out = []
    for _ in range(count):
        width = rng.uniform(*WINDOW_WIDTH)
        latest = max(WINDOW_EARLIEST, horizon - HOME_MARGIN - width)
        opens = rng.uniform(WINDOW_EARLIEST, latest)
        lo = round(round(opens / DT) * DT, 3)
        hi = round(min(horizon - HOME_MARGIN, round((opens + width) / DT) * DT), 3)
        out.append((lo, max(hi, lo)))
    return out


def mission_text(family: Family) -> str:
    """The mission file of one instance."""
    family.check()
    rng = random.Random(family.seed)
    zones = _zones(rng, family.airspaces)
    points = _waypoints(rng, family.waypoints, zones)
    horizon = family.steps * DT
    windows = _windows(rng, family.waypoints, horizon)
    cmd = (
        f"uavdsl generate --seed {family.seed} --fine-steps {family.fine_steps} "
        f"--uavs {family.uavs} --steps {family.steps} --waypoints {family.waypoints} "
        f"--airspaces {family.airspaces}"
    )
    if family.types != ("heron-tp",):
        cmd += f" --types {','.join(family.types)}"
    if family.model != "extended":
        cmd += f" --model {family.model}"
    model = (
        "the paper's extended model, objective (3')"
        if family.model == "extended"
        else "the basic model (2), objective (3)"
    )
    lines = [
        "# yaml-language-server: $schema=../schemas/mission.schema.json",
        "# Benchmark instance of the paper's Sect. 4.1.1 family (Schmidt & Fügenschuh 2023):",
        f"# {family.uavs} UAV(s) at a hub, {family.waypoints} windowed waypoints, "
        f"{family.steps} steps of 0.1 h,",
        f"# {family.airspaces} restricted airspaces, n_f = {family.fine_steps}; {model}.",
        "# Generated (same seed, same file everywhere) by",
        f"#     {cmd}",
        "# The choices the paper leaves open are listed in docs/performance.md.",
        f"name: {family.name}",
        f"description: Sect. 4.1.1 family, seed {family.seed}, n_f = {family.fine_steps}, "
        f"{family.uavs} UAV(s), T = {family.steps}, {family.model} model",
        f"time: {{steps: {family.steps}, dt: {DT:g}, fine_steps: {family.fine_steps}}}",
        f"area: {{min: [0, 0, 0], max: [{AREA[0]:g}, {AREA[1]:g}, {AREA[2]:g}]}}",
        "uavs:",
    ]
    for i in range(family.uavs):
        kind = family.types[i % len(family.types)]
        lines.append(f"  - {{id: UAV-{i + 1}, type: {kind}, start: [{HUB[0]:g}, {HUB[1]:g}, 0]}}")
    lines.append("waypoints:" + ("" if points else " []"))
    for i, ((x, y), (lo, hi)) in enumerate(zip(points, windows, strict=True)):
        lines.append(
            f"  - {{id: WP-{i + 1}, position: [{x:g}, {y:g}, 0], window: [{lo:g}, {hi:g}]}}"
        )
    if zones:
        lines += ["airspaces:", "  zones:"]
        for i, z in enumerate(zones):
            corners = ", ".join(f"[{x:g}, {y:g}]" for x, y in z.corners)
            lines += [
                f"    - id: R-{i + 1}",
                f"      prism: {{footprint: [{corners}], floor: 0, ceiling: {AREA[2]:g}}}",
            ]
    if family.model == "extended":
        lines += EXTENDED_SECTIONS
    lines += ["solver:", "  time_limit: 10 min"]
    return "\n".join(lines) + "\n"
