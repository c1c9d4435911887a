"""The README's five-minute tutorial, followed literally (issue 19): a real airfield, three
sites, a Heron TP and a Hunter, no ``area``. It validates, solves and verifies as written."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

from uavdsl import testing
from uavdsl.testing import Invoke

README = Path(__file__).resolve().parents[1] / "README.md"


def tutorial() -> str:
    """The tutorial's mission: the first ``yaml`` block of its section."""
    text = README.read_text(encoding="utf-8")
    section = text[text.index("## Five minutes") :]
    found = re.search(r"```yaml\n(.*?)```", section, re.S)
    assert found, "the tutorial has no yaml block"
    return found.group(1)


def test_the_tutorial_names_a_real_airfield_and_leaves_the_area_out() -> None:
    data = yaml.safe_load(tutorial())
    assert "area" not in data
    assert data["origin"]["lat"] == pytest.approx(48.0814)
    assert {u["type"] for u in data["uavs"]} == {"heron-tp", "rq-5a-hunter"}
    assert len(data["waypoints"]) == 3


def test_the_tutorial_validates_with_its_area_derived(tmp_path: Path, invoke: Invoke) -> None:
    path = tmp_path / "survey.yaml"
    path.write_text(tutorial(), encoding="utf-8")
    result = invoke("validate", path)
    assert result.exit_code == 0, result.output
    assert "area derived from the positions" in result.output


@pytest.mark.slow
def test_the_tutorial_solves_and_verifies() -> None:
    """Bounded by nodes, not by the clock: the route start flies the sites and the search may
    only improve it."""
    bounded = "solver: {options: {mip_max_nodes: 50}}"
    text = tutorial().replace("solver: {time_limit: 60 s}", bounded)
    assert "mip_max_nodes" in text
    solved = testing.solve(text, time_limit=None)
    assert solved.report is not None and solved.report.ok, solved.report
    visited = {v.waypoint for tr in solved.solution.uavs for v in tr.visits}
    assert visited == {"herrsching", "dachau", "landsberg"}
    for tr in solved.solution.uavs:  # each flight starts and ends on its airfield, on the ground
        start = solved.mission.uavs[tr.id].start
        assert (tr.x[0], tr.y[0], tr.z[0]) == pytest.approx(start, abs=1e-6)
        assert (tr.x[-1], tr.y[-1], tr.z[-1]) == pytest.approx(start, abs=1e-3)
