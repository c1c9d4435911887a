"""The built-in types carry the paper's numbers; `uavdsl derive` shows what the model derives."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.fleet import acceleration_from_thrust
from uavdsl.testing import Invoke

FLEET = """
name: fleet
time: {steps: 8, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [300, 300, 14]}
uavs:
  - {id: H, type: heron-tp, start: [20, 20, 0]}
  - {id: R, type: rq-5a-hunter, start: [40, 20, 0]}
waypoints:
  - {id: W, position: [60, 40, 0]}
"""


def test_builtin_types_reproduce_tables_6_to_8() -> None:
    m = load_mission_text(FLEET)
    h, r = m.uavs["H"], m.uavs["R"]
    assert h.max_acceleration == pytest.approx(26478.9, abs=0.05)  # eq. (28), gross mass
    assert r.max_acceleration == pytest.approx(11788.87, abs=0.05)
    assert acceleration_from_thrust(1250, 4000) == pytest.approx(26478.9 * 6000 / 4000)  # empty
    assert h.climb_fuel == pytest.approx(0.2 / 60 * 1000)  # kg/min per m/s = 3.33 kg per km
    assert (h.min_speed, h.max_speed, r.min_speed, r.max_speed) == (130, 232, 167, 204)
    assert h.initial_climb_rate == pytest.approx(28.8) and r.initial_climb_rate == pytest.approx(
        7.2
    )
    assert h.band_ceilings == (3.658, 7.315, 10.972, 13.716)
    assert r.band_ceilings == (3.658, 4.572)
    assert h.fuel_flow[0] == pytest.approx((2.08 * 60, 2.60 * 60, 5.23 * 60))
    assert r.fuel_flow[1] == pytest.approx((0.14 * 60, 0.17 * 60, 0.32 * 60))
    assert h.descent_rates[3] == pytest.approx((28.8, 86.4, 86.4))  # 8, 24, 24 m/s
    assert r.descent_rates[0] == pytest.approx((7.2, 21.6, 21.6))  # 2, 6, 6 m/s
    assert (h.sensor_radius, r.sensor_radius) == (10, 3)
    assert h.static_thrust == 1250 and r.static_thrust == 64


def test_derive_prints_every_derived_parameter(tmp_path: Path, invoke: Invoke) -> None:
    path = tmp_path / "m.yaml"
    path.write_text(
        FLEET
        + "operating_range: {mode: altitude}\n"
        + "mass_dynamics: {phi_alt1: 0.05, phi_alt2: 0.5}\n"
        + "airspaces: {zones: [{id: A, box: {min: [100, 100, 0], max: [120, 120, 5]}}]}\n"
    )
    result = invoke("derive", str(path), "--json")
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    heron = data["H"]
    assert heron["fleet"]["max_acceleration_kmh2 (a_bar, eq. 28)"] == pytest.approx(
        26478.9, abs=0.05
    )
    assert heron["mass_dynamics"]["phi_acc"] == pytest.approx(-0.591, abs=5e-4)
    assert data["R"]["mass_dynamics"]["phi_acc"] == pytest.approx(-0.554, abs=5e-4)
    assert heron["mass_dynamics"]["ceiling_full_tank_km"] == pytest.approx(0.5 * 13.716)
    assert heron["mass_dynamics"]["ceiling_reserve_km"] == pytest.approx(13.716)
    assert heron["flight_dynamics"]["t_bar"] == 1
    assert heron["operating_range"]["rho_alt"] == pytest.approx(23.30, abs=0.01)
    assert heron["operating_range"]["rho_init"] == pytest.approx(116.61, abs=0.01)
    assert heron["operating_range"]["rho_init_tilde"] == pytest.approx(124.59, abs=0.01)
    assert heron["core"]["visit_big_m_max_km"] > 0
    assert heron["core"]["speed_equality_big_m_kmh"] == pytest.approx(232 * (1 + 0.92388), rel=1e-4)
    assert heron["airspaces"]["side_big_m_max_km"] > 0
    table = invoke("derive", str(path))
    assert table.exit_code == 0 and "phi_acc" in table.output and "rho_alt" in table.output
