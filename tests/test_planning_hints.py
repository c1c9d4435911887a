"""The starting heuristic reads what the plugins' ``planning_hints`` say, never a plugin's name."""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

import pytest

from uavdsl.assembly.builder import build_model
from uavdsl.contract.plugin import PlanningHints, Plugin
from uavdsl.contract.registry import discover
from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.base import Section
from uavdsl.solver.routes import PlanningUav, feasible, leg_length
from uavdsl.solver.start import _planning_uavs, planning_hints

ROOT = Path(__file__).resolve().parents[1]

MISSION = """
name: hints
time: {steps: 12, dt: 0.1, fine_steps: 0}
area: {min: [0, 0, 0], max: [200, 200, 14]}
uavs:
  - {id: U, type: heron-tp, start: [20, 20, 0]}
waypoints:
  - {id: W, position: [120, 20, 0]}
"""
WALL = "airspaces:\n  zones:\n    - {id: wall, box: {min: [60, 0, 0], max: [70, 60, 14]}}\n"


def test_leg_length_goes_round_a_footprint_over_its_corners() -> None:
    square = [(4.0, -1.0), (6.0, -1.0), (6.0, 1.0), (4.0, 1.0)]
    assert leg_length((0, 0), (10, 0), []) == 10.0
    around = leg_length((0, 0), (10, 0), [square])
    assert around == pytest.approx(2 * math.hypot(4, 1) + 2, abs=1e-2)
    assert leg_length((0, 5), (10, 5), [square]) == 10.0  # passes by


def test_the_builtin_hints_reach_the_planner() -> None:
    """flight_dynamics delays take-off and landing by t̄, operating_range bounds the range,
    mass_dynamics slows the plan by the full-tank factor, airspaces forbid their footprint."""
    text = MISSION + WALL + "mass_dynamics: {}\noperating_range: {range: 150}\n"
    built = build_model(load_mission_text(text))
    h = planning_hints(built)["U"]
    assert (h.takeoff_steps, h.landing_steps) == (1, 1)  # t̄ of the Heron at dt = 0.1 h
    guaranteed = built.ctx.derived["operating_range"]["U"]["range_guaranteed"]
    assert h.max_range == pytest.approx(guaranteed) and h.range_center == (20, 20)
    assert 150 - 0.1 <= guaranteed < 150
    assert h.speed_share == pytest.approx(1 - 0.591 * 2000 / 6000, abs=1e-3)
    (wall,) = h.forbidden
    assert sorted(wall) == [(60.0, 0.0), (60.0, 60.0), (70.0, 0.0), (70.0, 60.0)]
    (uav,) = _planning_uavs(built)
    assert uav.first_step == 2 and uav.last_step == 12 - 1 - 1
    assert uav.forbidden == (tuple(wall),)
    detour = uav.hours((20, 20), (120, 20)) - math.dist((20, 20), (120, 20)) / uav.speed
    assert detour > 0  # the leg east goes round the wall


class Delay(Section):
    """Test section."""


class LateStart(Plugin):
    """A third-party plugin that needs three extra steps after take-off."""

    name = "late_start"
    Config = Delay

    def planning_hints(self, mission: Any, cfg: Any) -> dict[str, PlanningHints]:
        return {uid: PlanningHints(takeoff_steps=3) for uid in mission.uavs}


def test_a_third_party_hint_changes_the_plan() -> None:
    reg = discover(extra=[LateStart])
    built = build_model(load_mission_text(MISSION + "late_start: {}\n", registry=reg))
    (uav,) = _planning_uavs(built)
    assert uav.first_step == 1 + 3


def test_feasible_counts_the_detour() -> None:
    square = ((40.0, -20.0), (60.0, -20.0), (60.0, 20.0), (40.0, 20.0))
    free = PlanningUav("U", (0, 0), (0, 0), 100.0, 0, 10)
    walled = PlanningUav("U", (0, 0), (0, 0), 100.0, 0, 10, forbidden=(square,))
    from uavdsl.solver.routes import Stop

    stops = [Stop("far", 5)]
    positions = {"far": (100.0, 0.0)}
    assert feasible(free, stops, positions, dt=0.2)  # 100 km in 1 h at 100 km/h, and back
    assert not feasible(walled, stops, positions, dt=0.2)  # round the square it takes longer


@pytest.mark.parametrize(
    "module", ["uavdsl/solver/start.py", "uavdsl/drawing/figure.py", "uavdsl/verify"]
)
def test_the_engines_import_no_plugin(module: str) -> None:
    paths = [ROOT / module] if module.endswith(".py") else sorted((ROOT / module).glob("*.py"))
    for path in paths:
        text = path.read_text(encoding="utf-8")
        assert not re.search(r"^\s*(from|import) uavdsl_plugins", text, re.M), path
