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

Registered under the entry-point group ``uavdsl.plugins`` of its package. The built-in plugins
import nothing of uavdsl but this module (``tests/test_layers.py`` checks it), so what they need,
a third-party plugin has too.

Importing this module does not import Pyomo, HiGHS or typer: the names of the last section
(running missions from a plugin's own commands, e.g. ``uavdsl rcp solve``) load when first used.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from uavdsl.assembly.caps import norm_cap
from uavdsl.assembly.outside import (
    HeldPoint,
    OutsideOneFace,
    arc_control,
    control_box,
    flight_points,
    position,
)
from uavdsl.assembly.visit_gaps import pair_gaps
from uavdsl.batch import Done, Job, run_batch
from uavdsl.contract.build import Box, BuildContext, CoreIndex, CoreVars, Envelope, Slots
from uavdsl.contract.plugin import (
    HOOKS,
    BuildError,
    Member,
    PlanningHints,
    Plugin,
    PluginCrash,
    PluginError,
    Views,
    family,
    objective_term,
)
from uavdsl.contract.replay import ReplayUav, VerifyContext
from uavdsl.contract.resolved import PluginSet, ResolvedMission
from uavdsl.contract.sizes import ModelSize
from uavdsl.drawing.figure import draw_prism, shape_footprint, shape_label
from uavdsl.exports.plan import uav_colour
from uavdsl.linear import (
    NormPolytope,
    boundary_radius,
    box_max_dot,
    box_min_dot,
    directions_for,
    polygon_for_loss,
    selector,
    sphere_for_loss,
)
from uavdsl.linear.norms import RANGE_LOSS_KM, VISIT_LOSS_KM
from uavdsl.loading.loader import load_mission, load_mission_data, load_mission_text
from uavdsl.loading.size import (
    SizeGrid,
    range_direction_count,
    reachable_steps,
    size_grid,
    sphere_direction_count,
    zone_faces,
    zone_steps,
)
from uavdsl.machine import available_cores
from uavdsl.mission.altitude import Altitude, parse_altitude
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
    per_uav,
)
from uavdsl.mission.fleet import UavParams, acceleration_from_thrust, given_endpoints
from uavdsl.mission.geo import AREA_KEY, BASE_KEY, FRAME_KEY, LocalFrame, note_warning
from uavdsl.mission.landing import approach_steps, glide_ratio, lands
from uavdsl.mission.loaded import LoadedMission
from uavdsl.mission.model import Identifier
from uavdsl.mission.points import Vec2, Vec3
from uavdsl.mission.problems import MissionError, Problem, YamlPath, error, quoted, warning
from uavdsl.mission.shapes import (
    HalfSpace3,
    PrismSpec,
    ShapeSpec,
    boxes_outside,
    footprint,
    halfspaces_per_step,
    interior_volume,
    prism_halfspaces,
    shape_zone,
    signed_depth,
)
from uavdsl.mission.units import convert
from uavdsl.mission.visits import dwell_steps, visit_band, visit_points
from uavdsl.mission.zones import MapZone
from uavdsl.results.files import (
    OutputFolder,
    check_new_file,
    read_solution,
    write_bytes_atomic,
    write_text_atomic,
)
from uavdsl.results.report import (
    ACCELERATION_ABS_TOL,
    ACCELERATION_REL_TOL,
    ALTITUDE_TOL,
    DISTANCE_MATCH_TOL,
    DISTANCE_TOL,
    FUEL_TOL,
    POSITION_TOL,
    RATE_TOL,
    SERIES_TOL,
    SPEED_TOL,
    TIME_TOL,
    ZONE_TOL,
    Violation,
    dyn_tol,
    fmt_pt,
    fmt_v,
)
from uavdsl.results.solution import Solution
from uavdsl.safe_read import UnreadableFile, read_limited, read_text_limited
from uavdsl.starter import with_modeline
from uavdsl.timegrid import TimeGrid
from uavdsl.verify.geometry import arc_depth, arc_interior, segment_depth, segment_interior

if TYPE_CHECKING:
    from uavdsl.assembly.builder import BuiltModel, build_model
    from uavdsl.cli.support import (
        EXIT_FEASIBLE,
        EXIT_INVALID,
        EXIT_NO_SOLUTION,
        EXIT_OK,
        err,
        handled,
        out,
    )
    from uavdsl.solver.extract import extract_solution
    from uavdsl.solver.highs import SolveOutcome, SolveSettings, solve_model
    from uavdsl.solver.interrupts import InterruptGuard, current_guard
    from uavdsl.solver.relaxed import Relaxed, complete, solve_relaxed
    from uavdsl.solver.start import RELAXATION_PROOF, solve_with_start

#: Names that load their module when first used (it imports Pyomo, HiGHS or typer).
_LAZY = {
    "BuiltModel": "uavdsl.assembly.builder",
    "build_model": "uavdsl.assembly.builder",
    "extract_solution": "uavdsl.solver.extract",
    "InterruptGuard": "uavdsl.solver.interrupts",
    "SolveOutcome": "uavdsl.solver.highs",
    "SolveSettings": "uavdsl.solver.highs",
    "current_guard": "uavdsl.solver.interrupts",
    "RELAXATION_PROOF": "uavdsl.solver.start",
    "solve_with_start": "uavdsl.solver.start",
    "solve_model": "uavdsl.solver.highs",
    "Relaxed": "uavdsl.solver.relaxed",
    "complete": "uavdsl.solver.relaxed",
    "solve_relaxed": "uavdsl.solver.relaxed",
    "EXIT_FEASIBLE": "uavdsl.cli.support",
    "EXIT_INVALID": "uavdsl.cli.support",
    "EXIT_NO_SOLUTION": "uavdsl.cli.support",
    "EXIT_OK": "uavdsl.cli.support",
    "err": "uavdsl.cli.support",
    "handled": "uavdsl.cli.support",
    "out": "uavdsl.cli.support",
}


def __getattr__(name: str) -> Any:
    """The running-missions names, imported when first used."""
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


__all__ = [
    "ACCELERATION_ABS_TOL",
    "ACCELERATION_REL_TOL",
    "ALTITUDE_TOL",
    "AREA_KEY",
    "BASE_KEY",
    "DISTANCE_MATCH_TOL",
    "DISTANCE_TOL",
    "EXIT_FEASIBLE",
    "EXIT_INVALID",
    "EXIT_NO_SOLUTION",
    "EXIT_OK",
    "FRAME_KEY",
    "FUEL_TOL",
    "HOOKS",
    "POSITION_TOL",
    "RANGE_LOSS_KM",
    "RATE_TOL",
    "RELAXATION_PROOF",
    "SERIES_TOL",
    "SPEED_TOL",
    "TIME_TOL",
    "VISIT_LOSS_KM",
    "ZONE_TOL",
    "Acceleration",
    "Altitude",
    "Box",
    "BuildContext",
    "BuildError",
    "BuiltModel",
    "CoreIndex",
    "CoreVars",
    "Done",
    "Envelope",
    "Force",
    "FuelFlow",
    "FuelPerClimb",
    "HalfSpace3",
    "HeldPoint",
    "Hours",
    "Identifier",
    "InterruptGuard",
    "Job",
    "Km",
    "LoadedMission",
    "LocalFrame",
    "MapZone",
    "Mass",
    "Member",
    "MissionError",
    "ModelSize",
    "NormPolytope",
    "OutputFolder",
    "OutsideOneFace",
    "PerUav",
    "PlanningHints",
    "Plugin",
    "PluginCrash",
    "PluginError",
    "PluginSet",
    "PrismSpec",
    "Problem",
    "Relaxed",
    "ReplayUav",
    "ResolvedMission",
    "Seconds",
    "Section",
    "ShapeSpec",
    "SizeGrid",
    "Slots",
    "Solution",
    "SolveOutcome",
    "SolveSettings",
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
    "acceleration_from_thrust",
    "approach_steps",
    "arc_control",
    "arc_depth",
    "arc_interior",
    "available_cores",
    "boundary_radius",
    "box_max_dot",
    "box_min_dot",
    "boxes_outside",
    "build_model",
    "check_new_file",
    "complete",
    "control_box",
    "convert",
    "current_guard",
    "directions_for",
    "draw_prism",
    "dwell_steps",
    "dyn_tol",
    "err",
    "error",
    "extract_solution",
    "family",
    "flight_points",
    "fmt_pt",
    "fmt_v",
    "footprint",
    "given_endpoints",
    "glide_ratio",
    "halfspaces_per_step",
    "handled",
    "interior_volume",
    "lands",
    "load_mission",
    "load_mission_data",
    "load_mission_text",
    "norm_cap",
    "note_warning",
    "objective_term",
    "out",
    "pair_gaps",
    "parse_altitude",
    "per_uav",
    "polygon_for_loss",
    "position",
    "prism_halfspaces",
    "quoted",
    "range_direction_count",
    "reachable_steps",
    "read_limited",
    "read_solution",
    "read_text_limited",
    "run_batch",
    "segment_depth",
    "segment_interior",
    "selector",
    "shape_footprint",
    "shape_label",
    "shape_zone",
    "signed_depth",
    "size_grid",
    "solve_model",
    "solve_relaxed",
    "solve_with_start",
    "sphere_direction_count",
    "sphere_for_loss",
    "uav_colour",
    "visit_band",
    "visit_points",
    "warning",
    "with_modeline",
    "write_bytes_atomic",
    "write_text_atomic",
    "zone_faces",
    "zone_steps",
]
