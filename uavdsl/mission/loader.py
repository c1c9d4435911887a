"""From a mission file to a validated :class:`LoadedMission` (or every problem at once).

Steps: YAML with positions (:mod:`.source`) → the pydantic model of the core plus every
registered plugin's section → UAV types resolved (:mod:`.fleet`) → semantic checks of the core
and of every active plugin. Problems carry their YAML path and line/column.
"""

from __future__ import annotations

import difflib
import types
import typing
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import TYPE_CHECKING, Any, Optional

from pydantic import BaseModel, ValidationError, create_model

from uavdsl.mission.fleet import UavParams, resolve_type_specs, resolve_uav
from uavdsl.mission.model import CoreMission
from uavdsl.mission.problems import MissionError, Problem, YamlPath, error, warning
from uavdsl.mission.source import SourceMap, YamlDocument, parse_yaml, read_yaml
from uavdsl.timegrid import TimeGrid

if TYPE_CHECKING:
    from uavdsl.build.registry import Registry


@dataclass(frozen=True)
class LoadedMission:
    """A validated mission: the parsed sections, the resolved fleet and the time grid."""

    file: str
    spec: CoreMission
    source: SourceMap
    uavs: dict[str, UavParams]
    grid: TimeGrid
    active: tuple[str, ...]
    """Active plugins in build order (``core`` first)."""
    configs: dict[str, Any]
    """Each active plugin's configuration (its section, or its defaults)."""
    warnings: list[Problem] = field(default_factory=list)

    @property
    def name(self) -> str:
        return self.spec.name

    def config(self, plugin: str) -> Any:
        return self.configs.get(plugin)

    def normalised(self) -> dict[str, Any]:
        """The mission as solved: every value in model units (km, h, kg), defaults filled in."""
        data = self.spec.model_dump(mode="json", exclude_none=True)
        data["resolved_uavs"] = {u: _params_json(p) for u, p in self.uavs.items()}
        return data


def _params_json(p: UavParams) -> dict[str, Any]:
    from dataclasses import asdict

    return asdict(p)


@cache
def mission_model(registry: Registry) -> type[CoreMission]:
    """The ``Mission`` model: the core sections plus one optional section per plugin."""
    fields: dict[str, Any] = {}
    for plugin in registry:
        if plugin.name == "core" or plugin.Config is None:
            continue
        if plugin.name in CoreMission.model_fields:
            from uavdsl.build.registry import PluginError

            raise PluginError(f"plugin {plugin.name!r} would shadow the core section of that name")
        fields[plugin.name] = (
            Optional[plugin.Config],  # noqa: UP045 - create_model needs a runtime type
            _section_field(plugin),
        )
    model: type[CoreMission] = create_model(  # type: ignore[call-overload]
        "Mission", __base__=CoreMission, __doc__=CoreMission.__doc__, **fields
    )
    return model


def _section_field(plugin: Any) -> Any:
    from pydantic import Field

    doc = (plugin.summary or (plugin.Config.__doc__ or "")).strip()
    return Field(default=None, description=f"Plugin `{plugin.name}`: {doc}")


def load_mission(
    path: str | Path, registry: Registry | None = None, disabled: Sequence[str] = ()
) -> LoadedMission:
    """Read, validate and resolve a mission file; raises :class:`MissionError` with all problems."""
    return _load(read_yaml(path), registry, disabled)


def load_mission_text(
    text: str, file: str = "<string>", registry: Registry | None = None, disabled: Sequence[str] = ()
) -> LoadedMission:
    """Like :func:`load_mission` for YAML text (tests, notebooks)."""
    return _load(parse_yaml(text, file), registry, disabled)


def load_mission_data(
    data: dict[str, Any], file: str = "<data>", registry: Registry | None = None
) -> LoadedMission:
    """Like :func:`load_mission` for already-parsed data, e.g. the normalised mission embedded in
    ``solution.json`` (its ``resolved_uavs`` key is ignored: the fleet is resolved again)."""
    clean = {k: v for k, v in data.items() if k != "resolved_uavs"}
    return _load(YamlDocument(clean, SourceMap(), file), registry, ())


def _load(doc: YamlDocument, registry: Registry | None, disabled: Sequence[str]) -> LoadedMission:
    if registry is None:
        from uavdsl.build.registry import discover

        registry = discover()
    model = mission_model(registry)
    file = doc.file
    try:
        spec = model.model_validate(doc.data)
    except ValidationError as exc:
        raise MissionError(file, _place(doc.source, pydantic_problems(exc, doc.data, model))) from None

    problems: list[Problem] = []
    unknown = [n for n in disabled if n not in registry]
    problems += [error((), f"--disable {n}: no plugin of that name") for n in unknown]
    active, more = _active_plugins(spec, registry, set(disabled) - set(unknown))
    problems += more

    types_, type_problems = resolve_type_specs(spec.uav_types)
    problems += type_problems
    uavs: dict[str, UavParams] = {}
    for idx, u in enumerate(spec.uavs):
        params, found = resolve_uav(u, types_, spec.uav_types, ("uavs", idx))
        problems += found
        if params is not None and u.id not in uavs:
            uavs[u.id] = params
    grid = TimeGrid(spec.time.steps, spec.time.dt, spec.time.fine_steps)
    configs = {
        p.name: (getattr(spec, p.name, None) or p.default_config()) for p in registry.ordered(active)
    }
    loaded = LoadedMission(file, spec, doc.source, uavs, grid, tuple(configs), configs)
    if not any(p.is_error for p in problems):
        for plugin in registry.ordered(active):
            problems += plugin.check(loaded, configs[plugin.name])
    placed = _place(doc.source, problems)
    if any(p.is_error for p in placed):
        raise MissionError(file, placed)
    return LoadedMission(
        file, spec, doc.source, uavs, grid, tuple(configs), configs, [p for p in placed if not p.is_error]
    )


def _active_plugins(
    spec: CoreMission, registry: Registry, disabled: set[str]
) -> tuple[list[str], list[Problem]]:
    problems: list[Problem] = []
    if "core" in disabled:
        problems.append(error((), "the core plugin cannot be disabled"))
        disabled = disabled - {"core"}
    wanted = {"core"}
    for p in registry:
        present = getattr(spec, p.name, None) is not None and p.name != "core"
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
                problems.append(error((name,), f"plugin {name!r} requires {dep!r}, which is disabled"))
            elif dep not in wanted:
                wanted.add(dep)
                stack.append(dep)
    return [p.name for p in registry.ordered(wanted)], problems


def _place(source: SourceMap, problems: Iterable[Problem]) -> list[Problem]:
    return [source.place(p) for p in problems]


# --- pydantic errors → problems --------------------------------------------------------------


def pydantic_problems(exc: ValidationError, data: Any, model: type[BaseModel]) -> list[Problem]:
    """Translate pydantic errors to problems at real YAML paths, with did-you-mean for keys."""
    out: list[Problem] = []
    seen: set[YamlPath] = set()
    for err in exc.errors(include_url=False):
        path = _real_path(err["loc"], data)
        if path in seen:  # one message per place: unions report once per member
            continue
        seen.add(path)
        out.append(error(path, _message(err, path, model)))
    return out


def _real_path(loc: Sequence[str | int], data: Any) -> YamlPath:
    """Drop pydantic's union-member tags from ``loc``, keeping keys that exist in the data."""
    path: list[str | int] = []
    cur = data
    for i, part in enumerate(loc):
        last = i == len(loc) - 1
        if isinstance(cur, dict) and part in cur:
            path.append(part)
            cur = cur[part]
        elif isinstance(cur, list) and isinstance(part, int) and 0 <= part < len(cur):
            path.append(part)
            cur = cur[part]
        elif last and isinstance(cur, dict) and isinstance(part, str) and "[" not in part:
            path.append(part)  # a missing or unknown key
    return tuple(path)


def _message(err: Any, path: YamlPath, model: type[BaseModel]) -> str:
    kind = err["type"]
    msg = str(err["msg"]).removeprefix("Value error, ").removeprefix("Assertion failed, ")
    if kind == "extra_forbidden" and path:
        allowed = _fields_at(model, path[:-1])
        hint = difflib.get_close_matches(str(path[-1]), allowed, n=1, cutoff=0.6)
        known = f"; did you mean {hint[0]!r}?" if hint else (
            f"; allowed: {', '.join(allowed)}" if allowed else ""
        )
        return f"unknown key {path[-1]!r}{known}"
    if kind == "missing":
        return "required key is missing"
    inp = err.get("input")
    if kind in {"float_parsing", "int_parsing", "float_type", "int_type", "bool_type", "string_type"}:
        return f"{msg} (got {inp!r})"
    return msg


def _fields_at(model: type[BaseModel], path: Sequence[str | int]) -> list[str]:
    """Field names of the model(s) found at ``path`` (all union members), for suggestions."""
    current: list[Any] = [model]
    for part in path:
        nxt: list[Any] = []
        for tp in _expand(current):
            if isinstance(tp, type) and issubclass(tp, BaseModel):
                f = tp.model_fields.get(str(part))
                if f is not None:
                    nxt.append(f.annotation)
            else:
                origin = typing.get_origin(tp)
                args = typing.get_args(tp)
                if origin in (list, tuple, Sequence) and args:
                    nxt.extend(args)
                elif origin is dict and len(args) == 2:
                    nxt.append(args[1])
        current = nxt
    names: list[str] = []
    for tp in _expand(current):
        if isinstance(tp, type) and issubclass(tp, BaseModel):
            names += [n for n in tp.model_fields if n not in names]
    return names


def _expand(tps: Iterable[Any]) -> list[Any]:
    out: list[Any] = []
    for tp in tps:
        origin = typing.get_origin(tp)
        if origin is typing.Annotated:
            out += _expand([typing.get_args(tp)[0]])
        elif origin in (typing.Union, types.UnionType):
            out += _expand(typing.get_args(tp))
        else:
            out.append(tp)
    return out
