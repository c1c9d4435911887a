"""pydantic's validation errors as the mission language's problems: each at its real YAML path,
one message per value (a union's members folded into one), placed at its line and column."""

from __future__ import annotations

import difflib
import re
import types
import typing
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

from pydantic import BaseModel, ValidationError

from uavdsl.mission.problems import Problem, YamlPath, error
from uavdsl.mission.source import SourceMap


def _position(p: Problem) -> tuple[int, int]:
    return (p.line or 0, p.column or 0)


def place(source: SourceMap, problems: Iterable[Problem]) -> list[Problem]:
    """Problems with line/column, in file order."""
    return sorted((source.place(p) for p in problems), key=_position)


# --- pydantic errors → problems --------------------------------------------------------------

#: Errors that say the value has the wrong kind (rather than a wrong value of the right kind).
_KIND_ERRORS = {
    "model_type": "a mapping",
    "model_attributes_type": "a mapping",
    "dict_type": "a mapping",
    "list_type": "a list",
    "tuple_type": "a list",
    "int_type": "a whole number",
    "int_parsing": "a whole number",
    "int_from_float": "a whole number",
    "float_type": "a number",
    "float_parsing": "a number",
    "bool_type": "true or false",
    "bool_parsing": "true or false",
    "string_type": "a string",
}
_LIMITS = {
    "greater_than": ">",
    "greater_than_equal": ">=",
    "less_than": "<",
    "less_than_equal": "<=",
}
_IDENTIFIER = r"^[A-Za-z0-9_.\-]+$"


@dataclass
class _Error:
    path: YamlPath
    union: tuple[YamlPath, str] | None  # (where, member) when pydantic tried several types
    err: Any


def pydantic_problems(exc: ValidationError, data: Any, model: type[BaseModel]) -> list[Problem]:
    """Translate pydantic errors to problems at real YAML paths, with did-you-mean for keys.

    Where a value may have one of several types (a union), only the member that fits the value's
    kind speaks; when none fits, one message lists what would.
    """
    errors = [_Error(*_real_path(e, data), e) for e in exc.errors(include_url=False)]
    unions: dict[YamlPath, dict[str, list[_Error]]] = {}
    for e in errors:
        if e.union is not None:
            unions.setdefault(e.union[0], {}).setdefault(e.union[1], []).append(e)
    out: dict[YamlPath, str] = {}
    for e in errors:
        if e.path in out:
            continue  # one message per place
        if e.union is None:
            out[e.path] = _message(e, errors, data, model)
            continue
        where, members = e.union[0], unions[e.union[0]]
        if where in out:
            continue
        fitting = [m for m in members.values() if not all(_is_kind_error(x, where) for x in m)]
        if fitting:
            best = max(fitting, key=lambda m: max((_suggest(x.err) != "", len(x.path)) for x in m))
            for x in best:
                out.setdefault(x.path, _message(x, best, data, model))
        else:
            wanted = [_expected(m[0], data, model) for m in members.values()]
            out[where] = f"expected {', or '.join(dict.fromkeys(wanted))}; got {_show(e.err)}"
    for path, message in list(out.items()):  # a misspelt required key is one problem, not two
        typo = re.search(r"; did you mean '(.+)'\?$", message)
        fixed = (*path[:-1], typo[1]) if typo and message.startswith("unknown key") else None
        if fixed is not None and out.get(fixed, "").startswith("required key"):
            del out[fixed]
    return [error(path, message) for path, message in out.items()]


def _real_path(err: Any, data: Any) -> tuple[YamlPath, tuple[YamlPath, str] | None]:
    """The YAML path of an error, and the first union member tag that pydantic put into ``loc``."""
    path: list[str | int] = []
    union: tuple[YamlPath, str] | None = None
    cur = data
    loc = err["loc"]
    for i, part in enumerate(loc):
        in_dict = isinstance(cur, dict) and part in cur
        if in_dict or (isinstance(cur, list) and isinstance(part, int) and 0 <= part < len(cur)):
            cur = cur[part]
        elif i == len(loc) - 1 and err["type"] == "missing":
            if isinstance(part, str):
                path.append(part)  # a missing key; a missing list item stays at the list
            break
        else:
            if union is None and part != "[key]":
                union = (tuple(path), str(part))
            continue
        path.append(part)
    return tuple(path), union


def _is_kind_error(e: _Error, where: YamlPath) -> bool:
    """True when the value is not of the kind this union member wants (a close literal is)."""
    msg = str(e.err["msg"]).removeprefix("Value error, ")
    literal = e.err["type"] == "literal_error" and not _suggest(e.err)
    return e.path == where and (
        e.err["type"] in _KIND_ERRORS or literal or msg.startswith("expected ")
    )


def _suggest(err: Any) -> str:
    """``; did you mean 'gross'?`` for a string close to one of a literal's options."""
    if err["type"] != "literal_error" or not isinstance(err.get("input"), str):
        return ""
    options = re.findall(r"'([^']*)'", str((err.get("ctx") or {}).get("expected", "")))
    close = difflib.get_close_matches(err["input"], options, n=1, cutoff=0.6)
    return f"; did you mean {close[0]!r}?" if close else ""


def _expected(e: _Error, data: Any, model: type[BaseModel]) -> str:
    """What one union member wanted, e.g. ``a list`` or ``'auto'``."""
    kind = e.err["type"]
    if kind == "literal_error":
        return str(e.err.get("ctx", {}).get("expected", "another value"))
    if kind in {"model_type", "model_attributes_type"}:
        return _mapping_of(e.path, model)
    if kind in _KIND_ERRORS:
        return _KIND_ERRORS[kind]
    msg = str(e.err["msg"]).removeprefix("Value error, ").removeprefix("expected ")
    return msg.split(", got ")[0].split(", not ")[0]


def _mapping_of(path: YamlPath, model: type[BaseModel]) -> str:
    keys = _fields_at(model, path)
    return f"a mapping ({', '.join(keys)})" if 0 < len(keys) <= 6 else "a mapping"


def _show(err: Any) -> str:
    """The offending input, short: ``'ten'``, ``3.5``, ``a list``, ``null``."""
    value = err.get("input")
    if value is None:
        return "null"
    if isinstance(value, bool):
        return f"a boolean ({str(value).lower()})"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list | tuple):
        return "a list"
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def _message(e: _Error, group: Sequence[_Error], data: Any, model: type[BaseModel]) -> str:
    err, path = e.err, e.path
    kind = err["type"]
    ctx = err.get("ctx") or {}
    inp = err.get("input")
    msg = str(err["msg"]).removeprefix("Value error, ").removeprefix("Assertion failed, ")
    if "[key]" in err["loc"]:  # a mapping key (a name) that the model refuses
        plain = _message(_Error(path, None, {**err, "loc": ()}), [], data, model)
        return f"invalid name {path[-1]!r}: {plain.split('; got ')[0]}"
    if kind == "extra_forbidden" and path:
        allowed = _fields_at(model, path[:-1])
        hint = difflib.get_close_matches(str(path[-1]), allowed, n=1, cutoff=0.6)
        if hint:
            return f"unknown key {path[-1]!r}; did you mean {hint[0]!r}?"
        return f"unknown key {path[-1]!r}" + (f"; allowed: {', '.join(allowed)}" if allowed else "")
    if kind == "missing":
        if isinstance(err["loc"][-1], int):  # a tuple such as [x, y, z] that is too short
            n = 1 + max(x.err["loc"][-1] for x in group if x.path == path and x.err["type"] == kind)
            return f"expected {n} values, got {len(_at(data, path))}"
        return f"required key {path[-1]!r} is missing" if path else "required key is missing"
    if kind in {"model_type", "model_attributes_type"}:
        return f"expected {_mapping_of(path, model)}; got {_show(err)}"
    with_unit = isinstance(inp, str) and re.match(r"\s*[-+]?[0-9.]+\s*[^\d\s]", inp)
    if kind in {"int_parsing", "int_type", "int_from_float"} and with_unit:
        return f"expected a plain whole number without a unit; got {_show(err)}"
    if kind in _KIND_ERRORS:
        quote = " (quote it to make it text)" if kind == "string_type" and _scalar(inp) else ""
        return f"expected {_KIND_ERRORS[kind]}; got {_show(err)}{quote}"
    if kind in _LIMITS:
        limit = next(iter(ctx.values()), "?")
        limit = f"{limit:g}" if isinstance(limit, float) else limit  # ints in full
        return f"must be {_LIMITS[kind]} {limit}; got {_show(err)}"
    if kind == "literal_error":
        expected = ctx.get("expected", "another value")
        return f"expected {expected}; got {_show(err)}{_suggest(err)}"
    if kind in {"too_short", "too_long"}:
        n = ctx.get("min_length" if kind == "too_short" else "max_length")
        got = ctx.get("actual_length")
        if str(ctx.get("field_type")) == "Tuple":
            return f"expected {n} values, got {got}"
        bound = "at least" if kind == "too_short" else "at most"
        return f"needs {bound} {n} entr{'y' if n == 1 else 'ies'}, got {got}"
    if kind == "string_too_short":
        return "must not be empty"
    if kind == "string_too_long":
        return f"must be at most {ctx.get('max_length')} characters long; got {len(str(inp))}"
    if kind == "string_pattern_mismatch":
        if ctx.get("pattern") == _IDENTIFIER:
            return f"use only letters, digits, '_', '.' and '-'; got {_show(err)}"
        return f"must match the pattern {ctx.get('pattern')}; got {_show(err)}"
    return msg


def _scalar(value: Any) -> bool:
    return isinstance(value, int | float | bool)


def _at(data: Any, path: YamlPath) -> Any:
    for part in path:
        data = data[part]
    return data


def _fields_at(model: type[BaseModel], path: Sequence[str | int]) -> list[str]:
    """Field names of the model(s) found at ``path`` (all union members), for suggestions."""
    current: list[Any] = [model]
    for part in path:
        nxt: list[Any] = []
        for tp in _expand(current):
            if isinstance(tp, type) and issubclass(tp, BaseModel):
                f = tp.model_fields.get(str(part))
                if f is not None:
                    nxt.append(f.annotation)
            else:
                origin = typing.get_origin(tp)
                args = typing.get_args(tp)
                if origin in (list, tuple, Sequence) and args:
                    nxt.extend(args)
                elif origin is dict and len(args) == 2:
                    nxt.append(args[1])
        current = nxt
    names: list[str] = []
    for tp in _expand(current):
        if isinstance(tp, type) and issubclass(tp, BaseModel):
            names += [n for n in tp.model_fields if n not in names]
    return names


def _expand(tps: Iterable[Any]) -> list[Any]:
    out: list[Any] = []
    for tp in tps:
        origin = typing.get_origin(tp)
        if origin is typing.Annotated:
            out += _expand([typing.get_args(tp)[0]])
        elif origin in (typing.Union, types.UnionType):
            out += _expand(typing.get_args(tp))
        else:
            out.append(tp)
    return out
