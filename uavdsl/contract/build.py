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
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, TypeVar

from uavdsl.linear import NormPolytope

if TYPE_CHECKING:
    from uavdsl.mission.fleet import UavParams
    from uavdsl.mission.loaded import LoadedMission
    from uavdsl.timegrid import TimeGrid

Box = tuple[tuple[float, float, float], tuple[float, float, float]]

T = TypeVar("T")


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
    band_speed: dict[str, tuple[tuple[float, ...], ...]] = field(default_factory=dict)
    """Per UAV the speed ``θ`` of band (i, j) that the core's speed expression ``ctx.core.speed``
    (the objective's speed term) uses: the core sets ``θ_{u,j}`` in ``derive``,
    ``flight_dynamics`` ``θ_{u,i,j}`` (2.22'). Set it in ``derive``; the core reads it in
    ``declare``."""
    burn: dict[tuple[str, int], list[tuple[Any, float]]] = field(
        default_factory=lambda: defaultdict(list)
    )
    """Extra fuel flow (kg/h) per (u, coarse k), added to every fuel balance ((2.20) or
    (2.20i)–(2.20iv)), as ``(expression, largest value)`` so that big-Ms stay valid (e.g. the
    take-off and landing phases of ``flight_dynamics``)."""

    def add_drift(self, u: str, t: int, wx: Any, wy: Any) -> None:
        self.drift[(u, t)].append((wx, wy))

    def add_burn(self, u: str, k: int, flow: Any, largest: float) -> None:
        self.burn[(u, k)].append((flow, largest))

    def extra_burn(self, u: str, k: int) -> Any:
        """Σ of the extra fuel flows of (u, k) (kg/h), 0 without any."""
        return sum(flow for flow, _ in self.burn.get((u, k), ()))

    def max_extra_burn(self, u: str) -> float:
        """The largest extra fuel flow UAV ``u`` can have on any step (kg/h)."""
        return max(
            (sum(top for _, top in terms) for (v, _), terms in self.burn.items() if v == u),
            default=0.0,
        )

    def add_speed_cap(
        self, owner: str, name: str, equations: str, bounds: dict[tuple[str, int], Any]
    ) -> None:
        self.speed_caps.append(Cap(owner, name, equations, bounds))

    def add_accel_cap(
        self, owner: str, name: str, equations: str, bounds: dict[tuple[str, int], Any]
    ) -> None:
        self.accel_caps.append(Cap(owner, name, equations, bounds))


@dataclass(frozen=True)
class CoreIndex:
    """The core's sparse index lists (set in its ``declare``), shared with every plugin."""

    flyable: dict[str, set[int]]
    """Coarse indices ``k`` on which each UAV may be airborne."""
    fly_t: list[tuple[str, int]]
    """``(u, t)`` with ``⟦t⟧`` flyable: where speed, heading and band rows exist."""
    visits: list[tuple[str, str, int]]
    """``(u, w, k)`` of the visit binaries."""
    move_t: list[tuple[str, int]]
    """``(u, t ∈ T_f⁻)`` where the acceleration may be non-zero (airborne or take-off roll)."""


@dataclass(frozen=True)
class CoreVars:
    """The core's Pyomo components that other plugins and the solver read (set in its
    ``declare``): read them as ``ctx.core.x`` instead of by name from the core's block, so a
    renamed component is a type error. Index: ``u`` UAV id, ``t`` fine step, ``k`` coarse index,
    ``i``/``j`` altitude / throttle band name, ``w`` waypoint id."""

    x: Any
    """``r^x_u(t)``: position x (km), ``[u, t ∈ T_f]``."""
    y: Any
    """``r^y_u(t)``: position y (km), ``[u, t ∈ T_f]``."""
    z: Any
    """``r^z_u(t)``: altitude (km), ``[u, t ∈ T_f]``."""
    vx: Any
    """``v^x_u(t)``: airspeed x (km/h), ``[u, t ∈ T_f]``."""
    vy: Any
    """``v^y_u(t)``: airspeed y (km/h), ``[u, t ∈ T_f]``."""
    ax: Any
    """``a^x_u(t)``: acceleration x (km/h²), ``[u, t ∈ T_f⁻]``."""
    ay: Any
    """``a^y_u(t)``: acceleration y (km/h²), ``[u, t ∈ T_f⁻]``."""
    climb: Any
    """``v^{z,+}_u(t)``: climb rate (km/h), ``[u, t ∈ T_f⁻]``."""
    descent: Any
    """``v^{z,-}_u(t)``: descent rate (km/h), ``[u, t ∈ T_f⁻]``."""
    fuel: Any
    """``g_u(t)``: fuel on board (kg), ``[u, t ∈ T_f]``."""
    b: Any
    """``b_u(k)``: airborne binary, ``[u, k]``."""
    b_plus: Any
    """``b⁺_u(k)``: task started (2.10)–(2.12), continuous in [0, 1], ``[u, k]``."""
    b_minus: Any
    """``b⁻_u(k)``: still on its way (2.10)–(2.12), continuous in [0, 1], ``[u, k]``."""
    s: Any
    """``s_{u,i,j}(k)``: altitude band i and throttle band j binary, ``[u, i, j, k]``."""
    heading: Any
    """Polygon edge the velocity lies on for the speed equality (2.22) (not in the paper):
    ``[u, t, l]`` one-hot over edges ``l``, or ``[u, t, bit]`` Gray-code bits (``log``
    encoding), for ``(u, t)`` in :attr:`CoreIndex.fly_t`."""
    speed: Any
    """``‖v_u(t)‖ = Σ θ_{u,i,j} s_{u,i,j}(⟦t⟧)`` of (2.22) (km/h), a Pyomo ``Expression``,
    ``[u, t ∈ T_f]``."""
    d: Any
    """``d_{u,w}(k)``: visit binary, ``[u, w, k]`` for the keys of :attr:`CoreIndex.visits`."""
    score_term: str
    """Full name of the objective term ``Σ S_w d_{u,w}(k)`` of (3) (a key of the built model's
    objective terms unless a plugin replaced it)."""
    visit_members: tuple[str, ...]
    """Full names of the core's members that say how a visit is made and counted (the visit
    distance (2.13), at most one visit (2.14), the score of (3))."""


@dataclass
class BuildContext:
    """Shared state of one model build."""

    mission: LoadedMission
    model: Any
    envelopes: dict[str, Envelope] = field(default_factory=dict)
    slots: Slots = field(default_factory=Slots)
    reach: dict[str, list[Box]] = field(default_factory=dict)
    """Per UAV and fine step ``t``: a box containing every position the UAV can have at ``t``."""
    core_index: CoreIndex | None = None
    """The core's sparse index lists; read them through :attr:`index`."""
    core_vars: CoreVars | None = None
    """The core's variables; read them through :attr:`core`."""
    separated: list[tuple[str, str]] = field(default_factory=list)
    """Pairs of UAVs a feature keeps apart (``collision``, set in its ``derive``), in mission
    order: a starting solution must give each pair a safety face."""
    derived: dict[str, dict[str, dict[str, Any]]] = field(default_factory=dict)
    """``{plugin: {uav: {name: value}}}``: parameters derived in the build (``uavdsl derive``)."""
    _states: dict[str, object] = field(default_factory=dict, init=False, repr=False)
    """Each plugin's private build state, by plugin name (see :meth:`state_of`)."""

    @property
    def index(self) -> CoreIndex:
        """The core's sparse index lists (from the core's ``declare`` on)."""
        if self.core_index is None:
            raise RuntimeError("the core's index exists only after the core's declare phase")
        return self.core_index

    @property
    def core(self) -> CoreVars:
        """The core's variables (from the core's ``declare`` on)."""
        if self.core_vars is None:
            raise RuntimeError("the core's variables exist only after the core's declare phase")
        return self.core_vars

    def state_of(self, owner: str, kind: type[T], make: Callable[[], T] | None = None) -> T:
        """The private build state of plugin ``owner`` (pass your own ``self.name``): the
        ``kind`` object kept for it between the build phases, created on first use by ``make``
        (default ``kind()``). Never read another plugin's: what plugins share is a typed
        attribute of this context (``index``, ``core``, ``reach``, ``envelopes``, ``slots``).

        Raises ``TypeError`` when the object kept for ``owner`` is not a ``kind``.
        """
        if owner not in self._states:
            self._states[owner] = make() if make is not None else kind()
        found = self._states[owner]
        if not isinstance(found, kind):
            raise TypeError(
                f"the build state of {owner!r} is a {type(found).__name__}, not a {kind.__name__}"
            )
        return found

    @property
    def grid(self) -> TimeGrid:
        return self.mission.grid

    @property
    def uavs(self) -> dict[str, UavParams]:
        return self.mission.uavs

    @property
    def polygon(self) -> NormPolytope:
        """The 2-D polygon of the speed and acceleration norms (``linearization.directions``);
        families that are rows only (range, visit distance) choose their own, finer ones."""
        return _polygon(self.mission.spec.linearization.directions)

    def block(self, plugin: str) -> Any:
        return getattr(self.model, plugin)

    def config(self, plugin: str) -> Any:
        return self.mission.config(plugin)

    def is_active(self, plugin: str) -> bool:
        return plugin in self.mission.active

    def record(self, plugin: str, uav: str, **values: Any) -> None:
        """Store derived parameters for ``uavdsl derive``."""
        self.derived.setdefault(plugin, {}).setdefault(uav, {}).update(values)


_POLYS: dict[int, NormPolytope] = {}


def _polygon(k: int) -> NormPolytope:
    return _POLYS.setdefault(k, NormPolytope.polygon(k))
