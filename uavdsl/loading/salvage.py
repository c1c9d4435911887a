"""What can still be read of a mission with structural problems, and its semantic problems.

``uavdsl validate`` reports every problem at once. A structural problem (a value of the wrong
kind, a misspelt key, ``dt: 6 kg``) stops the schema, so the semantic checks (a waypoint
outside the area, an unknown UAV type) would only speak in the next run. Here the parts that
failed are taken out of the data, the rest is validated again (a few rounds, as taking a part
out may uncover the next), and the semantic stage runs on what is left: UAV types resolved,
plugin activation, the core plugin's checks (and the other plugins' checks when the fleet and
the time grid are as written).

What is taken out grows with what the schema refuses: first the key that failed (a misspelt
key, an optional value of the wrong kind: the UAV or waypoint stays, with its other problems);
when the schema then misses it (a required key) or its parent fails, the whole record — a UAV,
waypoint or UAV type — or the whole section (an optional one taken out, a required one:
``name``, ``time``, ``area``, ``uavs``, replaced by a neutral placeholder).

Only what the user wrote speaks: a problem at or under a part taken out is dropped, so is one
of a record or section that lost a key with a meaning (a misspelt key has none), so are the
problems that the placeholders or a changed fleet may cause (the time windows, the
reachability of waypoints, the radius names of waypoints, a type that names a dropped type),
and problems found only in a later round (they may follow from what was taken out). The paths
and the messages' ``uavs[i]``, ``waypoints[i]`` speak of the file's own list indices. When
nothing can be read (the root, the ``origin``, a placeholder that fails), there is no salvage
and only the structural problems are reported.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

from pydantic import ValidationError

from uavdsl.contract.plugin import CORE, call
from uavdsl.contract.registry import Registry
from uavdsl.loading.resolution import plugins_and_fleet
from uavdsl.mission.fleet import builtin_type_names
from uavdsl.mission.loaded import LoadedMission
from uavdsl.mission.model import CoreMission
from uavdsl.mission.problems import Problem, YamlPath
from uavdsl.mission.source import SourceMap
from uavdsl.mission.validation_errors import pydantic_problems
from uavdsl.timegrid import TimeGrid

__all__ = ["MAX_ROUNDS", "Cuts", "Salvaged", "salvage", "salvaged_problems"]

MAX_ROUNDS = 6
"""Validations of the pruned data at most: each round takes out what the last one refused (a
key, then its record, then its section: a part taken out may uncover the next)."""

#: Sections whose entries are taken out one by one (a list's items, a mapping's values); any
#: other section is taken out (or replaced) whole.
_RECORDS = ("uavs", "waypoints", "uav_types")
#: Sections without which there is no frame to read positions in: no salvage.
_UNREADABLE = ("origin",)


def _placeholders() -> dict[str, Any]:
    """Neutral values for the required sections: an area that holds every position, one UAV of
    a built-in type (its problems are never reported)."""
    return {
        "name": "salvaged",
        "time": {"steps": 1, "dt": 1.0},
        "area": {"min": [-1e4, -1e4, -1e4], "max": [1e4, 1e4, 1e4]},
        "uavs": [{"id": "salvaged", "type": builtin_type_names()[0], "start": [0.0, 0.0, 0.0]}],
    }


@dataclass
class Cuts:
    """What was taken out of a mission's data, and how its paths map back to the file."""

    cut: set[YamlPath] = field(default_factory=set)
    """The records and sections taken out, at their paths in the file."""
    removed: set[YamlPath] = field(default_factory=set)
    """The single keys taken out of a record or section that stays, at their paths in the
    file."""
    unknown: set[YamlPath] = field(default_factory=set)
    """Those of :attr:`removed` that the schema does not know (misspelt keys)."""
    replaced: set[str] = field(default_factory=set)
    """The required sections replaced by placeholders."""
    kept: dict[str, list[int]] = field(default_factory=dict)
    """For each list section with items taken out: the file's index of each remaining item."""

    def original(self, path: YamlPath) -> YamlPath:
        """A path into the salvaged data as a path into the file."""
        if len(path) > 1 and isinstance(path[1], int) and str(path[0]) in self.kept:
            indices = self.kept[str(path[0])]
            if 0 <= path[1] < len(indices):
                return (path[0], indices[path[1]], *path[2:])
        return path

    def original_message(self, message: str) -> str:
        """A message whose ``uavs[i]``-like references speak of the file's indices."""
        if not self.kept:
            return message
        names = "|".join(re.escape(k) for k in self.kept)

        def index(m: re.Match[str]) -> str:
            indices = self.kept[m[1]]
            i = int(m[2])
            return f"{m[1]}[{indices[i]}]" if i < len(indices) else m[0]

        return re.sub(rf"\b({names})\[(\d+)\]", index, message)

    def covered(self, path: YamlPath) -> bool:
        """Whether ``path`` (in the file) lies at or under a record or section taken out or
        replaced."""
        if path[:1] and str(path[0]) in self.replaced:
            return True
        return any(_under(path, c) for c in self.cut)

    def touched(self, path: YamlPath) -> bool:
        """Whether ``path`` (in the file) lies at or under a part taken out or replaced."""
        return self.covered(path) or any(_under(path, r) for r in self.removed)

    def around(self, path: YamlPath) -> bool:
        """Whether ``path`` (in the file, not the root) holds a key with a meaning that was
        taken out: what is said of it may follow from the key missing."""
        return bool(path) and any(_under(r, path) for r in self.removed - self.unknown)

    def changed(self, section: str) -> bool:
        """Whether anything in the top-level ``section`` was taken out or replaced."""
        parts = (*self.cut, *self.removed)
        return section in self.replaced or any(str(c[0]) == section for c in parts)

    def size(self) -> int:
        return len(self.cut) + len(self.replaced) + len(self.removed)


def _under(path: YamlPath, parent: YamlPath) -> bool:
    return path[: len(parent)] == parent


@dataclass
class Salvaged:
    """A mission validated after its failing parts were taken out."""

    spec: CoreMission
    cuts: Cuts


def salvage(
    data: Any,
    failed: Iterable[Problem],
    validate: Callable[[Any], CoreMission],
    model: type[CoreMission],
) -> Salvaged | None:
    """``data`` validated with the parts that the ``failed`` problems spoil taken out (and
    what that uncovers, for :data:`MAX_ROUNDS` rounds); ``None`` when nothing is left."""
    if not isinstance(data, dict):
        return None
    placeholders = _placeholders()
    required = {n for n, f in model.model_fields.items() if f.is_required()}
    if not required <= set(placeholders):  # a required section nothing can stand in for
        return None
    cuts = Cuts()
    pending = [(p.path, _unknown_key(p)) for p in failed]
    for _ in range(MAX_ROUNDS):
        before, stood_in = cuts.size(), set(cuts.replaced)
        for path, unknown in pending:
            if not path or str(path[0]) in _UNREADABLE or str(path[0]) in stood_in:
                return None  # the whole mission, its frame, or a placeholder fails
            _take_out(path, unknown, data, cuts, required)
        if cuts.size() == before:
            return None  # no progress: the same parts fail again
        cuts.kept = {}
        working = _pruned(data, cuts, placeholders)
        try:
            return Salvaged(validate(working), cuts)
        except ValidationError as exc:
            pending = [
                (cuts.original(p.path), _unknown_key(p))
                for p in pydantic_problems(exc, working, model)
            ]
        except (ValueError, TypeError, RecursionError):
            return None
    return None


def _unknown_key(p: Problem) -> bool:
    """Whether ``p`` is a key the schema does not know (a misspelling): taking it out changes
    nothing the mission means."""
    return p.message.startswith("unknown key")


def _take_out(
    path: YamlPath, unknown: bool, data: dict[str, Any], cuts: Cuts, required: set[str]
) -> None:
    """Mark the part of ``data`` that a problem at ``path`` spoils: the key that failed, or
    when that was taken out already (the schema misses it, or its parent fails now) its
    record of a UAV, waypoint or UAV type, else its top-level section (a required one is
    replaced)."""
    if cuts.covered(path):
        return
    leaf = _failed_key(path, data)
    related = any(_under(path, r) or _under(r, path) for r in cuts.removed)
    if leaf is not None and not related:
        cuts.removed.add(leaf)
        if unknown and leaf == path:
            cuts.unknown.add(leaf)
        return
    top = str(path[0])
    if top in _RECORDS and len(path) > 1 and isinstance(data.get(top), list | dict):
        entry = path[1]
        if isinstance(data[top], list) == isinstance(entry, int):
            cuts.cut.add((top, entry))
            return
    if top in required:
        cuts.replaced.add(top)
    else:
        cuts.cut.add((top,))


def _failed_key(path: YamlPath, data: dict[str, Any]) -> YamlPath | None:
    """The deepest key along ``path`` that is written in ``data`` inside a record or a
    section (not a record or section itself), or ``None``."""
    node: Any = data
    found: YamlPath | None = None
    shallowest = 3 if str(path[0]) in _RECORDS else 2
    for depth, step in enumerate(path, start=1):
        if isinstance(node, dict) and isinstance(step, str) and step in node:
            node = node[step]
            if depth >= shallowest:
                found = path[:depth]
        elif isinstance(node, list) and isinstance(step, int) and 0 <= step < len(node):
            node = node[step]
        else:
            break
    return found


def _without(node: Any, removed: list[YamlPath]) -> Any:
    """``node`` without the keys at the paths ``removed`` (relative to it); copied along
    those paths only."""
    if not removed:
        return node
    if isinstance(node, dict):
        drop = {str(r[0]) for r in removed if len(r) == 1}
        return {
            k: _without(v, [r[1:] for r in removed if len(r) > 1 and r[0] == k])
            for k, v in node.items()
            if k not in drop
        }
    if isinstance(node, list):
        return [
            _without(v, [r[1:] for r in removed if len(r) > 1 and r[0] == i])
            for i, v in enumerate(node)
        ]
    return node


def _pruned(data: dict[str, Any], cuts: Cuts, placeholders: dict[str, Any]) -> dict[str, Any]:
    """``data`` without the parts taken out, with the placeholders; records ``cuts.kept``."""
    data = _without(data, sorted(cuts.removed, key=str))
    out: dict[str, Any] = {}
    for key, value in data.items():
        if (key,) in cuts.cut or key in cuts.replaced:
            continue
        if key in _RECORDS and isinstance(value, list):
            keep = [i for i in range(len(value)) if (key, i) not in cuts.cut]
            if len(keep) < len(value):
                cuts.kept[key] = keep
                value = [value[i] for i in keep]
        elif key in _RECORDS and isinstance(value, dict):
            value = {k: v for k, v in value.items() if (key, k) not in cuts.cut}
        out[key] = value
    for key in sorted(cuts.replaced):
        out[key] = placeholders[key]
    return out


def salvaged_problems(
    data: Any,
    structural: Sequence[Problem],
    validate: Callable[[Any], CoreMission],
    model: type[CoreMission],
    registry: Registry,
    disabled: Sequence[str],
    file: str,
    source: SourceMap,
) -> list[Problem]:
    """The semantic problems of what can still be read of a mission with ``structural``
    problems, at their paths in the file, none of them already among ``structural``.

    Best effort: when nothing can be salvaged, or a check fails on what was, there are none
    (the structural problems are reported either way)."""
    salvaged = salvage(data, structural, validate, model)
    if salvaged is None:
        return []
    try:
        found = _semantic(salvaged.spec, salvaged.cuts, registry, disabled, file, source)
    except Exception:  # a check that trips over a salvaged fleet must not hide the real errors
        return []
    cuts = salvaged.cuts
    seen = {(p.path, p.message, p.severity) for p in structural}
    out: list[Problem] = []
    for p in found:
        if _caused_by_salvage(p, salvaged):
            continue
        moved = Problem(cuts.original(p.path), cuts.original_message(p.message), p.severity)
        key = (moved.path, moved.message, moved.severity)
        if cuts.touched(moved.path) or cuts.around(moved.path) or key in seen:
            continue
        seen.add(key)
        out.append(moved)
    return out


def _caused_by_salvage(p: Problem, salvaged: Salvaged) -> bool:
    """Whether ``p`` (at its path in the salvaged data) may follow from a placeholder or from
    the parts taken out rather than from what the file says."""
    cuts, spec, path = salvaged.cuts, salvaged.spec, p.path
    kind = tuple("*" if isinstance(x, int) else x for x in path)
    if cuts.changed("time") and kind in {
        ("waypoints", "*", "window"),  # the horizon, the coarse steps
        ("waypoints", "*"),  # reachability within the horizon
        ("uavs", "*"),  # taking off within one fine step
        ("uavs", "*", "end"),  # back at the end within the horizon
    }:
        return True
    fleet_changed = cuts.changed("uavs") or cuts.changed("uav_types")
    if fleet_changed and (kind == ("waypoints", "*") or kind[:3] == ("waypoints", "*", "radius")):
        return True  # reachability by the fleet; radii named by UAV id or type
    if fleet_changed and path[:1] == ("linearization",):
        return True  # the placeholder UAV's speeds against the speed polygon
    if ("uav_types",) in cuts.cut and kind == ("uavs", "*", "type"):
        return True
    dropped = {str(c[1]) for c in cuts.cut if len(c) > 1 and c[0] == "uav_types"}
    if not dropped:
        return False
    if kind == ("uavs", "*", "type") and isinstance(path[1], int):
        return spec.uavs[path[1]].type in dropped  # a type taken out is unknown now
    if len(path) == 3 and path[0] == "uav_types" and path[2] == "base":
        user_type = spec.uav_types.get(str(path[1]))
        return user_type is not None and user_type.base in dropped
    return False


def _semantic(
    spec: CoreMission,
    cuts: Cuts,
    registry: Registry,
    disabled: Sequence[str],
    file: str,
    source: SourceMap,
) -> list[Problem]:
    """The loader's semantic stage on a salvaged mission: plugin activation, the UAV types
    resolved and adjusted by the active plugins, the core plugin's checks; the other plugins'
    checks (which may assume a complete fleet) only when the fleet and the time grid are as
    written and the core found no error, each on its own (one that trips is left out)."""
    active, uavs, problems = plugins_and_fleet(spec, registry, disabled)
    configs: dict[str, Any] = {}
    for p in registry.ordered(active):
        section = getattr(spec, p.name, None)
        try:
            configs[p.name] = section if section is not None else p.default_config()
        except ValidationError:
            configs[p.name] = None
    for p in registry.ordered(active):
        if configs[p.name] is not None or p.Config is None:
            uavs = {uid: call(p, "adjust_uav", u, configs[p.name]) for uid, u in uavs.items()}
    grid = TimeGrid(spec.time.steps, spec.time.dt, spec.time.fine_steps)
    loaded = LoadedMission(file, spec, source, uavs, grid, tuple(configs), configs)
    problems += call(registry[CORE], "check", loaded, configs[CORE])
    as_written = not any(cuts.changed(s) for s in ("uavs", "uav_types", "time"))
    if not as_written or any(p.is_error for p in problems):
        return problems
    for plugin in registry.ordered(active):
        if plugin.name == CORE or configs[plugin.name] is None:
            continue
        try:
            problems += call(plugin, "check", loaded, configs[plugin.name])
        except Exception:  # best effort: the structural problems speak anyway
            continue
    return problems
