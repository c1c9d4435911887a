"""From a mission file to a validated :class:`ResolvedMission` (or every problem at once).

Steps: YAML with positions (:mod:`uavdsl.mission.source`) → the pydantic model of the core plus
every registered plugin's section (:mod:`.schema_model`) → the active plugins
(:mod:`.activation`) → UAV types resolved (:mod:`uavdsl.mission.fleet`) → semantic checks of the
core and of every active plugin → the plugins resolved once (:mod:`uavdsl.contract.resolved`)
→ the objective's weights (:mod:`.weights`) → the solver settings against this machine and
HiGHS (:mod:`.solver_options`) → the estimated model size against ``solver.max_model``
(:mod:`.size`). Problems carry their YAML path and line/column.

The registry is discovered here, once, unless the caller passes one; everything downstream
takes it from the mission.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, TypeVar

from pydantic import ValidationError

from uavdsl.contract.plugin import CORE, call
from uavdsl.contract.registry import Registry, discover
from uavdsl.contract.resolved import ResolvedMission, resolve
from uavdsl.loading.resolution import plugins_and_fleet
from uavdsl.loading.salvage import salvaged_problems
from uavdsl.loading.schema_model import mission_model
from uavdsl.loading.size import size_problems
from uavdsl.loading.solver_options import solver_problems
from uavdsl.loading.weights import objective_weight_problems
from uavdsl.mission.base import Section
from uavdsl.mission.fleet import resolve_type_specs, resolve_uav
from uavdsl.mission.geo import (
    AREA_KEY,
    BASE_KEY,
    FRAME_KEY,
    NEEDS_ORIGIN,
    NOTES_KEY,
    LocalFrame,
    frame_for,
)
from uavdsl.mission.loaded import LoadedMission
from uavdsl.mission.model import CoreMission, UavSpec, UavTypeSpec, Waypoint
from uavdsl.mission.problems import MissionError, Problem, YamlPath, error, quoted
from uavdsl.mission.source import SourceMap, YamlDocument, parse_document, read_document
from uavdsl.mission.validation_errors import place, pydantic_problems
from uavdsl.timegrid import TimeGrid

_S = TypeVar("_S", bound=Section)


def load_mission(
    path: str | Path,
    registry: Registry | None = None,
    disabled: Sequence[str] = (),
    steps: int | None = None,
    formulation: str | None = None,
) -> ResolvedMission:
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
) -> ResolvedMission:
    """Like :func:`load_mission` for YAML text (tests, notebooks)."""
    return _load(parse_document(text, file), registry, disabled, to_solve=True)


#: How problems of the mission embedded in a solution.json name their file.
EMBEDDED = "<solution.json mission>"


def load_mission_data(
    data: dict[str, Any], file: str = "<data>", registry: Registry | None = None
) -> ResolvedMission:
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
        disabled = [p.name for p in registry if p.name != CORE and p.name not in was_on]
    return _load(YamlDocument(clean, SourceMap(), file), registry, disabled, to_solve=False)


def _load(
    doc: YamlDocument, registry: Registry | None, disabled: Sequence[str], to_solve: bool
) -> ResolvedMission:
    if registry is None:
        registry = discover()
    model = mission_model(registry)
    file = doc.file
    problems = [*doc.problems, *_unrepresentable(doc.data, ())]
    data, area_derived, area_problems = _with_area(_without_surrogates(doc.data))
    problems += [p for p in area_problems if not any(_under(p.path, q.path) for q in problems)]
    notes: list[Problem] = []  # warnings of the validators (an imported zone repaired, ...)
    try:
        spec = _validate(model, data, _folder(file), notes)
    except ValidationError as exc:
        bad = [p.path for p in problems]
        problems += [
            p
            for p in pydantic_problems(exc, doc.data, model)
            if not any(p.path[: len(b)] == b for b in bad)
        ]
    if any(p.path[:1] == ("origin",) for p in problems):  # the follow-ups of a bad origin
        problems = [p for p in problems if not p.message.endswith(NEEDS_ORIGIN)]
    if problems:  # with the semantic problems of what can still be read (salvage.py)
        problems += salvaged_problems(
            data,
            problems,
            lambda rest: _validate(model, rest, _folder(file)),
            model,
            registry,
            disabled,
            file,
            doc.source,
        )
        raise MissionError(file, place(doc.source, problems))
    problems += notes

    active, uavs, more = plugins_and_fleet(spec, registry, disabled)
    problems += more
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
    loaded = LoadedMission(
        file, spec, doc.source, uavs, grid, tuple(configs), configs, area_derived=area_derived
    )
    # The core's checks cope with UAVs whose type did not resolve; a plugin may assume a fleet.
    complete = not any(p.is_error for p in problems)
    for plugin in registry.ordered(active):
        if complete or plugin.name == CORE:
            problems += call(plugin, "check", loaded, configs[plugin.name])
    if to_solve:
        problems += solver_problems(spec.solver)
    if any(p.is_error for p in problems):
        raise MissionError(file, place(doc.source, problems))
    plugins = resolve(loaded, registry)  # a PluginError when two plugins replace one member
    problems += objective_weight_problems(loaded, plugins)
    if to_solve:  # last: the estimate assumes an otherwise valid mission
        problems += size_problems(loaded, plugins)
    placed = place(doc.source, problems)
    if any(p.is_error for p in placed):
        raise MissionError(file, placed)
    warnings = [p for p in placed if not p.is_error]
    return ResolvedMission(
        file,
        spec,
        doc.source,
        uavs,
        grid,
        tuple(configs),
        configs,
        warnings,
        area_derived=area_derived,
        plugins=plugins,
    )


#: How far (km) a derived area reaches beyond the outermost positions, on top of the largest
#: sensor radius: room to turn and to fly round a zone near the edge (docs/geography.md).
DERIVED_AREA_MARGIN_KM = 10.0


def _with_area(data: Any) -> tuple[Any, bool, list[Problem]]:
    """``data`` with its ``area`` derived when a mission with an ``origin`` leaves it out (and
    whether it was), or the error that says why there is none. The area must be known before
    the main validation: imported airspaces are clipped to it (``AREA_KEY``)."""
    if not isinstance(data, dict) or "area" in data:
        return data, False, []
    frame = frame_for(data)
    if frame is None:  # no origin, or an invalid one (then this error is dropped with the rest)
        message = (
            "required key 'area' is missing: write `area: {min: [x, y, z], max: [x, y, z]}` "
            "(km) or a {south, west, north, east, ceiling} box; an area left out is derived "
            f"from the positions, which {NEEDS_ORIGIN}"
        )
        return data, False, [error(("area",), message)]
    derived = derived_area(data, frame)
    if derived is None:
        message = (
            "left out, and it cannot be derived from the positions while the UAVs (their "
            "positions or types) have errors: fix those, or write `area`"
        )
        return data, False, [error(("area",), message)]
    return {**data, "area": {"min": list(derived[0]), "max": list(derived[1])}}, True, []


def _under(path: YamlPath, parent: YamlPath) -> bool:
    return path[: len(parent)] == parent


def derived_area(
    data: dict[str, Any], frame: LocalFrame
) -> tuple[tuple[float, float, float], tuple[float, float, float]] | None:
    """The area of a mission that leaves it out: the box holding every position (UAV start,
    end and ground station; waypoints), grown horizontally by the largest sensor radius (of
    the fleet's types and the waypoints' radii) plus :data:`DERIVED_AREA_MARGIN_KM`, from the
    ground (``z = 0``) to the fleet's highest service ceiling (or a higher position), corners
    rounded outward to the metre. Reads only what it needs, each UAV, type and waypoint on its
    own (the main validation reports the invalid ones); ``None`` when no UAV resolves."""
    context = {FRAME_KEY: frame}

    def valid(model: type[_S], raw: Any) -> _S | None:
        try:
            return model.model_validate_json(json.dumps(raw), strict=True, context=context)
        except (ValidationError, TypeError, ValueError, RecursionError):
            return None

    raw_types = data.get("uav_types")
    user_types = {
        name: spec
        for name, raw in (raw_types.items() if isinstance(raw_types, dict) else ())
        if isinstance(name, str) and (spec := valid(UavTypeSpec, raw)) is not None
    }
    types_, _ = resolve_type_specs(user_types)
    points: list[tuple[float, float, float]] = []
    ceilings: list[float] = []
    radii: list[float] = []
    raw_uavs = data.get("uavs")
    for idx, raw in enumerate(raw_uavs if isinstance(raw_uavs, list) else ()):
        uav = valid(UavSpec, raw)
        if uav is None:
            continue
        points += [p for p in (uav.start, uav.end, uav.ground_station) if p is not None]
        params, _ = resolve_uav(uav, types_, user_types, ("uavs", idx))
        if params is not None:
            ceilings.append(params.max_altitude)
            radii.append(params.sensor_radius)
    raw_waypoints = data.get("waypoints")
    for raw in raw_waypoints if isinstance(raw_waypoints, list) else ():
        waypoint = valid(Waypoint, raw)
        if waypoint is None:
            continue
        points.append(waypoint.position)
        if isinstance(waypoint.radius, dict):
            radii += waypoint.radius.values()
        elif waypoint.radius is not None:
            radii.append(waypoint.radius)
    if not points or not ceilings:
        return None
    grow = max(radii, default=0.0) + DERIVED_AREA_MARGIN_KM
    top = max(max(ceilings), *(p[2] for p in points))
    low = (min(p[0] for p in points) - grow, min(p[1] for p in points) - grow, 0.0)
    high = (max(p[0] for p in points) + grow, max(p[1] for p in points) + grow, top)
    return (
        (_metre(low[0], math.floor), _metre(low[1], math.floor), 0.0),
        (_metre(high[0], math.ceil), _metre(high[1], math.ceil), _metre(high[2], math.ceil)),
    )


def _metre(km: float, direction: Callable[[float], int]) -> float:
    """``km`` rounded to the metre, outward (``math.floor`` below, ``math.ceil`` above)."""
    return direction(round(km * 1000.0, 6)) / 1000.0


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
