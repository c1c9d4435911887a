"""Read YAML text into plain data plus a map from YAML path to line/column.

PyYAML's composer gives every node its position; we convert the node graph ourselves so that
we can (a) remember where each value came from, (b) reject duplicate keys, which PyYAML silently
collapses, and (c) bound the expansion of aliases (a "billion laughs" document composes in linear
size but would expand exponentially).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from uavdsl.mission.problems import MissionError, Problem, YamlPath, error

#: Upper bound on the number of values produced from one document, aliases expanded.
MAX_NODES = 200_000
#: Upper bound on the mission file size in bytes.
MAX_BYTES = 20_000_000

_MERGE_TAG = "tag:yaml.org,2002:merge"


@dataclass
class SourceMap:
    """Where each YAML path starts in the file (1-based line and column)."""

    marks: dict[YamlPath, tuple[int, int]] = field(default_factory=dict)

    def locate(self, path: YamlPath) -> tuple[int, int] | None:
        """Position of ``path`` or of its nearest ancestor present in the file."""
        p = tuple(path)
        while True:
            if p in self.marks:
                return self.marks[p]
            if not p:
                return None
            p = p[:-1]

    def place(self, problem: Problem) -> Problem:
        """Return ``problem`` with line/column filled in from this map."""
        if problem.line is not None:
            return problem
        pos = self.locate(problem.path)
        if pos is None:
            return problem
        return Problem(problem.path, problem.message, problem.severity, pos[0], pos[1])


@dataclass
class YamlDocument:
    data: Any
    source: SourceMap
    file: str


class _Converter:
    def __init__(self, file: str) -> None:
        self.file = file
        self.marks: dict[YamlPath, tuple[int, int]] = {}
        self.count = 0
        self.problems: list[Problem] = []
        self._scalar_loader = yaml.SafeLoader("")

    def convert(self, node: yaml.Node, path: YamlPath) -> Any:
        self.count += 1
        if self.count > MAX_NODES:
            raise _TooLarge(path, node)
        self.marks.setdefault(path, (node.start_mark.line + 1, node.start_mark.column + 1))
        if isinstance(node, yaml.MappingNode):
            return self._mapping(node, path)
        if isinstance(node, yaml.SequenceNode):
            return [self.convert(item, (*path, i)) for i, item in enumerate(node.value)]
        return self._scalar_loader.construct_object(node, deep=True)

    def _mapping(self, node: yaml.MappingNode, path: YamlPath) -> dict[Any, Any]:
        out: dict[Any, Any] = {}
        merged: dict[Any, Any] = {}
        seen: dict[Any, int] = {}
        for key_node, value_node in node.value:
            if key_node.tag == _MERGE_TAG:
                merged.update(self._merge_sources(value_node, path))
                continue
            if not isinstance(key_node, yaml.ScalarNode):
                self.problems.append(
                    self._at(key_node, path, "mapping keys must be plain scalars")
                )
                continue
            key = self._scalar_loader.construct_object(key_node, deep=True)
            if not isinstance(key, str | int | float | bool) and key is not None:
                key = str(key)
            if key in seen:
                self.problems.append(
                    self._at(
                        key_node,
                        (*path, key),
                        f"duplicate key {key!r} (first given on line {seen[key]})",
                    )
                )
                continue
            seen[key] = key_node.start_mark.line + 1
            self.marks[(*path, key)] = (key_node.start_mark.line + 1, key_node.start_mark.column + 1)
            out[key] = self.convert(value_node, (*path, key))
        return {**merged, **out}

    def _merge_sources(self, node: yaml.Node, path: YamlPath) -> dict[Any, Any]:
        sources = node.value if isinstance(node, yaml.SequenceNode) else [node]
        result: dict[Any, Any] = {}
        for src in reversed(sources):
            value = self.convert(src, path)
            if not isinstance(value, dict):
                self.problems.append(self._at(src, path, "'<<' merges only mappings"))
                continue
            result.update(value)
        return result

    def _at(self, node: yaml.Node, path: YamlPath, message: str) -> Problem:
        return Problem(
            tuple(path), message, line=node.start_mark.line + 1, column=node.start_mark.column + 1
        )


class _TooLarge(Exception):
    def __init__(self, path: YamlPath, node: yaml.Node) -> None:
        self.path = path
        self.node = node


def parse_yaml(text: str, file: str = "<string>") -> YamlDocument:
    """Parse one YAML document; every problem is raised as :class:`MissionError`."""
    try:
        nodes = list(yaml.compose_all(text, Loader=yaml.SafeLoader))
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        msg = " ".join(str(s) for s in (exc.context, exc.problem) if s) or "invalid YAML"
        prob = Problem((), f"not valid YAML: {msg}")
        if mark is not None:
            prob = Problem((), prob.message, line=mark.line + 1, column=mark.column + 1)
        raise MissionError(file, [prob]) from None
    except yaml.YAMLError as exc:
        raise MissionError(file, [error((), f"not valid YAML: {exc}")]) from None
    except RecursionError:
        raise MissionError(file, [error((), "YAML nesting is too deep")]) from None
    if not nodes or nodes[0] is None:
        raise MissionError(file, [Problem((), "the file is empty; a mission is a YAML mapping", line=1, column=1)])
    if len(nodes) > 1:
        second = nodes[1]
        raise MissionError(
            file,
            [
                Problem(
                    (),
                    "the file holds several YAML documents; a mission is exactly one",
                    line=second.start_mark.line + 1 if second is not None else None,
                    column=1,
                )
            ],
        )
    conv = _Converter(file)
    try:
        data = conv.convert(nodes[0], ())
    except _TooLarge as big:
        raise MissionError(
            file,
            [
                conv._at(
                    big.node,
                    big.path,
                    f"the document expands to more than {MAX_NODES} values "
                    "(aliases nested too deeply?)",
                )
            ],
        ) from None
    except RecursionError:
        raise MissionError(file, [error((), "YAML nesting is too deep (recursive alias?)")]) from None
    except yaml.YAMLError as exc:
        raise MissionError(file, [error((), f"not valid YAML: {exc}")]) from None
    if conv.problems:
        raise MissionError(file, conv.problems)
    if not isinstance(data, dict):
        raise MissionError(
            file,
            [Problem((), f"a mission is a YAML mapping, not a {type(data).__name__}", line=1, column=1)],
        )
    return YamlDocument(data, SourceMap(conv.marks), file)


def read_yaml(path: str | Path) -> YamlDocument:
    """Read and parse a mission file; unreadable files become a :class:`MissionError`."""
    p = Path(path)
    name = str(path)
    try:
        if p.is_dir():
            raise MissionError(name, [error((), "is a directory, not a mission file")])
        size = p.stat().st_size
        if size > MAX_BYTES:
            raise MissionError(name, [error((), f"file is too large ({size} bytes)")])
        raw = p.read_bytes()
    except MissionError:
        raise
    except FileNotFoundError:
        raise MissionError(name, [error((), "no such file")]) from None
    except OSError as exc:
        raise MissionError(name, [error((), f"cannot read the file: {exc.strerror or exc}")]) from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise MissionError(name, [error((), f"not UTF-8 text ({exc.reason} at byte {exc.start})")]) from None
    return parse_yaml(text, name)
