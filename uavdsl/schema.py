"""JSON Schemas of the mission language and of ``solution.json``, generated from the models.

The mission schema is the core's sections plus the section of every registered plugin, so an
editor with the yaml-language-server modeline knows third-party sections too.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from uavdsl.build.registry import Registry, discover
from uavdsl.mission.loader import mission_model
from uavdsl.results.solution import Solution

DRAFT = "https://json-schema.org/draft/2020-12/schema"


def mission_schema(registry: Registry | None = None) -> dict[str, Any]:
    schema = mission_model(registry or discover()).model_json_schema()
    return {"$schema": DRAFT, "title": "uavdsl mission", **{k: v for k, v in schema.items() if k != "title"}}


def solution_schema() -> dict[str, Any]:
    schema = Solution.model_json_schema()
    return {"$schema": DRAFT, "title": "uavdsl solution", **{k: v for k, v in schema.items() if k != "title"}}


def schema_texts(registry: Registry | None = None) -> dict[str, str]:
    """File name → text, deterministic (sorted keys), for writing and for staleness tests."""
    return {
        "mission.schema.json": json.dumps(mission_schema(registry), indent=2, sort_keys=True, ensure_ascii=False) + "\n",
        "solution.schema.json": json.dumps(solution_schema(), indent=2, sort_keys=True, ensure_ascii=False) + "\n",
    }


def write_schemas(folder: Path, registry: Registry | None = None) -> list[Path]:
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for name, text in schema_texts(registry).items():
        path = folder / name
        path.write_text(text, encoding="utf-8")
        written.append(path)
    return written
