"""Regenerate the corpus of tampered solutions: ``python tests/data/tampered/make_corpus.py``.

Solves ``mission.yaml`` into ``valid.json`` (a plan ``uavdsl verify`` accepts) and writes one
file per tampering next to it, each changing the plan in one way a hostile or careless edit
would, plus ``corpus.json``: per file what it changes and the check, UAV, time (h) and least
amount the verifier must report. Run it again after a change of the model or the solution
format (then review the diff: the expectations are asserted by tests/test_tampered.py).
"""

from __future__ import annotations

import copy
import json
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
Plan = dict[str, Any]


def _uav(plan: Plan) -> dict[str, Any]:
    uav: dict[str, Any] = plan["uavs"][0]
    return uav


def _per(plan: Plan) -> int:
    return int(plan["time_grid"]["fine_steps"]) + 1


def _inner(plan: Plan) -> list[int]:
    """Fine steps strictly inside the flight (their and the next coarse step airborne)."""
    u, per = _uav(plan), _per(plan)
    n = len(u["t"]) - 1
    return [t for t in range(1, n) if u["airborne"][t // per] and u["airborne"][(t + 1) // per]]


def _at(plan: Plan, t: int) -> float:
    return float(_uav(plan)["t"][t])


def into_airspace(plan: Plan) -> dict[str, Any]:
    """A fine point moved into the middle of airspace R1 (box [50, 70] × [55, 95] × [0, 14])."""
    t = _inner(plan)[4]
    u = _uav(plan)
    u["x"][t], u["y"][t], u["z"][t] = 60.0, 75.0, 7.0
    return {"check": "airspaces", "t": _at(plan, t), "excess": 6.9}


def edited_drift(plan: Plan) -> dict[str, Any]:
    """The reported wind drift changed at one step (the positions untouched)."""
    t = _inner(plan)[1]
    _uav(plan)["series"]["wind.drift_x"][t] += 25.0
    return {"check": "wind_drift", "t": _at(plan, t), "excess": 24.9}


def over_speed(plan: Plan) -> dict[str, Any]:
    """One velocity scaled to 1.2 × v̄ (232 km/h)."""
    t = _inner(plan)[2]
    u = _uav(plan)
    scale = 1.2 * 232.0 / math.hypot(u["vx"][t], u["vy"][t])
    u["vx"][t] *= scale
    u["vy"][t] *= scale
    return {"check": "speed", "t": _at(plan, t), "excess": 0.2 * 232.0 - 0.01}


def stall(plan: Plan) -> dict[str, Any]:
    """One velocity scaled down to 100 km/h, below the Heron's stall speed of 130 km/h."""
    t = _inner(plan)[3]
    u = _uav(plan)
    scale = 100.0 / math.hypot(u["vx"][t], u["vy"][t])
    u["vx"][t] *= scale
    u["vy"][t] *= scale
    return {"check": "stall", "t": _at(plan, t), "excess": 29.9}


def visit_outside_window(plan: Plan) -> dict[str, Any]:
    """The first visit claimed on coarse step 1 (t = 0.1 h), before its window opens at 0.3 h."""
    visit = _uav(plan)["visits"][0]
    visit["step"], visit["time"] = 1, 0.1
    return {"check": "visits", "t": 0.1, "excess": 0.19}


def fuel_increases(plan: Plan) -> dict[str, Any]:
    """The tank gains 5 kg between two fine steps in flight."""
    t = _inner(plan)[5]
    u = _uav(plan)
    u["fuel"][t + 1] = u["fuel"][t] + 5.0
    return {"check": "fuel", "t": _at(plan, t + 1), "excess": 4.9}


def swapped_times(plan: Plan) -> dict[str, Any]:
    """Two fine-step times swapped."""
    u = _uav(plan)
    u["t"][3], u["t"][4] = u["t"][4], u["t"][3]
    return {"check": "format", "t": _at(plan, 4), "excess": 0.049}


def shifted_times(plan: Plan) -> dict[str, Any]:
    """Every time of the trajectory shifted by 0.01 h."""
    u = _uav(plan)
    u["t"] = [x + 0.01 for x in u["t"]]
    return {"check": "format", "t": 0.0, "excess": 0.0099}


def nan_position(plan: Plan) -> dict[str, Any]:
    """One coordinate replaced by NaN (compares false with every limit)."""
    t = _inner(plan)[0]
    _uav(plan)["x"][t] = math.nan
    return {"check": "format", "t": _at(plan, t), "excess": 1.0}


def all_nan(plan: Plan) -> dict[str, Any]:
    """Every number of the trajectory NaN."""
    u = _uav(plan)
    for key in ("x", "y", "z", "vx", "vy", "climb", "descent", "ax", "ay", "fuel", "speed"):
        u[key] = [math.nan] * len(u[key])
    return {"check": "format", "t": 0.0, "excess": 1.0}


def deleted_visit(plan: Plan) -> dict[str, Any]:
    """A visit removed, the summary kept (the score no longer adds up)."""
    del _uav(plan)["visits"][0]
    return {"check": "objective", "uav": None, "t": None, "excess": 0.99}


def faked_objective(plan: Plan) -> dict[str, Any]:
    """The objective raised by 1 (the terms untouched)."""
    plan["objective"] += 1.0
    plan["gap"] = abs(plan["bound"] - plan["objective"]) / abs(plan["objective"])
    return {"check": "summary", "uav": None, "t": None, "excess": 0.99}


def faked_status(plan: Plan) -> dict[str, Any]:
    """A 30 % gap reported as optimal."""
    plan["bound"] = plan["objective"] * 1.3
    plan["gap"] = 0.3
    return {"check": "summary", "uav": None, "t": None, "excess": 0.29}


def faked_gap(plan: Plan) -> dict[str, Any]:
    """The bound raised by 50 % but the gap left as it was."""
    plan["bound"] = plan["objective"] * 1.5
    return {"check": "summary", "uav": None, "t": None, "excess": 0.49}


TAMPERINGS: list[Callable[[Plan], dict[str, Any]]] = [
    into_airspace,
    edited_drift,
    over_speed,
    stall,
    visit_outside_window,
    fuel_increases,
    swapped_times,
    shifted_times,
    nan_position,
    all_nan,
    deleted_visit,
    faked_objective,
    faked_status,
    faked_gap,
]


def main() -> None:
    from uavdsl.pipeline import solve_file
    from uavdsl.results.files import solution_json
    from uavdsl.verify import verify_solution

    solved = solve_file(HERE / "mission.yaml")
    sol = solved.solution
    report = verify_solution(sol)
    if sol.status != "optimal" or not report.ok:
        raise SystemExit(
            "the base plan is not an optimal, verified plan:\n" + "\n".join(report.lines())
        )
    text = solution_json(sol)
    (HERE / "valid.json").write_text(text, encoding="utf-8")
    base = json.loads(text)
    corpus = []
    for tamper in TAMPERINGS:
        plan = copy.deepcopy(base)
        expect = {"uav": "UAV-1", **tamper(plan)}
        name = f"{tamper.__name__}.json"
        (HERE / name).write_text(json.dumps(plan, indent=1) + "\n", encoding="utf-8")
        corpus.append({"file": name, "what": (tamper.__doc__ or "").strip(), **expect})
    (HERE / "corpus.json").write_text(json.dumps(corpus, indent=1) + "\n", encoding="utf-8")
    print(f"wrote valid.json and {len(corpus)} tampered files")


if __name__ == "__main__":
    main()
