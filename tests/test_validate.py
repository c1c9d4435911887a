"""``uavdsl validate FILE``: every problem at once, as ``FILE:LINE:COL: yaml.path: message``,
exit 2 on errors, 0 with only warnings, and never a traceback, whatever the input."""

from __future__ import annotations

import os
import random
import re
import subprocess
import sys
import textwrap
import threading
from pathlib import Path
from typing import Any

import pytest
from typer.testing import Result

from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.problems import MissionError
from uavdsl.mission.source import MAX_BYTES, MAX_DEPTH, MAX_NODES
from uavdsl.testing import invoke, mission_text

# Line/column landmarks of BASE, used throughout:
#   2:8 time.steps   2:19 time.dt    5:5 uavs[0]   5:17 uavs[0].type   5:33 uavs[0].start
#   7:5 waypoints[0]   7:16 waypoints[0].position   7:39 waypoints[0].window
BASE = mission_text(Path(__file__).parent / "missions" / "one-heron.yaml")

_LINE = re.compile(r"^(?P<file>.+?):(?P<line>\d+):(?P<col>\d+): (?P<path>.+?): (?P<msg>.*)$")

Expected = tuple[int, int, str, str]  # line, column, yaml path, message fragment


def write(tmp_path: Path, text: str | bytes, name: str = "mission.yaml") -> Path:
    path = tmp_path / name
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(textwrap.dedent(text), encoding="utf-8")
    return path


def validate(path: Path | str, *args: str) -> Result:
    """``uavdsl validate PATH``: never a traceback, an internal error or an exception."""
    return invoke("validate", path, *args)


def problems(result: Result, file: Path | str) -> list[tuple[int, int, str, str]]:
    """The located problem lines of the output: (line, column, path, message)."""
    found = []
    for text in result.output.splitlines():
        m = _LINE.match(text)
        if m:
            assert m["file"] == str(file), text
            found.append((int(m["line"]), int(m["col"]), m["path"], m["msg"]))
    return found


def check(
    tmp_path: Path, text: str | bytes, *expected: Expected, code: int = 2, exact: bool = True
) -> Result:
    """Validate ``text``; the problems must be ``expected`` (all of them, in file order)."""
    path = write(tmp_path, text)
    result = validate(path)
    assert result.exit_code == code, result.output
    found = problems(result, path)
    if exact:
        assert len(found) == len(expected), result.output
    for line, col, ypath, fragment in expected:
        hits = [f for f in found if f[:3] == (line, col, ypath) and fragment in f[3]]
        assert hits, f"no {line}:{col}: {ypath}: ...{fragment}... in\n{result.output}"
    if code == 2:
        n = sum(not f[3].startswith("warning: ") for f in found)
        assert f"{path}: {n} error" in result.output
    return result


def test_base_mission_is_valid(tmp_path: Path) -> None:
    result = check(tmp_path, BASE, code=0)
    assert "ok — 1 UAV(s), 1 waypoint(s)" in result.output


# --- not YAML, or not one mapping ---------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        pytest.param(
            "name: t\n  time: 3\n",
            (2, 7, "<root>", "not valid YAML: mapping values are not allowed here"),
            id="bad-indentation",
        ),
        pytest.param(
            "name: t\ntime: {steps: 10\n",
            (
                3,
                1,
                "<root>",
                "expected ',' or '}', but got '<stream end>' (while parsing a flow "
                "mapping on line 2)",
            ),
            id="unclosed-brace",
        ),
        pytest.param(
            "name: t\nuavs: [a, b\n",
            (3, 1, "<root>", "expected ',' or ']'"),
            id="unclosed-bracket",
        ),
        pytest.param(
            "name: t\n\ttime: 3\n", (2, 1, "<root>", "indent with spaces, not tabs"), id="tab"
        ),
        pytest.param("", (1, 1, "<root>", "the file is empty"), id="empty"),
        pytest.param("# a\n\n# b\n", (1, 1, "<root>", "the file is empty"), id="only-comments"),
        pytest.param(
            "# missions\n- name: t\n- name: u\n",
            (2, 1, "<root>", "a mission is a YAML mapping (key: value lines), not a list"),
            id="top-level-list",
        ),
        pytest.param("hello\n", (1, 1, "<root>", "not a string"), id="top-level-string"),
        pytest.param("42\n", (1, 1, "<root>", "not a number"), id="top-level-number"),
        pytest.param(
            BASE + "---\nname: u\n",
            (8, 1, "<root>", "several YAML documents (separated by '---'); a mission is one"),
            id="several-documents",
        ),
        pytest.param(
            "a: *nope\n",
            (1, 4, "<root>", "not valid YAML: found undefined alias 'nope'"),
            id="undefined-alias",
        ),
        pytest.param(
            "a: &x 1\nb: &x 2\n", (2, 4, "<root>", "duplicate anchor 'x'"), id="duplicate-anchor"
        ),
        pytest.param(
            "a: " + "[" * 10_000 + "]" * 10_000 + "\n",
            (1, 3 + MAX_DEPTH, "<root>", f"nested more than {MAX_DEPTH} levels deep"),
            id="too-deep",
        ),
        pytest.param(
            BASE.replace("name: t", "name: !!python/object/apply:os.system [echo hi]"),
            (1, 7, "name", "unsupported YAML tag '!!python/object/apply:os.system'"),
            id="python-tag",
        ),
        pytest.param(
            "name: t\n? [a, b]\n: c\n",
            (2, 3, "<root>", "a key must be a plain name, not a list or mapping"),
            id="list-as-key",
        ),
        pytest.param(
            "name: t\x00\n",
            (1, 8, "<root>", "a NUL byte (binary file?) is not allowed"),
            id="nul-character",
        ),
    ],
)
def test_not_a_yaml_mapping(tmp_path: Path, text: str, expected: Expected) -> None:
    check(tmp_path, text, expected)


@pytest.mark.parametrize(
    ("old", "new", "expected"),
    [
        pytest.param(
            "window: [0.2, 0.6]",
            "window: &w [0.2, *w]",
            (7, 47, "waypoints[0].window[1]", "recursive alias: this value contains itself"),
            id="in-a-list",
        ),
        pytest.param(
            "{id: UAV-1, type: heron-tp, start: [20, 20, 0]}",
            "&u {id: UAV-1, type: heron-tp, start: [20, 20, 0], overrides: *u}",
            (5, 56, "uavs[0].overrides", "recursive alias: this value contains itself"),
            id="in-a-mapping",
        ),
        pytest.param(
            "name: t\n",
            "name: t\nobjective: &o {<<: *o}\n",
            (2, 1, "objective", "recursive alias: this value contains itself"),
            id="in-a-merge",
        ),
    ],
)
def test_recursive_aliases(tmp_path: Path, old: str, new: str, expected: Expected) -> None:
    check(tmp_path, BASE.replace(old, new), expected)


def test_duplicate_keys_report_both_lines(tmp_path: Path) -> None:
    text = BASE.replace("fine_steps: 1}", "fine_steps: 1, fine_steps: 2}") + "name: again\n"
    check(
        tmp_path,
        text,
        (2, 43, "time.fine_steps", "duplicate key 'fine_steps' (first given on line 2, column 28)"),
        (8, 1, "name", "duplicate key 'name' (first given on line 1)"),
    )


def test_duplicate_key_is_reported_with_schema_errors(tmp_path: Path) -> None:
    text = BASE.replace("steps: 10", "steps: ten") + "name: again\n"
    check(
        tmp_path,
        text,
        (2, 8, "time.steps", "expected a whole number; got 'ten'"),
        (8, 1, "name", "duplicate key 'name'"),
    )


def test_alias_bomb_stops_fast(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """9**9 values through aliases: refused after converting at most MAX_NODES of them (the
    work is bounded by the count, whatever the machine)."""
    from uavdsl.mission import source

    rows = ['a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for prev, cur in zip("abcdefgh", "bcdefghi", strict=True):
        rows.append(f"{cur}: &{cur} [{', '.join([f'*{prev}'] * 9)}]")  # 9**9 values in the end
    converted = 0
    convert = source._Converter.convert

    def counted(self: Any, node: Any, path: Any) -> Any:
        nonlocal converted
        converted += 1
        return convert(self, node, path)

    monkeypatch.setattr(source._Converter, "convert", counted)
    check(
        tmp_path,
        "\n".join(rows) + "\n",
        (6, 1, "f", f"the document expands to more than {MAX_NODES} values through its aliases"),
    )
    assert MAX_NODES < converted <= MAX_NODES + 1  # stopped at the cap, not at 9**9 = 387 420 489


@pytest.mark.parametrize(
    ("value", "fragment"),
    [
        ("!!bool maybe", "'maybe' is not a valid !!bool"),
        ("!!int x", "'x' is not a valid !!int"),
        ("!!binary aGk=", "unsupported YAML tag '!!binary'"),
        ("!local t", "unsupported YAML tag '!local'"),
    ],
)
def test_explicit_tags(tmp_path: Path, value: str, fragment: str) -> None:
    check(tmp_path, BASE.replace("name: t", f"name: {value}"), (1, 7, "name", fragment))


def test_dates_and_numeric_keys_are_text(tmp_path: Path) -> None:
    text = BASE.replace("name: t", "name: 2024-05-01") + "uav_types:\n  123: {base: heron-tp}\n"
    check(tmp_path, text.replace("type: heron-tp,", "type: '123',"), code=0)


def test_parse_yaml_still_raises_on_duplicate_keys() -> None:
    from uavdsl.mission.source import parse_yaml

    with pytest.raises(MissionError) as exc:
        parse_yaml("a: 1\na: 2\n", "x.yaml")
    assert str(exc.value) == "x.yaml:2:1: a: duplicate key 'a' (first given on line 1)"


def test_merge_keys_work_and_bad_merges_are_reported(tmp_path: Path) -> None:
    ok = BASE.replace(
        "  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}\n",
        "  - &uav {id: UAV-1, type: heron-tp, start: [20, 20, 0]}\n  - {<<: *uav, id: UAV-2}\n",
    )
    assert "2 UAV(s)" in check(tmp_path, ok, code=0).output
    bad = BASE.replace("{id: UAV-1,", "{<<: 3, id: UAV-1,")
    check(tmp_path, bad, (5, 10, "uavs[0]", "'<<' merges only mappings"))


# --- files that cannot be read ------------------------------------------------------------------


def test_nonexistent_path(tmp_path: Path) -> None:
    missing = tmp_path / "nope.yaml"
    result = validate(missing)
    assert result.exit_code == 2
    assert f"{missing}: <root>: no such file" in result.output


def test_directory(tmp_path: Path) -> None:
    result = validate(tmp_path)
    assert result.exit_code == 2
    assert f"{tmp_path}: <root>: is a directory, not a mission file" in result.output


@pytest.mark.skipif(
    not hasattr(os, "geteuid") or os.geteuid() == 0, reason="root can read a chmod 000 file"
)
def test_unreadable_file(tmp_path: Path) -> None:
    path = write(tmp_path, BASE)
    path.chmod(0)
    try:
        result = validate(path)
    finally:
        path.chmod(0o644)
    assert result.exit_code == 2
    assert f"{path}: <root>: permission denied: cannot read the file" in result.output


def test_read_error_without_root(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The unreadable-file path also where the tests run as root (``os.open`` itself refuses)."""
    from uavdsl import safe_read

    def refuse(*args: object, **kwargs: object) -> None:
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(safe_read.os, "open", refuse)
    path = write(tmp_path, BASE)
    result = validate(path)
    assert result.exit_code == 2
    assert f"{path}: <root>: permission denied: cannot read the file" in result.output


@pytest.mark.parametrize(
    ("raw", "expected"),
    [
        pytest.param(
            b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR",
            (1, 1, "<root>", "a binary file: byte 0x89 cannot be decoded"),
            id="binary",
        ),
        pytest.param(
            "name: t\ndescription: café\n".encode("latin-1"),
            (2, 17, "<root>", "not UTF-8 text: byte 0xe9 cannot be decoded"),
            id="latin-1",
        ),
        pytest.param(
            BASE.encode("utf-16"), (1, 1, "<root>", "UTF-16 text; save it as UTF-8"), id="utf-16"
        ),
    ],
)
def test_not_utf8(tmp_path: Path, raw: bytes, expected: Expected) -> None:
    check(tmp_path, raw, expected)


def test_utf8_bom_is_fine(tmp_path: Path) -> None:
    check(tmp_path, "\ufeff".encode() + BASE.encode(), code=0)


def test_huge_file_is_refused_fast(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Refused by its size before it is parsed; a file of 16 GiB is refused the same way, so no
    more than MAX_BYTES + 1 bytes are ever read."""
    from uavdsl.mission import source

    read = 0
    os_read = os.read

    def counted(fd: int, n: int) -> bytes:
        nonlocal read
        chunk = os_read(fd, n)
        if threading.current_thread() is threading.main_thread():  # not xdist's own channel
            read += len(chunk)
        return chunk

    def composed(*args: object) -> None:
        raise AssertionError("a file above MAX_BYTES was parsed")

    monkeypatch.setattr(os, "read", counted)
    monkeypatch.setattr(source, "_compose", composed)
    path = write(tmp_path, BASE + ("# padding " * 10 + "\n") * (MAX_BYTES // 100))
    sparse = tmp_path / "sparse.yaml"
    with sparse.open("wb") as f:
        f.write(BASE.encode())
        f.truncate(2**34)  # a hole: 16 GiB long, no disk used
    for target in (path, sparse):
        result = validate(target)
        assert result.exit_code == 2
        assert f"{target}: <root>: the file is larger than {MAX_BYTES} bytes" in result.output
    assert read <= 2 * (MAX_BYTES + 1)


# --- the schema: types, keys, units, numbers ------------------------------------------------------


@pytest.mark.parametrize(
    ("old", "new", "expected"),
    [
        pytest.param(
            "steps: 10",
            "steps: ten",
            (2, 8, "time.steps", "expected a whole number; got 'ten'"),
            id="string-for-int",
        ),
        pytest.param(
            "steps: 10",
            'steps: "10"',
            (2, 8, "time.steps", "expected a whole number; got '10'"),
            id="quoted-int",
        ),
        pytest.param(
            "steps: 10",
            "steps: 10.5",
            (2, 8, "time.steps", "expected a whole number; got 10.5"),
            id="float-for-int",
        ),
        pytest.param(
            "window: [0.2, 0.6]}",
            "window: [0.2, 0.6], score: high}",
            (7, 59, "waypoints[0].score", "expected a number; got 'high'"),
            id="string-for-float",
        ),
        pytest.param(
            "time: {steps: 10, dt: 0.1, fine_steps: 1}",
            "time: [10, 0.1, 1]",
            (2, 1, "time", "expected a mapping (steps, dt, fine_steps); got a list"),
            id="list-for-mapping",
        ),
        pytest.param(
            "  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}",
            "  - UAV-1",
            (
                5,
                5,
                "uavs[0]",
                "expected a mapping (id, type, start, end, ground_station, overrides); got 'UAV-1'",
            ),
            id="string-for-mapping",
        ),
        pytest.param(
            "waypoints:\n  - {id: WP-1, position: [60, 30, 0], window: [0.2, 0.6]}",
            "waypoints: {WP-1: [60, 30, 0]}",
            (6, 1, "waypoints", "expected a list; got a mapping"),
            id="mapping-for-list",
        ),
        pytest.param(
            "  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}\n",
            "",
            (4, 1, "uavs", "expected a list; got null"),
            id="null-for-list",
        ),
        pytest.param(
            "name: t",
            "name: 123",
            (1, 1, "name", "expected a string; got 123 (quote it to make it text)"),
            id="number-for-string",
        ),
        pytest.param(
            "[60, 30, 0]",
            "[60, 30]",
            (7, 16, "waypoints[0].position", "expected 3 values, got 2"),
            id="short-vector",
        ),
        pytest.param(
            "[60, 30, 0]",
            "[60, 30, 0, 1]",
            (7, 16, "waypoints[0].position", "expected 3 values, got 4"),
            id="long-vector",
        ),
        pytest.param(
            "id: WP-1",
            "id: WP 1",
            (7, 6, "waypoints[0].id", "use only letters, digits, '_', '.' and '-'; got 'WP 1'"),
            id="identifier",
        ),
        pytest.param(
            "id: WP-1", "id: ''", (7, 6, "waypoints[0].id", "must not be empty"), id="empty-id"
        ),
        pytest.param(
            "steps: 10",
            "steps: 5000",
            (2, 8, "time.steps", "must be <= 2000; got 5000"),
            id="too-large",
        ),
        pytest.param(
            "[0.2, 0.6]",
            "[0.6, 0.2]",
            (7, 39, "waypoints[0].window", "window opens after it closes"),
            id="window-order",
        ),
        pytest.param(
            "uavs:\n  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}",
            "uavs: []",
            (4, 1, "uavs", "needs at least 1 entry, got 0"),
            id="no-uav",
        ),
    ],
)
def test_wrong_types_and_values(tmp_path: Path, old: str, new: str, expected: Expected) -> None:
    assert old in BASE
    check(tmp_path, BASE.replace(old, new), expected)


def test_long_inputs_are_shortened(tmp_path: Path) -> None:
    result = check(
        tmp_path,
        BASE.replace("steps: 10", "steps: [" + ", ".join(["1"] * 5000) + "]"),
        (2, 8, "time.steps", "expected a whole number; got a list"),
    )
    assert max(len(line) for line in result.output.splitlines()) < 200


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        pytest.param(
            BASE.replace("waypoints:", "waypionts:"),
            (6, 1, "waypionts", "unknown key 'waypionts'; did you mean 'waypoints'?"),
            id="top-level",
        ),
        pytest.param(
            BASE + "uav_types:\n  my-type:\n    base: heron-tp\n    min_sped: 100\n",
            (
                11,
                5,
                "uav_types.my-type.min_sped",
                "unknown key 'min_sped'; did you mean 'min_speed'?",
            ),
            id="uav-type",
        ),
        pytest.param(
            BASE.replace("[20, 20, 0]}", "[20, 20, 0], overrides: {fuel_capacty: 100}}"),
            (5, 65, "uavs[0].overrides.fuel_capacty", "did you mean 'fuel_capacity'?"),
            id="overrides",
        ),
        pytest.param(
            BASE + "airspace: {zones: []}\n",
            (8, 1, "airspace", "did you mean 'airspaces'?"),
            id="plugin-section",
        ),
        pytest.param(
            BASE + "operating_range: {range: {defualt: 150}}\n",
            (
                8,
                27,
                "operating_range.range.defualt",
                "unknown key 'defualt'; did you mean 'default'?",
            ),
            id="inside-a-union",
        ),
        pytest.param(
            BASE + "zzz: 1\n",
            (8, 1, "zzz", "unknown key 'zzz'; allowed: name, description, time, area"),
            id="no-close-match",
        ),
    ],
)
def test_unknown_keys(tmp_path: Path, text: str, expected: Expected) -> None:
    check(tmp_path, text, expected)


def test_misspelt_required_key_is_one_problem(tmp_path: Path) -> None:
    check(
        tmp_path,
        BASE.replace("name: t", "nmae: t"),
        (1, 1, "nmae", "unknown key 'nmae'; did you mean 'name'?"),
    )


def test_missing_keys_are_named_at_the_parent(tmp_path: Path) -> None:
    text = BASE.replace("dt: 0.1, ", "").replace("type: heron-tp, start: [20, 20, 0]", "type: x")
    check(
        tmp_path,
        text.replace("area: {min: [0, 0, 0], max: [200, 200, 14]}\n", ""),
        (1, 1, "area", "required key 'area' is missing"),
        (2, 1, "time.dt", "required key 'dt' is missing"),
        (4, 5, "uavs[0].start", "required key 'start' is missing"),
    )


@pytest.mark.parametrize(
    ("value", "fragment"),
    [
        pytest.param(
            '"3 kg"',
            "'3 kg' is a mass, expected a time (in h or a compatible unit)",
            id="wrong-dimension",
        ),
        pytest.param('"8 m/s"', "'8 m/s' is a speed, expected a time", id="speed-for-time"),
        pytest.param(
            '"3 furlongz"',
            "unknown unit 'furlongz' in '3 furlongz'; write e.g. '1.5 h'",
            id="unknown-unit",
        ),
        pytest.param('"3 +/ )"', "cannot read '3 +/ )' as a number with a unit", id="garbage"),
        pytest.param('"h"', "cannot read 'h' as a number with a unit", id="no-number"),
        pytest.param(
            '"3"', "'3' has no unit; write a plain number (in h) or add a unit", id="no-unit"
        ),
        pytest.param('"1e999 h"', "must be a finite number, got inf", id="overflow"),
        pytest.param("no", "expected a number (in h), not a boolean", id="boolean"),
        pytest.param(
            "[1, 2]",
            "expected a number (in h) or a string with a unit such as '1 h', got a list",
            id="list",
        ),
    ],
)
def test_unit_strings(tmp_path: Path, value: str, fragment: str) -> None:
    check(tmp_path, BASE.replace("dt: 0.1", f"dt: {value}"), (2, 19, "time.dt", fragment))


def test_unit_strings_and_exponent_numbers_are_accepted(tmp_path: Path) -> None:
    text = BASE.replace("dt: 0.1", 'dt: "6 min"') + "objective: {M_vel: 1e5, M_alt: 1.0e3}\n"
    check(tmp_path, text.replace("[60, 30, 0]", "[6e1, 30 km, 0 m]"), code=0)


def test_number_with_unit_where_a_count_is_needed(tmp_path: Path) -> None:
    check(
        tmp_path,
        BASE.replace("steps: 10", 'steps: "10 min"'),
        (2, 8, "time.steps", "expected a plain whole number without a unit; got '10 min'"),
    )


@pytest.mark.parametrize(
    ("old", "new", "expected"),
    [
        pytest.param(
            "dt: 0.1",
            "dt: .nan",
            (2, 19, "time.dt", "must be a finite number, got nan"),
            id="nan-quantity",
        ),
        pytest.param(
            "[0.2, 0.6]}",
            "[0.2, 0.6], score: .nan}",
            (7, 59, "waypoints[0].score", "must be a finite number, got nan"),
            id="nan-score",
        ),
        pytest.param(
            "[60, 30, 0]",
            "[.inf, 30, 0]",
            (7, 27, "waypoints[0].position[0]", "must be a finite number, got inf"),
            id="inf-coordinate",
        ),
        pytest.param(
            "dt: 0.1", "dt: -.inf", (2, 19, "time.dt", "must be a finite number"), id="minus-inf"
        ),
        pytest.param(
            "dt: 0.1",
            "dt: 1e400",
            (2, 19, "time.dt", "must be a finite number, got inf"),
            id="overflowing-literal",
        ),
        pytest.param(
            "[0.2, 0.6]}",
            "[0.2, 0.6], score: yes}",
            (7, 59, "waypoints[0].score", "expected a number; got a boolean (true)"),
            id="yes-for-score",
        ),
        pytest.param(
            "steps: 10",
            "steps: true",
            (2, 8, "time.steps", "expected a whole number; got a boolean (true)"),
            id="true-for-steps",
        ),
        pytest.param(
            "[60, 30, 0]",
            "[60, off, 0]",
            (7, 31, "waypoints[0].position[1]", "not a boolean"),
            id="off-for-km",
        ),
    ],
)
def test_nan_inf_and_booleans_are_not_numbers(
    tmp_path: Path, old: str, new: str, expected: Expected
) -> None:
    check(tmp_path, BASE.replace(old, new), expected)


@pytest.mark.parametrize(
    ("extra", "expected"),
    [
        pytest.param(
            "operating_range: {range: [150]}",
            (
                8,
                19,
                "operating_range.range",
                "expected a number (in km) or a string with a unit "
                "such as '1 km', or a mapping (default, types, uavs); got a list",
            ),
            id="scalar-or-table",
        ),
        pytest.param(
            "operating_range: {range: {default: 3 kg}}",
            (8, 27, "operating_range.range.default", "'3 kg' is a mass, expected a length"),
            id="table-member",
        ),
        pytest.param(
            "airspaces: {margin: autox}",
            (8, 13, "airspaces.margin", "expected 'auto'; got 'autox'; did you mean 'auto'?"),
            id="literal-member",
        ),
        pytest.param(
            "uav_types:\n  a: {base: heron-tp, acceleration_mass: gros}",
            (
                9,
                23,
                "uav_types.a.acceleration_mass",
                "expected 'gross' or 'empty'; got 'gros'; did you mean 'gross'?",
            ),
            id="literal",
        ),
        pytest.param(
            'uav_types:\n  "my type": {base: heron-tp}',
            (9, 3, "uav_types.my type", "invalid name 'my type': use only letters, digits"),
            id="invalid-name",
        ),
    ],
)
def test_one_clear_message_per_union(tmp_path: Path, extra: str, expected: Expected) -> None:
    result = check(tmp_path, BASE + extra + "\n", expected)
    assert "function-before" not in result.output and "PerUav[" not in result.output


def test_waypoint_radius_union(tmp_path: Path) -> None:
    text = BASE.replace("[0.2, 0.6]}", "[0.2, 0.6], radius: [1, 2]}")
    check(tmp_path, text, (7, 59, "waypoints[0].radius", "or a mapping; got a list"))
    text = BASE.replace("[0.2, 0.6]}", "[0.2, 0.6], radius: {UAV-1: far}}")
    check(tmp_path, text, (7, 68, "waypoints[0].radius.UAV-1", "cannot read 'far'"))


# --- semantic checks -----------------------------------------------------------------------------


def test_duplicate_ids(tmp_path: Path) -> None:
    text = BASE.replace(
        "waypoints:\n", "  - {id: UAV-1, type: heron-tp, start: [30, 20, 0]}\nwaypoints:\n"
    )
    check(
        tmp_path,
        text + "  - {id: WP-1, position: [70, 30, 0]}\n",
        (6, 6, "uavs[1].id", "UAV id 'UAV-1' is already used by uavs[0]"),
        (9, 6, "waypoints[1].id", "waypoint id 'WP-1' is already used by waypoints[0]"),
    )


def test_unknown_uav_type_with_hint(tmp_path: Path) -> None:
    check(
        tmp_path,
        BASE.replace("type: heron-tp", "type: heron-tq"),
        (5, 17, "uavs[0].type", "unknown UAV type 'heron-tq'; did you mean 'heron-tp'?"),
    )
    check(
        tmp_path,
        BASE.replace("type: heron-tp", "type: zeppelin"),
        (5, 17, "uavs[0].type", "known types: heron-tp, rq-5a-hunter"),
    )


def test_type_inheritance_cycle(tmp_path: Path) -> None:
    text = BASE + "uav_types:\n  a: {base: b}\n  b: {base: a}\n  c: {base: c}\n"
    check(
        tmp_path,
        text,
        (9, 7, "uav_types.a.base", "types inherit in a cycle: a -> b -> a"),
        (10, 7, "uav_types.b.base", "types inherit in a cycle: b -> a -> b"),
        (11, 7, "uav_types.c.base", "types inherit in a cycle: c -> c"),
    )


def test_radius_names_an_unknown_uav(tmp_path: Path) -> None:
    check(
        tmp_path,
        BASE.replace("[0.2, 0.6]}", "[0.2, 0.6], radius: {UAV-2: 3}}"),
        (7, 68, "waypoints[0].radius.UAV-2", "'UAV-2' is neither a UAV id nor a type in use"),
    )


def test_positions_outside_the_area(tmp_path: Path) -> None:
    text = BASE.replace("[60, 30, 0]", "[260, 30, 0]").replace("[20, 20, 0]", "[-5, 20, 0]")
    check(
        tmp_path,
        text,
        (
            5,
            33,
            "uavs[0].start",
            "start [-5, 20, 0] lies outside the area [0, 0, 0]–[200, 200, 14]",
        ),
        (7, 16, "waypoints[0].position", "position [260, 30, 0] lies outside the area"),
        exact=False,  # operating_range adds a warning about the waypoint
    )


def test_start_beyond_the_range_of_the_ground_station(tmp_path: Path) -> None:
    text = BASE.replace("[20, 20, 0]}", "[20, 20, 0], ground_station: [199, 199, 0]}")
    check(
        tmp_path,
        text,
        (5, 33, "uavs[0].start", "start lies 253.1 km from the ground station"),
        exact=False,  # operating_range also reports the end, which defaults to the start
    )


def test_window_outside_the_horizon(tmp_path: Path) -> None:
    check(
        tmp_path,
        BASE.replace("[0.2, 0.6]", "[0.2, 1.6]"),
        (7, 39, "waypoints[0].window", "window [0.2, 1.6] h leaves the horizon [0, 1] h"),
    )


def test_window_without_coarse_step_is_a_warning(tmp_path: Path) -> None:
    result = check(
        tmp_path,
        BASE.replace("[0.2, 0.6]", "[0.21, 0.29]"),
        (7, 39, "waypoints[0].window", "warning: window [0.21, 0.29] h holds no coarse step"),
        code=0,
    )
    assert "ok — 1 UAV(s)" in result.output


def test_unreachable_waypoint_is_a_warning(tmp_path: Path) -> None:
    text = BASE.replace("[60, 30, 0]", "[150, 150, 0]").replace("[0.2, 0.6]", "[0.2, 0.3]")
    check(
        tmp_path,
        text,
        (7, 5, "waypoints[0]", "warning: waypoint WP-1 cannot be reached by any UAV"),
        code=0,
    )


AIRSPACE = """\
airspaces:
  zones:
    - id: Z
"""


def test_start_inside_an_airspace(tmp_path: Path) -> None:
    text = BASE.replace("[20, 20, 0]", "[20, 20, 1]")
    check(
        tmp_path,
        text + AIRSPACE + "      box: {min: [10, 10, 0], max: [30, 30, 5]}\n",
        (5, 33, "uavs[0].start", "start [20, 20, 1] lies inside airspace Z"),
    )


def test_start_on_the_ground_right_under_an_airspace(tmp_path: Path) -> None:
    check(
        tmp_path,
        BASE + AIRSPACE + "      box: {min: [10, 10, 0], max: [30, 30, 5]}\n",
        (5, 33, "uavs[0].start", "start [20, 20, 0] lies right under airspace Z"),
    )


def test_airspace_shapes(tmp_path: Path) -> None:
    prism = "      prism: {footprint: [[0, 0], [10, 0], [5, 2], [10, 10], [0, 10]], ceiling: 3}\n"
    square = prism.replace("[5, 2], ", "")
    check(
        tmp_path,
        BASE + AIRSPACE + prism,
        (11, 7, "airspaces.zones[0].prism", "footprint must be a convex polygon"),
    )
    both = "      box: {min: [100, 100, 0], max: [130, 130, 5]}\n" + square
    check(
        tmp_path,
        BASE + AIRSPACE + both,
        (
            10,
            7,
            "airspaces.zones[0]",
            "give exactly one of halfspaces, box, prism (got box, prism)",
        ),
    )


def test_per_band_list_of_the_wrong_length(tmp_path: Path) -> None:
    text = BASE.replace("type: heron-tp", "type: my-type") + textwrap.dedent(
        """\
        uav_types:
          my-type:
            base: heron-tp
            altitude_bands:
              - {ceiling: 3, descent_rate: [8 m/s, 24 m/s, 24 m/s], fuel_flow: [1, 2, 3]}
              - {ceiling: 6, descent_rate: [8 m/s, 24 m/s, 24 m/s], fuel_flow: [1, 2]}
        """
    )
    check(
        tmp_path,
        text,
        (
            13,
            61,
            "uav_types.my-type.altitude_bands[1].fuel_flow",
            "needs one value per throttle band (3), got 2",
        ),
    )


def test_overrides_cannot_name_a_base(tmp_path: Path) -> None:
    check(
        tmp_path,
        BASE.replace("[20, 20, 0]}", "[20, 20, 0], overrides: {base: rq-5a-hunter}}"),
        (5, 53, "uavs[0].overrides", "overrides cannot name a base; set the UAV's type instead"),
    )


def test_disable_flags(tmp_path: Path) -> None:
    path = write(tmp_path, BASE)
    result = validate(path, "--disable", "nope", "--disable", "core")
    assert result.exit_code == 2
    assert problems(result, path) == [
        (1, 1, "<root>", "--disable nope: no plugin of that name"),
        (1, 1, "<root>", "the core plugin cannot be disabled"),
    ]


# --- every problem at once ----------------------------------------------------------------------


def test_all_schema_errors_in_one_run(tmp_path: Path) -> None:
    text = (
        BASE.replace("steps: 10", "steps: ten")
        .replace("dt: 0.1", 'dt: "3 kg"')  # moves to column 20 after "ten"
        .replace("waypoints:", "waypionts:")
        .replace("[20, 20, 0]", "[20, 20]")
    )
    check(
        tmp_path,
        text,
        (2, 8, "time.steps", "expected a whole number"),
        (2, 20, "time.dt", "is a mass, expected a time"),
        (5, 33, "uavs[0].start", "expected 3 values, got 2"),
        (6, 1, "waypionts", "did you mean 'waypoints'?"),
    )


def test_all_semantic_errors_in_one_run(tmp_path: Path) -> None:
    text = BASE.replace("type: heron-tp", "type: heron-tq").replace("[60, 30, 0]", "[260, 30, 0]")
    check(
        tmp_path,
        text + "  - {id: WP-1, position: [70, 30, 0], window: [0.2, 5]}\n",
        (5, 17, "uavs[0].type", "unknown UAV type 'heron-tq'"),
        (7, 16, "waypoints[0].position", "lies outside the area"),
        (8, 6, "waypoints[1].id", "already used by waypoints[0]"),
        (8, 39, "waypoints[1].window", "leaves the horizon"),
    )


# --- robustness: no traceback for any input -------------------------------------------------------


def test_mutated_missions_never_crash() -> None:
    """Random edits of a richer mission: the loader either accepts it or raises MissionError."""
    text = BASE + textwrap.dedent(
        """\
          - {id: WP-2, position: [90, 90, 3], radius: {UAV-1: 5 km}, score: 2}
        uav_types:
          my-type: {base: heron-tp, max_speed: 220 km/h, sensor_radius: 8}
        operating_range: {range: {default: 185, uavs: {UAV-1: 150 km}}}
        airspaces:
          margin: auto
          zones:
            - {id: Z, prism: {footprint: [[100, 0], [120, 0], [110, 20]], ceiling: 4}}
        """
    )
    rng = random.Random(2024)
    alphabet = "[]{}:,-&*!|>'\"\t\n .e0123456789ax%#?~<"
    for _ in range(300):
        chars = list(text)
        for _ in range(rng.randint(1, 3)):
            i = rng.randrange(len(chars))
            op = rng.random()
            if op < 0.4:
                del chars[i]
            elif op < 0.8:
                chars.insert(i, rng.choice(alphabet))
            else:
                chars[i] = rng.choice(alphabet)
        try:
            load_mission_text("".join(chars), "m.yaml")
        except MissionError as exc:
            assert exc.problems
            assert all(p.message and "Traceback" not in p.message for p in exc.problems)


# --- the real console script --------------------------------------------------------------------


def _script() -> str:
    return str(Path(sys.executable).with_name("uavdsl"))


def test_console_script_reports_errors(tmp_path: Path) -> None:
    """In a process of its own, so that a hang fails here (the timeout is far above the second
    it takes) instead of stalling the run: ``"9**9**9 km/h"`` is refused unread (pint would
    compute a number of 370 million digits)."""
    tower = 'start: [20, 20, 0], overrides: {max_speed: "9**9**9 km/h"}}'
    text = BASE.replace("waypoints:", "waypionts:").replace("dt: 0.1", "dt: .nan")
    path = write(tmp_path, text.replace("start: [20, 20, 0]}", tower))
    proc = subprocess.run(
        [_script(), "validate", str(path)], capture_output=True, text=True, timeout=120
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr + proc.stdout
    assert proc.stderr.splitlines() == [
        f"{path}:2:19: time.dt: must be a finite number, got nan",
        f"{path}:5:65: uavs[0].overrides.max_speed: cannot read '9**9**9 km/h' as a number with "
        "a unit; write e.g. '1.5 km/h'",
        f"{path}:6:1: waypionts: unknown key 'waypionts'; did you mean 'waypoints'?",
        f"{path}: 3 errors",
    ]


def test_console_script_binary_file_and_warnings(tmp_path: Path) -> None:
    binary = write(tmp_path, bytes(range(256)) * 4, "blob.yaml")
    proc = subprocess.run(
        [_script(), "validate", str(binary)], capture_output=True, text=True, timeout=120
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr + proc.stdout
    assert proc.stderr.startswith(f"{binary}:2:118: <root>: a binary file: byte 0x80")
    warned = write(tmp_path, BASE.replace("[0.2, 0.6]", "[0.21, 0.29]"), "warned.yaml")
    proc = subprocess.run(
        [_script(), "validate", str(warned)], capture_output=True, text=True, timeout=120
    )
    assert proc.returncode == 0
    assert proc.stderr.startswith(f"{warned}:7:39: waypoints[0].window: warning: window")
    assert f"{warned}: ok" in proc.stdout
