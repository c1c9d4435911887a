"""JSON Schemas of the mission language and of ``solution.json``, generated from the models.

The mission schema is the core's sections plus the section of every registered plugin, so an
editor with the yaml-language-server modeline knows third-party sections too.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from uavdsl.contract.registry import Registry, discover
from uavdsl.mission.loader import mission_model
from uavdsl.results.solution import Solution

DRAFT = "https://json-schema.org/draft/2020-12/schema"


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


def mission_schema(registry: Registry | None = None) -> dict[str, Any]:
    schema = _standard(mission_model(registry or discover()).model_json_schema())
    return {
        "$schema": DRAFT,
        "title": "uavdsl mission",
        **{k: v for k, v in schema.items() if k != "title"},
    }


def solution_schema() -> dict[str, Any]:
    schema = Solution.model_json_schema()
    return {
        "$schema": DRAFT,
        "title": "uavdsl solution",
        **{k: v for k, v in schema.items() if k != "title"},
    }


def bench_schema() -> dict[str, Any]:
    from uavdsl.bench.spec import BenchSpec

    schema = _standard(BenchSpec.model_json_schema())
    return {
        "$schema": DRAFT,
        "title": "uavdsl bench spec",
        **{k: v for k, v in schema.items() if k != "title"},
    }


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


def write_schemas(folder: Path, registry: Registry | None = None) -> list[Path]:
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for name, text in schema_texts(registry).items():
        path = folder / name
        path.write_text(text, encoding="utf-8")
        written.append(path)
    return written
