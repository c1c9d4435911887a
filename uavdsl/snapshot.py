"""Formulation snapshots: the rows of each constraint family as stable, readable LP-like text.

A model change that no solver test notices (a big-M that grew, a row that vanished, a sign)
should still show up in review. :func:`family_rows` renders the rows one family built, so that
the text of a tiny mission can be checked in and compared (like Calliope's LP baselines):

* one line per row, sorted by row name, ``name: +c1 var1 -c2 var2 ... <= rhs`` (``>=``, ``==``,
  or ``lo <= ... <= hi`` for a range row), with the Pyomo names (``core.x[UAV-1,3]``);
* each body goes through ``pyomo.repn.generate_standard_repn``: fixed variables become constants
  and every constant moves to the right-hand side, so the text is what a solver sees (the same
  normal form as ``uavdsl export``; a ``>=`` between two expressions reads ``... <= 0``);
* terms sorted by variable name; coefficients and right-hand sides rounded to 9 significant
  digits with ``-0`` written ``0`` (rounding noise of the last bits never makes a diff);
* names sort "naturally" (``[UAV-1,2]`` before ``[UAV-1,10]``), so a longer horizon only adds
  lines at the end of each block;
* the variables the family created itself, with their domain and bounds (fixed ones with their
  value); the variables a plugin declares outside its families (``declare``) have a file of
  their own per plugin, :func:`plugin_variables`, because their bounds (reach boxes) are part of
  the formulation too;
* objective terms render as the linear expression they add to the maximised objective.

Header lines (starting with ``\\``, the LP comment) name the member, its paper equation(s), the
mission and the components, so a diff says at once which equation changed.

The snapshot files of uavdsl live in ``tests/snapshots/<mission>/<member>.lp`` (one tiny mission
per group of features in ``tests/snapshots/missions/``); ``tests/test_snapshots.py`` compares them
and ``make snapshots`` (``python -m uavdsl.snapshot tests/snapshots``) rewrites them on purpose.
Plugin authors can do the same for their own plugins with :func:`mission_snapshots` and their
own registry (``uavdsl.contract.registry.discover(extra=[MyPlugin])``).
"""

from __future__ import annotations

import argparse
import math
import re
import sys
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pyomo.environ as pyo
from pyomo.repn import generate_standard_repn

from uavdsl.assembly.builder import BuiltModel, FamilyRecord, build_model
from uavdsl.contract.registry import Registry, builtin_registry, discover
from uavdsl.loading.loader import load_mission
from uavdsl.results.files import write_text_atomic

__all__ = [
    "DIGITS",
    "SUFFIX",
    "SnapshotReport",
    "check_snapshots",
    "family_rows",
    "format_number",
    "has_rows",
    "main",
    "member_file",
    "mission_snapshots",
    "missions_in",
    "natural_key",
    "plugin_variables",
    "row_text",
    "snapshots",
    "variable_text",
    "write_snapshots",
]

#: Extension of a snapshot file.
SUFFIX = ".lp"
#: Significant digits of coefficients and bounds: enough to see any real change, few enough that
#: the last bits of floating-point noise never do.
DIGITS = 9

_DIGIT_RUN = re.compile(r"(\d+)")


# --- numbers and names ---------------------------------------------------------------------------


def format_number(value: float) -> str:
    """``value`` with :data:`DIGITS` significant digits, ``-0`` as ``0``, ``inf`` as ``+inf``."""
    if math.isinf(value):
        return "+inf" if value > 0 else "-inf"
    text = f"{value:.{DIGITS}g}"
    return "0" if text == "-0" else text


def natural_key(name: str) -> tuple[tuple[int, str], ...]:
    """Sort key that compares digit runs as numbers: ``x[U,2]`` < ``x[U,10]``.

    Total and stable: ties of equal numbers written differently (``01``/``1``) fall back to
    the text itself."""
    # split() alternates text (even positions, maybe empty) and digit runs (odd positions), so
    # a number is only ever compared with a number
    parts = _DIGIT_RUN.split(name)
    key = tuple((int(p), p) if i % 2 else (-1, p) for i, p in enumerate(parts))
    return (*key, (-1, name))


def _term(coef: float, name: str) -> str:
    text = format_number(abs(coef))
    sign = "-" if coef < 0 and text != "0" else "+"
    return f"{sign}{text} {name}"


# --- rows and variables ----------------------------------------------------------------------


def _linear_terms(expr: Any) -> tuple[list[str], float]:
    """Sorted ``+c name`` terms of ``expr`` (fixed variables folded in) and its constant."""
    repn = generate_standard_repn(expr, compute_values=True, quadratic=True)
    coefs: dict[str, float] = {}
    for var, coef in zip(repn.linear_vars, repn.linear_coefs, strict=True):
        coefs[var.name] = coefs.get(var.name, 0.0) + float(coef)
    for (v1, v2), coef in zip(repn.quadratic_vars, repn.quadratic_coefs, strict=True):
        name = "*".join(sorted((v1.name, v2.name), key=natural_key))
        coefs[name] = coefs.get(name, 0.0) + float(coef)
    terms = [_term(c, n) for n, c in sorted(coefs.items(), key=lambda nc: natural_key(nc[0])) if c]
    if repn.nonlinear_expr is not None:
        terms.append(f"+[nonlinear: {repn.nonlinear_expr}]")
    return terms, float(pyo.value(repn.constant))


def row_text(con: Any) -> str:
    """One constraint (a Pyomo ``ConstraintData``) as ``name: +c1 v1 +c2 v2 <= rhs``."""
    terms, constant = _linear_terms(con.body)
    lhs = " ".join(terms) or "0"
    lo = None if con.lower is None else float(pyo.value(con.lower)) - constant
    hi = None if con.upper is None else float(pyo.value(con.upper)) - constant
    if con.equality:
        assert lo is not None
        return f"{con.name}: {lhs} == {format_number(lo)}"
    if lo is not None and hi is not None:
        return f"{con.name}: {format_number(lo)} <= {lhs} <= {format_number(hi)}"
    if hi is not None:
        return f"{con.name}: {lhs} <= {format_number(hi)}"
    if lo is not None:
        return f"{con.name}: {lhs} >= {format_number(lo)}"
    return f"{con.name}: {lhs} free"


def variable_text(var: Any) -> str:
    """One variable (a Pyomo ``VarData``): ``name: binary``, ``name: continuous [lo, hi]``,
    ``name: fixed 0 (binary)``."""
    kind = "binary" if var.is_binary() else "integer" if var.is_integer() else "continuous"
    if var.fixed:
        return f"{var.name}: fixed {format_number(float(pyo.value(var)))} ({kind})"
    lo = -math.inf if var.lb is None else float(var.lb)
    hi = math.inf if var.ub is None else float(var.ub)
    if kind == "binary" and (lo, hi) == (0.0, 1.0):
        return f"{var.name}: binary"
    return f"{var.name}: {kind} [{format_number(lo)}, {format_number(hi)}]"


# --- one member --------------------------------------------------------------------------------


def _record(built: BuiltModel, full_name: str) -> FamilyRecord:
    for rec in built.records:
        if rec.full_name == full_name:
            return rec
    known = ", ".join(sorted(r.full_name for r in built.records))
    raise KeyError(f"no member {full_name!r} in this model (members: {known})")


def _components(built: BuiltModel, rec: FamilyRecord) -> Iterator[Any]:
    """The Pyomo components a member built (``owner.name`` when built into another block)."""
    for name in rec.components:
        owner, _, local = name.rpartition(".")
        comp = built.ctx.block(owner or rec.plugin).component(local)
        if comp is not None:
            yield comp


def _data(components: Iterable[Any], kind: Any) -> list[Any]:
    """Active data objects of type ``kind`` (Constraint / Var) in ``components``, blocks
    included, sorted by name."""
    out: list[Any] = []
    for comp in components:
        if isinstance(comp, kind):
            out += comp.values()
        elif isinstance(comp, pyo.Block):
            out += comp.component_data_objects(kind, descend_into=True)
    if kind is pyo.Constraint:
        out = [c for c in out if c.active]
    return sorted(out, key=lambda d: natural_key(d.name))


def _rows(built: BuiltModel, rec: FamilyRecord) -> list[Any]:
    return _data(_components(built, rec), pyo.Constraint)


def _expression(built: BuiltModel, rec: FamilyRecord) -> Any | None:
    return built.objective_terms.get(rec.full_name)


def has_rows(built: BuiltModel, rec: FamilyRecord) -> bool:
    """Whether a member put anything into the model: rows (a family) or terms (an objective)."""
    if rec.replaced_by is not None:
        return False
    if rec.member.kind == "family":
        return bool(_rows(built, rec))
    expr = _expression(built, rec)
    return expr is not None and bool(_linear_terms(expr.expr)[0])


def _header(built: BuiltModel, title: str, lines: Sequence[str]) -> list[str]:
    return [f"\\ {title}", *(f"\\ {line}" for line in lines), f"\\ mission: {built.mission.name}"]


def family_rows(built: BuiltModel, full_name: str) -> str:
    """The rows (and created variables) of one member, e.g. ``core.fuel_balance``, as text.

    ``full_name`` may also name an objective term (``core.objective.fuel``): its expression,
    one term per line. A member another plugin replaced renders as a header saying so."""
    rec = _record(built, full_name)
    member = rec.member
    kind = "family" if member.kind == "family" else "objective term (maximised)"
    head = _header(built, f"{kind}: {full_name}", [f"equations: {member.equations}"])
    if rec.replaced_by is not None:
        return "\n".join([*head, f"\\ not built: replaced by {rec.replaced_by}"]) + "\n"
    comps = list(_components(built, rec))
    head.append(f"\\ components: {', '.join(rec.components) or '-'}")
    if member.kind != "family":
        expr = _expression(built, rec)
        terms, constant = _linear_terms(expr.expr) if expr is not None else ([], 0.0)
        body = [f"{expr.name if expr is not None else full_name}:", *(f"  {t}" for t in terms)]
        if constant:
            body.append(f"  constant {format_number(constant)}")
        return "\n".join([*head, f"\\ terms: {len(terms)}", *body]) + "\n"
    rows = [row_text(c) for c in _data(comps, pyo.Constraint)]
    variables = [variable_text(v) for v in _data(comps, pyo.Var)]
    out = [*head, f"\\ rows: {len(rows)}", *rows]
    if variables:
        out += [f"\\ variables: {len(variables)}", *variables]
    return "\n".join(out) + "\n"


def plugin_variables(built: BuiltModel, plugin: str) -> str:
    """The variables of a plugin's block that no family created (declared in ``declare``), with
    domain and bounds: ``""`` when there are none."""
    made = {
        id(v)
        for rec in built.records
        for v in _data(_components(built, rec), pyo.Var)
        if rec.replaced_by is None
    }
    block = built.ctx.block(plugin)
    found = sorted(
        (v for v in block.component_data_objects(pyo.Var, descend_into=True) if id(v) not in made),
        key=lambda v: natural_key(v.name),
    )
    if not found:
        return ""
    free = sum(1 for v in found if not v.fixed)
    head = _header(
        built,
        f"variables of plugin {plugin} (declared outside its families)",
        [f"variables: {len(found)} ({free} free, {len(found) - free} fixed)"],
    )
    return "\n".join([*head, *(variable_text(v) for v in found)]) + "\n"


# --- a whole model / mission ---------------------------------------------------------------------


def member_file(full_name: str) -> str:
    """File name of a member's snapshot: ``core.fuel_balance.lp``; a plugin's variables are
    ``core.lp`` (a plugin name has no dot, so the two never collide)."""
    return f"{full_name}{SUFFIX}"


def snapshots(built: BuiltModel) -> dict[str, str]:
    """File name → text for every member that put rows into the model, and for every active
    plugin's declared variables."""
    out: dict[str, str] = {}
    for rec in built.records:
        if has_rows(built, rec):
            out[member_file(rec.full_name)] = family_rows(built, rec.full_name)
    for p in built.plugins:
        text = plugin_variables(built, p.name)
        if text:
            out[member_file(p.name)] = text
    return out


def mission_snapshots(path: str | Path, registry: Registry | None = None) -> dict[str, str]:
    """Load and build the mission file ``path`` (never solve it) and render its snapshots."""
    return snapshots(build_model(load_mission(path, registry)))


@dataclass
class SnapshotReport:
    """What :func:`write_snapshots` / :func:`check_snapshots` found, as paths."""

    written: list[Path] = field(default_factory=list)
    """New or changed files (rewritten unless checking)."""
    removed: list[Path] = field(default_factory=list)
    """Files no member produces any more (deleted unless checking)."""
    unchanged: int = 0

    @property
    def clean(self) -> bool:
        return not self.written and not self.removed


def missions_in(root: Path) -> list[Path]:
    """The snapshot missions: ``root/missions/*.yaml``, by name."""
    return sorted((Path(root) / "missions").glob("*.yaml"))


def _sync(root: Path, registry: Registry, write: bool) -> SnapshotReport:
    report = SnapshotReport()
    root = Path(root)
    for mission in missions_in(root):
        folder = root / mission.stem
        wanted = mission_snapshots(mission, registry)
        existing = {p.name: p for p in folder.glob(f"*{SUFFIX}")} if folder.is_dir() else {}
        for name, text in sorted(wanted.items()):
            target = folder / name
            old = target.read_text(encoding="utf-8") if name in existing else None
            if old == text:
                report.unchanged += 1
                continue
            report.written.append(target)
            if write:
                folder.mkdir(parents=True, exist_ok=True)
                write_text_atomic(target, text)  # temp file + fsync + rename
        for name, path in sorted(existing.items()):
            if name not in wanted:
                report.removed.append(path)
                if write:
                    path.unlink()
    return report


def write_snapshots(root: str | Path, registry: Registry | None = None) -> SnapshotReport:
    """Rewrite the snapshots of every mission in ``root/missions/`` into ``root/<mission>/``,
    deleting files that no member produces any more."""
    return _sync(Path(root), registry or builtin_registry(), write=True)


def check_snapshots(root: str | Path, registry: Registry | None = None) -> SnapshotReport:
    """Like :func:`write_snapshots`, but only report what would change."""
    return _sync(Path(root), registry or builtin_registry(), write=False)


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m uavdsl.snapshot ROOT [--check] [--all-plugins]``."""
    parser = argparse.ArgumentParser(
        prog="python -m uavdsl.snapshot",
        description="Rewrite (or --check) the formulation snapshots of ROOT/missions/*.yaml.",
    )
    parser.add_argument("root", type=Path, help="folder with missions/ (e.g. tests/snapshots)")
    parser.add_argument("--check", action="store_true", help="only report stale files (exit 1)")
    parser.add_argument(
        "--all-plugins",
        action="store_true",
        help="use every installed plugin, not only the built-in ones",
    )
    args = parser.parse_args(argv)
    if not missions_in(args.root):
        print(f"no missions in {args.root / 'missions'}", file=sys.stderr)
        return 2
    registry = discover() if args.all_plugins else builtin_registry()
    sync = check_snapshots if args.check else write_snapshots
    report = sync(args.root, registry)
    verb = ("stale", "obsolete") if args.check else ("written", "removed")
    for path in report.written:
        print(f"{verb[0]}: {path}")
    for path in report.removed:
        print(f"{verb[1]}: {path}")
    print(
        f"{len(report.written)} {verb[0]}, {len(report.removed)} {verb[1]}, "
        f"{report.unchanged} unchanged"
    )
    return 1 if args.check and not report.clean else 0


if __name__ == "__main__":
    sys.exit(main())
