"""Model statistics per plugin and constraint family (``uavdsl build --stats``)."""

from __future__ import annotations

from dataclasses import dataclass

import pyomo.environ as pyo
from pyomo.core.expr.visitor import identify_variables

from uavdsl.assembly.builder import BuiltModel


@dataclass
class FamilyStats:
    plugin: str
    family: str
    equations: str
    components: str
    rows: int
    nonzeros: int
    seconds: float
    replaced_by: str | None


@dataclass
class VariableStats:
    plugin: str
    name: str
    columns: int
    binaries: int
    fixed: int


def family_stats(built: BuiltModel) -> list[FamilyStats]:
    out = []
    for rec in built.records:
        if rec.member.kind != "family":
            continue
        rows = nnz = 0
        names = []
        for name in rec.components:
            owner, _, local = name.rpartition(".")  # "plugin.name" when built into another block
            comp = built.ctx.block(owner or rec.plugin).component(local)
            if isinstance(comp, pyo.Constraint):
                names.append(name)
                for con in comp.values():
                    rows += 1
                    nnz += sum(1 for v in identify_variables(con.body, include_fixed=False))
        out.append(
            FamilyStats(
                rec.plugin,
                rec.member.name,
                rec.member.equations,
                ", ".join(names),
                rows,
                nnz,
                rec.seconds,
                rec.replaced_by,
            )
        )
    return out


def variable_stats(built: BuiltModel) -> list[VariableStats]:
    out = []
    for p in built.plugins:
        block = built.ctx.block(p.name)
        for var in block.component_objects(pyo.Var, descend_into=False):
            cols = binaries = fixed = 0
            for v in var.values():
                if v.fixed:
                    fixed += 1
                    continue
                cols += 1
                binaries += int(v.is_binary())
            out.append(VariableStats(p.name, var.local_name, cols, binaries, fixed))
    return out
