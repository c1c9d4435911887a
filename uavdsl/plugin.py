"""Everything a plugin author may use — the stable API. Anything else in uavdsl is private and
may change between versions.

A plugin is a :class:`Plugin` subclass with a ``name``, a :class:`Section` for its YAML section
and the hooks it needs (see ``docs/plugin-guide.md``)::

    from uavdsl.plugin import BuildContext, Plugin, Section, family

    class FuelReserve(Plugin):
        name = "fuel_reserve"
        Config = ReserveConfig

        @family("extension (not in the paper)")
        def reserve(self, ctx: BuildContext, block, cfg) -> None: ...

Registered under the entry-point group ``uavdsl.plugins`` of its package. Importing this module
does not import Pyomo (helpers that build components import it when they run).
"""

from __future__ import annotations

from uavdsl.assembly.caps import norm_cap
from uavdsl.assembly.context import Box, BuildContext, CoreIndex, Envelope, Slots
from uavdsl.assembly.outside import (
    HeldPoint,
    OutsideOneFace,
    arc_control,
    control_box,
    flight_points,
    position,
)
from uavdsl.contract.plugin import (
    HOOKS,
    BuildError,
    MapZone,
    Member,
    PlanningHints,
    Plugin,
    PluginCrash,
    PluginError,
    Views,
    family,
    objective_term,
)
from uavdsl.linear import NormPolytope, boundary_radius, box_max_dot, box_min_dot
from uavdsl.mission.base import (
    Acceleration,
    Force,
    FuelFlow,
    FuelPerClimb,
    Hours,
    Km,
    Mass,
    PerUav,
    Seconds,
    Section,
    Speed,
    Vec2,
    Vec3,
    per_uav,
)
from uavdsl.mission.fleet import UavParams
from uavdsl.mission.loader import LoadedMission
from uavdsl.mission.model import Identifier
from uavdsl.mission.problems import Problem, YamlPath, error, quoted, warning
from uavdsl.mission.shapes import (
    HalfSpace3,
    ShapeSpec,
    boxes_outside,
    footprint,
    halfspaces_per_step,
    prism_halfspaces,
    shape_zone,
    signed_depth,
)
from uavdsl.safe_read import UnreadableFile, read_limited, read_text_limited
from uavdsl.timegrid import TimeGrid
from uavdsl.verify.context import ReplayUav, VerifyContext
from uavdsl.verify.geometry import arc_depth, arc_interior, segment_depth, segment_interior
from uavdsl.verify.report import Violation

__all__ = [
    "HOOKS",
    "Acceleration",
    "Box",
    "BuildContext",
    "BuildError",
    "CoreIndex",
    "Envelope",
    "Force",
    "FuelFlow",
    "FuelPerClimb",
    "HalfSpace3",
    "HeldPoint",
    "Hours",
    "Identifier",
    "Km",
    "LoadedMission",
    "MapZone",
    "Mass",
    "Member",
    "NormPolytope",
    "OutsideOneFace",
    "PerUav",
    "PlanningHints",
    "Plugin",
    "PluginCrash",
    "PluginError",
    "Problem",
    "ReplayUav",
    "Seconds",
    "Section",
    "ShapeSpec",
    "Slots",
    "Speed",
    "TimeGrid",
    "UavParams",
    "UnreadableFile",
    "Vec2",
    "Vec3",
    "VerifyContext",
    "Views",
    "Violation",
    "YamlPath",
    "arc_control",
    "arc_depth",
    "arc_interior",
    "boundary_radius",
    "box_max_dot",
    "box_min_dot",
    "boxes_outside",
    "control_box",
    "error",
    "family",
    "flight_points",
    "footprint",
    "halfspaces_per_step",
    "norm_cap",
    "objective_term",
    "per_uav",
    "position",
    "prism_halfspaces",
    "quoted",
    "read_limited",
    "read_text_limited",
    "segment_depth",
    "segment_interior",
    "shape_zone",
    "signed_depth",
    "warning",
]
