"""Hostile missions: every one is refused with exit 2 and a FILE:LINE:COL message, never a
traceback or a hang (issue 16).

The corpus lies in tests/data/hostile (written by its ``make_corpus.py``, expectations in
``expected.json``); a seeded mutation run of the shipped missions checks that other hostile
files of the same kinds are refused as cleanly; the rest are the cases that need code: a fleet
that warns about millions of pairs, the YAML 1.1 number traps, text that JSON cannot carry.
"""

from __future__ import annotations

import copy
import json
import random
import re
from pathlib import Path
from typing import Any

import pytest
import yaml
from typer.testing import Result

from uavdsl.cli.support import EXIT_INVALID, EXIT_OK
from uavdsl.loading.loader import load_mission, load_mission_text
from uavdsl.mission.problems import MissionError, Problem, condense, error, quoted, warning
from uavdsl.testing import invoke, mission_text

ROOT = Path(__file__).parent.parent
CORPUS = Path(__file__).parent / "data" / "hostile"
EXPECTED: dict[str, dict[str, str]] = json.loads(
    (CORPUS / "expected.json").read_text(encoding="utf-8")
)
#: A problem line: ``FILE:LINE:COL: yaml.path: message``.
LINE = re.compile(r"^(?P<file>[^:]+):(?P<line>\d+):(?P<col>\d+): (?P<path>\S+): (?P<msg>.+)$")

#: One Heron TP, one waypoint: the mutations of the number traps below start from it.
BASE = mission_text(Path(__file__).parent / "missions" / "one-heron.yaml")


def validate(path: Path) -> Result:
    return invoke("validate", path)


def test_the_corpus_is_complete() -> None:
    files = {p.stem for p in CORPUS.glob("*.yaml")}
    assert files == set(EXPECTED)
    assert len(files) >= 60


@pytest.mark.timeout(60)
@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_each_hostile_mission_is_refused_with_a_placed_message(
    name: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(CORPUS)  # imports are relative to the mission; so are the messages
    result = validate(Path(f"{name}.yaml"))
    output = result.output
    assert result.exit_code == EXIT_INVALID, output
    assert "Traceback" not in output and "internal error" not in output, output
    lines = output.splitlines()
    assert re.fullmatch(rf"{re.escape(name)}\.yaml: \d+ errors?", lines[-1]), output
    problems = [LINE.match(line) for line in lines[:-1]]
    assert all(problems), output  # every problem names file, line and column
    want = EXPECTED[name]
    assert any(
        m is not None and m["path"] == want["path"] and want["message"] in m["msg"]
        for m in problems
    ), f"expected {want} in:\n{output}"


def _mutations(seed: int, n: int) -> list[tuple[str, str]]:
    """``n`` hostile variants of the shipped missions: one to three values replaced by a
    hostile value (NaN, 1e308, huge text, a list for a number, ...) or removed."""
    hostile: list[Any] = [
        float("nan"),
        float("inf"),
        -1,
        0,
        1e308,
        -1e308,
        1e-308,
        10**30,
        "",
        "x" * 3000,
        [],
        {},
        None,
        True,
        "1e400 ft",
        "-5 km",
        "nan km",
        "1e308 km",
        [1, 2],
        [[[[1]]]],
        {"a": 1},
        "3 m/s",
        "UAV-1",
        "\x00",
    ]
    rng = random.Random(seed)
    sources = sorted((ROOT / "missions").glob("*.yaml"))
    out: list[tuple[str, str]] = []
    while len(out) < n:
        source = rng.choice(sources)
        data = yaml.safe_load(source.read_text(encoding="utf-8"))
        for _ in range(rng.choice((1, 1, 2, 3))):
            paths = list(_leaf_paths(data))
            if not paths:
                break
            path = rng.choice(paths)
            parent = data
            for key in path[:-1]:
                parent = parent[key]
            if rng.random() < 0.15:
                del parent[path[-1]]
            else:
                parent[path[-1]] = copy.deepcopy(rng.choice(hostile))
        out.append((source.name, yaml.safe_dump(data, allow_unicode=True, sort_keys=False)))
    return out


def _leaf_paths(data: Any, path: tuple[Any, ...] = ()) -> Any:
    if path:
        yield path
    if isinstance(data, dict):
        for k, v in data.items():
            yield from _leaf_paths(v, (*path, k))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            yield from _leaf_paths(v, (*path, i))


@pytest.mark.timeout(300)
def test_mutated_missions_are_refused_or_loaded_never_crash(tmp_path: Path) -> None:
    """200 seeded mutations: each loads or raises MissionError with every problem placed at a
    line; nothing else (an internal error) escapes. The seed is fixed, so a failure repeats."""
    crashes: list[str] = []
    refused = 0
    for k, (source, text) in enumerate(_mutations(seed=16, n=200)):
        path = tmp_path / f"m{k}.yaml"
        path.write_text(text, encoding="utf-8")
        try:
            load_mission(path)
        except MissionError as exc:
            refused += 1
            unplaced = [p for p in exc.problems if p.line is None]
            if unplaced:
                crashes.append(f"{source} -> {path.name}: unplaced {unplaced[0]}")
        except Exception as exc:
            crashes.append(f"{source} -> {path.name}: {type(exc).__name__}: {exc}")
    assert not crashes, "\n".join(crashes[:10])
    assert refused > 100  # the mutations are hostile: most must be refused


# --- a fleet that warns about millions of pairs ---------------------------------------------


def _crowd(n: int) -> str:
    uavs = "".join(f"  - {{id: U{i}, type: heron-tp, start: [20, 20, 0]}}\n" for i in range(n))
    return (
        "name: crowd\ntime: {steps: 8, dt: 6 min, fine_steps: 1}\n"
        "area: {min: [0, 0, 0], max: [200, 200, 14]}\n"
        f"uavs:\n{uavs}collision: {{}}\n"
    )


@pytest.mark.timeout(120)
def test_a_crowded_fleet_is_refused_in_a_few_lines(tmp_path: Path) -> None:
    """1000 UAVs on one spot with collision avoidance: the size guard refuses the mission, the
    499 500 pairs on the ground are counted, five spelled out, and the output stays short."""
    path = tmp_path / "crowd.yaml"
    path.write_text(_crowd(1000), encoding="utf-8")
    result = validate(path)
    assert result.exit_code == EXIT_INVALID
    lines = result.output.splitlines()
    assert len(lines) <= 20, result.output
    assert any("solver.max_model" in line for line in lines)
    assert any("… and 499495 more pair(s) start within the safety box" in x for x in lines)
    assert any("499500 pair(s) can pass through each other" in x for x in lines)


def test_close_pairs_counts_every_pair_once() -> None:
    from uavdsl_plugins.collision.plugin import close_pairs

    points = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (3.0, 0.0, 0.0), (0.5, 0.5, 1.0), (0.5, 0.5, 2.0)]
    eps = (2.0, 2.0, 1.5)
    found = close_pairs(points, eps)
    brute = {
        (i, j)
        for i in range(5)
        for j in range(i + 1, 5)
        if all(abs(points[i][a] - points[j][a]) < eps[a] for a in range(3))
    }
    assert found.counts[False] + found.counts[True] == len(brute) == 4
    assert found.first[False] == [(0, 1), (0, 3), (1, 3)]  # in mission order
    assert found.first[True] == [(3, 4)]  # both airborne
    assert close_pairs(points, eps, [(0, 1), (2, 3)]).first[False] == [(0, 1)]


# --- condensed problems ----------------------------------------------------------------------


def test_condense_keeps_five_of_a_kind_and_sums_up_the_rest() -> None:
    many = [warning(("uavs", i, "start"), f"U{i} and U{i + 1} start close") for i in range(40)]
    other = error(("time",), "something else")
    out = condense([*many, other])
    assert [p.message for p in out[:5]] == [p.message for p in many[:5]]
    assert out[5].message == "… and 35 more warnings like the ones above"
    assert out[5].path == ("uavs", 5, "start") and not out[5].is_error
    assert out[6] is other and len(out) == 7


def test_long_values_are_shortened_in_messages() -> None:
    assert quoted("abc") == "'abc'"
    assert quoted("x" * 500) == "'" + "x" * 40 + "'… (500 characters)"
    assert quoted(10**400) == "1" + "0" * 39 + "… (401 characters)"  # no quotes: a number
    assert quoted(10**5000) == "a number of thousands of digits"
    long = Problem(("k" * 300,), "m" * 5000)
    text = long.format("f.yaml")
    assert len(text) < 1300 and "(5000 characters)" in text and "(300 characters)" in text


# --- YAML 1.1 traps --------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("value", "message"),
    [
        ("1:30", "sexagesimal"),
        ("1:30:00", "sexagesimal"),
        ("-1:30", "sexagesimal"),
        ("1:30.5", "sexagesimal"),
        ("010", "leading zero"),
        ("-07", "leading zero"),
        ("0b1010", "binary"),
    ],
)
def test_yaml_11_numbers_are_refused(value: str, message: str) -> None:
    with pytest.raises(MissionError) as exc:
        load_mission_text(BASE.replace("steps: 10", f"steps: {value}"), "m.yaml")
    found = [p for p in exc.value.problems if p.path == ("time", "steps")]
    assert found and message in found[0].message and found[0].line == 2, exc.value.problems


@pytest.mark.parametrize(("value", "steps"), [("10", 10), ("0x0a", 10), ("1_0", 10)])
def test_plain_numbers_still_read(value: str, steps: int) -> None:
    mission = load_mission_text(BASE.replace("steps: 10", f"steps: {value}"), "m.yaml")
    assert mission.grid.steps == steps


def test_quoted_sexagesimal_is_text_with_a_unit_message() -> None:
    with pytest.raises(MissionError) as exc:
        load_mission_text(BASE.replace("dt: 0.1", 'dt: "1:30"'), "m.yaml")
    assert any(p.path == ("time", "dt") for p in exc.value.problems)


@pytest.mark.parametrize(
    ("replace", "path"),
    [
        (("name: t\n", 'name: t\ndescription: "a \\udc80 b"\n'), ("description",)),
        (("id: WP-1", 'id: WP-1, note: ["\\ud800"]'), ("waypoints", 0, "note", 0)),
    ],
)
def test_lone_surrogates_are_named_where_they_stand(
    replace: tuple[str, str], path: tuple[Any, ...]
) -> None:
    with pytest.raises(MissionError) as exc:
        load_mission_text(BASE.replace(*replace), "m.yaml")
    assert not any("Invalid JSON" in p.message for p in exc.value.problems), exc.value.problems
    found = [p for p in exc.value.problems if p.path == path]
    assert found and "surrogate" in found[0].message and found[0].line is not None


def test_the_starter_and_shipped_missions_still_validate() -> None:
    for path in sorted((ROOT / "missions").glob("*.yaml")):
        result = validate(path)
        assert result.exit_code == EXIT_OK, (path, result.output)


# --- libyaml and PyYAML read the same -------------------------------------------------------


@pytest.mark.parametrize("path", sorted((ROOT / "missions").glob("*.yaml")), ids=lambda p: p.stem)
def test_libyaml_and_pyyaml_give_the_same_data_and_marks(
    path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from uavdsl.mission import source

    text = path.read_text(encoding="utf-8")
    fast = source.parse_document(text, path.name)
    monkeypatch.setattr(source, "_CLoader", None)
    slow = source.parse_document(text, path.name)
    assert fast.data == slow.data
    assert fast.source.marks == slow.source.marks


def test_a_large_file_with_a_late_syntax_error_is_placed(tmp_path: Path) -> None:
    """Above EXACT_ERRORS_BELOW libyaml's own message is shown, at the right line."""
    from uavdsl.mission.source import EXACT_ERRORS_BELOW

    filler = "".join(f"# comment line {i} of a large mission\n" for i in range(3000))
    text = BASE + filler + "objective: {M_air: 1\n"
    assert len(text) > EXACT_ERRORS_BELOW
    path = tmp_path / "late.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(MissionError) as exc:
        load_mission(path)
    (problem,) = exc.value.problems
    assert problem.line == BASE.count("\n") + 3000 + 2 and "not valid YAML" in problem.message
