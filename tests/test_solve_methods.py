"""Solve methods: the lexicographic two-phase solve and the race of seeded searches reach the
optimum of the direct search, report valid bounds, and refuse what they cannot do."""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from uavdsl.assembly.builder import build_model
from uavdsl.cli import app
from uavdsl.loading.loader import load_mission, load_mission_text
from uavdsl.pipeline import Solved, settings_for, solve_loaded
from uavdsl.solver.lexicographic import score_split
from uavdsl.verify import verify_solution

QUICKSTART = Path(__file__).resolve().parents[1] / "missions" / "quickstart.yaml"

TWO_SITES = """
name: two-sites
time: {steps: 8, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [120, 120, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}
waypoints:
  - {id: A, position: [50, 30, 0], window: [0.2, 0.4], score: SCORE_A}
  - {id: B, position: [40, 60, 0], window: [0.3, 0.6]}
"""


def solve_mission(mission_text: str | None = None, **kw: object) -> Solved:
    mission = load_mission(QUICKSTART) if mission_text is None else load_mission_text(mission_text)
    return solve_loaded(mission, settings_for(mission, time_limit=60, **kw))  # type: ignore[arg-type]


def test_score_split_needs_scores_in_steps_the_subordinate_terms_cannot_bridge() -> None:
    whole = score_split(build_model(load_mission_text(TWO_SITES.replace("SCORE_A", "3"))))
    assert whole is not None
    assert whole.quantum == 1.0  # gcd(3, 1)
    assert 0 < whole.spread < 1.0
    assert whole.reward_max > 0 and whole.penalty_max > 0
    even = score_split(
        build_model(
            load_mission_text(
                TWO_SITES.replace("SCORE_A", "2").replace(
                    "window: [0.3, 0.6]}", "window: [0.3, 0.6], score: 4}"
                )
            )
        )
    )
    assert even is not None and even.quantum == 2.0
    # a fractional score: scores are no multiples of one step, so (3) is solved directly
    assert score_split(build_model(load_mission_text(TWO_SITES.replace("SCORE_A", "1.5")))) is None


@pytest.mark.slow
def test_lexicographic_and_direct_reach_the_same_optimum() -> None:
    lex = solve_mission(method="lexicographic")
    direct = solve_mission(method="direct")
    for solved in (lex, direct):
        assert solved.solution.status == "optimal"
        report = verify_solution(solved.solution, solved.mission)
        assert report.ok, report.lines()
    assert lex.outcome.method == "lexicographic" and direct.outcome.method == "direct"
    assert lex.solution.objective == pytest.approx(direct.solution.objective, rel=2e-4)
    assert set(lex.solution.visited()) == set(direct.solution.visited())
    proof = lex.solution.solver["score_proof_seconds"]
    assert proof is not None and 0 < proof <= lex.solution.solve_seconds
    assert "===== phase 2: score fixed at 3" in lex.outcome.log


@pytest.mark.slow
def test_a_race_of_two_returns_the_optimum_with_both_logs() -> None:
    single = solve_mission(race=1)
    raced = solve_mission(race=2)
    assert raced.solution.status == single.solution.status == "optimal"
    assert raced.solution.objective == pytest.approx(single.solution.objective, rel=2e-4)
    assert raced.solution.solver["race"] == 2
    assert raced.solution.bound is not None
    assert raced.solution.bound >= raced.solution.objective - 1e-6
    assert "===== racer 0 (seed 0)" in raced.outcome.log
    assert "===== racer 1 (seed 1)" in raced.outcome.log
    report = verify_solution(raced.solution, raced.mission)
    assert report.ok, report.lines()


def test_race_beyond_the_cores_is_refused(tmp_path: Path) -> None:
    result = CliRunner().invoke(
        app, ["solve", str(QUICKSTART), "--race", "999", "-o", str(tmp_path / "x")]
    )
    assert result.exit_code == 2
    assert "--race must be >= 1 and <=" in result.output
    assert not (tmp_path / "x").exists()
    from uavdsl.loading.solver_options import available_cores

    more = available_cores() + 1
    if more > 64:
        pytest.skip("more cores than the schema allows racers")
    text = QUICKSTART.read_text(encoding="utf-8")
    bad = text.replace("solver:\n", f"solver:\n  race: {more}\n")
    (tmp_path / "m.yaml").write_text(bad, encoding="utf-8")
    result = CliRunner().invoke(app, ["validate", str(tmp_path / "m.yaml")])
    assert result.exit_code == 2
    assert "solver.race: must be at most" in result.output
    assert "m.yaml:" in result.output  # file and line of the value


def test_a_reused_highs_sees_every_new_fixing() -> None:
    """The route start's attempts share one HiGHS instance: fixing a variable to another value
    changes the optimum as a fresh solve would."""
    import pyomo.environ as pyo

    from uavdsl.solver.highs import SolveSettings, reusable_highs, solve_model

    m = pyo.ConcreteModel()
    m.x = pyo.Var([1, 2, 3], domain=pyo.Binary)
    m.y = pyo.Var(bounds=(0, 10))
    m.cap = pyo.Constraint(expr=m.x[1] + m.x[2] + m.x[3] <= 2)
    m.link = pyo.Constraint(expr=m.y <= 3 * m.x[1] + 2 * m.x[2] + m.x[3])
    m.obj = pyo.Objective(expr=m.y, sense=pyo.maximize)
    solver = reusable_highs()
    settings = SolveSettings(time_limit=30.0, gap=0.0)
    expected = {None: 5.0, 1: 3.0, 2: 4.0, 3: 5.0}  # x[i] fixed to 0: the best two of the rest
    for _ in range(2):
        for off, best in expected.items():
            if off is not None:
                m.x[off].fix(0)
            outcome = solve_model(m, settings, solver=solver)
            assert outcome.status == "optimal"
            assert outcome.objective == pytest.approx(best)
            assert pyo.value(m.y) == pytest.approx(best)
            if off is not None:
                m.x[off].unfix()


def test_a_reused_backend_is_loaded_once_and_each_run_asks_for_its_own_options() -> None:
    """The loop's side of a reused instance, on a fake backend: one load, then every run with
    exactly its own options, limit and start."""
    from uavdsl.solver.fake import FakeBackend
    from uavdsl.solver.highs import SolveSettings, reusable_highs, solve_model
    from uavdsl.solver.selection import use_backend

    model = object()
    with use_backend(lambda persistent: FakeBackend()):
        solver = reusable_highs(model)
    assert isinstance(solver, FakeBackend) and solver.loads == 1
    start = [("x", 1.0)]
    solve_model(model, SolveSettings(time_limit=5.0, options={"a": 1}), solver=solver, start=start)
    assert solver.start == start
    solve_model(model, SolveSettings(gap=0.0, seed=3), solver=solver)
    assert solver.loads == 1
    assert solver.start is None
    assert [(r.time_limit, r.rel_gap, dict(r.options)) for r in solver.requests] == [
        (5.0, 1e-4, {"a": 1, "random_seed": 0}),
        (None, 0.0, {"random_seed": 3}),
    ]


@pytest.mark.slow
def test_each_run_of_a_reused_highs_gets_its_own_time_limit() -> None:
    """Four 1 s runs of a MIP that none of them finishes (a market split instance) on one
    instance: each stops after its own second, none earlier (a limit read from a clock that
    ran on) and none later (a limit moved on by the earlier runs)."""
    import random

    import pyomo.environ as pyo

    from uavdsl.solver.highs import SolveSettings, reusable_highs, solve_model

    rng = random.Random(1)
    rows, cols = 5, 40
    a = [[rng.randint(0, 99) for _ in range(cols)] for _ in range(rows)]
    m = pyo.ConcreteModel()
    m.x = pyo.Var(range(cols), domain=pyo.Binary)
    m.over = pyo.Var(range(rows), bounds=(0, None))
    m.under = pyo.Var(range(rows), bounds=(0, None))
    m.split = pyo.Constraint(
        range(rows),
        rule=lambda m, i: (
            sum(a[i][j] * m.x[j] for j in range(cols)) + m.under[i] - m.over[i] == sum(a[i]) // 2
        ),
    )
    m.obj = pyo.Objective(expr=sum(m.over[i] + m.under[i] for i in range(rows)))
    solver = reusable_highs()
    for _ in range(4):
        outcome = solve_model(m, SolveSettings(time_limit=1.0, gap=0.0), solver=solver)
        assert outcome.termination == "maxTimeLimit"
        ran = outcome.seconds - (outcome.load_seconds or 0.0)
        assert 0.9 <= ran <= 1.8, ran  # the bug gave 1, 2, 4, 8 s


def test_a_reused_highs_runs_with_its_own_options_only() -> None:
    """The main search reuses the starts' instance: a start attempt's option (stop at the first
    improving plan) must not carry over into it."""
    import highspy
    import pyomo.environ as pyo

    from uavdsl.solver.highs import SolveSettings, reusable_highs, solve_model
    from uavdsl.solver.highs_backend import HighsBackend

    def option(h: object, name: str) -> float:
        value = h.getOptionValue(name)  # type: ignore[attr-defined]
        return float(value[1] if isinstance(value, tuple) else value)

    m = pyo.ConcreteModel()
    m.x = pyo.Var(range(12), domain=pyo.Binary)
    weights = [3 + (7 * i) % 11 for i in range(12)]
    m.cap = pyo.Constraint(expr=sum(w * m.x[i] for i, w in enumerate(weights)) <= 31)
    m.obj = pyo.Objective(expr=sum(w * m.x[i] for i, w in enumerate(weights)), sense=pyo.maximize)
    solver = reusable_highs()
    assert isinstance(solver, HighsBackend)
    attempt = SolveSettings(time_limit=30.0, gap=1.0, options={"mip_max_improving_sols": 1})
    solve_model(m, attempt, solver=solver)
    h = solver.highs
    assert option(h, "mip_max_improving_sols") == 1
    outcome = solve_model(m, SolveSettings(time_limit=30.0, gap=0.0), solver=solver)
    assert option(h, "mip_max_improving_sols") == option(highspy.Highs(), "mip_max_improving_sols")
    assert option(h, "mip_rel_gap") == 0.0
    assert outcome.status == "optimal"
    assert outcome.objective == pytest.approx(31.0)  # 10 + 13 + 8: the capacity, exactly


def test_the_starts_share_one_instance_and_the_main_search_gets_a_fresh_one(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """The starts share one instance, loaded once; the main search loads a fresh one (fixed
    variables as parameters), whose root LP HiGHS solves far faster on the full-size missions."""
    import inspect

    import uavdsl.solver.highs as highs
    import uavdsl.solver.start as start
    from uavdsl.solver.highs import SolveSettings

    made: list[object] = []
    used: list[object] = []
    real_reusable, real_solve = start.reusable_highs, highs.solve_model

    def recording_reusable(model: object = None) -> object:
        made.append(real_reusable(model))
        return made[-1]

    def recording_solve(*args: object, **kw: object) -> highs.SolveOutcome:
        used.append(inspect.signature(real_solve).bind(*args, **kw).arguments.get("solver"))
        return real_solve(*args, **kw)  # type: ignore[arg-type]

    monkeypatch.setattr(start, "reusable_highs", recording_reusable)
    for module in ("uavdsl.solver.start", "uavdsl.solver.lexicographic"):
        monkeypatch.setattr(f"{module}.solve_model", recording_solve)
    built = build_model(load_mission_text(TWO_SITES.replace("SCORE_A", "3")))
    outcome = start.solve_with_start(built, SolveSettings(time_limit=60.0, start="grounded"))
    assert outcome.status == "optimal" and outcome.start == "grounded"
    assert len(made) == 1
    assert used == [made[0], None]  # the grounded start on the shared one, then a fresh one
