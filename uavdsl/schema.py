"""JSON Schemas of the mission language and of ``solution.json``, generated from the models.

The mission schema is the core's sections plus the section of every registered plugin, so an
editor with the yaml-language-server modeline knows third-party sections too.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from uavdsl.contract.registry import Registry, discover
from uavdsl.loading.schema_model import mission_model
from uavdsl.results.solution import Solution

#: JSON Schema draft-07: what yaml-language-server (VS Code, Neovim, ...) reads today.
DRAFT = "http://json-schema.org/draft-07/schema#"
#: Base of every schema's ``$id``; editors resolve references against it.
SCHEMA_BASE = "https://uavdsl.org/schemas/v1"


_KEYWORDS = {"gt": "exclusiveMinimum", "ge": "minimum", "lt": "exclusiveMaximum", "le": "maximum"}


def _standard(node: Any) -> Any:
    """Unit-aware quantities carry pydantic's ``gt``/``ge`` bounds; put them into standard
    JSON-Schema keywords on the number branch, so editors enforce them too."""
    if isinstance(node, list):
        return [_standard(n) for n in node]
    if not isinstance(node, dict):
        return node
    node = {k: _standard(v) for k, v in node.items()}
    bounds = {_KEYWORDS[k]: node.pop(k) for k in list(node) if k in _KEYWORDS}
    if bounds and "anyOf" in node and "x-unit" in node:
        node["anyOf"] = [{**b, **bounds} if b.get("type") == "number" else b for b in node["anyOf"]]
    elif bounds:
        node.update(bounds)
    return node


def _draft07(node: Any) -> Any:
    """Pydantic writes draft 2020-12: ``$defs`` become ``definitions`` and a tuple's
    ``prefixItems`` the array form of ``items``, so draft-07 readers see the same rules."""
    if isinstance(node, list):
        return [_draft07(n) for n in node]
    if not isinstance(node, dict):
        return node
    out: dict[str, Any] = {}
    for key, value in node.items():
        if key == "$defs":
            out["definitions"] = _draft07(value)
        elif key == "$ref" and isinstance(value, str):
            out["$ref"] = value.replace("#/$defs/", "#/definitions/")
        elif key == "prefixItems":
            out["items"] = _draft07(value)
            out["additionalItems"] = False
        else:
            out[key] = _draft07(value)
    return out


def _document(schema: dict[str, Any], name: str, title: str) -> dict[str, Any]:
    return {
        "$schema": DRAFT,
        "$id": f"{SCHEMA_BASE}/{name}",
        "title": title,
        **{k: v for k, v in _draft07(schema).items() if k != "title"},
    }


def mission_schema(registry: Registry | None = None) -> dict[str, Any]:
    schema = _standard(mission_model(registry or discover()).model_json_schema())
    return _document(schema, "mission.schema.json", "uavdsl mission")


def solution_schema() -> dict[str, Any]:
    return _document(Solution.model_json_schema(), "solution.schema.json", "uavdsl solution")


def bench_schema() -> dict[str, Any]:
    from uavdsl.bench.spec import BenchSpec

    schema = _standard(BenchSpec.model_json_schema())
    return _document(schema, "bench.schema.json", "uavdsl bench spec")


def schema_texts(registry: Registry | None = None) -> dict[str, str]:
    """File name → text, deterministic (sorted keys), for writing and for staleness tests."""
    return {
        "mission.schema.json": json.dumps(
            mission_schema(registry), indent=2, sort_keys=True, ensure_ascii=False
        )
        + "\n",
        "solution.schema.json": json.dumps(
            solution_schema(), indent=2, sort_keys=True, ensure_ascii=False
        )
        + "\n",
        "bench.schema.json": json.dumps(
            bench_schema(), indent=2, sort_keys=True, ensure_ascii=False
        )
        + "\n",
    }


def write_schemas(
    folder: Path, registry: Registry | None = None, force: bool = False
) -> list[tuple[Path, bool]]:
    """Write the schemas into ``folder`` (:func:`uavdsl.results.files.write_generated`)."""
    from uavdsl.results.files import write_generated

    texts = {folder / name: text for name, text in schema_texts(registry).items()}
    return write_generated(texts, force)
