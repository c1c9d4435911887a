"""Regenerate the corpus of tampered solutions: ``python tests/data/tampered/make_corpus.py``.

Solves ``mission.yaml`` into ``valid.json`` (a plan ``uavdsl verify`` accepts) and writes one
file per tampering next to it, each changing the plan in one way a hostile or careless edit
would; a tampering of the table ``trajectory.csv`` is a result folder (``csv_*/``: the valid
``solution.json`` and the edited table). ``corpus.json`` says per file or folder what it changes
and the check, UAV, time (h) and least amount the verifier must report. Run it again after a
change of the model or the solution format (then review the diff: the expectations are asserted
by tests/test_tampered.py).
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
Table = list[list[str]]
"""trajectory.csv as rows of cells, the header first."""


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


def _visit(plan: Plan, waypoint: str) -> dict[str, Any]:
    visit: dict[str, Any] = next(v for v in _uav(plan)["visits"] if v["waypoint"] == waypoint)
    return visit


def visit_outside_window(plan: Plan) -> dict[str, Any]:
    """The visit of east claimed on coarse step 1 (t = 0.1 h), before its window opens at 0.3 h."""
    visit = _visit(plan, "east")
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
    visits = _uav(plan)["visits"]
    visits.remove(_visit(plan, "east"))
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


def requested_gap_edited(plan: Plan) -> dict[str, Any]:
    """The requested gap edited to 1 % (solver.gap too) to pass a 0.5 % gap off as optimal."""
    plan["requested_gap"]["relative"] = plan["solver"]["gap"] = 0.01
    plan["bound"] = plan["objective"] * 1.005
    plan["gap"] = 0.005
    return {"check": "summary", "uav": None, "t": None, "excess": 0.0099}


def mission_name_edited(plan: Plan) -> dict[str, Any]:
    """mission_name changed; the embedded mission is still tampered-base."""
    plan["mission_name"] = "another-mission"
    return {"check": "format", "uav": None, "t": None, "excess": 1.0}


def grounded_visit(plan: Plan) -> dict[str, Any]:
    """The visit of home moved to step 0 (t = 0 h), where the UAV still stands on it."""
    u = _uav(plan)
    visit = _visit(plan, "home")
    visit["step"], visit["time"] = 0, 0.0
    visit["distance"] = math.dist((u["x"][0], u["y"][0], u["z"][0]), (20.0, 75.0, 0.0))
    return {"check": "visits", "t": 0.0, "excess": 1.0}


def _row(plan: Plan, table: Table, t: int) -> int:
    """Index in ``table`` of UAV-1's row at fine step ``t`` (the header is row 0)."""
    assert table[1 + t][:2] == ["UAV-1", repr(_at(plan, t))], table[1 + t]
    return 1 + t


def csv_dropped_row(plan: Plan, table: Table) -> dict[str, Any]:
    """One row of trajectory.csv deleted."""
    t = _inner(plan)[2]
    del table[_row(plan, table, t)]
    return {"check": "trajectory.csv", "t": _at(plan, t), "excess": 1.0}


def csv_duplicated_row(plan: Plan, table: Table) -> dict[str, Any]:
    """One row of trajectory.csv written twice."""
    t = _inner(plan)[3]
    i = _row(plan, table, t)
    table.insert(i, list(table[i]))
    return {"check": "trajectory.csv", "t": _at(plan, t), "excess": 1.0}


def csv_x_plus_5km(plan: Plan, table: Table) -> dict[str, Any]:
    """x of one row of trajectory.csv moved 5 km east."""
    t = _inner(plan)[4]
    row = table[_row(plan, table, t)]
    row[2] = repr(float(row[2]) + 5.0)
    return {"check": "trajectory.csv", "t": _at(plan, t), "excess": 4.99}


def csv_z_in_metres(plan: Plan, table: Table) -> dict[str, Any]:
    """Every altitude of trajectory.csv written in metres (the header still says z_km)."""
    z = _uav(plan)["z"]
    for row in table[1:]:
        row[4] = repr(float(row[4]) * 1000.0)
    top = max(range(len(z)), key=lambda t: z[t])  # the first highest point: the worst row
    return {"check": "trajectory.csv", "t": _at(plan, top), "excess": 999.0 * z[top] - 0.01}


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
    requested_gap_edited,
    mission_name_edited,
    grounded_visit,
]
#: Tamperings of the table: each a folder with the valid solution.json and its edited table.
TABLE_TAMPERINGS: list[Callable[[Plan, Table], dict[str, Any]]] = [
    csv_dropped_row,
    csv_duplicated_row,
    csv_x_plus_5km,
    csv_z_in_metres,
]


def main() -> None:
    import csv
    import io

    from uavdsl.pipeline import solve_file
    from uavdsl.results.files import solution_json, trajectory_csv
    from uavdsl.verify import verify_solution

    solved = solve_file(HERE / "mission.yaml")
    sol = solved.solution
    report = verify_solution(sol)
    if sol.status != "optimal" or not report.ok:
        raise SystemExit(
            "the base plan is not an optimal, verified plan:\n" + "\n".join(report.lines())
        )
    home = next(v for v in sol.uavs[0].visits if v.waypoint == "home")
    if not sol.uavs[0].airborne[home.step]:
        raise SystemExit("the base plan visits home on the ground")
    text = solution_json(sol)
    (HERE / "valid.json").write_text(text, encoding="utf-8")
    base = json.loads(text)
    table = list(csv.reader(io.StringIO(trajectory_csv(sol), newline="")))
    corpus = []
    for tamper in TAMPERINGS:
        plan = copy.deepcopy(base)
        expect = {"uav": "UAV-1", **tamper(plan)}
        name = f"{tamper.__name__}.json"
        (HERE / name).write_text(json.dumps(plan, indent=1) + "\n", encoding="utf-8")
        corpus.append({"file": name, "what": (tamper.__doc__ or "").strip(), **expect})
    for edit in TABLE_TAMPERINGS:
        rows = copy.deepcopy(table)
        expect = {"uav": "UAV-1", **edit(copy.deepcopy(base), rows)}
        folder = HERE / edit.__name__
        folder.mkdir(exist_ok=True)
        (folder / "solution.json").write_text(text, encoding="utf-8")
        buf = io.StringIO()
        csv.writer(buf, lineterminator="\n").writerows(rows)
        (folder / "trajectory.csv").write_text(buf.getvalue(), encoding="utf-8")
        corpus.append({"file": edit.__name__, "what": (edit.__doc__ or "").strip(), **expect})
    (HERE / "corpus.json").write_text(json.dumps(corpus, indent=1) + "\n", encoding="utf-8")
    print(f"wrote valid.json and {len(corpus)} tampered files and folders")


if __name__ == "__main__":
    main()
