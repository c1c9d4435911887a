"""The plugin contract: what a plugin is, which hooks it may implement, what they return.

A plugin is a class with a ``name`` (its YAML section and Pyomo block), a pydantic ``Config`` for
that section, the plugins it ``requires``, and hooks. Every hook is optional; each phase runs over
all active plugins in dependency order before the next one starts:

* load: ``adjust_uav`` → ``check`` → ``objective_bounds`` → ``size``;
* build: ``derive`` → ``declare`` → ``contribute`` → constraint families → objective terms;
* after a solve: ``series`` (output columns), ``derived`` (``uavdsl derive``);
* ``uavdsl verify``: ``replay`` → ``verify``;
* ``uavdsl plot``: ``draw``; the starting solution: ``warm_start``, ``planning_hints``.

Constraint families and objective terms are methods marked with :func:`family` and
:func:`objective_term`. Each has a stable full name (``core.fuel_balance``,
``core.objective.fuel``); a member that builds another plugin's member differently declares it
(``@family("(2.22')", replaces="core.speed_definition")``), and the replaced member is not built.
Components a family creates should start with the family's name and carry the paper's equation
number in their ``doc``.

:func:`uavdsl.contract.registry.validate` checks a plugin class against this contract when it
registers (misspelt hooks, wrong signatures); :func:`call` checks what a hook returns.
"""

from __future__ import annotations

import inspect
import types
import typing
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, ClassVar, TypeVar

from pydantic import BaseModel

from uavdsl.contract.build import BuildContext
from uavdsl.contract.replay import VerifyContext
from uavdsl.contract.sizes import ModelSize
from uavdsl.mission.fleet import UavParams
from uavdsl.mission.loaded import LoadedMission
from uavdsl.mission.problems import Problem
from uavdsl.mission.zones import MapZone
from uavdsl.results.report import Violation
from uavdsl.results.solution import Solution

F = TypeVar("F", bound=Callable[..., Any])

#: The base plugin of every mission: always active, built first, its sections are the mission's
#: top level (``uavdsl_plugins.core`` registers under this name). The one plugin the engine names.
CORE = "core"


class PluginError(Exception):
    """A plugin cannot be loaded, breaks the contract, collides with another, or its
    dependencies are unmet (a message naming the plugin; exit 2)."""


class PluginCrash(Exception):
    """A plugin hook raised: the message names the plugin and the hook or member (exit 1)."""

    def __init__(self, plugin: str, where: str, exc: BaseException) -> None:
        super().__init__(f"plugin {plugin!r} failed in {where}: {type(exc).__name__}: {exc}")
        self.plugin, self.where, self.original = plugin, where, exc


class BuildError(Exception):
    """A mission that validated cannot be turned into a model (e.g. its end is unreachable)."""


@dataclass(frozen=True)
class Member:
    """A constraint family or objective term of a plugin."""

    name: str
    equations: str
    doc: str
    method: str
    kind: str  # "family" | "objective"
    replaces: tuple[str, ...] = ()
    """Full names of other plugins' members this one builds instead (they are not built)."""

    @property
    def is_cut(self) -> bool:
        """A valid inequality (``eq`` says so): it only tightens the relaxation, so
        ``formulation: paper`` leaves it out."""
        return self.kind == "family" and "valid inequality" in self.equations

    def full_name(self, plugin: str) -> str:
        return (
            f"{plugin}.objective.{self.name}"
            if self.kind == "objective"
            else f"{plugin}.{self.name}"
        )


def _member(kind: str, eq: str, name: str | None, replaces: str | tuple[str, ...]) -> Any:
    targets = (replaces,) if isinstance(replaces, str) else tuple(replaces)

    def mark(fn: F) -> F:
        fn.__uavdsl_member__ = Member(  # type: ignore[attr-defined]
            name or fn.__name__, eq, _first_line(fn.__doc__), fn.__name__, kind, targets
        )
        return fn

    return mark


def family(
    eq: str, name: str | None = None, replaces: str | tuple[str, ...] = ()
) -> Callable[[F], F]:
    """Mark ``def fam(self, ctx, block, cfg) -> None`` as the constraint family ``name``
    (default: the method's name) implementing paper equation(s) ``eq``; ``replaces`` names the
    members of other plugins it builds instead (``"core.speed_definition"``)."""
    return _member("family", eq, name, replaces)  # type: ignore[no-any-return]


def objective_term(
    eq: str, name: str | None = None, replaces: str | tuple[str, ...] = ()
) -> Callable[[F], F]:
    """Mark ``def term(self, ctx, block, cfg) -> expr | None`` as an objective term (maximised);
    ``replaces`` as for :func:`family` (``"core.objective.fuel"``)."""
    return _member("objective", eq, name, replaces)  # type: ignore[no-any-return]


def _first_line(doc: str | None) -> str:
    return (doc or "").strip().splitlines()[0].strip() if doc and doc.strip() else ""


# --- what hooks exchange besides the contexts ----------------------------------------------------


@dataclass
class PlanningHints:
    """What a route plan for one UAV must respect (``planning_hints``); the starting heuristic
    merges the hints of every active plugin (the larger delays, the smaller range, all regions)."""

    takeoff_steps: int = 0
    """Coarse steps after take-off before the UAV can be anywhere useful (e.g. ``t̄_u``)."""
    landing_steps: int = 0
    """Coarse steps before landing the UAV needs (e.g. ``t̄_u``)."""
    speed_share: float = 1.0
    """Share of the top speed the plan may count on (e.g. mass-dependent caps)."""
    max_range: float | None = None
    """Largest horizontal distance (km) from ``range_center`` the UAV may fly to."""
    range_center: tuple[float, float] | None = None
    forbidden: list[list[tuple[float, float]]] = field(default_factory=list)
    """Convex footprints (x, y corners, km) a straight leg must go round."""

    def merge(self, other: PlanningHints) -> PlanningHints:
        ranges = [
            (r, c)
            for r, c in ((self.max_range, self.range_center), (other.max_range, other.range_center))
            if r is not None
        ]
        best = min(ranges, default=(None, None), key=lambda rc: rc[0] or 0.0)
        return PlanningHints(
            takeoff_steps=max(self.takeoff_steps, other.takeoff_steps),
            landing_steps=max(self.landing_steps, other.landing_steps),
            speed_share=min(self.speed_share, other.speed_share),
            max_range=best[0],
            range_center=best[1],
            forbidden=[*self.forbidden, *other.forbidden],
        )


@dataclass
class Views:
    """Where ``draw`` may draw (matplotlib ``Axes``): the top view ``map`` (x, y in km), the time
    panels ``altitude``, ``speed``, ``fuel`` (h on the x axis; fuel in % of capacity), the
    waypoints' time ``windows`` and the 3-D view ``view3d``; a panel not drawn is ``None``."""

    map: Any
    altitude: Any = None
    speed: Any = None
    fuel: Any = None
    view3d: Any = None
    windows: Any = None


# --- the base class ------------------------------------------------------------------------------


class Plugin:
    """Base class of every plugin, built-in or third-party."""

    name: ClassVar[str]
    """YAML top-level key and Pyomo block name."""
    Config: ClassVar[type[BaseModel] | None] = None
    """Model of the YAML section (``extra="forbid"``); ``None`` when the plugin has no section."""
    requires: ClassVar[tuple[str, ...]] = ()
    """Plugins that must be active too (activated automatically)."""
    default_active: ClassVar[bool] = False
    """Active even without a YAML section (``--disable NAME`` turns it off)."""
    summary: ClassVar[str] = ""
    """One line for ``uavdsl plugins``."""
    example: ClassVar[dict[str, Any]] = {}
    """A YAML section (as data) with which the plugin builds its families in a small sample
    mission (the generated equation table); ``{}`` when its defaults do."""
    members: ClassVar[tuple[Member, ...]] = ()
    """Families and objective terms, collected from the decorated methods in definition order."""

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        found: dict[str, Member] = {}
        for klass in reversed(cls.__mro__):
            for value in vars(klass).values():
                member = getattr(value, "__uavdsl_member__", None)
                if isinstance(member, Member):
                    found[member.method] = member
        cls.members = tuple(found.values())

    @property
    def families(self) -> tuple[Member, ...]:
        return tuple(m for m in self.members if m.kind == "family")

    @property
    def objective_terms(self) -> tuple[Member, ...]:
        return tuple(m for m in self.members if m.kind == "objective")

    @property
    def equations(self) -> list[str]:
        """Paper equations implemented by this plugin, in order of its members."""
        return [m.equations for m in self.members]

    @classmethod
    def replacements(cls) -> dict[str, str]:
        """Full names of other plugins' members → ``"(eq) member"`` of this plugin that builds
        them instead (for ``uavdsl plugins`` and the equation table)."""
        return {target: f"{m.equations} {m.name}" for m in cls.members for target in m.replaces}

    def default_config(self) -> BaseModel | None:
        """The configuration used when the plugin is active without a YAML section."""
        return self.Config() if self.Config is not None else None

    # --- load ----------------------------------------------------------------------------------
    def adjust_uav(self, uav: UavParams, cfg: Any) -> UavParams:
        """The UAV's parameters as this feature sees them (at load time, before any check).

        Every consumer (model, verifier, starting heuristic) then reads one consistent set:
        e.g. ``mass_dynamics`` with ``acceleration_reference: empty`` returns ``ā_u`` of eq. (28)
        with the empty mass. Return ``uav`` unchanged (the default) or a
        ``dataclasses.replace`` of it.
        """
        return uav

    def check(self, mission: LoadedMission, cfg: Any) -> list[Problem]:
        """Semantic checks of the section against the whole mission (after schema validation)."""
        return []

    def objective_bounds(self, mission: LoadedMission, cfg: Any) -> dict[str, tuple[float, float]]:
        """For each subordinate objective term (full name): the largest penalty and the largest
        reward it can contribute, for the weight check (29)–(30) (score terms: leave out)."""
        return {}

    def size(self, mission: LoadedMission, cfg: Any) -> ModelSize:
        """Estimated rows, columns, binaries and nonzeros of this plugin's families and
        variables, from the same index lists its families use (the time grid, the reach of each
        UAV, the zones), for the ``solver.max_model`` guard: counts only, no per-fine-step work
        (``ModelSize().add(rows, per_row, columns, binaries)``). A member that replaces another
        plugin's counts only what it adds; 0 by default."""
        return ModelSize()

    # --- build ---------------------------------------------------------------------------------
    def derive(self, ctx: BuildContext, cfg: Any) -> None:
        """Compute derived parameters; widen or narrow the UAVs' envelopes (before any variable)."""

    def declare(self, ctx: BuildContext, block: Any, cfg: Any) -> None:
        """Add sets, parameters and variables to the plugin's block."""

    def contribute(self, ctx: BuildContext, block: Any, cfg: Any) -> None:
        """Add terms to other plugins' slots (e.g. wind drift into the core's motion equation)."""

    # --- after a solve -------------------------------------------------------------------------
    def series(self, ctx: BuildContext, block: Any, cfg: Any) -> dict[str, dict[str, list[Any]]]:
        """Extra per-UAV output series of a solved model: ``{uav_id: {series: values}}``."""
        return {}

    def derived(self, ctx: BuildContext, cfg: Any) -> dict[str, dict[str, Any]]:
        """Derived parameters per UAV for ``uavdsl derive``: ``{uav_id: {name: value}}``."""
        return {}

    # --- verification (``uavdsl verify``), from the mission and the solution's numbers only -----
    def replay(self, vctx: VerifyContext, cfg: Any) -> None:
        """Recompute from the mission what other plugins' checks need, into the context's
        replay slots (e.g. the wind drift ``w̃_u(t)`` for the core's motion check); the
        counterpart of ``contribute``. Never read the solution's own series for that."""

    def verify(self, vctx: VerifyContext, cfg: Any) -> list[Violation]:
        """Independent checks of this plugin's rules on the solution (true norms, exact
        geometry); skip the rules of members another plugin replaced (``vctx.built``)."""
        return []

    # --- pictures and plans --------------------------------------------------------------------
    def draw(self, mission: LoadedMission, solution: Solution, cfg: Any, views: Views) -> None:
        """Draw this feature's layers (shapes, zones, limits) onto the plot's ``views``."""

    def planning_hints(self, mission: LoadedMission, cfg: Any) -> dict[str, PlanningHints]:
        """Per UAV id: what a route plan must respect because of this feature (take-off delay,
        forbidden regions, range) — the starting heuristic knows no plugin by name."""
        return {}

    def map_zones(self, mission: LoadedMission, cfg: Any) -> list[MapZone]:
        """This feature's regions for maps and exports (restricted airspaces, wind zones), as
        they are at ``t = 0`` and clipped to the mission area."""
        return []

    def warm_start(self, ctx: BuildContext, block: Any, cfg: Any) -> list[tuple[Any, float]]:
        """Variables of the built model with the values a known plan gives them (e.g. the
        binaries of a construction): the solver fixes them, completes the rest in a short solve
        and starts HiGHS from the completed assignment, before any generic start. ``[]``: no
        start from this plugin."""
        return []


# --- hooks: their parameters and what they must return ----------------------------------------
#
# The signatures of :class:`Plugin`'s hook methods are the contract's one source: the table below
# is derived from them (parameter names, return annotation), and so is the check of what a hook
# returns.


@dataclass(frozen=True)
class HookSpec:
    """One hook of the contract: its parameters (after ``self``) and what it returns."""

    params: tuple[str, ...]
    returns: str
    annotation: Any

    def valid(self, value: Any) -> bool:
        """``value`` is of the hook's return type (containers checked element by element)."""
        return conforms(value, self.annotation)


def conforms(value: Any, tp: Any) -> bool:
    """``value`` is an instance of the annotation ``tp`` (``list[X]``, ``dict[K, V]``,
    ``tuple[A, B]``, ``None``, ``Any``, classes; an int passes for a float)."""
    if tp is Any:
        return True
    if tp is None or tp is type(None):
        return value is None
    origin, args = typing.get_origin(tp), typing.get_args(tp)
    if origin in (typing.Union, types.UnionType):
        return any(conforms(value, a) for a in args)
    if origin is list:
        return isinstance(value, list) and all(conforms(v, args[0]) for v in value)
    if origin is dict:
        return isinstance(value, dict) and all(
            conforms(k, args[0]) and conforms(v, args[1]) for k, v in value.items()
        )
    if origin is tuple:
        return (
            isinstance(value, tuple)
            and len(value) == len(args)
            and all(conforms(v, a) for v, a in zip(value, args, strict=True))
        )
    if tp is float:
        return isinstance(value, int | float) and not isinstance(value, bool)
    return isinstance(value, origin or tp)


def _spec(method: Callable[..., Any]) -> HookSpec:
    params = tuple(inspect.signature(method).parameters)[1:]
    returns = typing.get_type_hints(method)["return"]
    text = inspect.signature(method).return_annotation
    return HookSpec(params, str(text), returns)


#: Public methods of :class:`Plugin` that are not hooks.
_NOT_HOOKS = {"default_config"}

HOOK_NAMES = tuple(
    name
    for name, value in vars(Plugin).items()
    if inspect.isfunction(value) and not name.startswith("_") and name not in _NOT_HOOKS
)
"""The hooks a plugin may implement, in the order the class defines them."""

HOOKS: dict[str, HookSpec] = {name: _spec(getattr(Plugin, name)) for name in HOOK_NAMES}
"""Every hook a plugin may implement, derived from :class:`Plugin`'s signatures."""

#: Constraint families and objective terms take these parameters.
MEMBER_PARAMS = ("ctx", "block", "cfg")


def call(plugin: Plugin, hook: str, *args: Any) -> Any:
    """Run ``plugin.<hook>(*args)``: a crash is reported with the plugin and the hook, and a
    result of the wrong type is a :class:`PluginError` naming both."""
    try:
        value = getattr(plugin, hook)(*args)
    except (BuildError, PluginError, PluginCrash):
        raise
    except Exception as exc:
        raise PluginCrash(plugin.name, hook, exc) from exc
    spec = HOOKS[hook]
    if not spec.valid(value):
        raise PluginError(
            f"plugin {plugin.name!r}: hook {hook} must return {spec.returns}, "
            f"returned {type(value).__name__}"
        )
    return value


def call_member(plugin: Plugin, member: Member, *args: Any) -> Any:
    """Run a family or objective term; a crash names the plugin and the member."""
    try:
        value = getattr(plugin, member.method)(*args)
    except (BuildError, PluginError, PluginCrash):
        raise
    except Exception as exc:
        what = "family" if member.kind == "family" else "objective term"
        raise PluginCrash(plugin.name, f"{what} {member.full_name(plugin.name)}", exc) from exc
    if member.kind == "family" and value is not None:
        raise PluginError(
            f"plugin {plugin.name!r}: family {member.full_name(plugin.name)} must return None "
            f"(build components on its block), returned {type(value).__name__}"
        )
    return value
