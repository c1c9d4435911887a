"""The example third-party packages of the plugin guide, end to end, as if pip-installed.

``docs/examples/uavdsl-nofly-circle`` adds a shape (circular no-fly zones) with its own verify
and draw; ``docs/examples/uavdsl-fuel-reserve`` a landing reserve. Each is registered only
through a ``*.dist-info`` with an ``entry_points.txt`` on ``sys.path`` (no network, no install)
and uses only ``uavdsl.plugin``; ``uavdsl verify`` catches a tampered plan through its hook.
"""

from __future__ import annotations

import importlib
import json
import math
from pathlib import Path

import pytest

from uavdsl.cli.support import EXIT_OK, EXIT_SOLVER_ERROR
from uavdsl.contract.plugin import Views
from uavdsl.contract.registry import Registry, discover
from uavdsl.loading.loader import load_mission_text
from uavdsl.pipeline import Solved, solve_loaded
from uavdsl.results.files import solution_json
from uavdsl.testing import Invoke
from uavdsl.verify import verify_solution

EXAMPLES = Path(__file__).resolve().parents[1] / "docs" / "examples"
PACKAGES = {
    "uavdsl-nofly-circle": ("nofly_circles", "uavdsl_nofly_circle:NoFlyCirclesPlugin"),
    "uavdsl-fuel-reserve": ("fuel_reserve", "uavdsl_fuel_reserve:FuelReservePlugin"),
}

CIRCLE = """\
name: round-the-stadium
time: {steps: 12, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [160, 80, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 40, 0]}
waypoints:
  - {id: W, position: [110, 40, 0], window: [0.4, 0.8]}
nofly_circles:
  zones:
    - {id: stadium, center: [65, 40], radius: 12, ceiling: 14}
"""
RESERVE = """\
name: reserve
time: {steps: 10, dt: 0.1, fine_steps: 0}
area: {min: [0, 0, 0], max: [200, 200, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}
waypoints:
  - {id: near, position: [45, 20, 0]}
  - {id: far, position: [90, 20, 0]}
"""


@pytest.fixture(scope="module")
def registry(tmp_path_factory: pytest.TempPathFactory) -> Registry:
    site = tmp_path_factory.mktemp("site")
    for folder, (name, target) in PACKAGES.items():
        info = site / f"{folder.replace('-', '_')}-0.1.0.dist-info"
        info.mkdir()
        (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {folder}\nVersion: 0.1.0\n")
        (info / "entry_points.txt").write_text(f"[uavdsl.plugins]\n{name} = {target}\n")
    mp = pytest.MonkeyPatch()
    for folder in PACKAGES:
        mp.syspath_prepend(str(EXAMPLES / folder))
    mp.syspath_prepend(str(site))
    importlib.invalidate_caches()
    yield discover()
    mp.undo()


@pytest.fixture(scope="module")
def stadium(registry: Registry) -> Solved:
    mission = load_mission_text(CIRCLE, registry=registry)
    solved = solve_loaded(mission)
    assert solved.solution.status == "optimal"
    return solved


def _distances(tr: object, samples: int = 16) -> list[float]:
    """Horizontal distance to the stadium's centre along the flown arcs (the true path)."""
    out = []
    dt = 0.05
    for t in range(len(tr.t) - 1):  # type: ignore[attr-defined]
        for i in range(samples + 1):
            tau = dt * i / samples
            x = tr.x[t] + tr.vx[t] * tau + tr.ax[t] * tau * tau / 2  # type: ignore[attr-defined]
            y = tr.y[t] + tr.vy[t] * tau + tr.ay[t] * tau * tau / 2  # type: ignore[attr-defined]
            out.append(math.hypot(x - 65, y - 40))
    return out


def test_the_circle_is_flown_round_and_verified(stadium: Solved) -> None:
    sol = stadium.solution
    tr = sol.uavs[0]
    assert [v.waypoint for v in tr.visits] == ["W"]
    assert min(_distances(tr)) >= 12 - 1e-6  # the true circle, points and arcs
    report = verify_solution(sol, stadium.mission, stadium.built.plugins.registry)
    assert report.ok, "\n".join(report.lines())
    assert report.checks["nofly_circles"] == len(tr.t)
    rows = stadium.built.model.nofly_circles
    assert len(rows.points) > 0 and len(rows.arcs) > 0 and len(rows.one_side) > 0


def test_the_route_start_goes_round_it(stadium: Solved) -> None:
    from uavdsl.solver.start import planning_hints

    (poly,) = planning_hints(stadium.built)["UAV-1"].forbidden
    assert len(poly) == 16
    assert min(math.hypot(x - 65, y - 40) for x, y in poly) >= 12  # circumscribed: it contains


def test_a_tampered_plan_fails_verify_through_the_plugin(
    stadium: Solved, tmp_path: Path, invoke: Invoke
) -> None:
    data = json.loads(solution_json(stadium.solution))
    tr = data["uavs"][0]
    t = next(t for t, x in enumerate(tr["x"]) if abs(x - 65) < 15 and tr["z"][t] > 0.5)
    tr["x"][t], tr["y"][t] = 65.0, 40.0 + 3.0  # 3 km from the centre: 9 km inside
    path = tmp_path / "tampered.json"
    path.write_text(json.dumps(data))
    result = invoke("verify", str(path))
    assert result.exit_code == EXIT_SOLVER_ERROR, result.output
    line = next(x for x in result.output.splitlines() if " nofly_circles: inside" in x)
    assert line.startswith(f"UAV-1 t={t * 0.05:.3f} h")
    depth = min(9.0, tr["z"][t], 14 - tr["z"][t])  # radially, above the floor, below the top
    assert f"(+{depth:.4g})" in line
    clean = tmp_path / "clean.json"
    clean.write_text(solution_json(stadium.solution))
    assert invoke("verify", str(clean)).exit_code == EXIT_OK


def test_the_circle_is_drawn(stadium: Solved) -> None:
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    plugin = stadium.built.plugins.registry["nofly_circles"]
    cfg = stadium.mission.config("nofly_circles")
    plugin.draw(stadium.mission, stadium.solution, cfg, Views(map=ax))
    assert len(ax.patches) == 2  # the circle and its prism
    plt.close(fig)


def test_the_reserve_binds_and_a_tampered_landing_is_caught(registry: Registry) -> None:
    free = solve_loaded(load_mission_text(RESERVE, registry=registry))
    mission = load_mission_text(RESERVE + "fuel_reserve: {share: 0.97}\n", registry=registry)
    kept = solve_loaded(mission)
    assert len(free.solution.uavs[0].visits) == 2
    assert [v.waypoint for v in kept.solution.uavs[0].visits] == ["near"]  # far burns too much
    assert kept.solution.uavs[0].fuel[-1] >= 0.97 * 2000 - 1e-6
    assert verify_solution(kept.solution, mission, registry).ok
    tampered = kept.solution.model_copy(deep=True)
    tampered.uavs[0].fuel[-1] = 1000.0
    report = verify_solution(tampered, mission, registry)
    (short,) = report.of("fuel_reserve")
    assert short.uav == "UAV-1" and short.excess == pytest.approx(940.0)
