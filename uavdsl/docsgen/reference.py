"""The mission-language reference ``docs/mission-reference.md``, rendered from the JSON Schema
of the mission (:func:`uavdsl.schema.mission_schema`): an overview of the top-level keys, one
section per key (core keys first, then the plugins' sections) and one table per nested type,
with ``$ref`` resolved into links."""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import jinja2

from uavdsl.contract.plugin import CORE, Plugin
from uavdsl.contract.registry import Registry
from uavdsl.docsgen.markdown import code, md, slug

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
        self.defs: dict[str, Any] = schema.get("definitions", schema.get("$defs", {}))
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
        return "type-" + slug(self.names[key])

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
            if _tuple_items(node) is not None:
                return "[" + ", ".join(self.type_of(n) for n in _tuple_items(node) or []) + "]"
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
        fixed = _tuple_items(n) is not None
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
    plugin_names = {p.name for p in registry if p.name != CORE}
    order = [k for k in props if k not in plugin_names] + [k for k in props if k in plugin_names]

    rendered: set[str] = set()
    sections: list[Section] = []
    overview: list[FieldRow] = []
    for key in order:
        node = props[key]
        row = doc.row(key, node, key in required)
        anchor = f"section-{slug(key)}"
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


def reference_page(registry: Registry, env: jinja2.Environment) -> str:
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


def _defaults_ok(plugin: Plugin) -> bool:
    """Whether the plugin's section may be empty (``{}``)."""
    if plugin.Config is None:
        return False
    try:
        plugin.Config.model_validate({})
    except Exception:
        return False
    return True


def _tuple_items(node: dict[str, Any]) -> list[Any] | None:
    """A tuple's item schemas: draft-07 ``items: [...]`` or 2020-12 ``prefixItems``."""
    items = node.get("prefixItems", node.get("items"))
    return items if isinstance(items, list) else None
