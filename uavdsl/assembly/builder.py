"""Build one Pyomo ``ConcreteModel`` from a mission by running the plugin phases in order."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import pyomo.environ as pyo

from uavdsl.contract.build import BuildContext, CoreVars
from uavdsl.contract.plugin import Member, call, call_member
from uavdsl.contract.resolved import PluginSet, plugins_of
from uavdsl.mission.loaded import LoadedMission

#: Why a valid inequality is not built under ``formulation: paper``.
PAPER_SKIPS_CUTS = "formulation: paper builds no valid inequality"


@dataclass
class FamilyRecord:
    """One constraint family or objective term as it went into (or stayed out of) the model."""

    plugin: str
    member: Member
    seconds: float = 0.0
    components: list[str] = field(default_factory=list)
    replaced_by: str | None = None
    """``None`` when built; else ``"plugin: (eq) member"``, the member that builds it instead."""

    @property
    def full_name(self) -> str:
        return self.member.full_name(self.plugin)


@dataclass
class BuiltModel:
    """A built model with everything needed to solve, export, report and explain it."""

    model: Any
    ctx: BuildContext
    plugins: PluginSet
    records: list[FamilyRecord]
    seconds: float
    phase_seconds: dict[str, float]
    objective_terms: dict[str, Any]
    """Full term name → Pyomo ``Expression`` (so solutions can report each term's value)."""

    @property
    def mission(self) -> LoadedMission:
        return self.ctx.mission

    @property
    def core(self) -> CoreVars:
        """The core's variables (:attr:`BuildContext.core`)."""
        return self.ctx.core


def build_model(mission: LoadedMission) -> BuiltModel:
    """Run derive → declare → contribute → families → objective over the mission's active
    plugins (as resolved when it loaded)."""
    start = time.perf_counter()
    plugins = plugins_of(mission)
    replaced = plugins.replaced
    model = pyo.ConcreteModel(name=mission.name)
    ctx = BuildContext(mission, model)
    for p in plugins:
        model.add_component(p.name, pyo.Block(doc=p.summary or p.name))

    phases: dict[str, float] = {}
    cfg = mission.configs

    def phase(name: str, with_block: bool) -> None:
        t0 = time.perf_counter()
        for p in plugins:
            args = (ctx, ctx.block(p.name), cfg[p.name]) if with_block else (ctx, cfg[p.name])
            call(p, name, *args)
        phases[name] = time.perf_counter() - t0

    phase("derive", False)
    phase("declare", True)
    phase("contribute", True)

    records: list[FamilyRecord] = []
    t_fam = time.perf_counter()
    paper = mission.spec.formulation == "paper"
    for p in plugins:
        block = ctx.block(p.name)
        for member in p.families:
            instead = replaced.get(member.full_name(p.name))
            if instead is None and paper and member.is_cut:
                instead = PAPER_SKIPS_CUTS
            rec = FamilyRecord(p.name, member, replaced_by=instead)
            records.append(rec)
            if rec.replaced_by:
                continue
            before = _all_names(ctx, plugins)
            t0 = time.perf_counter()
            call_member(p, member, ctx, block, cfg[p.name])
            rec.seconds = time.perf_counter() - t0
            # own block: plain names; a slot may build into another plugin's block: "plugin.name"
            rec.components = [
                n if owner == p.name else f"{owner}.{n}"
                for owner, n in _all_names(ctx, plugins)
                if (owner, n) not in before
            ]
    phases["constrain"] = time.perf_counter() - t_fam

    t_obj = time.perf_counter()
    terms: dict[str, Any] = {}
    for p in plugins:
        block = ctx.block(p.name)
        for member in p.objective_terms:
            rec = FamilyRecord(p.name, member, replaced_by=replaced.get(member.full_name(p.name)))
            records.append(rec)
            if rec.replaced_by:
                continue
            expr = call_member(p, member, ctx, block, cfg[p.name])
            if expr is None:
                continue
            comp = f"objective_{member.name}"
            block.add_component(
                comp, pyo.Expression(expr=expr, doc=f"{member.equations} {member.doc}")
            )
            rec.components = [comp]
            terms[member.full_name(p.name)] = getattr(block, comp)
    model.objective = pyo.Objective(
        expr=sum(terms.values()) if terms else 0.0, sense=pyo.maximize, doc="(3) / (3')"
    )
    phases["objective"] = time.perf_counter() - t_obj
    return BuiltModel(model, ctx, plugins, records, time.perf_counter() - start, phases, terms)


def _all_names(ctx: BuildContext, plugins: PluginSet) -> list[tuple[str, str]]:
    return [
        (p.name, c.local_name)
        for p in plugins
        for c in ctx.block(p.name).component_objects(descend_into=False)
    ]
