"""What the build phases share: the mission, the model, envelopes, reach boxes and slots.

**Envelopes** bound what a UAV can physically do (ground speed, climb, confinement box). Plugins
adjust them in ``derive`` (wind raises the ground speed, a range limit shrinks the box); the core
then derives per-fine-step **reach boxes** from them, which every plugin uses to prune index sets
and to derive big-M constants.

**Slots** are the extension points of the core's constraint families: terms other plugins add
in ``contribute`` and the core reads when it builds (``drift`` of (2.5'), extra speed and
acceleration caps).
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from uavdsl.linear import NormPolytope

if TYPE_CHECKING:
    from uavdsl.build.registry import Registry
    from uavdsl.mission.fleet import UavParams
    from uavdsl.mission.loader import LoadedMission
    from uavdsl.timegrid import TimeGrid

Box = tuple[tuple[float, float, float], tuple[float, float, float]]


@dataclass
class Envelope:
    """Physical limits of one UAV used for reachability; plugins may adjust them in ``derive``."""

    max_ground_speed: float
    """Upper bound on ``‖Δr‖/Δt_f`` (airspeed plus the strongest wind), km/h."""
    max_climb_rate: float
    max_descent_rate: float
    lo: list[float]
    """Lower corner of the static confinement box (area, range, ...)."""
    hi: list[float]
    """Upper corner of the static confinement box."""

    def confine(self, lo: tuple[float, float, float], hi: tuple[float, float, float]) -> None:
        """Intersect the confinement box with ``[lo, hi]``."""
        self.lo = [max(a, b) for a, b in zip(self.lo, lo, strict=True)]
        self.hi = [min(a, b) for a, b in zip(self.hi, hi, strict=True)]


@dataclass(frozen=True)
class Cap:
    """An extra norm cap ``‖vector(u, t)‖ ≤ bound(u, t)`` contributed to a core slot."""

    owner: str
    name: str
    equations: str
    bounds: dict[tuple[str, int], Any]


@dataclass
class Slots:
    """Terms that plugins add to the core's families."""

    drift: dict[tuple[str, int], list[tuple[Any, Any]]] = field(
        default_factory=lambda: defaultdict(list)
    )
    """Horizontal drift ``w̃_u(t)`` (km/h) per (u, t ∈ T_f^-), summed into (2.5')."""
    speed_caps: list[Cap] = field(default_factory=list)
    """Extra caps on ``‖v_u(t)‖`` (e.g. (2.28)); built with the core's polygon."""
    accel_caps: list[Cap] = field(default_factory=list)
    """Extra caps on ``‖a_u(t)‖`` (e.g. (2.29)); built with the core's polygon."""

    def add_drift(self, u: str, t: int, wx: Any, wy: Any) -> None:
        self.drift[(u, t)].append((wx, wy))

    def add_speed_cap(
        self, owner: str, name: str, equations: str, bounds: dict[tuple[str, int], Any]
    ) -> None:
        self.speed_caps.append(Cap(owner, name, equations, bounds))

    def add_accel_cap(
        self, owner: str, name: str, equations: str, bounds: dict[tuple[str, int], Any]
    ) -> None:
        self.accel_caps.append(Cap(owner, name, equations, bounds))


@dataclass
class BuildContext:
    """Shared state of one model build."""

    mission: LoadedMission
    registry: Registry
    model: Any
    envelopes: dict[str, Envelope] = field(default_factory=dict)
    slots: Slots = field(default_factory=Slots)
    reach: dict[str, list[Box]] = field(default_factory=dict)
    """Per UAV and fine step ``t``: a box containing every position the UAV can have at ``t``."""
    state: dict[str, Any] = field(default_factory=dict)
    """Per-plugin build state (index lists, derived constants), keyed by plugin name."""
    derived: dict[str, dict[str, dict[str, Any]]] = field(default_factory=dict)
    """``{plugin: {uav: {name: value}}}``: parameters derived in the build (``uavdsl derive``)."""

    @property
    def grid(self) -> TimeGrid:
        return self.mission.grid

    @property
    def uavs(self) -> dict[str, UavParams]:
        return self.mission.uavs

    @property
    def polygon(self) -> NormPolytope:
        """The 2-D polygon of every horizontal norm (speed, acceleration, range)."""
        return _polygon(self.mission.spec.linearization.directions)

    @property
    def sphere(self) -> NormPolytope:
        """The 3-D polyhedron of the visit distance (2.13)."""
        return _sphere(self.mission.spec.linearization.sphere_directions)

    def block(self, plugin: str) -> Any:
        return getattr(self.model, plugin)

    def config(self, plugin: str) -> Any:
        return self.mission.config(plugin)

    def is_active(self, plugin: str) -> bool:
        return plugin in self.mission.active

    def record(self, plugin: str, uav: str, **values: Any) -> None:
        """Store derived parameters for ``uavdsl derive``."""
        self.derived.setdefault(plugin, {}).setdefault(uav, {}).update(values)


_POLYS: dict[tuple[str, int], NormPolytope] = {}


def _polygon(k: int) -> NormPolytope:
    return _POLYS.setdefault(("2d", k), NormPolytope.polygon(k))


def _sphere(k: int) -> NormPolytope:
    return _POLYS.setdefault(("3d", k), NormPolytope.polyhedron(k))
