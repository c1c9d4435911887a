"""The ``solver`` section against this machine (its cores) and this HiGHS (its options, their
types and ranges), checked when a mission is loaded to be solved here."""

from __future__ import annotations

import difflib
import os
import re
import sys
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

from uavdsl.machine import available_cores
from uavdsl.mission.model import SolverOptions
from uavdsl.mission.problems import Problem, error

#: HiGHS options that uavdsl sets from its own ``solver`` keys: giving them as raw options would
#: fight with those (and solution.json would record a seed or gap that was not used).
RESERVED_OPTIONS = {
    "time_limit": "time_limit",
    "mip_rel_gap": "gap",
    "threads": "threads",
    "random_seed": "seed",
}


def solver_problems(solver: SolverOptions) -> list[Problem]:
    """``threads`` within the machine's cores (HiGHS hangs starting 100000 threads) and every raw
    option known to HiGHS with a value of its type and range."""
    out: list[Problem] = []
    cores = available_cores()
    if solver.threads is not None and solver.threads > cores:
        out.append(
            error(
                ("solver", "threads"),
                f"must be at most {cores} (the CPU cores available on this machine); "
                f"got {solver.threads}",
            )
        )
    if solver.race > cores:
        out.append(
            error(
                ("solver", "race"),
                f"must be at most {cores} (one racer per CPU core available on this machine); "
                f"got {solver.race}",
            )
        )
    for name, value in solver.options.items():
        path = ("solver", "options", name)
        if name in RESERVED_OPTIONS:
            key = RESERVED_OPTIONS[name]
            most = f", at most {cores} here" if name == "threads" else ""
            out.append(
                error(
                    path,
                    f"{name!r} is set by uavdsl from solver.{key}; give solver.{key} instead "
                    f"(so that solution.json records the value used{most})",
                )
            )
            continue
        message = highs_option_problem(name, value)
        if message:
            out.append(error(path, message))
    return out


@dataclass(frozen=True)
class _HighsOptions:
    """HiGHS's option list: a silent scratch instance to try values on, and, where HiGHS writes
    them out (its non-advanced options), each option's description and range."""

    scratch: Any  # highspy.Highs
    ok: Any  # highspy.HighsStatus.kOk
    described: dict[str, tuple[str, str | None]]
    """Name → (description, range such as ``[0, 1]``)."""
    names: tuple[str, ...]
    """Every name known, for did-you-mean."""


_KIND_TEXT = {"kBool": "true or false", "kInt": "a whole number", "kDouble": "a number"}


def highs_option_problem(name: str, value: bool | int | float | str) -> str | None:
    """Why HiGHS would refuse ``name: value``, or ``None`` (also when highspy is missing)."""
    info = _highs_options()
    if info is None:
        return None
    h = info.scratch
    status, kind = h.getOptionType(name)
    if status != info.ok:
        hint = difflib.get_close_matches(name, info.names, n=1, cutoff=0.6)
        if hint and hint[0] in RESERVED_OPTIONS:
            key = RESERVED_OPTIONS[hint[0]]
            return f"unknown HiGHS option {name!r}; did you mean solver.{key}?"
        return f"unknown HiGHS option {name!r}" + (f"; did you mean {hint[0]!r}?" if hint else "")
    wanted = kind.name
    fits = {
        "kBool": isinstance(value, bool),
        "kInt": isinstance(value, int) and not isinstance(value, bool),
        "kDouble": isinstance(value, int | float) and not isinstance(value, bool),
        "kString": isinstance(value, str),
    }.get(wanted, True)
    shown = str(value).lower() if isinstance(value, bool) else repr(value)
    if not fits:
        return f"HiGHS option {name!r} takes {_KIND_TEXT.get(wanted, 'a string')}; got {shown}"
    if wanted == "kString" and name.endswith("_file"):
        return None  # any path is fine, and setting log_file would create the file right now
    h.resetOptions()
    h.setOptionValue("output_flag", False)
    try:
        ok = h.setOptionValue(name, value) == info.ok
    except (TypeError, ValueError, OverflowError):
        ok = False
    if ok:
        return None
    description, bounds = info.described.get(name, ("", None))
    if bounds is not None:
        return f"HiGHS option {name!r} must lie in {bounds}; got {shown}"
    tail = f" ({description})" if description else ""
    return f"HiGHS refuses {shown} for option {name!r}{tail}"


@cache
def _highs_options() -> _HighsOptions | None:
    try:
        import highspy
    except ImportError:  # pragma: no cover - highspy is a dependency
        return None
    with _quiet_stdout():  # HiGHS prints its banner on the first instance of a process
        h = highspy.Highs()  # type: ignore[no-untyped-call]
    h.setOptionValue("output_flag", False)
    with tempfile.TemporaryDirectory() as folder:
        listing = os.path.join(folder, "options.txt")
        h.writeOptions(listing)
        text = Path(listing).read_text(encoding="utf-8", errors="replace")
    described: dict[str, tuple[str, str | None]] = {}
    lines = text.splitlines()
    for i, line in enumerate(lines):
        m = re.fullmatch(r"(\w+) = .*", line)
        if m and i >= 2 and lines[i - 1].startswith("# ["):
            bounds = re.search(r"range: [\[{]([^\]}]*)[\]}]", lines[i - 1])
            interval = f"[{bounds[1]}]" if bounds else None  # HiGHS writes {a, b} for integers
            described[m[1]] = (lines[i - 2].lstrip("# ").strip(), interval)
    names = {*described, *(a for a in dir(highspy.HighsOptions()) if not a.startswith("_"))}
    return _HighsOptions(h, highspy.HighsStatus.kOk, described, tuple(sorted(names)))


@contextmanager
def _quiet_stdout() -> Iterator[None]:
    """Silence file descriptor 1 (C code writes there directly, past ``sys.stdout``)."""
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1)
        os.close(null)
        yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)
