"""Independent replay of a solution against its mission (``uavdsl verify``).

:mod:`.engine` runs the file checks and every active plugin's ``replay`` and ``verify`` hooks
(their shared state is :mod:`uavdsl.contract.replay`); :mod:`.trajectory` reads a result folder
and checks its ``trajectory.csv`` against ``solution.json``; :mod:`.geometry` clips chords and
flown arcs against convex polyhedra. Violations and the report are plain results
(:mod:`uavdsl.results.report`).
"""

from uavdsl.verify.engine import verify_solution
from uavdsl.verify.geometry import arc_depth, arc_interior, segment_depth, segment_interior
from uavdsl.verify.trajectory import check_trajectory, trajectory_beside, verify_result

__all__ = [
    "arc_depth",
    "arc_interior",
    "check_trajectory",
    "segment_depth",
    "segment_interior",
    "trajectory_beside",
    "verify_result",
    "verify_solution",
]
