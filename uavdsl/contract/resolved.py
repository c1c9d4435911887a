"""What the installed plugins resolve to for one mission, worked out once when it loads.

Build, solve, verify, plot and the exports take the active plugins, the replaced members and
the objective's bounds from the mission (:attr:`ResolvedMission.plugins`) instead of discovering
the registry again: a plugin registered for one load (``discover(extra=[...])``) is the plugin
that builds, verifies and draws that mission.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

from uavdsl.contract.plugin import Plugin, PluginError, call
from uavdsl.contract.registry import Registry, replacements
from uavdsl.mission.loaded import LoadedMission


@dataclass(frozen=True)
class PluginSet:
    """The registry a mission was loaded with and what it resolved to."""

    registry: Registry
    active: tuple[Plugin, ...]
    """Active plugins in build order (``core`` first, each after what it requires)."""
    replaced: dict[str, str]
    """Full member name → ``"plugin: (eq) member"`` that builds it instead (it is not built)."""
    objective_bounds: dict[str, tuple[float, float]] = field(default_factory=dict)
    """Per subordinate objective term that is built: its largest penalty and reward (29)–(30)."""

    def __iter__(self) -> Iterator[Plugin]:
        return iter(self.active)

    def __contains__(self, name: object) -> bool:
        return any(p.name == name for p in self.active)

    def names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.active)


@dataclass(frozen=True)
class ResolvedMission(LoadedMission):
    """A loaded mission together with the plugins it resolved to (what ``load_mission``
    returns); hooks see it as a :class:`~uavdsl.mission.loaded.LoadedMission`."""

    plugins: PluginSet = field(kw_only=True)


def resolve(mission: LoadedMission, registry: Registry) -> PluginSet:
    """The mission's active plugins in order, the members they replace and the objective
    bounds of the terms that stay (a :class:`PluginError` when two plugins both replace one
    member without one requiring the other)."""
    active = tuple(registry.ordered(mission.active))
    replaced = replacements(list(active), registry)
    known = {m.full_name(p.name) for p in active for m in p.members}
    for target, by in replaced.items():
        if target.split(".", 1)[0] in mission.active and target not in known:
            raise PluginError(f"{by.split(':')[0]} replaces unknown member {target!r}")
    bounds: dict[str, tuple[float, float]] = {}
    for p in active:
        found: dict[str, Any] = call(p, "objective_bounds", mission, mission.configs[p.name])
        bounds.update({t: (float(a), float(b)) for t, (a, b) in found.items() if t not in replaced})
    return PluginSet(registry, active, replaced, bounds)


def plugins_of(mission: LoadedMission) -> PluginSet:
    """The resolved plugins of a mission that came from the loader (a clear error otherwise)."""
    if isinstance(mission, ResolvedMission):
        return mission.plugins
    raise PluginError(
        "this mission was not loaded by uavdsl's loader (load_mission, load_mission_text or "
        "load_mission_data), so its plugins are unknown"
    )
