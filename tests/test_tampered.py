"""The corpus of tampered solutions (tests/data/tampered, made by its ``make_corpus.py``).

``valid.json`` is a verified optimal plan; every other file changes it in one way, and every
``csv_*`` folder holds it with an edited ``trajectory.csv``. ``uavdsl verify`` must pass the
first and reject each of the others with exit 6 and a violation of the expected check naming the
UAV, the time and at least the expected amount.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from uavdsl.cli.support import EXIT_OK, EXIT_SOLVER_ERROR
from uavdsl.results.files import read_solution, trajectory_csv
from uavdsl.testing import Invoke
from uavdsl.verify import verify_result, verify_solution

CORPUS = Path(__file__).parent / "data" / "tampered"
ENTRIES: list[dict[str, Any]] = json.loads((CORPUS / "corpus.json").read_text(encoding="utf-8"))


def _valid() -> dict[str, Any]:
    data: dict[str, Any] = json.loads((CORPUS / "valid.json").read_text(encoding="utf-8"))
    return data


def test_the_untouched_plan_passes(invoke: Invoke) -> None:
    result = invoke("verify", str(CORPUS / "valid.json"))
    assert result.exit_code == EXIT_OK, result.output
    assert result.output.splitlines()[-1].startswith("verification passed:")
    assert "trajectory.csv" not in result.output  # a lone file has no table beside it


def test_the_untouched_folder_passes_with_its_table_checked(tmp_path: Path, invoke: Invoke) -> None:
    """The valid plan as ``uavdsl solve`` leaves it: solution.json and the writer's table."""
    sol = read_solution(CORPUS / "valid.json")
    (tmp_path / "solution.json").write_bytes((CORPUS / "valid.json").read_bytes())
    (tmp_path / "trajectory.csv").write_text(trajectory_csv(sol), encoding="utf-8")
    rows = len(sol.uavs) * len(sol.time_grid.t)
    for target in (tmp_path, tmp_path / "solution.json"):
        result = invoke("verify", str(target))
        assert result.exit_code == EXIT_OK, result.output
        assert f"trajectory.csv: {rows} checked, ok" in result.output.splitlines()
    # the same table re-printed with CRLF and 12 significant digits is still the same table
    text = "".join(
        ",".join(_reprinted(cell) for cell in line.split(",")) + "\r\n"
        for line in trajectory_csv(sol).splitlines()
    )
    (tmp_path / "trajectory.csv").write_text(text, encoding="utf-8", newline="")
    report = verify_result(tmp_path)
    assert report.ok, "\n".join(report.lines())
    assert report.checks["trajectory.csv"] == rows


def _reprinted(cell: str) -> str:
    try:
        return f"{float(cell):.12g}"
    except ValueError:
        return cell


def test_the_corpus_folders_hold_the_valid_solution() -> None:
    """A csv_* tampering changes the table only: its solution.json is valid.json."""
    folders = [e["file"] for e in ENTRIES if e["file"].startswith("csv_")]
    assert len(folders) == 4
    for name in folders:
        assert (CORPUS / name / "solution.json").read_bytes() == (
            CORPUS / "valid.json"
        ).read_bytes()
        assert verify_solution(read_solution(CORPUS / name)).ok


def test_a_version_1_file_without_requested_gap_still_verifies(
    tmp_path: Path, invoke: Invoke
) -> None:
    """Files written before requested_gap: the gap asked for is unknown, a note, no failure."""
    data = _valid()
    del data["requested_gap"]
    data["version"] = 1
    path = tmp_path / "old.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    report = verify_solution(read_solution(path))
    assert report.ok, "\n".join(report.lines())
    assert "requested gap unknown" in report.skipped["summary"]
    result = invoke("verify", str(path))
    assert result.exit_code == EXIT_OK, result.output
    assert any(
        line.startswith("summary: 1 checked, ok (requested gap unknown")
        for line in result.output.splitlines()
    )


def test_a_version_2_file_must_record_its_requested_gap(tmp_path: Path) -> None:
    data = _valid()
    assert data["version"] == 2
    del data["requested_gap"]
    path = tmp_path / "stripped.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    report = verify_solution(read_solution(path))
    assert [v.message for v in report.of("summary")] == [
        "requested_gap is missing from a version-2 solution"
    ]


def test_a_gap_from_the_command_line_is_held_to_itself(tmp_path: Path) -> None:
    """``source: override`` (``solve --gap``): no comparison with the mission, but ``optimal``
    still only within the recorded gap."""
    data = _valid()
    data["requested_gap"].update(relative=0.01, source="override")
    data["solver"]["gap"] = 0.01
    data["bound"] = data["objective"] * 1.005
    data["gap"] = abs(data["bound"] - data["objective"]) / data["objective"]
    path = tmp_path / "override.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    assert verify_solution(read_solution(path)).ok
    data["bound"] = data["objective"] * 1.02
    data["gap"] = abs(data["bound"] - data["objective"]) / data["objective"]
    path.write_text(json.dumps(data), encoding="utf-8")
    (found,) = verify_solution(read_solution(path)).of("summary")
    assert found.message.startswith("status optimal with gap 0.02 above the requested gap")
    assert found.excess == pytest.approx(0.01, rel=1e-6)
    data["solver"]["gap"] = 0.05  # the two records of one setting disagree
    path.write_text(json.dumps(data), encoding="utf-8")
    messages = [v.message for v in verify_solution(read_solution(path)).of("summary")]
    assert "solver.gap 0.05 is not the requested gap 0.01" in messages


def test_the_corpus_covers_every_kind_of_tampering_the_issue_lists() -> None:
    files = {e["file"] for e in ENTRIES}
    for needed in (
        "into_airspace.json",
        "edited_drift.json",
        "over_speed.json",
        "stall.json",
        "visit_outside_window.json",
        "fuel_increases.json",
        "swapped_times.json",
        "nan_position.json",
        "deleted_visit.json",
        "faked_objective.json",
        "faked_status.json",
        "faked_gap.json",
        "shifted_times.json",
        "all_nan.json",
        "requested_gap_edited.json",
        "mission_name_edited.json",
        "grounded_visit.json",
        "csv_dropped_row",
        "csv_duplicated_row",
        "csv_x_plus_5km",
        "csv_z_in_metres",
    ):
        assert needed in files
        assert (CORPUS / needed).exists()


@pytest.mark.parametrize("entry", ENTRIES, ids=[e["file"] for e in ENTRIES])
def test_each_tampering_is_caught_with_uav_time_and_amount(
    entry: dict[str, Any], invoke: Invoke
) -> None:
    path = CORPUS / entry["file"]
    result = invoke("verify", str(path))
    assert result.exit_code == EXIT_SOLVER_ERROR, result.output
    assert "verification FAILED" in result.output

    report = verify_result(path)
    found = [
        v
        for v in report.of(entry["check"])
        if v.uav == entry["uav"]
        and (entry["t"] is None or (v.t is not None and abs(v.t - entry["t"]) < 1e-6))
    ]
    assert found, f"{entry['what']}: expected {entry['check']}, got:\n" + "\n".join(report.lines())
    worst = max(found, key=lambda v: v.excess)
    assert worst.excess >= entry["excess"]
    head = entry["check"] if entry["uav"] is None else f"{entry['uav']} t={entry['t']:.3f} h"
    assert any(line.startswith(head) and "(+" in line for line in result.output.splitlines())
