"""Fixtures shared by the test files.

* ``invoke``: the uavdsl CLI in this process (:func:`uavdsl.testing.invoke`).
* The missions of ``tests/missions/`` that several files solve, solved once per test run
  (per xdist worker) and shared read-only: tests must not change them (copy a solution with
  ``model_copy(deep=True)`` first).
* A scheduler for ``pytest -n N`` (``make test``) that keeps the test files sharing an
  expensive solve on one worker, so that the solve runs once (``XDIST_GROUPS``).

The base missions are files (``tests/missions/*.yaml``, see its README); a test derives its
variants with :func:`uavdsl.testing.variant`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from uavdsl import testing

MISSIONS = Path(__file__).parent / "missions"

#: Test files, tests (``file::name``) or test cases (``file::name[id]``) that share a solve of
#: seconds (a module or a session fixture), and the group each runs in under ``pytest -n N``:
#: all the tests of a group go to one worker, so the shared solve runs once instead of once per
#: worker that gets one of them. The other tests are handed out one by one, the groups (the
#: largest first) before them. The grouping changes where a test runs, never what it checks.
XDIST_GROUPS = {
    "test_core.py": "slow-hunter",  # slow_hunter_grounded; survey_solved
    "test_flight_dynamics.py": "slow-hunter",  # slow_hunter_phases, slow_hunter_grounded
    "test_safe_physics.py": "slow-hunter",  # slow_hunter_phases; corner
    "test_missions.py::test_quickstart_is_optimal": "quickstart",  # quickstart_solution
    "test_notebook.py": "quickstart",  # quickstart_solution
    "test_paper_missions.py": "paper-missions",  # windy
    "test_bench.py": "bench",  # local_bench (the smoke bench), quickstart
    "test_mass_dynamics.py": "mass-dynamics",  # heavy
    "test_rcp.py::test_construction_is_a_feasible_warm_start_2d[n3]": "rcp-n3",  # warm_n3
    "test_rcp.py::test_verifier_catches_a_collision_and_a_restart": "rcp-n3",
    "test_rcp.py::test_sequential_method_finds_t_min[rcp-2d-n2-even]": "rcp-even2",  # even2_cli
    "test_rcp.py::test_rcp_solve_cli_writes_the_plan": "rcp-even2",
    "test_batch.py": "batch",  # scheduler: a dask LocalCluster
    "test_wind.py": "wind",  # jet
    "test_collision.py": "collision",  # free, safe
    "test_range.py": "range",  # high
    "test_figures.py": "figures",  # solved
    "test_docs.py": "docs",  # pages
    "test_example_plugins.py": "example-plugins",  # registry, stadium
    "test_cli_solve.py": "cli-solve",  # small, console_run
    "test_export.py": "export",  # exported, standalone, wall_stats
    "test_plan_exports.py": "plan-exports",  # solved, plan
    "test_verify.py": "verify",  # basic, airspace, home
    "test_trajectory_table.py": "trajectory-table",  # solved
}
#: The shipped missions (``missions/`` at the top of the repository).
SHIPPED = Path(__file__).resolve().parents[1] / "missions"


@pytest.hookimpl(optionalhook=True, tryfirst=True)
def pytest_xdist_make_scheduler(config: pytest.Config, log: Any) -> Any:
    """``--dist load`` (what ``-n N`` does by default) with the groups of :data:`XDIST_GROUPS`;
    an explicit other ``--dist`` is left to pytest-xdist."""
    if config.getvalue("dist") != "load":
        return None
    from xdist.scheduler import LoadScopeScheduling

    class SharedSolves(LoadScopeScheduling):  # type: ignore[misc]
        def _split_scope(self, nodeid: str) -> str:
            path, _, name = nodeid.partition("::")
            file = path.rsplit("/", 1)[-1]
            for key in (f"{file}::{name}", f"{file}::{name.split('[', 1)[0]}", file):
                if key in XDIST_GROUPS:
                    return XDIST_GROUPS[key]
            return nodeid

    return SharedSolves(config, log)


@pytest.fixture(scope="session")
def invoke() -> testing.Invoke:
    """``invoke("validate", path)``: run the CLI in-process (:func:`uavdsl.testing.invoke`),
    asserting that it did not crash (``check=False`` lets a test expect an internal error)."""
    return testing.invoke


def _solved(text: str) -> testing.Solved:
    """Solved without a time limit (the plan does not depend on the machine) and verified."""
    solved = testing.solve(text, time_limit=None)
    assert solved.solution.status == "optimal", solved.solution.status
    return solved


@pytest.fixture(scope="session")
def survey_solved() -> testing.Solved:
    """``survey.yaml`` solved: a Heron TP sees A, B and C and flies home."""
    return _solved(testing.mission_text(MISSIONS / "survey.yaml"))


@pytest.fixture(scope="session")
def slow_hunter_grounded() -> testing.Solved:
    """``slow-hunter.yaml`` on the core model: ā Δt_f = 150 km/h < v̲ = 167 km/h, so the
    Hunter cannot reach its minimum speed in one fine step and stays on the ground."""
    return _solved(testing.mission_text(MISSIONS / "slow-hunter.yaml"))


@pytest.fixture(scope="session")
def slow_hunter_phases() -> testing.Solved:
    """``slow-hunter.yaml`` with ``flight_dynamics: {}``: the Hunter rolls off below v̲ in a
    take-off phase, sees W and lands in a landing phase."""
    return _solved(testing.variant(MISSIONS / "slow-hunter.yaml", "flight_dynamics: {}"))


@pytest.fixture(scope="session")
def quickstart_solution() -> Any:
    """``missions/quickstart.yaml`` solved through the notebook API (``uavdsl.solve``), with a
    time limit of 120 s given as an argument (the mission's own is 60 s); optimal in seconds."""
    import uavdsl

    return uavdsl.solve(uavdsl.load(SHIPPED / "quickstart.yaml"), time_limit=120)
