"""From a mission file to a validated :class:`LoadedMission` (or every problem at once).

Steps: YAML with positions (:mod:`.source`) → the pydantic model of the core plus every
registered plugin's section → UAV types resolved (:mod:`.fleet`) → semantic checks of the core
and of every active plugin → the solver settings against this machine and HiGHS → the estimated
model size against ``solver.max_model`` (:mod:`.size`). Problems carry their YAML path and
line/column.
"""

from __future__ import annotations

import difflib
import json
import math
import os
import re
import sys
import tempfile
import types
import typing
from collections.abc import Iterable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Any, Optional

from pydantic import BaseModel, ValidationError, create_model

from uavdsl.contract.plugin import PluginError, call
from uavdsl.contract.registry import Registry, discover, replacements
from uavdsl.mission.fleet import UavParams, resolve_type_specs, resolve_uav
from uavdsl.mission.geo import AREA_KEY, BASE_KEY, FRAME_KEY, NEEDS_ORIGIN, NOTES_KEY, frame_for
from uavdsl.mission.model import CoreMission, SolverOptions
from uavdsl.mission.problems import MissionError, Problem, YamlPath, error, quoted, warning
from uavdsl.mission.source import SourceMap, YamlDocument, parse_document, read_document
from uavdsl.timegrid import TimeGrid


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

    def sensor_radius(self, w_index: int, u: UavParams) -> float:
        """``δ_{u,w}``: waypoint ``w_index``'s radius for this UAV id, its type, or the type's
        sensor radius."""
        r = self.spec.waypoints[w_index].radius
        if r is None:
            return u.sensor_radius
        if isinstance(r, dict):
            value = r.get(u.id, r.get(u.type_name))
            return u.sensor_radius if value is None else float(value)
        return float(r)

    def normalised(self) -> dict[str, Any]:
        """The mission as solved: every value in model units (km, h, kg), defaults filled in."""
        data = self.spec.model_dump(mode="json", exclude_none=True)
        data["resolved_uavs"] = {u: _params_json(p) for u, p in self.uavs.items()}
        data["active_plugins"] = list(self.active)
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
    path: str | Path,
    registry: Registry | None = None,
    disabled: Sequence[str] = (),
    steps: int | None = None,
    formulation: str | None = None,
) -> LoadedMission:
    """Read, validate and resolve a mission file; raises :class:`MissionError` with all problems.
    ``steps`` replaces ``time.steps`` (a search over the horizon ``T``, e.g. ``uavdsl rcp
    solve``), ``formulation`` the mission's (``uavdsl solve --formulation``); problems are
    still placed in the file."""
    doc = read_document(path)
    if isinstance(doc.data, dict) and (steps is not None or formulation is not None):
        data = dict(doc.data)
        if steps is not None and isinstance(data.get("time"), dict):
            data["time"] = {**data["time"], "steps": steps}
        if formulation is not None:
            data["formulation"] = formulation
        doc = YamlDocument(data, doc.source, doc.file, doc.problems)
    return _load(doc, registry, disabled, to_solve=True)


def load_mission_text(
    text: str,
    file: str = "<string>",
    registry: Registry | None = None,
    disabled: Sequence[str] = (),
) -> LoadedMission:
    """Like :func:`load_mission` for YAML text (tests, notebooks)."""
    return _load(parse_document(text, file), registry, disabled, to_solve=True)


#: How problems of the mission embedded in a solution.json name their file.
EMBEDDED = "<solution.json mission>"


def load_mission_data(
    data: dict[str, Any], file: str = "<data>", registry: Registry | None = None
) -> LoadedMission:
    """Like :func:`load_mission` for already-parsed data, e.g. the normalised mission embedded in
    ``solution.json``: its ``resolved_uavs`` are resolved again, and plugins missing from its
    ``active_plugins`` (turned off with ``--disable`` for that solve) stay off.

    Such a mission was solved already, maybe elsewhere: what only matters for building and
    solving it here (threads against this machine's cores, HiGHS options against this HiGHS,
    the size guard) is not checked, so a solution can be verified on any machine."""
    clean = {k: v for k, v in data.items() if k not in ("resolved_uavs", "active_plugins")}
    disabled: list[str] = []
    if "active_plugins" in data:
        names = data["active_plugins"]
        if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
            message = f"must be a list of plugin names, got {quoted(names)}"
            raise MissionError(file, [error(("active_plugins",), message)])
        if registry is None:
            registry = discover()
        was_on = set(names)
        disabled = [p.name for p in registry if p.name != "core" and p.name not in was_on]
    return _load(YamlDocument(clean, SourceMap(), file), registry, disabled, to_solve=False)


def _load(
    doc: YamlDocument, registry: Registry | None, disabled: Sequence[str], to_solve: bool
) -> LoadedMission:
    if registry is None:
        registry = discover()
    model = mission_model(registry)
    file = doc.file
    problems = [*doc.problems, *_unrepresentable(doc.data, ())]
    notes: list[Problem] = []  # warnings of the validators (an imported zone repaired, ...)
    try:
        spec = _validate(model, _without_surrogates(doc.data), _folder(file), notes)
    except ValidationError as exc:
        bad = [p.path for p in problems]
        problems += [
            p
            for p in pydantic_problems(exc, doc.data, model)
            if not any(p.path[: len(b)] == b for b in bad)
        ]
    if any(p.path[:1] == ("origin",) for p in problems):  # the follow-ups of a bad origin
        problems = [p for p in problems if not p.message.endswith(NEEDS_ORIGIN)]
    if problems:
        raise MissionError(file, _place(doc.source, problems))
    problems += notes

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
    configs: dict[str, Any] = {}
    for p in registry.ordered(active):
        section = getattr(spec, p.name, None)
        try:
            configs[p.name] = section if section is not None else p.default_config()
        except ValidationError:
            problems.append(error((p.name,), f"plugin {p.name!r} is needed here: add its section"))
            configs[p.name] = None
    for p in registry.ordered(active):  # the parameters as the active features see them
        if configs[p.name] is not None or p.Config is None:
            uavs = {uid: call(p, "adjust_uav", u, configs[p.name]) for uid, u in uavs.items()}
    loaded = LoadedMission(file, spec, doc.source, uavs, grid, tuple(configs), configs)
    # The core's checks cope with UAVs whose type did not resolve; a plugin may assume a fleet.
    complete = not any(p.is_error for p in problems)
    for plugin in registry.ordered(active):
        if complete or plugin.name == "core":
            problems += call(plugin, "check", loaded, configs[plugin.name])
    if to_solve:
        problems += solver_problems(spec.solver)
    if not any(p.is_error for p in problems):
        problems += objective_weight_problems(loaded, registry)
        if to_solve:  # last: the estimate assumes an otherwise valid mission
            from uavdsl.mission.size import size_problems

            problems += size_problems(loaded)
    placed = _place(doc.source, problems)
    if any(p.is_error for p in placed):
        raise MissionError(file, placed)
    warnings = [p for p in placed if not p.is_error]
    return LoadedMission(file, spec, doc.source, uavs, grid, tuple(configs), configs, warnings)


def _area_bounds(data: Any, frame: Any) -> tuple[Any, Any] | None:
    """The mission area's corners (km) if ``area`` is valid, for sections that clip to it
    (imported airspaces); ``None`` otherwise (the area's own errors are reported where it is)."""
    from uavdsl.mission.geo import box_data
    from uavdsl.mission.model import Area

    if not isinstance(data, dict):
        return None
    try:
        area = Area.model_validate(box_data(data.get("area"), frame), context={FRAME_KEY: frame})
    except ValueError:
        return None
    return (area.min, area.max)


def _validate(
    model: type[CoreMission],
    data: Any,
    base: Path | None = None,
    notes: list[Problem] | None = None,
) -> CoreMission:
    """Strict validation (no ``yes`` for 1, no ``"3"`` for 3) of JSON-like data.

    Strict pydantic refuses lists for tuples in Python mode, so the data goes through JSON, where
    arrays are fine; data that is not JSON-like (a Python caller's) is validated leniently.
    A valid ``origin`` goes into the context, so ``{lat, lon, alt}`` positions convert; so do
    the area (for clipping) and the mission's folder ``base`` (files a section names); the
    validators' warnings are appended to ``notes``.
    """
    frame = frame_for(data)
    context = {
        FRAME_KEY: frame,
        AREA_KEY: _area_bounds(data, frame),
        BASE_KEY: base,
        NOTES_KEY: notes if notes is not None else [],
    }
    try:
        text = json.dumps(data)
    except (TypeError, ValueError, RecursionError):
        return model.model_validate(data, context=context)
    return model.model_validate_json(text, strict=True, context=context)


def _folder(file: str) -> Path:
    """The folder of a mission file (files it names are relative to it); the working folder
    for text and data that come from no file."""
    path = Path(file)
    return path.parent if path.is_file() else Path.cwd()


_SURROGATE = re.compile("[\ud800-\udfff]")


def _unrepresentable(data: Any, path: YamlPath) -> list[Problem]:
    """Values no mission may hold: ``.nan`` and ``.inf`` (no value may be infinite or
    undefined), and text with a lone UTF-16 surrogate (a ``"\\udc80"`` escape is no character:
    it cannot be written to JSON, UTF-8 or any export)."""
    if isinstance(data, float) and not math.isfinite(data):
        return [error(path, f"must be a finite number, got {data}")]
    if isinstance(data, str):
        found = _SURROGATE.search(data)
        if found is None:
            return []
        code = f"\\u{ord(found.group()):04x}"
        return [
            error(
                path,
                f"the text holds the escape {code}, half of a UTF-16 surrogate pair and no "
                f"character (at position {found.start()}); remove it or write the character",
            )
        ]
    if isinstance(data, dict):
        out = [p for k, v in data.items() for p in _unrepresentable(v, (*path, k))]
        return out + [p for k in data if isinstance(k, str) for p in _unrepresentable(k, path)]
    if isinstance(data, list):
        return [p for i, v in enumerate(data) for p in _unrepresentable(v, (*path, i))]
    return []


def _without_surrogates(data: Any) -> Any:
    """``data`` with every lone surrogate replaced by U+FFFD, so that the rest of a mission that
    :func:`_unrepresentable` refuses is still validated (JSON cannot carry a lone surrogate)."""
    if isinstance(data, str):
        return _SURROGATE.sub("\ufffd", data)
    if isinstance(data, dict):
        return {_without_surrogates(k): _without_surrogates(v) for k, v in data.items()}
    if isinstance(data, list):
        return [_without_surrogates(v) for v in data]
    return data


def _position(p: Problem) -> tuple[int, int]:
    return (p.line or 0, p.column or 0)


def objective_weight_problems(mission: LoadedMission, registry: Registry) -> list[Problem]:
    """(29)–(30): warn when the subordinate objective terms could outweigh the smallest score.

    Each active plugin reports the largest penalty and reward of its terms; terms another
    plugin replaces (e.g. the fuel term of (3) by that of (3')) do not count.
    """
    if not mission.spec.waypoints:
        return []
    plugins = registry.ordered(mission.active)
    try:
        replaced = replacements(plugins, registry)
    except PluginError:
        return []  # conflicting plugins: the build reports it
    penalty: dict[str, float] = {}
    reward: dict[str, float] = {}
    for p in plugins:
        bounds = call(p, "objective_bounds", mission, mission.configs[p.name])
        for term, (neg, pos) in bounds.items():
            if term not in replaced:
                penalty[term], reward[term] = neg, pos
    smallest = min(w.score for w in mission.spec.waypoints)
    out = []
    for kind, parts, eq in (("penalties", penalty, "(29)"), ("rewards", reward, "(30)")):
        total = sum(parts.values())
        if total >= smallest:
            detail = ", ".join(f"{t.split('.')[-1]} {v:.3g}" for t, v in parts.items() if v)
            out.append(
                warning(
                    ("objective",),
                    f"the subordinate {kind} can add up to {total:.3g} ({detail}), not less than "
                    f"the smallest waypoint score {smallest:g} {eq}: a waypoint may be skipped "
                    "to save them; raise the M weights",
                )
            )
    return out


# --- the solver section against this machine and this HiGHS ------------------------------------

#: HiGHS options that uavdsl sets from its own ``solver`` keys: giving them as raw options would
#: fight with those (and solution.json would record a seed or gap that was not used).
RESERVED_OPTIONS = {
    "time_limit": "time_limit",
    "mip_rel_gap": "gap",
    "threads": "threads",
    "random_seed": "seed",
}


def available_cores() -> int:
    """CPU cores this process may run on (its affinity mask where the OS has one)."""
    if hasattr(os, "sched_getaffinity"):
        return len(os.sched_getaffinity(0)) or 1
    return os.cpu_count() or 1


def solver_problems(solver: SolverOptions) -> list[Problem]:
    """``threads`` within the machine's cores (HiGHS hangs starting 100000 threads) and every raw
    option known to HiGHS with a value of its type and range."""
    out: list[Problem] = []
    cores = available_cores()
    if solver.threads is not None and solver.threads > cores:
        out.append(
            error(
                ("solver", "threads"),
                f"must be at most {cores} (the CPU cores available on this machine); "
                f"got {solver.threads}",
            )
        )
    if solver.race > cores:
        out.append(
            error(
                ("solver", "race"),
                f"must be at most {cores} (one racer per CPU core available on this machine); "
                f"got {solver.race}",
            )
        )
    for name, value in solver.options.items():
        path = ("solver", "options", name)
        if name in RESERVED_OPTIONS:
            key = RESERVED_OPTIONS[name]
            most = f", at most {cores} here" if name == "threads" else ""
            out.append(
                error(
                    path,
                    f"{name!r} is set by uavdsl from solver.{key}; give solver.{key} instead "
                    f"(so that solution.json records the value used{most})",
                )
            )
            continue
        message = highs_option_problem(name, value)
        if message:
            out.append(error(path, message))
    return out


@dataclass(frozen=True)
class _HighsOptions:
    """HiGHS's option list: a silent scratch instance to try values on, and, where HiGHS writes
    them out (its non-advanced options), each option's description and range."""

    scratch: Any  # highspy.Highs
    ok: Any  # highspy.HighsStatus.kOk
    described: dict[str, tuple[str, str | None]]
    """Name → (description, range such as ``[0, 1]``)."""
    names: tuple[str, ...]
    """Every name known, for did-you-mean."""


_KIND_TEXT = {"kBool": "true or false", "kInt": "a whole number", "kDouble": "a number"}


def highs_option_problem(name: str, value: bool | int | float | str) -> str | None:
    """Why HiGHS would refuse ``name: value``, or ``None`` (also when highspy is missing)."""
    info = _highs_options()
    if info is None:
        return None
    h = info.scratch
    status, kind = h.getOptionType(name)
    if status != info.ok:
        hint = difflib.get_close_matches(name, info.names, n=1, cutoff=0.6)
        if hint and hint[0] in RESERVED_OPTIONS:
            key = RESERVED_OPTIONS[hint[0]]
            return f"unknown HiGHS option {name!r}; did you mean solver.{key}?"
        return f"unknown HiGHS option {name!r}" + (f"; did you mean {hint[0]!r}?" if hint else "")
    wanted = kind.name
    fits = {
        "kBool": isinstance(value, bool),
        "kInt": isinstance(value, int) and not isinstance(value, bool),
        "kDouble": isinstance(value, int | float) and not isinstance(value, bool),
        "kString": isinstance(value, str),
    }.get(wanted, True)
    shown = str(value).lower() if isinstance(value, bool) else repr(value)
    if not fits:
        return f"HiGHS option {name!r} takes {_KIND_TEXT.get(wanted, 'a string')}; got {shown}"
    if wanted == "kString" and name.endswith("_file"):
        return None  # any path is fine, and setting log_file would create the file right now
    h.resetOptions()
    h.setOptionValue("output_flag", False)
    try:
        ok = h.setOptionValue(name, value) == info.ok
    except (TypeError, ValueError, OverflowError):
        ok = False
    if ok:
        return None
    description, bounds = info.described.get(name, ("", None))
    if bounds is not None:
        return f"HiGHS option {name!r} must lie in {bounds}; got {shown}"
    tail = f" ({description})" if description else ""
    return f"HiGHS refuses {shown} for option {name!r}{tail}"


@cache
def _highs_options() -> _HighsOptions | None:
    try:
        import highspy
    except ImportError:  # pragma: no cover - highspy is a dependency
        return None
    with _quiet_stdout():  # HiGHS prints its banner on the first instance of a process
        h = highspy.Highs()  # type: ignore[no-untyped-call]
    h.setOptionValue("output_flag", False)
    with tempfile.TemporaryDirectory() as folder:
        listing = os.path.join(folder, "options.txt")
        h.writeOptions(listing)
        text = Path(listing).read_text(encoding="utf-8", errors="replace")
    described: dict[str, tuple[str, str | None]] = {}
    lines = text.splitlines()
    for i, line in enumerate(lines):
        m = re.fullmatch(r"(\w+) = .*", line)
        if m and i >= 2 and lines[i - 1].startswith("# ["):
            bounds = re.search(r"range: [\[{]([^\]}]*)[\]}]", lines[i - 1])
            interval = f"[{bounds[1]}]" if bounds else None  # HiGHS writes {a, b} for integers
            described[m[1]] = (lines[i - 2].lstrip("# ").strip(), interval)
    names = {*described, *(a for a in dir(highspy.HighsOptions()) if not a.startswith("_"))}
    return _HighsOptions(h, highspy.HighsStatus.kOk, described, tuple(sorted(names)))


@contextmanager
def _quiet_stdout() -> Iterator[None]:
    """Silence file descriptor 1 (C code writes there directly, past ``sys.stdout``)."""
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1)
        os.close(null)
        yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)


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
                problems.append(
                    error((name,), f"plugin {name!r} requires {dep!r}, which is disabled")
                )
            elif dep not in wanted:
                wanted.add(dep)
                stack.append(dep)
    return [p.name for p in registry.ordered(wanted)], problems


def _place(source: SourceMap, problems: Iterable[Problem]) -> list[Problem]:
    """Problems with line/column, in file order."""
    return sorted((source.place(p) for p in problems), key=_position)


# --- pydantic errors → problems --------------------------------------------------------------

#: Errors that say the value has the wrong kind (rather than a wrong value of the right kind).
_KIND_ERRORS = {
    "model_type": "a mapping",
    "model_attributes_type": "a mapping",
    "dict_type": "a mapping",
    "list_type": "a list",
    "tuple_type": "a list",
    "int_type": "a whole number",
    "int_parsing": "a whole number",
    "int_from_float": "a whole number",
    "float_type": "a number",
    "float_parsing": "a number",
    "bool_type": "true or false",
    "bool_parsing": "true or false",
    "string_type": "a string",
}
_LIMITS = {
    "greater_than": ">",
    "greater_than_equal": ">=",
    "less_than": "<",
    "less_than_equal": "<=",
}
_IDENTIFIER = r"^[A-Za-z0-9_.\-]+$"


@dataclass
class _Error:
    path: YamlPath
    union: tuple[YamlPath, str] | None  # (where, member) when pydantic tried several types
    err: Any


def pydantic_problems(exc: ValidationError, data: Any, model: type[BaseModel]) -> list[Problem]:
    """Translate pydantic errors to problems at real YAML paths, with did-you-mean for keys.

    Where a value may have one of several types (a union), only the member that fits the value's
    kind speaks; when none fits, one message lists what would.
    """
    errors = [_Error(*_real_path(e, data), e) for e in exc.errors(include_url=False)]
    unions: dict[YamlPath, dict[str, list[_Error]]] = {}
    for e in errors:
        if e.union is not None:
            unions.setdefault(e.union[0], {}).setdefault(e.union[1], []).append(e)
    out: dict[YamlPath, str] = {}
    for e in errors:
        if e.path in out:
            continue  # one message per place
        if e.union is None:
            out[e.path] = _message(e, errors, data, model)
            continue
        where, members = e.union[0], unions[e.union[0]]
        if where in out:
            continue
        fitting = [m for m in members.values() if not all(_is_kind_error(x, where) for x in m)]
        if fitting:
            best = max(fitting, key=lambda m: max((_suggest(x.err) != "", len(x.path)) for x in m))
            for x in best:
                out.setdefault(x.path, _message(x, best, data, model))
        else:
            wanted = [_expected(m[0], data, model) for m in members.values()]
            out[where] = f"expected {', or '.join(dict.fromkeys(wanted))}; got {_show(e.err)}"
    for path, message in list(out.items()):  # a misspelt required key is one problem, not two
        typo = re.search(r"; did you mean '(.+)'\?$", message)
        fixed = (*path[:-1], typo[1]) if typo and message.startswith("unknown key") else None
        if fixed is not None and out.get(fixed, "").startswith("required key"):
            del out[fixed]
    return [error(path, message) for path, message in out.items()]


def _real_path(err: Any, data: Any) -> tuple[YamlPath, tuple[YamlPath, str] | None]:
    """The YAML path of an error, and the first union member tag that pydantic put into ``loc``."""
    path: list[str | int] = []
    union: tuple[YamlPath, str] | None = None
    cur = data
    loc = err["loc"]
    for i, part in enumerate(loc):
        in_dict = isinstance(cur, dict) and part in cur
        if in_dict or (isinstance(cur, list) and isinstance(part, int) and 0 <= part < len(cur)):
            cur = cur[part]
        elif i == len(loc) - 1 and err["type"] == "missing":
            if isinstance(part, str):
                path.append(part)  # a missing key; a missing list item stays at the list
            break
        else:
            if union is None and part != "[key]":
                union = (tuple(path), str(part))
            continue
        path.append(part)
    return tuple(path), union


def _is_kind_error(e: _Error, where: YamlPath) -> bool:
    """True when the value is not of the kind this union member wants (a close literal is)."""
    msg = str(e.err["msg"]).removeprefix("Value error, ")
    literal = e.err["type"] == "literal_error" and not _suggest(e.err)
    return e.path == where and (
        e.err["type"] in _KIND_ERRORS or literal or msg.startswith("expected ")
    )


def _suggest(err: Any) -> str:
    """``; did you mean 'gross'?`` for a string close to one of a literal's options."""
    if err["type"] != "literal_error" or not isinstance(err.get("input"), str):
        return ""
    options = re.findall(r"'([^']*)'", str((err.get("ctx") or {}).get("expected", "")))
    close = difflib.get_close_matches(err["input"], options, n=1, cutoff=0.6)
    return f"; did you mean {close[0]!r}?" if close else ""


def _expected(e: _Error, data: Any, model: type[BaseModel]) -> str:
    """What one union member wanted, e.g. ``a list`` or ``'auto'``."""
    kind = e.err["type"]
    if kind == "literal_error":
        return str(e.err.get("ctx", {}).get("expected", "another value"))
    if kind in {"model_type", "model_attributes_type"}:
        return _mapping_of(e.path, model)
    if kind in _KIND_ERRORS:
        return _KIND_ERRORS[kind]
    msg = str(e.err["msg"]).removeprefix("Value error, ").removeprefix("expected ")
    return msg.split(", got ")[0].split(", not ")[0]


def _mapping_of(path: YamlPath, model: type[BaseModel]) -> str:
    keys = _fields_at(model, path)
    return f"a mapping ({', '.join(keys)})" if 0 < len(keys) <= 6 else "a mapping"


def _show(err: Any) -> str:
    """The offending input, short: ``'ten'``, ``3.5``, ``a list``, ``null``."""
    value = err.get("input")
    if value is None:
        return "null"
    if isinstance(value, bool):
        return f"a boolean ({str(value).lower()})"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list | tuple):
        return "a list"
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def _message(e: _Error, group: Sequence[_Error], data: Any, model: type[BaseModel]) -> str:
    err, path = e.err, e.path
    kind = err["type"]
    ctx = err.get("ctx") or {}
    inp = err.get("input")
    msg = str(err["msg"]).removeprefix("Value error, ").removeprefix("Assertion failed, ")
    if "[key]" in err["loc"]:  # a mapping key (a name) that the model refuses
        plain = _message(_Error(path, None, {**err, "loc": ()}), [], data, model)
        return f"invalid name {path[-1]!r}: {plain.split('; got ')[0]}"
    if kind == "extra_forbidden" and path:
        allowed = _fields_at(model, path[:-1])
        hint = difflib.get_close_matches(str(path[-1]), allowed, n=1, cutoff=0.6)
        if hint:
            return f"unknown key {path[-1]!r}; did you mean {hint[0]!r}?"
        return f"unknown key {path[-1]!r}" + (f"; allowed: {', '.join(allowed)}" if allowed else "")
    if kind == "missing":
        if isinstance(err["loc"][-1], int):  # a tuple such as [x, y, z] that is too short
            n = 1 + max(x.err["loc"][-1] for x in group if x.path == path and x.err["type"] == kind)
            return f"expected {n} values, got {len(_at(data, path))}"
        return f"required key {path[-1]!r} is missing" if path else "required key is missing"
    if kind in {"model_type", "model_attributes_type"}:
        return f"expected {_mapping_of(path, model)}; got {_show(err)}"
    with_unit = isinstance(inp, str) and re.match(r"\s*[-+]?[0-9.]+\s*[^\d\s]", inp)
    if kind in {"int_parsing", "int_type", "int_from_float"} and with_unit:
        return f"expected a plain whole number without a unit; got {_show(err)}"
    if kind in _KIND_ERRORS:
        quote = " (quote it to make it text)" if kind == "string_type" and _scalar(inp) else ""
        return f"expected {_KIND_ERRORS[kind]}; got {_show(err)}{quote}"
    if kind in _LIMITS:
        limit = next(iter(ctx.values()), "?")
        limit = f"{limit:g}" if isinstance(limit, float) else limit  # ints in full
        return f"must be {_LIMITS[kind]} {limit}; got {_show(err)}"
    if kind == "literal_error":
        expected = ctx.get("expected", "another value")
        return f"expected {expected}; got {_show(err)}{_suggest(err)}"
    if kind in {"too_short", "too_long"}:
        n = ctx.get("min_length" if kind == "too_short" else "max_length")
        got = ctx.get("actual_length")
        if str(ctx.get("field_type")) == "Tuple":
            return f"expected {n} values, got {got}"
        bound = "at least" if kind == "too_short" else "at most"
        return f"needs {bound} {n} entr{'y' if n == 1 else 'ies'}, got {got}"
    if kind == "string_too_short":
        return "must not be empty"
    if kind == "string_too_long":
        return f"must be at most {ctx.get('max_length')} characters long; got {len(str(inp))}"
    if kind == "string_pattern_mismatch":
        if ctx.get("pattern") == _IDENTIFIER:
            return f"use only letters, digits, '_', '.' and '-'; got {_show(err)}"
        return f"must match the pattern {ctx.get('pattern')}; got {_show(err)}"
    return msg


def _scalar(value: Any) -> bool:
    return isinstance(value, int | float | bool)


def _at(data: Any, path: YamlPath) -> Any:
    for part in path:
        data = data[part]
    return data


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
