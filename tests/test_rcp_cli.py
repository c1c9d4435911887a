"""``uavdsl rcp``'s smaller promises (issue 20): bounds that explain themselves, a generated file
that points at the installed schema, a figure without a waypoint panel, snapshots of the fleet.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from test_rcp import EPS, cli, write

from uavdsl.results.solution import Solution
from uavdsl.starter import with_modeline
from uavdsl_plugins.rcp.generate import RcpFamily

N3 = RcpFamily(uavs=3, seed=5)


def test_bounds_explain_every_number(tmp_path: Path) -> None:
    path = write(tmp_path, N3)
    code, text = cli("rcp", "bounds", path)
    assert code == 0
    lines = {line.split()[0]: line for line in text.splitlines() if line.strip()}
    assert set(lines) == {
        "t_lower", "t_upper", "t_corollary2", "t_construction", "t_prime", "r_ub", "layers",
    }  # fmt: skip
    assert "2r = 180 km" in lines["t_lower"] and "v̄ = 232 km/h" in lines["t_lower"]
    assert lines["t_lower"].split()[1] == "39"
    assert "Proposition 4" in lines["t_upper"]
    assert "evenly spaced" in lines["t_corollary2"] and "not" in lines["t_corollary2"]
    assert "cos(π/K) f(g) v̄" in lines["t_construction"]
    code, text = cli("rcp", "bounds", path, "--json")
    assert json.loads(text) == {
        "t_lower": 39, "t_upper": 50, "t_corollary2": None, "t_construction": 52,
        "t_prime": 10, "r_ub": 43.6, "layers": None,
    }  # fmt: skip


def test_a_generated_file_points_at_the_installed_schema(tmp_path: Path) -> None:
    out = tmp_path / "rcp.yaml"
    code, _ = cli("rcp", "generate", "--uavs", 2, "--seed", 1, "-o", out)
    assert code == 0
    text = out.read_text(encoding="utf-8")
    first = text.splitlines()[0]
    assert first == with_modeline("").splitlines()[0]  # the line `uavdsl init` writes
    assert "../schemas" not in first and first.endswith("mission.schema.json")
    code, _ = cli("validate", out)
    assert code == 0


@pytest.fixture(scope="module")
def plan(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The construction's plan of N = 3 (``--time-limit 1``: the construction alone)."""
    folder = tmp_path_factory.mktemp("rcp-plot")
    out = folder / "plan"
    code, text = cli("rcp", "solve", write(folder, N3), "-o", out, "--time-limit", 1)
    assert code == 3, text
    return out


@pytest.mark.slow
def test_the_figure_of_a_plan_without_waypoints_has_no_waypoint_panel(plan: Path) -> None:
    from uavdsl.drawing.figure import solution_figure

    sol = Solution.model_validate_json((plan / "solution.json").read_text(encoding="utf-8"))
    fig = solution_figure(sol)
    assert len(fig.axes) == 5  # map, altitude, speed, fuel, 3-D: no time windows
    assert not [ax for ax in fig.axes if ax.get_title() == "time windows and visits"]
    labels = [t.get_text() for legend in fig.legends for t in legend.get_texts()]
    assert labels and not [t for t in labels if "waypoint" in t]


@pytest.mark.slow
def test_snapshots_show_each_uav_and_its_square(plan: Path) -> None:
    from matplotlib.patches import Rectangle

    from uavdsl.loading.loader import EMBEDDED, load_mission_data
    from uavdsl_plugins.rcp.snapshots import snapshot_figure

    sol = Solution.model_validate_json((plan / "solution.json").read_text(encoding="utf-8"))
    mission = load_mission_data(sol.mission, EMBEDDED)
    fig = snapshot_figure(sol, mission, [10, 25, 40])
    assert [ax.get_title().split()[1] for ax in fig.axes] == ["10", "25", "40"]
    for ax, k in zip(fig.axes, (10, 25, 40), strict=True):
        squares = [p for p in ax.patches if isinstance(p, Rectangle)]
        assert len(squares) == len(sol.uavs)
        for u, sq in zip(sol.uavs, squares, strict=True):  # centred on the UAV, side ε
            assert sq.get_width() == pytest.approx(EPS[0])
            assert sq.get_x() + EPS[0] / 2 == pytest.approx(u.x[k])
            assert sq.get_y() + EPS[1] / 2 == pytest.approx(u.y[k])
    code, text = cli("rcp", "plot", plan, "--at", "10,25,40")
    assert code == 0 and (plan / "snapshots.png").read_bytes()[:4] == b"\x89PNG"
    code, text = cli("rcp", "plot", plan, "--at", "10,25,40")
    assert code == 2  # never over the file without --force
    for bad in ("x", "10,999", ""):
        code, text = cli("rcp", "plot", plan, "--at", bad, "-o", plan / "s.png")
        assert code == 2 and "--at" in text


def test_the_benchmark_resumes_from_its_csv(tmp_path: Path) -> None:
    """Rows of an earlier run with the same dimension, budget and method are kept, not rerun:
    with every instance in the CSV already, nothing is solved and the rows come back."""
    from uavdsl_plugins.rcp.bench import COLUMNS, kept_rows, run_bench, summary, to_csv

    rows = [
        {
            "uavs": n, "seed": s, "dim": 2, "t_lower": 39, "t_min": 40 if s == 1 else None,
            "t_best": 40 if s == 1 else 43, "t_upper": 44, "t_construction": 45,
            "interval_low": 40 if s == 1 else 41, "status": "solved" if s == 1 else "feasible",
            "seconds": 12.5, "first_plan_seconds": 2.0, "time_limit": 300.0, "method": "search",
            "iteration_seconds": "45:c:p:2.0", "error": "",
        }
        for n in (2, 3)
        for s in (1, 2)
    ]  # fmt: skip
    assert set(rows[0]) == set(COLUMNS)
    (tmp_path / "rcp-bench.csv").write_text(to_csv(rows), encoding="utf-8")
    assert kept_rows(tmp_path / "rcp-bench.csv", 2, 300.0, "search") == rows
    assert kept_rows(tmp_path / "rcp-bench.csv", 2, 60.0, "search") == []  # another budget
    assert kept_rows(tmp_path / "rcp-bench.csv", 3, 300.0, "search") == []
    assert kept_rows(tmp_path / "rcp-bench.csv", 2, 300.0, "sequential") == []
    again = run_bench([2, 3], 2, 2, 300.0, tmp_path, workers=1)  # would take minutes to solve
    assert again == rows
    table = summary(again)
    assert [(t["uavs"], t["solved"], t["instances"]) for t in table] == [(2, 1, 2), (3, 1, 2)]
    assert table[0]["t_best_median"] == 41.5
