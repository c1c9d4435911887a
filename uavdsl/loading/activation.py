"""Which plugins a mission activates: those with a section, the default-active ones, and
everything they require, minus ``--disable``; in build order."""

from __future__ import annotations

from uavdsl.contract.plugin import CORE
from uavdsl.contract.registry import Registry
from uavdsl.mission.model import CoreMission
from uavdsl.mission.problems import Problem, error, warning


def active_plugins(
    spec: CoreMission, registry: Registry, disabled: set[str]
) -> tuple[list[str], list[Problem]]:
    """The active plugins' names in build order, and the problems: the core disabled, a section
    of a disabled plugin (ignored), a requirement that is disabled."""
    problems: list[Problem] = []
    if CORE in disabled:
        problems.append(error((), "the core plugin cannot be disabled"))
        disabled = disabled - {CORE}
    wanted = {CORE}
    for p in registry:
        present = getattr(spec, p.name, None) is not None and p.name != CORE
        if present and p.name in disabled:
            problems.append(warning((p.name,), f"section ignored: plugin {p.name!r} is disabled"))
        elif present or p.default_active:
            wanted.add(p.name)
    wanted -= disabled
    stack = list(wanted)
    while stack:
        name = stack.pop()
        for dep in registry[name].requires if name in registry else ():
            if dep in disabled:
                problems.append(
                    error((name,), f"plugin {name!r} requires {dep!r}, which is disabled")
                )
            elif dep not in wanted:
                wanted.add(dep)
                stack.append(dep)
    return [p.name for p in registry.ordered(wanted)], problems
