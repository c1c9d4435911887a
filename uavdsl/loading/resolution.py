"""The first step of the semantic stage, shared by the loader and the salvage of a mission the
schema refused in parts: which plugins are active, and the fleet with its UAV types resolved."""

from __future__ import annotations

from collections.abc import Sequence

from uavdsl.contract.registry import Registry
from uavdsl.loading.activation import active_plugins
from uavdsl.mission.fleet import UavParams, resolve_type_specs, resolve_uav
from uavdsl.mission.model import CoreMission
from uavdsl.mission.problems import Problem, error


def plugins_and_fleet(
    spec: CoreMission, registry: Registry, disabled: Sequence[str]
) -> tuple[list[str], dict[str, UavParams], list[Problem]]:
    """The active plugins (build order), every UAV whose type resolves (the first of a repeated
    id), and the problems: ``--disable`` of an unknown plugin, activation, types and UAVs."""
    unknown = [n for n in disabled if n not in registry]
    problems = [error((), f"--disable {n}: no plugin of that name") for n in unknown]
    active, found = active_plugins(spec, registry, set(disabled) - set(unknown))
    problems += found
    types_, found = resolve_type_specs(spec.uav_types)
    problems += found
    uavs: dict[str, UavParams] = {}
    for idx, u in enumerate(spec.uavs):
        params, found = resolve_uav(u, types_, spec.uav_types, ("uavs", idx))
        problems += found
        if params is not None and u.id not in uavs:
            uavs[u.id] = params
    return active, uavs, problems
