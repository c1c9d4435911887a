"""Independent replay of a solution against its mission (``uavdsl verify``).

:mod:`.engine` runs the file checks and every active plugin's ``replay`` and ``verify`` hooks;
:mod:`.trajectory` reads a result folder and checks its ``trajectory.csv`` against
``solution.json``; :mod:`.context` is what they share; :mod:`.report` holds violations, the
report and the tolerances; :mod:`.geometry` clips chords and flown arcs against convex polyhedra.
"""

from uavdsl.verify.context import ReplayUav, VerifyContext
from uavdsl.verify.engine import verify_solution
from uavdsl.verify.geometry import arc_depth, arc_interior, segment_depth, segment_interior
from uavdsl.verify.report import MAX_VIOLATION_LINES, VerifyReport, Violation
from uavdsl.verify.trajectory import check_trajectory, trajectory_beside, verify_result

__all__ = [
    "MAX_VIOLATION_LINES",
    "ReplayUav",
    "VerifyContext",
    "VerifyReport",
    "Violation",
    "arc_depth",
    "arc_interior",
    "check_trajectory",
    "segment_depth",
    "segment_interior",
    "trajectory_beside",
    "verify_result",
    "verify_solution",
]
