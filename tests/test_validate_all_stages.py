"""``uavdsl validate`` reports every problem in one run wherever the mission can still be read:
the structural problems (a value of the wrong kind, a misspelt key) no longer hide the
semantic ones (a position outside the area, an unknown UAV type, a plugin's checks) of the
rest of the file (uavdsl/loading/salvage.py, issue 19). ``uavdsl solve`` reports the same."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
import yaml

from uavdsl.cli.support import EXIT_INVALID
from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.problems import MissionError, format_path
from uavdsl.testing import Invoke

LINE = re.compile(r"^(?P<file>.+?):(?P<line>\d+):(?P<col>\d+): (?P<path>\S+): (?P<msg>.*)$")

Found = tuple[int, int, str, str]  # line, column, YAML path, message

HEAD = """\
name: t
time: {steps: 10, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [200, 200, 14]}
"""

#: Structural problems in lines 2, 6 and 8, semantic ones in lines 7, 8 and 10 (the same UAV
#: of line 8 has both: a misspelt key and an unknown type).
MIXED = """\
name: t
time: {steps: 10, dt: 6 kg, fine_steps: 1}
area: {min: [0, 0, 0], max: [200, 200, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}
  - {id: UAV-2, type: heron-tp, start: [30, 20, 0], end: [30, x, 0]}
  - {id: UAV-3, type: heron-tp, start: [300, 20, 0]}
  - {id: UAV-4, type: heron-tq, postion: [40, 20, 0], start: [40, 20, 0]}
waypoints:
  - {id: WP-1, position: [260, 30, 0]}
"""

MIXED_PROBLEMS = [
    (2, 19, "time.dt", "'6 kg' is a mass, expected a time (in h or a compatible unit)"),
    (6, 63, "uavs[1].end[1]", "cannot read 'x' as a number with a unit; write e.g. '1.5 km'"),
    (
        7,
        33,
        "uavs[2].start",
        "start [300, 20, 0] lies outside the area [0, 0, 0]–[200, 200, 14] (area: line 3)",
    ),
    (8, 17, "uavs[3].type", "unknown UAV type 'heron-tq'"),
    (8, 33, "uavs[3].postion", "unknown key 'postion'"),
    (
        10,
        16,
        "waypoints[0].position",
        "position [260, 30, 0] lies outside the area [0, 0, 0]–[200, 200, 14] (area: line 3)",
    ),
]


def write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "mission.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def located(output: str, path: Path) -> list[Found]:
    found = []
    for text in output.splitlines():
        m = LINE.match(text)
        if m:
            assert m["file"] == str(path), text
            found.append((int(m["line"]), int(m["col"]), m["path"], m["msg"]))
    return found


def matches(found: list[Found], expected: list[Found]) -> bool:
    """The same places in the same order, each message starting with the expected text."""
    return len(found) == len(expected) and all(
        f[:3] == e[:3] and f[3].startswith(e[3]) for f, e in zip(found, expected, strict=True)
    )


def test_structural_and_semantic_problems_in_one_run(invoke: Invoke, tmp_path: Path) -> None:
    path = write(tmp_path, MIXED)
    result = invoke("validate", path)
    assert result.exit_code == EXIT_INVALID, result.output
    found = located(result.output, path)
    assert matches(found, MIXED_PROBLEMS), result.output
    assert len(set(found)) == len(found)  # no problem twice
    assert f"{path}: {len(MIXED_PROBLEMS)} errors" in result.output


def test_solve_reports_the_same_list(invoke: Invoke, tmp_path: Path) -> None:
    path = write(tmp_path, MIXED)
    validated = invoke("validate", path)
    solved = invoke("solve", path, "-o", tmp_path / "out", "--quiet")
    assert solved.exit_code == EXIT_INVALID, solved.output
    assert located(solved.output, path) == located(validated.output, path)
    assert not (tmp_path / "out").exists()


def test_json_lists_them_all(invoke: Invoke, tmp_path: Path) -> None:
    path = write(tmp_path, MIXED)
    result = invoke("validate", path, "--json")
    assert result.exit_code == EXIT_INVALID
    report = json.loads(result.stdout)
    assert report["ok"] is False
    found = [(p["line"], p["column"], p["path"], p["message"]) for p in report["problems"]]
    assert matches(found, MIXED_PROBLEMS), found


def test_the_loader_raises_them_all() -> None:
    with pytest.raises(MissionError) as caught:
        load_mission_text(MIXED, "m.yaml")
    paths = [format_path(p.path) for p in caught.value.problems]
    assert paths == [e[2] for e in MIXED_PROBLEMS]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        pytest.param(  # a required section refused: the time grid is a placeholder now,
            # and nothing that depends on the horizon speaks (the window of WP-1 here)
            HEAD.replace("dt: 0.1", "dt: 6 kg")
            + "uavs:\n  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}\n"
            "waypoints:\n  - {id: WP-1, position: [60, 30, 0], window: [0.2, 0.6]}\n",
            [(2, 19, "time.dt", "'6 kg' is a mass")],
            id="time-alone",
        ),
        pytest.param(  # a UAV taken out: no waypoint is "unreachable" for want of it
            HEAD + "uavs:\n  - {id: UAV-1, type: heron-tp, start: [20, 20]}\n"
            "waypoints:\n  - {id: WP-1, position: [60, 30, 0], window: [0.2, 0.6]}\n",
            [(5, 33, "uavs[0].start", "expected 3 values, got 2")],
            id="uav-alone",
        ),
        pytest.param(  # a misspelt key only: the rest is as written, and it is fine
            HEAD + "uavs:\n  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}\n"
            "waypoints:\n  - {id: WP-1, position: [60, 30, 0], scor: 2}\n",
            [(7, 39, "waypoints[0].scor", "unknown key 'scor'; did you mean 'score'?")],
            id="typo-alone",
        ),
        pytest.param(  # a key with a meaning taken out says nothing of its section
            HEAD + "uavs:\n  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}\n"
            "waypoints:\n  - {id: WP-1, position: [60, 30, 0]}\n"
            "wind: {uniform: [1e300, 0]}\n",
            [(8, 18, "wind.uniform[0]", "must be at most")],
            id="section-emptied",
        ),
    ],
)
def test_no_problem_of_the_salvage_itself(
    invoke: Invoke, tmp_path: Path, text: str, expected: list[Found]
) -> None:
    """What the salvage takes out or puts in its place must not speak: only the file's own
    problems, each once."""
    path = write(tmp_path, text)
    result = invoke("validate", path)
    assert result.exit_code == EXIT_INVALID, result.output
    assert matches(located(result.output, path), expected), result.output


def test_indices_are_the_files(invoke: Invoke, tmp_path: Path) -> None:
    """With ``uavs[0]`` taken out, the unknown type of the file's third UAV is ``uavs[2]``."""
    text = HEAD + (
        "uavs:\n"
        "  - {id: UAV-1, type: heron-tp}\n"
        "  - {id: UAV-2, type: heron-tp, start: [30, 20, 0]}\n"
        "  - {id: UAV-3, type: heron-tq, start: [40, 20, 0]}\n"
        "waypoints:\n  - {id: WP-1, position: [60, 30, 0]}\n"
    )
    path = write(tmp_path, text)
    result = invoke("validate", path)
    found = located(result.output, path)
    assert [f[2] for f in found] == ["uavs[0].start", "uavs[2].type"], result.output
    assert "required key 'start' is missing" in found[0][3]


def test_a_plugins_checks_speak_too(invoke: Invoke, tmp_path: Path) -> None:
    """The fleet is as written: the collision plugin's check of its UAV names runs."""
    text = HEAD + (
        "uavs:\n"
        "  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}\n"
        "  - {id: UAV-2, type: heron-tp, start: [30, 20, 0]}\n"
        "waypoints:\n  - {id: WP-1, position: [60, 30, 0], scor: 2}\n"
        "collision: {pairs: [[UAV-1, UAV-9]]}\n"
    )
    path = write(tmp_path, text)
    result = invoke("validate", path)
    expected = [
        (8, 39, "waypoints[0].scor", "unknown key 'scor'"),
        (9, 29, "collision.pairs[0][1]", "unknown UAV 'UAV-9'"),
    ]
    assert matches(located(result.output, path), expected), result.output


def test_unknown_disable_with_structural_problems(invoke: Invoke, tmp_path: Path) -> None:
    path = write(tmp_path, MIXED)
    result = invoke("validate", path, "--disable", "nope")
    found = located(result.output, path)
    assert found[0] == (1, 1, "<root>", "--disable nope: no plugin of that name")
    assert matches(found[1:], MIXED_PROBLEMS), result.output


def test_nothing_to_salvage_without_a_frame(invoke: Invoke, tmp_path: Path) -> None:
    """A bad ``origin``: no frame to read the positions in, only the structural problems."""
    text = (
        "name: t\norigin: {lat: 91, lon: 11}\ntime: {steps: 10, dt: 6 kg}\n"
        "uavs:\n  - {id: UAV-1, type: heron-tq, start: [20, 20, 0]}\n"
    )
    path = write(tmp_path, text)
    result = invoke("validate", path)
    assert result.exit_code == EXIT_INVALID
    paths = [f[2] for f in located(result.output, path)]
    assert "origin.lat" in paths
    assert "uavs[0].type" not in paths


def _leaves(node: object, path: tuple[object, ...] = ()) -> list[tuple[object, ...]]:
    if isinstance(node, dict):
        return [p for k, v in node.items() for p in _leaves(v, (*path, k))]
    if isinstance(node, list):
        return [p for i, v in enumerate(node) for p in _leaves(v, (*path, i))]
    return [path]


def _replaced(node: object, path: tuple[object, ...], value: object) -> object:
    if not path:
        return value
    head, *rest = path
    if isinstance(node, dict):
        return {k: _replaced(v, tuple(rest), value) if k == head else v for k, v in node.items()}
    assert isinstance(node, list)
    return [_replaced(v, tuple(rest), value) if i == head else v for i, v in enumerate(node)]


@pytest.mark.parametrize("wrong", [{"a": [1, {"b": None}]}, "x", -1e308, True, [[[[]]]]])
def test_wrong_types_everywhere(wrong: object) -> None:
    """Each value of a mission (with collision and wind sections) replaced by a value of the
    wrong kind, one at a time and all at once: a MissionError with every problem placed and
    none twice, never another exception."""
    base = yaml.safe_load(
        MIXED.replace("dt: 6 kg", "dt: 0.1")
        + "collision: {pairs: [[UAV-1, UAV-2]]}\nwind: {uniform: [10, 0]}\n"
    )
    variants = [_replaced(base, leaf, wrong) for leaf in _leaves(base)]
    everything = base
    for leaf in _leaves(base):
        everything = _replaced(everything, leaf, wrong)
    for data in [*variants, everything]:
        text = yaml.safe_dump(data, sort_keys=False)
        try:
            load_mission_text(text, "m.yaml")
        except MissionError as exc:
            assert exc.problems
            assert all(p.line >= 1 and p.column >= 1 for p in exc.problems), exc.problems
            keys = [(p.path, p.message) for p in exc.problems]
            assert len(set(keys)) == len(keys), keys
