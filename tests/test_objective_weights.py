"""The objective weight check (29)–(30): subordinate terms must not outweigh a waypoint."""

from __future__ import annotations

from pathlib import Path

from uavdsl.loading.loader import load_mission, load_mission_text
from uavdsl.testing import variant

MISSIONS = Path(__file__).resolve().parents[1] / "missions"
HERON = Path(__file__).parent / "missions" / "one-heron.yaml"


def base(steps: int, score: float) -> str:
    """One Heron TP and one waypoint of ``score`` (no window) over ``steps`` coarse steps."""
    changes = {
        "steps: 10": f"steps: {steps}",
        "fine_steps: 1": "fine_steps: 0",
        "window: [0.2, 0.6]": f"score: {score:g}",
    }
    return variant(HERON, replace=changes)


def _weights(text: str) -> list[str]:
    return [w.message for w in load_mission_text(text).warnings if w.path == ("objective",)]


def test_paper_weights_pass_for_the_shipped_missions() -> None:
    for path in sorted(MISSIONS.glob("*.yaml")):
        assert not [w for w in load_mission(path).warnings if w.path == ("objective",)], path.name


def test_long_horizons_let_the_airtime_penalty_outweigh_a_waypoint() -> None:
    """Σ_k k/(T M_air) = (T+1)/(2 M_air): 1.005 per UAV for T = 200 and M_air = 100."""
    assert _weights(base(100, 1)) == []
    (msg,) = _weights(base(200, 1))
    assert "(29)" in msg and "airtime 1" in msg and "up to 1.01" in msg
    assert _weights(base(200, 2)) == []


def test_rewards_of_objective_3_are_checked_too() -> None:
    text = base(10, 1) + "objective: {M_alt: 10}\n"
    (msg,) = _weights(text)
    assert "(30)" in msg and "altitude 1.37" in msg


def test_objective_3_prime_replaces_the_fuel_reward_by_the_take_off_fuel_penalty() -> None:
    text = base(10, 0.1)
    plain = _weights(text)  # fuel reward of (3) 1/M_fuel = 0.1 ≥ 0.1
    assert any("(30)" in m and "fuel 0.1" in m for m in plain)
    mass = _weights(text + "mass_dynamics: {}\n")
    assert not any("(30)" in m and "fuel" in m for m in mass)
    assert any("(29)" in m and "takeoff_fuel 0.1" in m for m in mass)
