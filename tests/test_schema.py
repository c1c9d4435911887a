"""The checked-in JSON Schemas are generated, current, and accept every shipped mission."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import pytest

from uavdsl.contract.registry import builtin_registry
from uavdsl.mission.source import read_yaml
from uavdsl.schema import schema_texts

ROOT = Path(__file__).resolve().parents[1]
MISSIONS = sorted((ROOT / "missions").glob("*.yaml"))
MODELINE = "# yaml-language-server: $schema=../schemas/mission.schema.json"


def test_checked_in_schemas_are_current() -> None:
    for name, text in schema_texts(builtin_registry()).items():
        path = ROOT / "schemas" / name
        assert path.read_text(encoding="utf-8") == text, f"{path} is stale: run `uavdsl schema`"


def test_schema_knows_every_builtin_section() -> None:
    schema = json.loads((ROOT / "schemas" / "mission.schema.json").read_text())
    props = schema["properties"]
    for section in (
        "name",
        "time",
        "area",
        "uav_types",
        "uavs",
        "waypoints",
        "objective",
        "solver",
        "linearization",
        "operating_range",
        "airspaces",
    ):
        assert section in props
    assert schema["additionalProperties"] is False


@pytest.mark.parametrize("path", MISSIONS, ids=lambda p: p.name)
def test_every_mission_has_the_modeline_and_passes_the_json_schema(path: Path) -> None:
    assert path.read_text(encoding="utf-8").splitlines()[0] == MODELINE
    schema = json.loads((ROOT / "schemas" / "mission.schema.json").read_text())
    jsonschema.validate(read_yaml(path).data, schema)


def test_json_schema_rejects_what_the_loader_rejects() -> None:
    schema = json.loads((ROOT / "schemas" / "mission.schema.json").read_text())
    data = read_yaml(MISSIONS[0]).data
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({**data, "waypionts": []}, schema)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({**data, "time": {**data["time"], "steps": 0}}, schema)
