"""The corpus of tampered solutions (tests/data/tampered, made by its ``make_corpus.py``).

``valid.json`` is a verified optimal plan; every other file changes it in one way. ``uavdsl
verify`` must pass the first and reject each of the others with exit 6 and a violation of the
expected check naming the UAV, the time and at least the expected amount.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from typer.testing import CliRunner

from uavdsl.cli import EXIT_OK, EXIT_SOLVER_ERROR, app
from uavdsl.results.files import read_solution
from uavdsl.verify import verify_solution

CORPUS = Path(__file__).parent / "data" / "tampered"
ENTRIES: list[dict[str, Any]] = json.loads((CORPUS / "corpus.json").read_text(encoding="utf-8"))


def test_the_untouched_plan_passes() -> None:
    result = CliRunner().invoke(app, ["verify", str(CORPUS / "valid.json")])
    assert result.exit_code == EXIT_OK, result.output
    assert result.output.splitlines()[-1].startswith("verification passed:")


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
    ):
        assert needed in files
        assert (CORPUS / needed).exists()


@pytest.mark.parametrize("entry", ENTRIES, ids=[e["file"] for e in ENTRIES])
def test_each_tampering_is_caught_with_uav_time_and_amount(entry: dict[str, Any]) -> None:
    path = CORPUS / entry["file"]
    result = CliRunner().invoke(app, ["verify", str(path)])
    assert result.exit_code == EXIT_SOLVER_ERROR, result.output
    assert "verification FAILED" in result.output

    report = verify_solution(read_solution(path))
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
