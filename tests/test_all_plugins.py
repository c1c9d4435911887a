"""Every built-in mission plugin in one mission: they compose, solve and pass the physics replay.

``rcp`` is a problem class of its own (no waypoints, UAVs start in the air) and is left out
here; tests/test_rcp.py composes it with collision, flight and mass dynamics and range.
"""

from __future__ import annotations

from pathlib import Path

from uavdsl.contract.registry import builtin_registry
from uavdsl.loading.loader import load_mission
from uavdsl.pipeline import solve_loaded
from uavdsl.verify import verify_solution

MISSION = Path(__file__).parent / "data" / "all-plugins.yaml"


def test_all_builtin_plugins_compose() -> None:
    mission = load_mission(MISSION)
    assert set(mission.active) == set(builtin_registry().names()) - {"rcp"}
    solved = solve_loaded(mission)
    sol = solved.solution
    assert sol.status == "optimal"
    assert sol.visited() == {"W": "UAV-1", "W2": "UAV-2"}
    for name in mission.active:  # every plugin built something into its block
        block = getattr(solved.built.model, name)
        assert list(block.component_objects(descend_into=False)), name
    report = verify_solution(sol, mission)
    assert report.ok, "\n".join(report.lines())
    checked = {c for c, n in report.checks.items() if n}
    assert {"motion", "speed", "fuel", "mass", "range", "airspaces", "collision"} <= checked
