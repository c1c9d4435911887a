"""Ordering rows for identical UAVs lose no optimum and never cut the start they are given."""

from __future__ import annotations

import pytest

from uavdsl.assembly.builder import build_model
from uavdsl.loading.loader import load_mission_text
from uavdsl.solver.highs import SolveSettings, solve_model
from uavdsl.solver.routes import Route, Stop
from uavdsl.solver.symmetry import identical_groups, order_routes, symmetry_rows

FLEET = """
name: twins
time: {steps: 10, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [200, 200, 6]}
uavs:
  - {id: A, type: rq-5a-hunter, start: [20, 20, 0]}
  - {id: B, type: rq-5a-hunter, start: [20, 20, 0]}
  - {id: C, type: heron-tp, start: [20, 20, 0]}
waypoints:
  - {id: north, position: [30, 70, 0], window: [0.2, 0.6]}
  - {id: east, position: [70, 30, 0], window: [0.2, 0.6]}
  - {id: far, position: [90, 90, 0], window: [0.4, 0.8], score: 2}
"""


def test_identical_groups_need_every_parameter_and_no_mention() -> None:
    built = build_model(load_mission_text(FLEET))
    assert identical_groups(built) == [["A", "B"]]
    named = FLEET.replace(
        "window: [0.2, 0.6]}\n  - {id: east", "window: [0.2, 0.6], radius: {B: 2}}\n  - {id: east"
    )
    assert identical_groups(build_model(load_mission_text(named))) == []
    moved = FLEET.replace(
        "{id: B, type: rq-5a-hunter, start: [20, 20, 0]}",
        "{id: B, type: rq-5a-hunter, start: [21, 20, 0]}",
    )
    assert identical_groups(build_model(load_mission_text(moved))) == []


def test_routes_go_to_identical_uavs_in_key_order() -> None:
    built = build_model(load_mission_text(FLEET))
    routes = [Route("A", [Stop("north", 3)]), Route("B", [Stop("far", 6)]), Route("C", [])]
    ordered = order_routes(built, routes)
    assert [(r.uav, [s.waypoint for s in r.stops]) for r in ordered] == [
        ("A", ["far"]),  # far is the 3rd waypoint: key 3 > 1
        ("B", ["north"]),
        ("C", []),
    ]


@pytest.mark.slow
def test_rows_keep_the_optimum() -> None:
    built = build_model(load_mission_text(FLEET))
    settings = SolveSettings(time_limit=600, gap=1e-6)
    free = solve_model(built.model, settings)
    with symmetry_rows(built, None) as rows:
        assert rows == 1
        ordered = solve_model(built.model, settings)
    assert not hasattr(built.model, "uav_order")  # removed after the search
    assert free.status == ordered.status == "optimal"
    assert ordered.objective == pytest.approx(free.objective, rel=1e-5, abs=1e-6)


def test_rows_are_left_out_where_the_start_breaks_them() -> None:
    built = build_model(load_mission_text(FLEET))
    d = built.model.core.d
    b_far = next(v for (u, w, _k), v in d.items() if u == "B" and w == "far")
    start = [(v, 0.0) for v in d.values() if v is not b_far] + [(b_far, 1.0)]
    with symmetry_rows(built, start) as rows:
        assert rows == 0  # B's key 3 above A's 0: the start would violate A ≥ B
    with symmetry_rows(built, [(v, 0.0) for v in d.values()]) as rows:
        assert rows == 1
