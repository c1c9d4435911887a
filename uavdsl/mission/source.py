"""Read YAML text into plain data plus a map from YAML path to line/column.

PyYAML's composer gives every node its position; we convert the node graph ourselves so that
we can (a) remember where each value came from, (b) reject duplicate keys, which PyYAML silently
collapses, (c) bound the expansion of aliases (a "billion laughs" document composes in linear
size but would expand exponentially) and reject recursive ones, and (d) keep the data JSON-like:
keys are their source text, values are ``None``, bools, ints, floats, strings, lists and dicts.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from uavdsl.mission.problems import MissionError, Problem, YamlPath, error, quoted
from uavdsl.safe_read import UnreadableFile, read_limited

#: Upper bound on the number of values produced from one document, aliases expanded.
MAX_NODES = 200_000
#: Upper bound on the mission file size in bytes (libyaml composes about 500 kB/s, pure-Python
#: PyYAML 35 kB/s).
MAX_BYTES = 1_000_000
#: Upper bound on the nesting depth of mappings and lists (a mission needs less than ten).
MAX_DEPTH = 50

_MERGE_TAG = "tag:yaml.org,2002:merge"
_CORE = "tag:yaml.org,2002:"
_PLAIN_TAGS = {f"{_CORE}{t}" for t in ("null", "bool", "int", "float", "str")}
_COLLECTION_TAGS = {f"{_CORE}map", f"{_CORE}seq"}


class _TooDeep(yaml.composer.ComposerError):
    """Valid YAML, but deeper than any mission."""


class _Loader(yaml.SafeLoader):
    """SafeLoader that reads ``1e5`` as a number (YAML 1.1 wants ``1.0e+5``) and bounds nesting."""

    depth = 0

    def compose_node(self, parent: yaml.Node | None, index: int) -> yaml.Node | None:
        self.depth += 1
        try:
            if self.depth > MAX_DEPTH:
                mark = self.peek_event().start_mark  # type: ignore[no-untyped-call]
                raise _TooDeep(None, None, f"nested more than {MAX_DEPTH} levels deep", mark)
            return super().compose_node(parent, index)
        finally:
            self.depth -= 1


#: ``1e5``, ``2.5E-3``: numbers to YAML 1.2 and to every reader, text to YAML 1.1.
_EXPONENT_FLOAT = re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$")
_Loader.add_implicit_resolver(f"{_CORE}float", _EXPONENT_FLOAT, list("-+0123456789."))


def _c_loader() -> Any:
    """libyaml's parser and composer (``yaml.CSafeLoader``) with :class:`_Loader`'s resolver
    for ``1e5``; ``None`` where PyYAML was built without libyaml."""
    base = getattr(yaml, "CSafeLoader", None)
    if base is None:
        return None
    loader: Any = type("_CLoader", (base,), {})  # add_implicit_resolver copies the table
    loader.add_implicit_resolver(f"{_CORE}float", _EXPONENT_FLOAT, list("-+0123456789."))
    return loader


_CLoader: Any = _c_loader()
#: Below this size a text that is not valid YAML is parsed again by pure-Python PyYAML, whose
#: messages are more precise; above it libyaml's message is shown (no 25 s for a message).
EXACT_ERRORS_BELOW = 64_000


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
    problems: list[Problem] = field(default_factory=list)
    """Problems that leave the data usable (duplicate keys, bad tags): reported with the rest."""


def _pos(mark: Any) -> tuple[int, int]:
    return mark.line + 1, mark.column + 1


class _Converter:
    def __init__(self, file: str) -> None:
        self.file = file
        self.marks: dict[YamlPath, tuple[int, int]] = {}
        self.count = 0
        self.problems: list[Problem] = []
        self._active: set[int] = set()  # ids of the collections being converted (alias cycles)
        self._scalar_loader = yaml.SafeLoader("")

    def convert(self, node: yaml.Node, path: YamlPath) -> Any:
        self.count += 1
        if self.count > MAX_NODES:
            raise _TooLarge(path)
        self.marks.setdefault(path, _pos(node.start_mark))
        if isinstance(node, yaml.ScalarNode):
            return self._scalar(node, path)
        if id(node) in self._active:  # placed at the key holding the alias, where there is one
            line, column = self.marks[path]
            message = "recursive alias: this value contains itself"
            self.problems.append(Problem(path, message, line=line, column=column))
            return None
        if node.tag not in _COLLECTION_TAGS:
            self._unsupported(node, path)
        if len(path) > MAX_DEPTH:
            self.problems.append(self._at(node, path, f"nested more than {MAX_DEPTH} levels deep"))
            return None
        self._active.add(id(node))
        try:
            if isinstance(node, yaml.MappingNode):
                return self._mapping(node, path)
            return [self.convert(item, (*path, i)) for i, item in enumerate(node.value)]
        finally:
            self._active.discard(id(node))

    def _scalar(self, node: yaml.ScalarNode, path: YamlPath) -> Any:
        if node.tag == f"{_CORE}timestamp":
            return node.value  # dates are text to the mission language
        if node.tag not in _PLAIN_TAGS:
            self._unsupported(node, path)
            return None
        if not node.style and node.tag in (f"{_CORE}int", f"{_CORE}float"):  # plain: None or ""
            trap = _yaml11_number_trap(node.value)
            if trap is not None:
                self.problems.append(self._at(node, path, trap))
                return None
        try:
            return self._scalar_loader.construct_object(node, deep=True)
        except Exception:  # e.g. `!!int x`, `!!bool maybe`: ValueError, KeyError, ...
            tag = node.tag.replace(_CORE, "!!")
            self.problems.append(self._at(node, path, f"{node.value!r} is not a valid {tag}"))
            return None

    def _unsupported(self, node: yaml.Node, path: YamlPath) -> None:
        tag = node.tag.replace(_CORE, "!!")
        self.problems.append(self._at(node, path, f"unsupported YAML tag {tag!r}"))

    def _mapping(self, node: yaml.MappingNode, path: YamlPath) -> dict[str, Any]:
        out: dict[str, Any] = {}
        merged: dict[str, Any] = {}
        seen: dict[str, tuple[int, int]] = {}
        for key_node, value_node in node.value:
            if key_node.tag == _MERGE_TAG:
                merged.update(self._merge_sources(value_node, path))
                continue
            if not isinstance(key_node, yaml.ScalarNode):
                self.problems.append(
                    self._at(key_node, path, "a key must be a plain name, not a list or mapping")
                )
                continue
            key = str(key_node.value)  # the source text: keys are names, never numbers or dates
            line, column = _pos(key_node.start_mark)
            if key in seen:
                first_line, first_column = seen[key]
                first = f"line {first_line}"
                if first_line == line:
                    first += f", column {first_column}"
                message = f"duplicate key {key!r} (first given on {first})"
                self.problems.append(Problem((*path, key), message, line=line, column=column))
                continue
            seen[key] = (line, column)
            self.marks[(*path, key)] = (line, column)
            out[key] = self.convert(value_node, (*path, key))
        return {**merged, **out}

    def _merge_sources(self, node: yaml.Node, path: YamlPath) -> dict[str, Any]:
        sources = node.value if isinstance(node, yaml.SequenceNode) else [node]
        result: dict[str, Any] = {}
        for src in reversed(sources):
            known = len(self.problems)
            value = self.convert(src, path)
            if isinstance(value, dict):
                result.update(value)
            elif len(self.problems) == known:  # not already reported (a recursive alias)
                self.problems.append(self._at(src, path, "'<<' merges only mappings"))
        return result

    def _at(self, node: yaml.Node, path: YamlPath, message: str) -> Problem:
        line, column = _pos(node.start_mark)
        return Problem(tuple(path), message, line=line, column=column)


#: Plain numbers that YAML 1.1 (PyYAML) reads differently from YAML 1.2 and from what a
#: reader expects: ``1:30`` is the sexagesimal 90, ``010`` the octal 8, ``0b11`` binary 3.
_SEXAGESIMAL = re.compile(r"^[-+]?[0-9][0-9_]*(?::[0-5]?[0-9])+(?:\.[0-9_]*)?$")
_OCTAL = re.compile(r"^[-+]?0[0-7_]+$")
_BINARY = re.compile(r"^[-+]?0b[01_]+$")


def _yaml11_number_trap(text: str) -> str | None:
    """Why a plain scalar that YAML 1.1 resolves as a number must not be read as one."""
    shown = quoted(text)
    if _SEXAGESIMAL.match(text):
        return (
            f"{shown} is a sexagesimal number to YAML 1.1 (1:30 reads as 90), not a time of "
            "day or a duration; write the value with a unit, e.g. '1.5 h' or '90 min'"
        )
    if _OCTAL.match(text) and text.strip("+-0_"):
        return (
            f"{shown} has a leading zero, which YAML 1.1 reads as an octal number "
            f"({text} would be {int(text.replace('_', ''), 8)}); write it without the zero"
        )
    if _BINARY.match(text):
        return f"{shown} is a binary number in YAML 1.1 only; write it in decimal"
    return None


class _TooLarge(Exception):
    def __init__(self, path: YamlPath) -> None:
        self.path = path


_KINDS = {dict: "mapping", list: "list", str: "string", bool: "boolean", int: "number"}


def _kind(value: Any) -> str:
    """``a list``, ``a string``, ``null``: what a YAML value is, in YAML's words."""
    if value is None:
        return "null"
    name = _KINDS.get(type(value), "number")
    return f"{'an' if name[0] in 'aeiou' else 'a'} {name}"


def _syntax_problem(exc: yaml.YAMLError, text: str) -> Problem:
    """One problem for a PyYAML error: its position and a one-line message."""
    if isinstance(exc, yaml.reader.ReaderError):
        before = text[: exc.position]
        line, column = before.count("\n") + 1, exc.position - (before.rfind("\n") + 1) + 1
        char = exc.character if isinstance(exc.character, str) else chr(exc.character)
        what = "a NUL byte (binary file?)" if char == "\0" else f"control character {char!r}"
        return Problem((), f"not valid YAML: {what} is not allowed", line=line, column=column)
    if not isinstance(exc, yaml.MarkedYAMLError):
        return error((), f"not valid YAML: {exc}")
    mark = exc.problem_mark or exc.context_mark
    msg = exc.problem or exc.context or "invalid YAML"
    if exc.context and exc.problem:
        ctx = exc.context
        if exc.context_mark is not None and exc.context_mark is not mark:
            ctx += f" on line {exc.context_mark.line + 1}"
        msg += f" ({ctx})"
    if "'\\t'" in msg:
        msg += "; indent with spaces, not tabs"
    if mark is None:
        return error((), f"not valid YAML: {msg}")
    line, column = _pos(mark)
    prefix = "" if isinstance(exc, _TooDeep) else "not valid YAML: "
    return Problem((), prefix + msg, line=line, column=column)


def _separator_line(text: str, first: yaml.Node, second: yaml.Node | None) -> int | None:
    """Line of the ``---`` that starts the second document (else of its first node)."""
    if second is None:
        return None
    at = text.rfind("---", first.end_mark.index, second.start_mark.index)
    return text.count("\n", 0, at) + 1 if at >= 0 else second.start_mark.line + 1


def _compose(text: str, file: str) -> list[yaml.Node | None]:
    """The node graph of every document in ``text``.

    libyaml's C composer is used where it is available (a 1 MB mission composes in 2 s, where
    pure-Python PyYAML takes 25 s); PyYAML composes when the text is deeper than
    :data:`MAX_DEPTH` (it stops at the first level too deep) and for the error message of a
    small file that is not valid YAML (its messages name more, e.g. the tab that cannot start
    a token). The nodes are the same either way: the resolver is the same Python one."""
    if _CLoader is not None:
        try:
            nodes: list[yaml.Node | None] = list(yaml.compose_all(text, Loader=_CLoader))
        except yaml.YAMLError as exc:
            if len(text) > EXACT_ERRORS_BELOW:
                raise MissionError(file, [_syntax_problem(exc, text)]) from None
        else:
            if _shallow(nodes):
                return nodes
    try:
        return list(yaml.compose_all(text, Loader=_Loader))
    except yaml.YAMLError as exc:
        raise MissionError(file, [_syntax_problem(exc, text)]) from None
    except RecursionError:
        raise MissionError(file, [error((), "YAML nesting is too deep")]) from None


def _shallow(nodes: list[yaml.Node | None]) -> bool:
    """Whether no node lies deeper than :data:`MAX_DEPTH` (aliases followed; a recursive one
    counts as too deep, and the converter names it)."""
    deepest: dict[int, int] = {}
    stack = [(n, 0) for n in nodes if n is not None]
    while stack:
        node, depth = stack.pop()
        if depth > MAX_DEPTH:
            return False
        if deepest.get(id(node), -1) >= depth:
            continue
        deepest[id(node)] = depth
        if isinstance(node, yaml.MappingNode):
            stack += [(n, depth + 1) for pair in node.value for n in pair]
        elif isinstance(node, yaml.SequenceNode):
            stack += [(n, depth + 1) for n in node.value]
    return True


def parse_yaml(text: str, file: str = "<string>") -> YamlDocument:
    """Parse one YAML document; every problem is raised as :class:`MissionError`."""
    return _strict(parse_document(text, file))


def read_yaml(path: str | Path) -> YamlDocument:
    """Read and parse a mission file; unreadable files become a :class:`MissionError`."""
    return _strict(read_document(path))


def _strict(doc: YamlDocument) -> YamlDocument:
    if doc.problems:
        raise MissionError(doc.file, doc.problems)
    return doc


def parse_document(text: str, file: str = "<string>") -> YamlDocument:
    """Like :func:`parse_yaml`, but problems that leave a usable mapping (a duplicate key, an
    unsupported tag) come back in ``problems`` so that validation can report them with the rest.
    """
    nodes = _compose(text, file)
    if not nodes or nodes[0] is None:
        message = "the file is empty; a mission is a YAML mapping (name, time, area, uavs, ...)"
        raise MissionError(file, [Problem((), message, line=1, column=1)])
    if len(nodes) > 1:
        line = _separator_line(text, nodes[0], nodes[1])
        message = "the file holds several YAML documents (separated by '---'); a mission is one"
        raise MissionError(file, [Problem((), message, line=line, column=1)])
    conv = _Converter(file)
    try:
        data = conv.convert(nodes[0], ())
    except _TooLarge as big:
        message = (
            f"the document expands to more than {MAX_NODES} values through its aliases; "
            "a mission needs far fewer"
        )
        top = Problem(big.path[:1], message)
        raise MissionError(file, [SourceMap(conv.marks).place(top)]) from None
    if not isinstance(data, dict):
        line, column = _pos(nodes[0].start_mark)
        message = f"a mission is a YAML mapping (key: value lines), not {_kind(data)}"
        raise MissionError(file, [*conv.problems, Problem((), message, line=line, column=column)])
    return YamlDocument(data, SourceMap(conv.marks), file, conv.problems)


def read_document(path: str | Path) -> YamlDocument:
    """Like :func:`read_yaml`, with the usable-data problems of :func:`parse_document`.

    Only regular files are missions: a FIFO blocks until someone writes to it, and a device
    such as /dev/zero never ends (:mod:`uavdsl.safe_read`)."""
    name = str(path)

    def fail(message: str, line: int | None = None, column: int | None = None) -> MissionError:
        return MissionError(name, [Problem((), message, line=line, column=column)])

    try:
        raw = read_limited(path, MAX_BYTES, "a mission file", "give a regular YAML file")
    except UnreadableFile as exc:
        if exc.kind == "too-large":
            raise fail(
                f"the file is larger than {MAX_BYTES} bytes; a mission needs far less"
            ) from None
        raise fail(exc.reason) from None
    if raw.startswith((b"\xff\xfe", b"\xfe\xff")):
        raise fail("the file is UTF-16 text; save it as UTF-8", 1, 1)
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        start = exc.start
        line = raw.count(b"\n", 0, start) + 1
        column = start - (raw.rfind(b"\n", 0, start) + 1) + 1
        kind = "a binary file" if b"\0" in raw else "not UTF-8 text"
        raise fail(
            f"{kind}: byte 0x{raw[start]:02x} cannot be decoded; a mission is UTF-8 YAML text",
            line,
            column,
        ) from None
    return parse_document(text, name)
