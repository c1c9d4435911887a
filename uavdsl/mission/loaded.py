"""A validated mission as plain data: the parsed sections, the resolved fleet, the time grid and
the active plugins' configurations. Knows no plugin class: what the plugins resolved to travels
with it as :class:`uavdsl.contract.resolved.ResolvedMission`."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

from uavdsl.mission.fleet import UavParams
from uavdsl.mission.model import CoreMission
from uavdsl.mission.problems import Problem
from uavdsl.mission.source import SourceMap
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
    area_derived: bool = False
    """Whether the mission left ``area`` out and the loader derived it from the positions."""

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
    return asdict(p)
