"""The equation table ``docs/equations.md``: paper equation → plugin → Pyomo component.

One row per member (constraint family or objective term) of every registered plugin, with the
components it builds; the component names are read off a small internal sample mission in
which every plugin that can be switched on is active (:data:`SAMPLE_MISSION`). Then one row
per equation of the paper's Sect. 2 (the catalogue :data:`uavdsl.docsgen.paper.SECT2_EQUATIONS`)
with the members that implement it, derived from the members' equation numbers.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

import jinja2
import yaml

from uavdsl.assembly.builder import BuiltModel, build_model
from uavdsl.contract.plugin import CORE, BuildError
from uavdsl.contract.registry import PluginError, Registry
from uavdsl.docsgen.labels import equation_labels
from uavdsl.docsgen.markdown import code, md
from uavdsl.docsgen.paper import SECT2_EQUATIONS, SECTION_TITLES
from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.problems import MissionError

#: Sect. 2 equations implemented outside the plugins (label → dotted name of the code).
NON_PLUGIN_IMPLEMENTATIONS: dict[str, str] = {
    "(1)": "uavdsl.timegrid.TimeGrid.floor",
    "(11)": "uavdsl.mission.shapes.ShapeSpec.halfspaces_list",
    "(4)": "uavdsl_plugins.mass_dynamics.plugin.phi_acc",
    "(8)": "uavdsl_plugins.operating_range.plugin.range_fit",
}

#: The sample mission of the equation table: one UAV, one waypoint, one airspace.
SAMPLE_MISSION: dict[str, Any] = {
    "name": "docs-sample",
    "time": {"steps": 4, "dt": 0.1, "fine_steps": 1},
    "area": {"min": [0, 0, 0], "max": [200, 200, 14]},
    "uavs": [{"id": "U1", "type": "heron-tp", "start": [20, 20, 0]}],
    "waypoints": [{"id": "W1", "position": [30, 40, 1]}],
}


@dataclass(frozen=True)
class ComponentInfo:
    name: str
    """Full Pyomo name, e.g. ``m.core.fuel_balance``."""
    doc: str


@dataclass
class MemberRow:
    plugin: str
    full_name: str
    kind: str
    equations: str
    doc: str
    components: list[ComponentInfo] = field(default_factory=list)
    note: str = ""
    """Why no components are listed (not built in the sample)."""
    replaced_by: list[str] = field(default_factory=list)
    """``replaced by PLUGIN: what`` / ``removed by PLUGIN``, one per registered plugin."""
    replacers: list[str] = field(default_factory=list)
    """The plugins that replace or remove this member when they are active."""


@dataclass(frozen=True)
class VariableRow:
    name: str
    kind: str
    doc: str


@dataclass(frozen=True)
class EquationRow:
    label: str
    section: str
    description: str
    supersedes: str
    status: str


class _Samples:
    """Sample builds keyed by the set of active non-core plugins (each built at most once)."""

    def __init__(self, registry: Registry) -> None:
        self.registry = registry
        self.cache: dict[frozenset[str], BuiltModel | None] = {}

    def text(self, active: frozenset[str]) -> str:
        data = dict(SAMPLE_MISSION)
        for p in self.registry:
            if p.name in active and p.Config is not None:
                data[p.name] = dict(p.example)
        return yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100)

    def build(self, active: frozenset[str]) -> BuiltModel | None:
        if active not in self.cache:
            disabled = [p.name for p in self.registry if p.name != CORE and p.name not in active]
            try:
                mission = load_mission_text(
                    self.text(active), "<docs sample>", self.registry, disabled=disabled
                )
                self.cache[active] = build_model(mission)
            except (MissionError, BuildError, PluginError):
                self.cache[active] = None
        return self.cache[active]


def _activatable(registry: Registry) -> list[str]:
    """Non-core plugins the sample mission can switch on: a section with defaults, or always on."""
    out: list[str] = []
    for p in registry:
        if p.name == CORE:
            continue
        if p.Config is None:
            if p.default_active:
                out.append(p.name)
            continue
        try:
            p.Config.model_validate(dict(p.example))
        except Exception:  # a section that needs settings: listed without components
            continue
        out.append(p.name)
    return out


def _dependents(registry: Registry, names: Iterable[str]) -> set[str]:
    """``names`` and every plugin that requires one of them, directly or indirectly."""
    names = set(names)
    return names | {p.name for p in registry if any(registry.depends_on(p.name, n) for n in names)}


def _replacements(registry: Registry) -> dict[str, list[tuple[str, str]]]:
    """Target full name → ``(plugin, text)`` for every registered plugin that replaces it."""
    out: dict[str, list[tuple[str, str]]] = {}
    for p in registry:
        for target, what in p.replacements().items():
            out.setdefault(target, []).append((p.name, f"replaced by {p.name}: {what}"))
    return out


def _components(built: BuiltModel) -> dict[str, list[ComponentInfo]]:
    """Full member name → its components, for the members that ``built`` built."""
    out: dict[str, list[ComponentInfo]] = {}
    for rec in built.records:
        if rec.replaced_by is not None:
            continue
        infos = []
        for c in rec.components:  # "owner.name" when built into another plugin's block (slots)
            owner, _, local = c.rpartition(".")
            comp = getattr(built.model, owner or rec.plugin).component(local)
            infos.append(ComponentInfo(f"m.{owner or rec.plugin}.{local}", str(comp.doc or "")))
        out[rec.full_name] = infos
    return out


@dataclass
class MemberTable:
    rows: list[MemberRow]
    """One per member of every registered plugin, in registry and definition order."""
    variables: list[tuple[str, list[VariableRow]]]
    """Per plugin block of the sample: the components that no family or objective term built."""
    sample: str
    """YAML of the sample mission the component names were read from."""


def member_rows(registry: Registry) -> MemberTable:
    """One row per member of every registered plugin, with its components in the sample build."""
    samples = _Samples(registry)
    candidates = _activatable(registry)
    active = frozenset(candidates)
    main = samples.build(active)
    if main is None:  # some plugin cannot join the sample: add them one by one
        ok: set[str] = set()
        for name in candidates:
            if samples.build(frozenset(ok | {name})) is not None:
                ok.add(name)
        active = frozenset(ok)
        main = samples.build(active)
    found: dict[str, list[ComponentInfo]] = _components(main) if main else {}
    replaced = _replacements(registry)

    rows: list[MemberRow] = []
    for p in registry:
        for m in p.members:
            full = m.full_name(p.name)
            row = MemberRow(
                p.name,
                full,
                m.kind,
                m.equations,
                m.doc,
                replaced_by=[t for _, t in replaced.get(full, [])],
                replacers=list(dict.fromkeys(n for n, _ in replaced.get(full, []))),
            )
            in_sample = p.name == CORE or p.name in active
            if full not in found and in_sample and full in replaced:
                # built in a sample without the plugins that replace it
                alt = samples.build(active - _dependents(registry, (n for n, _ in replaced[full])))
                if alt is not None:
                    found.update({k: v for k, v in _components(alt).items() if k not in found})
            if full in found:
                row.components = found[full]
                if not row.components:
                    row.note = "no component in the sample mission"
            elif not in_sample:
                row.note = "plugin not active in the sample mission"
            else:
                row.note = "not built in the sample mission"
            rows.append(row)
    return MemberTable(rows, _variables(main, found) if main else [], samples.text(active))


def _variables(
    built: BuiltModel, found: dict[str, list[ComponentInfo]]
) -> list[tuple[str, list[VariableRow]]]:
    import pyomo.environ as pyo

    family_components = {c.name for comps in found.values() for c in comps}
    kinds = ((pyo.Var, "variable"), (pyo.Expression, "expression"), (pyo.Param, "parameter"))
    out: list[tuple[str, list[VariableRow]]] = []
    for p in built.plugins:
        block = getattr(built.model, p.name)
        rows: list[VariableRow] = []
        for comp in block.component_objects(descend_into=False):
            name = f"m.{p.name}.{comp.local_name}"
            kind = next((k for ctype, k in kinds if comp.ctype is ctype), None)
            if kind is not None and name not in family_components:
                rows.append(VariableRow(name, kind, str(comp.doc or "")))
        if rows:
            out.append((p.name, rows))
    return out


def equation_rows(rows: list[MemberRow]) -> tuple[list[EquationRow], list[tuple[str, list[str]]]]:
    """Status of every Sect. 2 equation, and the plugin equations that are not in Sect. 2."""
    by_label: dict[str, list[str]] = {}
    by_name = {r.full_name: r for r in rows}
    via_slot: dict[str, list[str]] = {}  # components a plugin had built into a slot (caps)
    for r in rows:
        for label in equation_labels(r.equations):
            by_label.setdefault(label, []).append(r.full_name)
        for c in r.components:
            if not c.name.startswith(f"m.{r.plugin}."):
                for label in equation_labels(c.doc):
                    via_slot.setdefault(label, []).append(f"{code(c.name)} (via `{r.full_name}`)")
    known = {e.label for e in SECT2_EQUATIONS}
    superseded_by: dict[str, list[str]] = {}
    for e in SECT2_EQUATIONS:
        for old in e.supersedes:
            superseded_by.setdefault(old, []).append(e.label)

    def implemented(label: str) -> str:
        parts = [_status(by_name[n]) for n in by_label.get(label, [])]
        parts += via_slot.get(label, [])
        if label in NON_PLUGIN_IMPLEMENTATIONS:
            parts.append(code(NON_PLUGIN_IMPLEMENTATIONS[label]) + " (not a plugin)")
        return ", ".join(parts)

    out: list[EquationRow] = []
    for e in SECT2_EQUATIONS:
        status = implemented(e.label)
        if not status:
            newer = [n for n in superseded_by.get(e.label, []) if implemented(n)]
            if newer:
                status = "superseded by " + "; ".join(f"{n}: {implemented(n)}" for n in newer)
            elif e.derivation:
                status = "derivation in a proof (no model component)"
            else:
                status = "planned"
        out.append(
            EquationRow(e.label, e.section, md(e.description), ", ".join(e.supersedes), status)
        )
    others = sorted((label, names) for label, names in by_label.items() if label not in known)
    return out, others


def _status(row: MemberRow) -> str:
    notes = [row.note] if row.note else []
    if row.replacers:
        notes.append("replaced when " + ", ".join(code(n) for n in row.replacers) + " is active")
    return code(row.full_name) + (f" ({'; '.join(notes)})" if notes else "")


def equations_page(registry: Registry, env: jinja2.Environment) -> str:
    table = member_rows(registry)
    sect2, others = equation_rows(table.rows)
    return env.get_template("equations.md.j2").render(
        members=table.rows,
        variables=table.variables,
        sample=table.sample,
        equations=sect2,
        others=others,
        sections=SECTION_TITLES,
        plugins=[p.name for p in registry],
    )
