"""Behaviour of the ``collision`` plugin, (2.17)–(2.18), checked on values.

Two heron-tp UAVs fly crossing straight routes (60 km each, crossing at [50, 50]) on a horizon so
tight that both must be airborne on exactly the coarse steps 1–3: without the section they meet
at the crossing, with it they keep the safety box at every fine point. Separation is recomputed
from the solution's own coordinates with true per-axis distances.
"""

from __future__ import annotations

import math

import pytest

from uavdsl.assembly.builder import build_model
from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.loaded import LoadedMission
from uavdsl.mission.problems import MissionError
from uavdsl.pipeline import Solved, solve_text
from uavdsl.results.solution import Solution
from uavdsl.verify import verify_solution
from uavdsl_plugins.collision.plugin import CollisionState

EPS = (9.26, 9.26, 1.0)

# At most 69.6 km per flight (take-off roll, 8 fine steps at 232 km/h, braking) against 60 km:
# both UAVs are airborne on steps 1–3 and pass the crossing at about the same time.
CROSSING = """
name: crossing
time: {steps: 4, dt: 0.1, fine_steps: FINE}
area: {min: [0, 0, 0], max: [150, 150, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 50, 0], end: [80, 50, 0]}
  - {id: UAV-2, type: heron-tp, start: [50, 20, 0], end: [50, 80, 0]}
SECTION
"""
SAFE = "collision: {safety: [9.26, 9.26, 1]}"


def crossing(section: str = "", fine: int = 2) -> str:
    return CROSSING.replace("FINE", str(fine)).replace("SECTION", section)


def conflicts(sol: Solution, eps: tuple[float, ...] = EPS) -> list[tuple[int, list[float]]]:
    """Fine steps where both are airborne and closer than ε on every axis (true distances)."""
    a, b = sol.uavs
    per = sol.time_grid.fine_steps + 1
    out = []
    for t in range(len(a.t)):
        k = t // per
        if a.airborne[k] == 1 and b.airborne[k] == 1:
            gap = [abs(a.x[t] - b.x[t]), abs(a.y[t] - b.y[t]), abs(a.z[t] - b.z[t])]
            if all(gap[i] < eps[i] - 1e-6 for i in range(3)):
                out.append((t, gap))
    return out


def both_airborne(sol: Solution) -> int:
    a, b = sol.uavs
    per = sol.time_grid.fine_steps + 1
    return sum(1 for t in range(len(a.t)) if a.airborne[t // per] == b.airborne[t // per] == 1)


@pytest.fixture(scope="module")
def free() -> Solved:
    solved = solve_text(crossing())
    assert solved.solution.status == "optimal"
    return solved


@pytest.fixture(scope="module")
def safe() -> Solved:
    solved = solve_text(crossing(SAFE))
    assert solved.solution.status == "optimal"
    return solved


def test_without_the_section_the_crossing_routes_conflict(free: Solved) -> None:
    sol = free.solution
    assert [u.airborne for u in sol.uavs] == [[0, 1, 1, 1, 0]] * 2
    found = conflicts(sol)
    assert found, "the instance must force a conflict"
    _, gap = found[0]
    assert max(gap[0], gap[1]) < 9.26 and gap[2] < 1.0
    report = verify_solution(sol)
    assert report.ok
    assert "collision" not in report.checks  # the inactive plugin checks nothing


def test_with_the_section_every_fine_step_keeps_the_safety_box(safe: Solved) -> None:
    sol = safe.solution
    assert [u.airborne for u in sol.uavs] == [[0, 1, 1, 1, 0]] * 2
    assert conflicts(sol) == []
    a, b = sol.uavs
    per = sol.time_grid.fine_steps + 1
    for t in range(len(a.t)):
        if a.airborne[t // per] == b.airborne[t // per] == 1:
            gap = (abs(a.x[t] - b.x[t]), abs(a.y[t] - b.y[t]), abs(a.z[t] - b.z[t]))
            assert max(g - e for g, e in zip(gap, EPS, strict=True)) >= -1e-6
    report = verify_solution(sol)
    assert report.ok, report.lines()
    assert report.of("collision") == []
    assert report.checks["collision"] == both_airborne(sol) == 9  # fine points 3..11


def test_avoiding_costs_objective(free: Solved, safe: Solved) -> None:
    """The free optimum conflicts, so keeping the box must cost something (never gain)."""
    assert free.solution.objective is not None and safe.solution.objective is not None
    assert safe.solution.objective < free.solution.objective - 1e-7


def test_verifier_catches_a_tampered_conflict(safe: Solved) -> None:
    sol = safe.solution.model_copy(deep=True)
    a, b = sol.uavs
    t = 6  # coarse step 2: both airborne
    b.x[t], b.y[t], b.z[t] = a.x[t] + 3.0, a.y[t] - 4.0, a.z[t] + 0.5
    found = verify_solution(sol).of("collision")
    assert len(found) == 1
    v = found[0]
    assert (v.uav, v.t) == ("UAV-1", pytest.approx(t * sol.time_grid.dt_fine))
    assert v.excess == pytest.approx(0.5)  # the smallest shortfall: z, 1 − 0.5
    assert "UAV-2 within the safety box" in v.message


def _built(text: str) -> tuple[LoadedMission, object]:
    mission = load_mission_text(text)
    return mission, build_model(mission)


def test_binaries_only_where_both_can_fly_and_boxes_overlap() -> None:
    mission, built = _built(crossing(SAFE))
    m = built.model.collision  # type: ignore[attr-defined]
    grid = mission.grid
    ks = {idx[2] for idx in m.apart}
    assert ks == {1, 2, 3}  # steps 0 and 4: both UAVs are on the ground
    assert set(m.separated) == {("UAV-1", "UAV-2", k) for k in (1, 2, 3)}
    # every big-M is the reach-box formula, and positive (no row that can never bind)
    reach = built.ctx.reach  # type: ignore[attr-defined]
    rows = built.ctx.state_of("collision", CollisionState).plan.big_m()
    assert len(rows) == len(m.safety)
    for (u, v, k, face, t), big_m in rows.items():
        a, sign = "xyz".index(face[0]), face[1]
        (ulo, uhi), (vlo, vhi) = reach[u][t], reach[v][t]
        expect = EPS[a] + (vhi[a] - ulo[a] if sign == "+" else uhi[a] - vlo[a])
        assert big_m == pytest.approx(expect) and big_m > 0
        assert grid.coarse(t) == k and k in (1, 2, 3)
    derived = built.ctx.derived["collision"]  # type: ignore[attr-defined]
    n_bin = len(m.apart)
    assert derived["UAV-1"]["UAV-2: binaries"] == derived["UAV-2"]["UAV-1: binaries"] == n_bin
    # 3 steps x 3 axes x 2 sides, less the two sides that cannot hold on step 3: near its end
    # UAV-1 is at x ≥ 72.3 and UAV-2 at x ≤ 57.7, so UAV-1 cannot be ε below UAV-2 in x (nor,
    # symmetrically, ε above it in y)
    assert n_bin == 16
    assert ("UAV-1", "UAV-2", 3, "x-") not in m.apart and ("UAV-1", "UAV-2", 3, "y+") not in m.apart
    assert derived["UAV-1"]["UAV-2: fine_step_relative_km (dt_f(v+v'))"] == pytest.approx(
        2 * 232 * 0.1 / 3
    )


FAR = """
name: far
time: {steps: 4, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [150, 150, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [10, 10, 0]}
  - {id: UAV-2, type: heron-tp, start: [140, 140, 0]}
  - {id: UAV-3, type: heron-tp, start: [140, 10, 0]}
collision: {safety: [9.26, 9.26, 1], pairs: [[UAV-2, UAV-1]]}
"""


def test_uavs_far_apart_get_no_binaries() -> None:
    """Out and back within 0.4 h: each stays within 46.4 km of its start, 37 km apart."""
    _, built = _built(FAR)
    m = built.model.collision  # type: ignore[attr-defined]
    assert len(m.apart) + len(m.separated) + len(m.safety) == 0
    derived = built.ctx.derived["collision"]  # type: ignore[attr-defined]
    assert derived["UAV-1"]["UAV-2: binaries"] == 0
    assert "UAV-3: binaries" not in derived["UAV-1"]  # not a listed pair


def test_pairs_restrict_the_check_and_are_ordered() -> None:
    from uavdsl_plugins.collision.plugin import pair_list

    mission = load_mission_text(FAR)
    cfg = mission.config("collision")
    assert pair_list(cfg, list(mission.uavs)) == [("UAV-1", "UAV-2")]
    default = load_mission_text(FAR.replace(", pairs: [[UAV-2, UAV-1]]", ""))
    assert pair_list(default.config("collision"), list(default.uavs)) == [
        ("UAV-1", "UAV-2"),
        ("UAV-1", "UAV-3"),
        ("UAV-2", "UAV-3"),
    ]


def test_defaults_and_units() -> None:
    mission = load_mission_text(crossing("collision: {}"))
    assert tuple(mission.config("collision").safety) == (9.26, 9.26, 0.3048)
    mission = load_mission_text(crossing('collision: {safety: ["5 nmi", 9260 m, 1000 ft]}'))
    assert [round(float(e), 6) for e in mission.config("collision").safety] == [
        9.26,
        9.26,
        0.3048,
    ]


def _messages(text: str) -> list[str]:
    return [p.message for p in load_mission_text(text).warnings]


def _errors(text: str) -> list[str]:
    with pytest.raises(MissionError) as info:
        load_mission_text(text)
    return [p.message for p in info.value.problems if p.is_error]


def test_check_warns_about_passing_between_fine_points() -> None:
    # Δt_f = 0.05 h: 0.05 · (232 + 232) = 23.2 km > 2 · 9.26 km (the paper's condition (15))
    coarse = [m for m in _messages(crossing(SAFE, fine=1)) if "between fine points" in m]
    assert len(coarse) == 1
    assert "Δt_f(v̄+v̄') = 23.2 km" in coarse[0] and "2·max(εx, εy) = 18.52 km" in coarse[0]
    assert f"Δt_f ≤ {18.52 / 464:.4g} h" in coarse[0]
    # Δt_f = 0.1/3 h: 15.5 km ≤ 18.52 km, no warning
    assert not [m for m in _messages(crossing(SAFE, fine=2)) if "between fine points" in m]


def test_check_warns_on_ground_and_rejects_in_the_air() -> None:
    near = crossing(SAFE).replace("[50, 20, 0], end: [50, 80, 0]", "[25, 45, 0], end: [50, 80, 0]")
    msgs = _messages(near)
    assert any("UAV-1 and UAV-2 start within the safety box" in m and "ground" in m for m in msgs)
    airborne = near.replace("[20, 50, 0], end", "[20, 50, 5], end").replace(
        "[25, 45, 0], end", "[25, 45, 5.5], end"
    )
    errors = _errors(airborne)
    assert any("start within the safety box" in m and "infeasible" in m for m in errors)
    # 1.5 km apart vertically with ε^z = 1: separated, no problem at all
    apart = airborne.replace("[25, 45, 5.5]", "[25, 45, 6.5]")
    assert not [m for m in _messages(apart) if "safety box" in m]


def test_check_rejects_bad_pairs() -> None:
    errors = _errors(crossing("collision: {pairs: [[UAV-1, UAV-9], [UAV-2, UAV-2]]}"))
    assert "unknown UAV 'UAV-9'" in errors
    assert any("two different UAVs" in m for m in errors)
    twice = _messages(crossing("collision: {pairs: [[UAV-1, UAV-2], [UAV-2, UAV-1]]}"))
    assert any("listed twice" in m for m in twice)


def test_true_distance_of_the_free_conflict_is_small(free: Solved) -> None:
    """Sanity of the instance: the free optimum brings them within one box width (Euclidean)."""
    a, b = free.solution.uavs
    closest = min(
        math.dist((a.x[t], a.y[t], a.z[t]), (b.x[t], b.y[t], b.z[t])) for t in range(len(a.t))
    )
    assert closest < 9.26
