"""Generated documentation pages: ``docs/equations.md`` and ``docs/mission-reference.md``.

Both pages come from metadata only, so they cannot drift from the code:

* ``equations.md`` maps the paper's equations to plugins, constraint families and the Pyomo
  components they build. Component names are read off a small internal sample mission in which
  every registered plugin is active (:data:`SAMPLE_MISSION`); Sect. 2's equation list is the
  constant :data:`SECT2_EQUATIONS`.
* ``mission-reference.md`` renders :func:`uavdsl.schema.mission_schema` as tables.

Output is deterministic (no dates, timings or set iteration), so ``uavdsl docs --check`` and
the tests can compare the checked-in pages with :func:`render_pages`.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from typing import Any

import jinja2
import yaml

from uavdsl.assembly.builder import BuiltModel, build_model
from uavdsl.contract.plugin import BuildError, Plugin
from uavdsl.contract.registry import PluginError, Registry, discover
from uavdsl.mission.loader import load_mission_text
from uavdsl.mission.problems import MissionError

# --- the paper's Sect. 2 ---------------------------------------------------------------------


@dataclass(frozen=True)
class PaperEquation:
    """A numbered equation of the paper's Sect. 2."""

    label: str
    """As printed, with parentheses: ``(2.15')``."""
    section: str
    """Subsection: ``2`` (model (2)), ``2.1`` … ``2.5``."""
    description: str
    supersedes: tuple[str, ...] = ()
    """Equations of the paper that this one replaces."""
    derivation: bool = False
    """Only part of a proof: defines no constraint and no parameter."""


def _eq(
    label: str,
    section: str,
    description: str,
    supersedes: tuple[str, ...] = (),
    derivation: bool = False,
) -> PaperEquation:
    return PaperEquation(label, section, description, supersedes, derivation)


#: Every numbered equation of Sect. 2, in the paper's order.
SECT2_EQUATIONS: tuple[PaperEquation, ...] = (
    _eq("(1)", "2", "fine-to-coarse time map ⟦t⟧ = ⌊t/(n_f+1)⌋(n_f+1)"),
    _eq("(2.1)", "2", "start location r_u(0) = R⁰_u"),
    _eq("(2.2)", "2", "end location r_u((n_f+1)T) = R^T_u"),
    _eq("(2.3)", "2", "constant operating range ‖r_u(t) − G_u‖₂ ≤ ϱ_u"),
    _eq("(2.4)", "2", "minimum and maximum altitude while airborne, 0 on the ground"),
    _eq("(2.5)", "2", "horizontal equation of motion (with constant wind)"),
    _eq("(2.6)", "2", "velocity integrates the acceleration"),
    _eq("(2.7)", "2", "altitude integrates climb minus descent rate"),
    _eq("(2.8)", "2", "minimum and maximum velocity while airborne"),
    _eq("(2.9)", "2", "maximum acceleration while airborne"),
    _eq("(2.10)", "2", "airborne b = b⁺ + b⁻ − 1"),
    _eq("(2.11)", "2", "b⁻ non-increasing: lands at most once"),
    _eq("(2.12)", "2", "b⁺ non-decreasing: takes off at most once"),
    _eq("(2.13)", "2", "within the operational distance δ_{u,w} of a visited waypoint"),
    _eq("(2.14)", "2", "every waypoint is visited at most once"),
    _eq("(2.15)", "2", "axis-parallel box airspaces: coordinate comparisons with the corners"),
    _eq("(2.16)", "2", "outside at least one side of every box airspace"),
    _eq("(2.17)", "2", "collision avoidance: safety distance ε between two UAVs"),
    _eq("(2.18)", "2", "collision avoidance binds only when both UAVs are airborne"),
    _eq("(2.19)", "2", "take off with a full tank g_u(0) = F_u"),
    _eq("(2.20)", "2", "fuel balance: climb surplus plus band consumption"),
    _eq("(2.21)", "2", "exactly one (altitude, throttle) band while airborne"),
    _eq("(2.22)", "2", "the speed equals the chosen throttle band's velocity θ_{u,j}"),
    _eq("(2.23)", "2", "the altitude lies in the chosen altitude band"),
    _eq("(3)", "2", "objective: score − airtime + fuel + altitude − speed"),
    _eq("(2.24)", "2.1", "b̄_u(t): airborne long enough to have minimum velocity (Prop. 1)"),
    _eq("(2.8')", "2.1", "minimum velocity only where b̄_u = 1", ("(2.8)",)),
    _eq("(2.21')", "2.1", "a band is chosen only where b̄_u = 1", ("(2.21)",)),
    _eq("(2.4')", "2.1", "minimum altitude only where b̄_u = 1", ("(2.4)",)),
    _eq("(2.8'')", "2.1", "altitude-dependent maximum velocity v̄_{u,i}", ("(2.8')",)),
    _eq("(2.22')", "2.1", "altitude-dependent band velocity θ_{u,i,j}", ("(2.22)",)),
    _eq("(2.25)", "2.1", "descent rate limit per band v̄^{z,−}_{u,i,j}"),
    _eq("(2.26)", "2.1", "climb rate limit per band, from the take-off climb rate v̄^{z,+,0}_u"),
    _eq("(2.9')", "2.1", "cruise acceleration reduced by the BADA factor 0.95", ("(2.9)",)),
    _eq("(2.27)", "2.2", "fuel-dependent maximum altitude"),
    _eq("(2.28)", "2.2", "fuel-dependent maximum velocity (Prop. 2)"),
    _eq("(2.29)", "2.2", "fuel-dependent maximum acceleration (Prop. 2)"),
    _eq("(4)", "2.2", "coefficient φ^acc_u of (2.28)–(2.29)"),
    _eq("(5)", "2.2", "mass-dependent maximum velocity by energy preservation", derivation=True),
    _eq("(6)", "2.2", "mass-dependent maximum acceleration", derivation=True),
    _eq("(7)", "2.2", "least-squares problem whose solution is (4)", derivation=True),
    _eq("(2.20i)", "2.2", "fuel-dependent fuel balance while airborne, upper side", ("(2.20)",)),
    _eq("(2.20ii)", "2.2", "fuel-dependent fuel balance while airborne, lower side", ("(2.20)",)),
    _eq("(2.20iii)", "2.2", "no fuel gain on the ground", ("(2.20)",)),
    _eq("(2.20iv)", "2.2", "no fuel burn on the ground", ("(2.20)",)),
    _eq("(3')", "2.2", "objective with variable take-off fuel (drops (2.19))", ("(3)",)),
    _eq("(2.3')", "2.3", "altitude-dependent operating range (Prop. 3)", ("(2.3)",)),
    _eq("(8)", "2.3", "coefficients ϱ^alt, ϱ^init of (2.3')"),
    _eq("(9)", "2.3", "exact range over the curved earth", derivation=True),
    _eq("(10)", "2.3", "least-squares problem whose solution is (8)", derivation=True),
    _eq(
        "(11)", "2.4", "restricted airspace as a convex polyhedron {x : c_{q,i}·x ≤ c^{rhs}_{q,i}}"
    ),
    _eq("(2.15')", "2.4", "outside the chosen half-space of a polyhedral airspace", ("(2.15)",)),
    _eq("(2.16')", "2.4", "outside at least one half-space of every airspace", ("(2.16)",)),
    _eq("(2.5')", "2.5", "horizontal motion with the wind influence w̃_u", ("(2.5)",)),
    _eq("(12)", "2.5", "w̃_u from altitude-dependent wind (convex combination over a step)"),
    _eq("(13)", "2.5", "wind zone as a convex polyhedron"),
    _eq("(2.30)", "2.5", "wind-zone half-space binaries w_{u,p,i}"),
    _eq("(2.31)", "2.5", "inside every half-space ⇒ inside the zone"),
    _eq("(2.32)", "2.5", "inside the zone ⇒ inside every half-space"),
    _eq("(2.33)", "2.5", "wind zones count only while airborne"),
    _eq("(2.34)", "2.5", "w̃_u from the wind zones (convex combination over a step)"),
)

#: Sect. 2 equations implemented outside the plugins (label → dotted name of the code).
NON_PLUGIN_IMPLEMENTATIONS: dict[str, str] = {
    "(1)": "uavdsl.timegrid.TimeGrid.floor",
    "(11)": "uavdsl.mission.shapes.ShapeSpec.halfspaces_list",
    "(4)": "uavdsl_plugins.mass_dynamics.plugin.phi_acc",
    "(8)": "uavdsl_plugins.operating_range.plugin.range_fit",
}

SECTION_TITLES: dict[str, str] = {
    "2": "model (2) and objective (3)",
    "2.1": "flight dynamics",
    "2.2": "fuel-dependent flight dynamics",
    "2.3": "range",
    "2.4": "restricted airspaces",
    "2.5": "wind",
}

# --- equation labels ---------------------------------------------------------------------------

_LABEL = re.compile(r"\(\s*(\d+)(?:\.(\d+))?((?:i|ii|iii|iv|v|vi|vii|viii|ix|x)?)('*)\s*\)")
_RANGE_SEPARATORS = {"–", "-", "—", "--", "to"}
_ROMAN = ("i", "ii", "iii", "iv", "v", "vi", "vii", "viii", "ix", "x")


def _normalise_primes(text: str) -> str:
    return text.replace("″", "''").replace("′", "'").replace("’", "'")


def equation_labels(text: str) -> list[str]:
    """The equation labels in a member's ``equations`` string, ranges expanded.

    ``"(2.8), (2.29)"`` → ``["(2.8)", "(2.29)"]``; ``"(2.20i)–(2.20iv)"`` → the four labels;
    ``"(2.27)–(2.29)"`` → ``(2.27), (2.28), (2.29)``; ``"(2.5)/(2.5')"`` → both.
    """
    text = _normalise_primes(text)
    matches = list(_LABEL.finditer(text))
    out: list[str] = []
    for i, m in enumerate(matches):
        between = text[matches[i - 1].end() : m.start()].strip() if i else ""
        if i and between in _RANGE_SEPARATORS:
            out.extend(_expand_range(matches[i - 1], m)[1:])
        else:
            out.append(_label(m))
    return list(dict.fromkeys(out))


def _label(m: re.Match[str]) -> str:
    major, minor, roman, primes = m.groups()
    return f"({major}{'.' + minor if minor else ''}{roman}{primes})"


def _expand_range(a: re.Match[str], b: re.Match[str]) -> list[str]:
    """Labels from ``a`` to ``b`` inclusive; just both ends when the range is not regular."""
    a_major, a_minor, a_roman, a_primes = a.groups()
    b_major, b_minor, b_roman, b_primes = b.groups()
    prefix = f"{a_major}." if a_minor else ""
    if a_major == b_major and a_primes == b_primes and a_roman and b_roman and a_minor == b_minor:
        lo, hi = _ROMAN.index(a_roman), _ROMAN.index(b_roman)
        if lo <= hi:
            return [f"({prefix}{a_minor}{r}{a_primes})" for r in _ROMAN[lo : hi + 1]]
    if not a_roman and not b_roman and a_primes == b_primes:
        if a_minor and b_minor and a_major == b_major and int(a_minor) <= int(b_minor):
            return [f"({a_major}.{n}{a_primes})" for n in range(int(a_minor), int(b_minor) + 1)]
        if not a_minor and not b_minor and int(a_major) <= int(b_major):
            return [f"({n}{a_primes})" for n in range(int(a_major), int(b_major) + 1)]
    return [_label(a), _label(b)]


# --- Markdown helpers ---------------------------------------------------------------------------

_CODE = re.compile(r"(`+)(.+?)\1")
_ROLE = re.compile(r":[a-z]+:`([^`]+)`")


def md(text: object) -> str:
    """Inline Markdown safe inside a table cell: one line, ``|`` escaped, RST roles as code."""
    s = " ".join(str(text).split())
    s = _ROLE.sub(lambda m: f"`{m.group(1).lstrip('~')}`", s)
    out: list[str] = []
    pos = 0
    for m in _CODE.finditer(s):
        out.append(_escape_plain(s[pos : m.start()]))
        out.append(m.group(0).replace("|", "\\|"))
        pos = m.end()
    out.append(_escape_plain(s[pos:]))
    return "".join(out)


def _escape_plain(s: str) -> str:
    return s.replace("\\", "\\\\").replace("|", "\\|").replace("*", "\\*").replace("<", "&lt;")


def code(text: object) -> str:
    """``text`` as an inline code span (safe in a table cell)."""
    s = str(text).replace("|", "\\|")
    fence = "``" if "`" in s else "`"
    pad = " " if fence == "``" else ""
    return f"{fence}{pad}{s}{pad}{fence}"


def _slug(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")


# --- equations.md ------------------------------------------------------------------------------

#: The sample mission of the equation table: one UAV, one waypoint, one airspace.
SAMPLE_MISSION: dict[str, Any] = {
    "name": "docs-sample",
    "time": {"steps": 4, "dt": 0.1, "fine_steps": 1},
    "area": {"min": [0, 0, 0], "max": [200, 200, 14]},
    "uavs": [{"id": "U1", "type": "heron-tp", "start": [20, 20, 0]}],
    "waypoints": [{"id": "W1", "position": [30, 40, 1]}],
}
#: Plugin sections of the sample mission that need content; every other plugin gets ``{}``.
SAMPLE_SECTIONS: dict[str, dict[str, Any]] = {
    "airspaces": {"zones": [{"id": "Q1", "box": {"min": [50, 50, 0], "max": [70, 70, 14]}}]},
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
                data[p.name] = SAMPLE_SECTIONS.get(p.name, {})
        return yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100)

    def build(self, active: frozenset[str]) -> BuiltModel | None:
        if active not in self.cache:
            disabled = [p.name for p in self.registry if p.name != "core" and p.name not in active]
            try:
                mission = load_mission_text(
                    self.text(active), "<docs sample>", self.registry, disabled=disabled
                )
                self.cache[active] = build_model(mission, self.registry)
            except (MissionError, BuildError, PluginError):
                self.cache[active] = None
        return self.cache[active]


def _activatable(registry: Registry) -> list[str]:
    """Non-core plugins the sample mission can switch on: a section with defaults, or always on."""
    out: list[str] = []
    for p in registry:
        if p.name == "core":
            continue
        if p.Config is None:
            if p.default_active:
                out.append(p.name)
            continue
        try:
            p.Config.model_validate(SAMPLE_SECTIONS.get(p.name, {}))
        except Exception:  # a section that needs settings: listed without components
            continue
        out.append(p.name)
    return out


def _defaults_ok(plugin: Plugin) -> bool:
    """Whether the plugin's section may be empty (``{}``)."""
    if plugin.Config is None:
        return False
    try:
        plugin.Config.model_validate({})
    except Exception:
        return False
    return True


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
            in_sample = p.name == "core" or p.name in active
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


def _equations_page(registry: Registry, env: jinja2.Environment) -> str:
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


# --- mission-reference.md ----------------------------------------------------------------------

IDENTIFIER_PATTERN = r"^[A-Za-z0-9_.\-]+$"
UNIT_NAMES: dict[str, str] = {"km/h^2": "km/h²", "kgf": "kgf (= kp)"}
UNIT_EXAMPLES: dict[str, str] = {
    "km": "500 m",
    "h": "6 min",
    "s": "10 min",
    "km/h": "8 m/s",
    "km/h^2": "2 m/s^2",
    "kg": "120 lb",
    "kg/h": "2.08 kg/min",
    "kg/km": "0.2 kg/min/(m/s)",
    "kgf": "300 kp",
}


@dataclass(frozen=True)
class FieldRow:
    name: str
    type: str
    unit: str
    default: str
    required: str
    description: str


@dataclass
class TypeTable:
    key: str
    """``$defs`` key."""
    name: str
    anchor: str
    description: str
    rows: list[FieldRow]


@dataclass
class Section:
    key: str
    anchor: str
    row: FieldRow
    plugin: dict[str, Any] | None
    tables: list[TypeTable]


class _SchemaDoc:
    """Renders the mission schema: field tables with resolved ``$ref`` links."""

    def __init__(self, schema: dict[str, Any]) -> None:
        self.schema = schema
        self.defs: dict[str, Any] = schema.get("$defs", {})
        self.names = self._display_names()

    def _display_names(self) -> dict[str, str]:
        """``$defs`` key → readable name (generic models: ``PerUav[km]``)."""
        out: dict[str, str] = {}
        for key, node in self.defs.items():
            title = str(node.get("title", key))
            name = key
            if "[" in title:
                base = title.split("[", 1)[0]
                units = _units(node, descend_refs=False)
                name = f"{base}[{', '.join(units)}]" if units else base
            out[key] = name
        taken: dict[str, int] = {}
        for key in self.defs:  # disambiguate collisions deterministically
            n = out[key]
            taken[n] = taken.get(n, 0) + 1
            if taken[n] > 1:
                out[key] = f"{n} ({taken[n]})"
        return out

    def anchor(self, key: str) -> str:
        return "type-" + _slug(self.names[key])

    @staticmethod
    def ref_key(node: dict[str, Any]) -> str:
        return str(node["$ref"]).rsplit("/", 1)[-1]

    # --- types ---
    def type_of(self, node: dict[str, Any]) -> str:
        if "$ref" in node:
            key = self.ref_key(node)
            return f"[{self.names.get(key, key)}](#{self.anchor(key)})"
        if _is_quantity(node):
            return "number"
        if "anyOf" in node:
            parts = [self.type_of(n) for n in node["anyOf"] if n.get("type") != "null"]
            return " or ".join(dict.fromkeys(parts)) or "null"
        if "const" in node:
            return code(_value(node["const"]))
        if "enum" in node:
            return "one of " + " \\| ".join(code(_value(v)) for v in node["enum"])
        kind = node.get("type")
        if kind == "array":
            if "prefixItems" in node:
                return "[" + ", ".join(self.type_of(n) for n in node["prefixItems"]) + "]"
            if "items" in node:
                return f"list of {self.type_of(node['items'])}"
            return "list"
        if kind == "object" or "additionalProperties" in node or "patternProperties" in node:
            values = node.get("patternProperties") or {}
            value = (
                next(iter(values.values()), None) if values else node.get("additionalProperties")
            )
            if isinstance(value, dict):
                keys = "identifier" if IDENTIFIER_PATTERN in values else "string"
                return f"map of {keys} → {self.type_of(value)}"
            return "object"
        if kind == "string" and node.get("pattern") == IDENTIFIER_PATTERN:
            return "identifier"
        return str(kind) if kind else "any"

    def type_cell(self, node: dict[str, Any]) -> str:
        limits = _constraints(node)
        return self.type_of(node) + (f" ({', '.join(limits)})" if limits else "")

    def default_cell(self, node: dict[str, Any], required: bool) -> str:
        if required:
            return "—"
        if "default" in node:
            return "—" if node["default"] is None else code(_value(node["default"]))
        target = node
        if "$ref" in node:
            target = self.defs.get(self.ref_key(node), {})
        if target.get("type") == "array":
            return code("[]")
        if "$ref" in node:
            return "its fields' defaults"
        if target.get("type") == "object":
            return code("{}")
        return "—"

    def row(self, name: str, node: dict[str, Any], required: bool) -> FieldRow:
        units = _units(node, descend_refs=False)
        unit = "; ".join(_unit_cell(u) for u in units)
        return FieldRow(
            code(name),
            self.type_cell(node),
            md(unit) if unit else "—",
            self.default_cell(node, required),
            "yes" if required else "no",
            md(node.get("description", "")) or "—",
        )

    def table(self, key: str) -> TypeTable:
        node = self.defs[key]
        required = set(node.get("required", []))
        rows = [self.row(n, f, n in required) for n, f in node.get("properties", {}).items()]
        return TypeTable(
            key, self.names[key], self.anchor(key), md(node.get("description", "")), rows
        )

    # --- references ---
    def refs(self, node: Any) -> Iterator[str]:
        """``$defs`` keys referenced in ``node`` (without following them), in document order."""
        if isinstance(node, dict):
            if "$ref" in node:
                yield self.ref_key(node)
            for k, v in node.items():
                if k != "$ref":
                    yield from self.refs(v)
        elif isinstance(node, list):
            for v in node:
                yield from self.refs(v)


def _unit_cell(unit: str) -> str:
    example = UNIT_EXAMPLES.get(unit, f"1 {unit}")
    return f'{UNIT_NAMES.get(unit, unit)} (number or string with unit, e.g. "{example}")'


def _is_quantity(node: dict[str, Any]) -> bool:
    return "x-unit" in node and "anyOf" in node


def _units(node: Any, descend_refs: bool) -> list[str]:
    out: list[str] = []

    def walk(n: Any) -> None:
        if isinstance(n, dict):
            if "x-unit" in n and n["x-unit"] not in out:
                out.append(str(n["x-unit"]))
            for k, v in n.items():
                if k != "$ref" or descend_refs:
                    walk(v)
        elif isinstance(n, list):
            for v in n:
                walk(v)

    walk(node)
    return out


_LIMITS = (
    ("minimum", "≥ {}"),
    ("ge", "≥ {}"),
    ("exclusiveMinimum", "> {}"),
    ("gt", "> {}"),
    ("maximum", "≤ {}"),
    ("le", "≤ {}"),
    ("exclusiveMaximum", "< {}"),
    ("lt", "< {}"),
)


def _constraints(node: dict[str, Any]) -> list[str]:
    """Readable limits of a field (numbers, list lengths, string lengths), from it and its union."""
    out: list[str] = []
    for n in [node, *(b for b in node.get("anyOf", []) if isinstance(b, dict))]:
        for key, fmt in _LIMITS:
            if key in n:
                out.append(fmt.format(_value(n[key])))
        fixed = "prefixItems" in n
        if "minItems" in n and not fixed:
            count = n["minItems"]
            out.append(f"at least {count} item{'s' if count != 1 else ''}")
        if "maxItems" in n and not fixed:
            out.append(f"at most {n['maxItems']} items")
        if n.get("pattern") == IDENTIFIER_PATTERN:
            continue  # explained with the type `identifier`
        if "pattern" in n and not _is_quantity(node):
            out.append(f"matches {code(n['pattern'])}")
        if "minLength" in n and n["minLength"] > 0:
            out.append(f"at least {n['minLength']} characters")
        if "maxLength" in n:
            out.append(f"at most {n['maxLength']} characters")
    return list(dict.fromkeys(out))


def _value(v: Any) -> str:
    """A default or constant as it would be written in YAML."""
    if isinstance(v, str):
        return v
    return json.dumps(v, ensure_ascii=False)


def reference_sections(
    schema: dict[str, Any], registry: Registry
) -> tuple[list[FieldRow], list[Section], list[TypeTable]]:
    """Overview rows, one section per top-level key, and the remaining (nested) types."""
    doc = _SchemaDoc(schema)
    required = set(schema.get("required", []))
    props: dict[str, Any] = schema.get("properties", {})
    plugin_names = {p.name for p in registry if p.name != "core"}
    order = [k for k in props if k not in plugin_names] + [k for k in props if k in plugin_names]

    rendered: set[str] = set()
    sections: list[Section] = []
    overview: list[FieldRow] = []
    for key in order:
        node = props[key]
        row = doc.row(key, node, key in required)
        anchor = f"section-{_slug(key)}"
        overview.append(
            FieldRow(
                f"[{code(key)}](#{anchor})",
                row.type,
                row.unit,
                row.default,
                row.required,
                row.description,
            )
        )
        tables: list[TypeTable] = []
        for ref in dict.fromkeys(_direct_refs(doc, node)):
            if ref not in rendered and ref in doc.defs:
                rendered.add(ref)
                tables.append(doc.table(ref))
        plugin: dict[str, Any] | None = None
        if key in plugin_names:
            p = registry[key]
            plugin = {
                "name": p.name,
                "default_active": p.default_active,
                "requires": list(p.requires),
                "empty_ok": _defaults_ok(p),
            }
        sections.append(Section(key, anchor, row, plugin, tables))

    # nested types: breadth-first from the sections, in order of first reference
    queue = [ref for s in sections for t in s.tables for ref in doc.refs(doc.defs[t.key])]
    types: list[TypeTable] = []
    while queue:
        ref = queue.pop(0)
        if ref in rendered or ref not in doc.defs:
            continue
        rendered.add(ref)
        types.append(doc.table(ref))
        queue.extend(doc.refs(doc.defs[ref]))
    for ref in sorted(set(doc.defs) - rendered):  # unreferenced definitions, for completeness
        types.append(doc.table(ref))
    return overview, sections, types


def _direct_refs(doc: _SchemaDoc, node: dict[str, Any]) -> list[str]:
    """Object types a top-level key holds directly: itself, a list of them, or a map of them."""
    if "$ref" in node:
        return [doc.ref_key(node)]
    out: list[str] = []
    for branch in node.get("anyOf", []):
        out += _direct_refs(doc, branch)
    if isinstance(node.get("items"), dict):
        out += _direct_refs(doc, node["items"])
    for value in (node.get("patternProperties") or {}).values():
        out += _direct_refs(doc, value)
    if isinstance(node.get("additionalProperties"), dict):
        out += _direct_refs(doc, node["additionalProperties"])
    return out


def _reference_page(registry: Registry, env: jinja2.Environment) -> str:
    from uavdsl.mission.units import MODEL_UNITS
    from uavdsl.schema import mission_schema

    schema = mission_schema(registry)
    overview, sections, types = reference_sections(schema, registry)
    units = [
        (UNIT_NAMES.get(u, u), dim, UNIT_EXAMPLES.get(u, "")) for u, dim in MODEL_UNITS.items()
    ]
    return env.get_template("mission-reference.md.j2").render(
        title=schema.get("title", "mission"),
        description=md(schema.get("description", "")),
        overview=overview,
        sections=sections,
        types=types,
        units=units,
    )


# --- entry point -------------------------------------------------------------------------------


def environment() -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.PackageLoader("uavdsl", "templates"),
        autoescape=False,  # Markdown, escaped by the `md` filter where needed
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        undefined=jinja2.StrictUndefined,
    )
    env.filters["md"] = md
    env.filters["code"] = code
    return env


def render_pages(registry: Registry | None = None) -> dict[str, str]:
    """Page file name (relative to ``docs/``) → Markdown text."""
    registry = registry or discover()
    env = environment()
    pages = {
        "equations.md": _equations_page(registry, env),
        "mission-reference.md": _reference_page(registry, env),
    }
    return {name: _tidy(text) for name, text in pages.items()}


def _tidy(text: str) -> str:
    """No trailing spaces, at most one blank line in a row, exactly one final newline."""
    lines = [line.rstrip() for line in text.splitlines()]
    out: list[str] = []
    for line in lines:
        if line or (out and out[-1]):
            out.append(line)
    return "\n".join(out).strip("\n") + "\n"
