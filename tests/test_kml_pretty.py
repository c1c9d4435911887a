"""KML is written pretty-printed (issue 19): the ``export`` extra brings lxml, without which
fastkml warns and writes the whole document on one line."""

from __future__ import annotations

import tomllib
import warnings
from pathlib import Path

import pytest

from uavdsl.exports.kml import kml_text
from uavdsl.exports.plan import geo_plan
from uavdsl.loading.loader import load_mission_text
from uavdsl.pipeline import settings_for, solve_loaded

ROOT = Path(__file__).resolve().parents[1]

MISSION = """\
name: pretty
origin: {lat: 46.95, lon: 7.45, alt: 510 m}
time: {steps: 6, dt: 6 min, fine_steps: 0}
uavs:
  - {id: A, type: rq-5a-hunter, start: {lat: 46.95, lon: 7.45}}
waypoints:
  - {id: north, position: {lat: 47.0, lon: 7.45}, window: [0.1, 0.4]}
solver: {options: {mip_max_nodes: 0}}
"""


def test_the_export_extra_brings_lxml() -> None:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    export = project["project"]["optional-dependencies"]["export"]
    assert any(dep.split(">")[0].split("=")[0].strip() == "lxml" for dep in export), export


def test_kml_is_written_on_indented_lines_without_a_warning() -> None:
    pytest.importorskip("lxml")  # the export extra's, installed by `make test`
    loaded = load_mission_text(MISSION)
    solved = solve_loaded(loaded, settings_for(loaded, time_limit=None))
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # fastkml's "lxml missing" would raise here
        text = kml_text(geo_plan(solved.solution))
    lines = text.splitlines()
    assert len(lines) > 20
    assert any(line.startswith("  <") for line in lines)  # nested elements indented
    assert max(len(line) for line in lines) < 2000
