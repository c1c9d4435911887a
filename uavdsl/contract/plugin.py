"""The plugin contract.

A plugin is a class with a ``name`` (its YAML section and Pyomo block), a pydantic ``Config`` for
that section, the plugins it ``requires``, and build phases that run over all active plugins in
dependency order, one phase after the other:

``check`` → ``derive`` → ``declare`` → ``contribute`` → constraint families → objective terms.

Constraint families and objective terms are methods marked with :func:`family` and
:func:`objective_term`. Each has a stable full name (``core.fuel_balance``,
``core.objective.fuel``) that another plugin may list in ``replaces`` or ``removes``; the builder
then does not build it. Components a family creates should start with the family's name and carry
the paper's equation number in their ``doc``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar, TypeVar

from pydantic import BaseModel

if TYPE_CHECKING:
    from uavdsl.assembly.context import BuildContext
    from uavdsl.mission.fleet import UavParams
    from uavdsl.mission.loader import LoadedMission
    from uavdsl.mission.problems import Problem
    from uavdsl.verify.context import VerifyContext
    from uavdsl.verify.report import Violation

F = TypeVar("F", bound=Callable[..., Any])


@dataclass(frozen=True)
class Member:
    """A constraint family or objective term of a plugin."""

    name: str
    equations: str
    doc: str
    method: str
    kind: str  # "family" | "objective"

    def full_name(self, plugin: str) -> str:
        return (
            f"{plugin}.objective.{self.name}"
            if self.kind == "objective"
            else f"{plugin}.{self.name}"
        )


def family(eq: str, name: str | None = None) -> Callable[[F], F]:
    """Mark ``def fam(self, ctx, block, cfg) -> None`` as the constraint family ``name``."""

    def mark(fn: F) -> F:
        fn.__uavdsl_member__ = Member(  # type: ignore[attr-defined]
            name or fn.__name__, eq, _first_line(fn.__doc__), fn.__name__, "family"
        )
        return fn

    return mark


def objective_term(eq: str, name: str | None = None) -> Callable[[F], F]:
    """Mark ``def term(self, ctx, block, cfg) -> expr | None`` as an objective term (maximised)."""

    def mark(fn: F) -> F:
        fn.__uavdsl_member__ = Member(  # type: ignore[attr-defined]
            name or fn.__name__, eq, _first_line(fn.__doc__), fn.__name__, "objective"
        )
        return fn

    return mark


def _first_line(doc: str | None) -> str:
    return (doc or "").strip().splitlines()[0].strip() if doc and doc.strip() else ""


class BuildError(Exception):
    """A mission that validated cannot be turned into a model (e.g. its end is unreachable)."""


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
    replaces: ClassVar[dict[str, str]] = {}
    """Full names of other plugins' families / objective terms → what this plugin builds instead."""
    removes: ClassVar[tuple[str, ...]] = ()
    """Full names of other plugins' families / objective terms that are dropped."""
    summary: ClassVar[str] = ""
    """One line for ``uavdsl plugins``."""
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

    def default_config(self) -> BaseModel | None:
        """The configuration used when the plugin is active without a YAML section."""
        return self.Config() if self.Config is not None else None

    # --- phases (all optional) --------------------------------------------------------------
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

    def derive(self, ctx: BuildContext, cfg: Any) -> None:
        """Compute derived parameters; widen or narrow the UAVs' envelopes (before any variable)."""

    def declare(self, ctx: BuildContext, block: Any, cfg: Any) -> None:
        """Add sets, parameters and variables to the plugin's block."""

    def contribute(self, ctx: BuildContext, block: Any, cfg: Any) -> None:
        """Add terms to other plugins' slots (e.g. wind drift into the core's motion equation)."""

    def objective_bounds(self, mission: LoadedMission, cfg: Any) -> dict[str, tuple[float, float]]:
        """For each subordinate objective term (full name): the largest penalty and the largest
        reward it can contribute, for the weight check (29)–(30) (score terms: leave out)."""
        return {}

    def unused_members(self, cfg: Any) -> dict[str, str]:
        """This plugin's own members not to build under ``cfg`` (member name → reason), e.g. the
        constant range (2.3) when the section selects the altitude-dependent mode (2.3')."""
        return {}

    def series(self, ctx: BuildContext, block: Any, cfg: Any) -> dict[str, dict[str, list[Any]]]:
        """Extra per-UAV output series of a solved model: ``{uav_id: {series: values}}``."""
        return {}

    def derived(self, ctx: BuildContext, cfg: Any) -> dict[str, dict[str, Any]]:
        """Derived parameters per UAV for ``uavdsl derive``: ``{uav_id: {name: value}}``."""
        return {}

    # --- verification (``uavdsl verify``), from the mission and the solution's numbers only ---
    def replay(self, vctx: VerifyContext, cfg: Any) -> None:
        """Recompute from the mission what other plugins' checks need, into the context's
        replay slots (e.g. the wind drift ``w̃_u(t)`` for the core's motion check); the
        counterpart of ``contribute``. Never read the solution's own series for that."""

    def verify(self, vctx: VerifyContext, cfg: Any) -> list[Violation]:
        """Independent checks of this plugin's rules on the solution (true norms, exact
        geometry); skip the rules of members another plugin replaced (``vctx.built``)."""
        return []
