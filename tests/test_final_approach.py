"""The final approach of a landing UAV (plugin ``core``, ``uavdsl_plugins.core.approach``):
its last fine steps descend no steeper than the type's glide slope and fly straight in; the
verifier recomputes both from the trajectory and the mission."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from uavdsl import testing
from uavdsl.mission.landing import approach_steps, glide_ratio
from uavdsl.verify import verify_solution

SURVEY = Path(__file__).parent / "missions" / "survey.yaml"


def _variant(glide: str, approach: str, encoding: str = "one-hot") -> str:
    return testing.variant(
        SURVEY,
        f"uav_types: {{steep: {{base: heron-tp, glide_slope: {glide}, "
        f"approach_altitude: {approach}}}}}",
        f"linearization: {{heading_encoding: {encoding}}}",
        "solver: {gap: 0.05}",
        replace={"type: heron-tp": "type: steep"},
    )


def _touchdown(airborne: list[int], per: int) -> int:
    last = max(k for k, a in enumerate(airborne) if a == 1)
    return (last + 1) * per


@pytest.mark.parametrize(
    ("glide", "approach", "encoding"),
    [("1 deg", "50 m", "one-hot"), ("2 deg", "1500 m", "one-hot"), ("2 deg", "1500 m", "log")],
    ids=["short-shallow", "long-straight", "long-straight-log"],
)
def test_the_final_approach_keeps_the_glide_slope(glide: str, approach: str, encoding: str) -> None:
    """Recomputed from the replayed trajectory: every approach leg and the whole approach from
    its first point straight to the touchdown descend at most γ; on a long approach the
    velocity keeps one polygon edge (straight in). Unconstrained, the survey's Heron lands
    from 150 m at 3.4 km (2.6°) after a 23° descent."""
    solved = testing.solve(_variant(glide, approach, encoding), time_limit=None)
    assert solved.report is not None and solved.report.ok, solved.report
    mission = solved.mission
    (u,) = mission.uavs.values()
    (tr,) = solved.solution.uavs
    grid = mission.grid
    n = approach_steps(u, grid.dt_fine)
    assert (n > 1) == (approach == "1500 m")  # one fine step, or several straight in
    touchdown = _touchdown(tr.airborne, grid.per_coarse)
    first = touchdown - n
    slope = glide_ratio(u)
    for a, b in [*((t, t + 1) for t in range(first, touchdown)), (first, touchdown)]:
        run = math.hypot(tr.x[b] - tr.x[a], tr.y[b] - tr.y[a])
        assert tr.z[a] - tr.z[b] <= slope * run + 1e-6, (a, b, tr.z[a], run)
    edge = 2 * math.pi / mission.spec.linearization.directions
    for t in range(first, touchdown - 1):
        turn = abs(
            math.remainder(
                math.atan2(tr.vy[t + 1], tr.vx[t + 1]) - math.atan2(tr.vy[t], tr.vx[t]), math.tau
            )
        )
        assert turn <= edge + 1e-6, (t, math.degrees(turn))
    assert tr.z[first] > 0.01  # the approach starts in the air, not on a taxiway


def test_verify_catches_a_steep_final_approach() -> None:
    """A plan that dives onto the field: the verifier's glide-slope check names the UAV."""
    solved = testing.solve(_variant("1 deg", "50 m"), time_limit=None)
    tampered = solved.solution.model_copy(deep=True)
    (tr,) = tampered.uavs
    touchdown = _touchdown(tr.airborne, solved.mission.grid.per_coarse)
    tr.z[touchdown - 1] += 0.5  # half a kilometre higher one fine step before touchdown
    report = verify_solution(tampered, solved.mission)
    found = [v for v in report.violations if v.check == "glide_slope"]
    assert found and found[0].uav == "UAV-1"
    assert "steeper than the glide slope 1°" in found[0].message
