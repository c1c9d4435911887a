"""Plugin discovery through the ``uavdsl.plugins`` entry-point group.

Built-in plugins are listed in uavdsl's own ``pyproject.toml`` exactly as a third-party package
lists its plugins, so there is one way in.
"""

from __future__ import annotations

import difflib
import inspect
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from importlib.metadata import entry_points

from pydantic import BaseModel

from uavdsl.contract.plugin import CORE, HOOKS, MEMBER_PARAMS, Member, Plugin, PluginError

GROUP = "uavdsl.plugins"

__all__ = ["GROUP", "PluginError", "Registry", "discover", "replacements", "validate"]

#: Class attributes of the contract (not hooks) that a plugin may set.
_ATTRIBUTES = {"name", "Config", "requires", "default_active", "summary", "example", "members"}
#: Attributes of earlier versions of the contract, with what replaced them.
_RETIRED = {
    "replaces": "declare it on the member: @family(..., replaces='plugin.member')",
    "removes": "declare it on the member that takes its place: @family(..., replaces=...)",
    "unused_members": "build nothing in the family under that configuration instead",
}


def validate(cls: type[Plugin], origin: str) -> None:
    """Check a plugin class against the contract, as it registers; a :class:`PluginError`
    names the plugin and the method.

    Public methods must be hooks, members or plainly not hook-like: one whose name is close to
    a hook (``contibute``) is taken for a misspelt hook. Hooks and members must take the
    contract's parameters; members' replacements must name members (``plugin.member`` or
    ``plugin.objective.term``).
    """
    name = getattr(cls, "name", None)
    if not isinstance(name, str) or not name.isidentifier():
        raise PluginError(f"plugin {origin} has no valid `name` (a Python identifier)")
    where = f"plugin {name!r} ({origin})"
    config = getattr(cls, "Config", None)
    if config is not None and not (isinstance(config, type) and issubclass(config, BaseModel)):
        raise PluginError(f"{where}: Config must be a pydantic model class or None")
    requires = getattr(cls, "requires", ())
    if not isinstance(requires, tuple) or not all(isinstance(r, str) for r in requires):
        raise PluginError(f"{where}: requires must be a tuple of plugin names")
    members = {m.method: m for m in cls.members}
    for klass in cls.__mro__:
        if klass is Plugin or not issubclass(klass, Plugin):
            continue
        for attr, value in vars(klass).items():
            if attr in _RETIRED:
                raise PluginError(
                    f"{where}: `{attr}` is no longer part of the contract; {_RETIRED[attr]}"
                )
            if attr.startswith("_") or attr in _ATTRIBUTES:
                continue
            if attr in members:
                _check_params(where, attr, value, MEMBER_PARAMS, "member")
                _check_targets(where, members[attr])
            elif attr in HOOKS:
                _check_params(where, attr, value, HOOKS[attr].params, "hook")
            elif callable(value) or isinstance(value, staticmethod | classmethod):
                close = difflib.get_close_matches(attr, list(HOOKS), n=1, cutoff=0.75)
                if close:
                    raise PluginError(
                        f"{where}: method `{attr}` looks like the hook `{close[0]}` misspelt; "
                        "rename it, or make it private (a leading underscore)"
                    )


def _check_params(where: str, attr: str, value: object, params: tuple[str, ...], kind: str) -> None:
    if isinstance(value, staticmethod | classmethod):
        raise PluginError(f"{where}: {kind} `{attr}` must be an instance method")
    if not callable(value):
        raise PluginError(f"{where}: {kind} `{attr}` is not a method")
    try:
        signature = inspect.signature(value)
    except (TypeError, ValueError):
        return
    got = list(signature.parameters.values())[1:]  # after self
    positional = [
        p
        for p in got
        if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD) and p.default is p.empty
    ]
    varargs = any(p.kind is p.VAR_POSITIONAL for p in got)
    if not varargs and len(positional) != len(params):
        raise PluginError(
            f"{where}: {kind} `{attr}` must take ({', '.join(params)}), "
            f"it takes ({', '.join(p.name for p in got)})"
        )


def _check_targets(where: str, member: Member) -> None:
    for target in member.replaces:
        parts = target.split(".")
        if not (len(parts) == 2 or (len(parts) == 3 and parts[1] == "objective")) or not all(
            part.isidentifier() for part in parts
        ):
            raise PluginError(
                f"{where}: member `{member.method}` replaces {target!r}, which is not a member "
                "name (plugin.member or plugin.objective.term)"
            )


@dataclass(eq=False)  # hashed by identity: caches key on the registry
class Registry:
    """Registered plugins by name, in a stable order (``core`` first, then by dependency/name)."""

    plugins: dict[str, Plugin] = field(default_factory=dict)
    origins: dict[str, str] = field(default_factory=dict)

    def __iter__(self) -> Iterator[Plugin]:
        return iter(self.plugins.values())

    def __contains__(self, name: object) -> bool:
        return name in self.plugins

    def __getitem__(self, name: str) -> Plugin:
        return self.plugins[name]

    def names(self) -> list[str]:
        return list(self.plugins)

    def add(self, plugin_cls: type[Plugin], origin: str) -> None:
        validate(plugin_cls, origin)
        name = plugin_cls.name
        if name in self.plugins:
            raise PluginError(
                f"plugin name {name!r} is registered twice: by {self.origins[name]} and by {origin}"
            )
        self.plugins[name] = plugin_cls()
        self.origins[name] = origin

    def ordered(self, names: Iterable[str]) -> list[Plugin]:
        """``names`` in dependency order (a plugin after everything it requires)."""
        wanted = set(names)
        out: list[str] = []
        visiting: set[str] = set()

        def visit(n: str, trail: tuple[str, ...]) -> None:
            if n in out:
                return
            if n in visiting:
                raise PluginError(
                    f"plugins require each other in a cycle: {' -> '.join((*trail, n))}"
                )
            visiting.add(n)
            for dep in self.plugins[n].requires:
                if dep not in self.plugins:
                    raise PluginError(f"plugin {n!r} requires {dep!r}, which is not installed")
                visit(dep, (*trail, n))
            visiting.discard(n)
            out.append(n)

        for n in [CORE, *sorted(wanted - {CORE})]:
            if n in wanted:
                visit(n, ())
        return [self.plugins[n] for n in out]

    def depends_on(self, a: str, b: str) -> bool:
        """True when plugin ``a`` requires ``b``, directly or indirectly."""
        seen: set[str] = set()
        stack = list(self.plugins[a].requires)
        while stack:
            n = stack.pop()
            if n == b:
                return True
            if n not in seen and n in self.plugins:
                seen.add(n)
                stack.extend(self.plugins[n].requires)
        return False


BUILTIN_PREFIX = "uavdsl_plugins."


def builtin_registry() -> Registry:
    """Only the plugins shipped with uavdsl (for the checked-in schema and docs)."""
    full = discover()
    reg = Registry()
    for name, plugin in full.plugins.items():
        if full.origins[name].removeprefix("entry point ").startswith(BUILTIN_PREFIX):
            reg.add(type(plugin), full.origins[name])
    return reg


def discover(extra: Iterable[type[Plugin]] = ()) -> Registry:
    """Load every plugin of the entry-point group (plus ``extra`` classes, for tests)."""
    reg = Registry()
    eps = sorted(entry_points(group=GROUP), key=lambda e: (e.name != CORE, e.name))
    seen_values: set[str] = set()
    for ep in eps:
        if ep.value in seen_values:  # the same distribution found twice on sys.path
            continue
        seen_values.add(ep.value)
        try:
            obj = ep.load()
        except Exception as exc:  # a broken third-party plugin must not crash with a traceback
            raise PluginError(f"cannot load plugin {ep.name!r} ({ep.value}): {exc}") from exc
        if not (isinstance(obj, type) and issubclass(obj, Plugin)):
            raise PluginError(f"entry point {ep.name!r} ({ep.value}) is not a uavdsl Plugin class")
        if obj.name != ep.name:
            raise PluginError(
                f"entry point {ep.name!r} loads plugin named {obj.name!r}; the names must match"
            )
        reg.add(obj, f"entry point {ep.value}")
    for cls in extra:
        if cls.name in reg and type(reg[cls.name]) is cls:
            continue  # the same class, already installed through its entry point
        reg.add(cls, f"class {cls.__module__}.{cls.__qualname__}")
    if CORE not in reg:
        raise PluginError("the core plugin is not registered (is uavdsl installed?)")
    return reg


def replacements(plugins: list[Plugin], registry: Registry) -> dict[str, str]:
    """Target full name → ``"plugin: (eq) plugin.member"`` for every member that another active
    plugin's member replaces (the target is then not built).

    Two plugins replacing the same member is an error unless one requires the other; then the
    dependent plugin's replacement wins.
    """
    by_target: dict[str, tuple[str, str]] = {}
    for p in plugins:
        for target, what in p.replacements().items():
            if target in by_target:
                other = by_target[target][0]
                if registry.depends_on(p.name, other):
                    pass  # p builds on `other`: p's choice wins
                elif registry.depends_on(other, p.name):
                    continue
                else:
                    raise PluginError(
                        f"plugins {other!r} and {p.name!r} both replace {target!r}; "
                        "one of them must require the other"
                    )
            by_target[target] = (p.name, what)
    return {t: f"{name}: {what}" for t, (name, what) in by_target.items()}
