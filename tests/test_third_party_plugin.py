"""A third-party plugin, end to end, without installing it and without touching uavdsl.

The example package ``docs/examples/uavdsl-airtime-cap`` is made visible the way ``pip install``
would: a ``*.dist-info`` folder with ``METADATA`` and ``entry_points.txt`` on ``sys.path`` (here
in ``tmp_path``) plus the package itself on ``sys.path``. From then on uavdsl finds the plugin
through the ``uavdsl.plugins`` entry-point group only: discovery, mission schema, loading and
checks, model building, solving and the ``uavdsl plugins`` command. No network is needed.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from uavdsl.assembly.builder import build_model
from uavdsl.contract.plugin import Plugin
from uavdsl.contract.registry import Registry, discover
from uavdsl.derive import derived_parameters
from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.loaded import LoadedMission
from uavdsl.mission.problems import MissionError, format_path
from uavdsl.pipeline import Solved, solve_loaded
from uavdsl.schema import mission_schema

EXAMPLE = Path(__file__).resolve().parents[1] / "docs" / "examples" / "uavdsl-airtime-cap"
ENTRY_POINT = "uavdsl_airtime_cap:AirtimeCapPlugin"
LABEL = "extension (not in the paper)"

# One Heron TP on the ground at [20, 20, 0] and three waypoints east of it at 25, 45 and 80 km
# (10 km sensor radius, so 15, 35 and 70 km to fly). Seeing all three and getting back home takes
# 8 coarse steps = 0.8 h airborne; within 0.4 h only the two nearer ones can be reached.
MISSION = """\
name: airtime-cap-test
time: {steps: 10, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [200, 200, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}
waypoints:
  - {id: near, position: [45, 20, 1], window: [0.1, 0.9]}
  - {id: mid, position: [65, 20, 1], window: [0.1, 0.9]}
  - {id: far, position: [100, 20, 1], window: [0.1, 0.9]}
"""
CAP = 0.4


def fake_distribution(root: Path) -> Path:
    """Write the metadata ``pip install uavdsl-airtime-cap`` would leave in site-packages."""
    info = root / "uavdsl_airtime_cap-0.1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(
        "Metadata-Version: 2.1\nName: uavdsl-airtime-cap\nVersion: 0.1.0\n", encoding="utf-8"
    )
    (info / "entry_points.txt").write_text(
        f"[uavdsl.plugins]\nairtime_cap = {ENTRY_POINT}\n", encoding="utf-8"
    )
    return info


@pytest.fixture
def site(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """``tmp_path`` as a site directory holding the fake distribution; the example importable."""
    fake_distribution(tmp_path)
    monkeypatch.syspath_prepend(str(EXAMPLE))
    monkeypatch.syspath_prepend(str(tmp_path))
    importlib.invalidate_caches()
    return tmp_path


@pytest.fixture
def registry(site: Path) -> Registry:
    """A fresh registry: ``mission_model`` is cached per Registry object."""
    return discover()


def load(registry: Registry, extra: str = "") -> LoadedMission:
    return load_mission_text(MISSION + extra, registry=registry)


def solve(registry: Registry, extra: str = "") -> Solved:
    solved = solve_loaded(load(registry, extra))
    assert solved.solution.status == "optimal"
    return solved


def test_without_the_distribution_the_plugin_is_unknown() -> None:
    """Guards the other tests: the plugin must come from the fake entry point, not elsewhere."""
    if any(
        ep.value == ENTRY_POINT for ep in importlib.metadata.entry_points(group="uavdsl.plugins")
    ):
        pytest.skip("uavdsl-airtime-cap is installed in this environment")
    reg = discover()
    assert "airtime_cap" not in reg
    with pytest.raises(MissionError) as exc:
        load(reg, f"airtime_cap: {{max_hours: {CAP}}}\n")
    assert [format_path(p.path) for p in exc.value.problems] == ["airtime_cap"]


def test_discovered_through_the_entry_point(registry: Registry) -> None:
    assert "airtime_cap" in registry.names()
    assert registry.origins["airtime_cap"] == f"entry point {ENTRY_POINT}"
    plugin = registry["airtime_cap"]
    assert type(plugin).__module__ == "uavdsl_airtime_cap"
    assert Path(sys.modules["uavdsl_airtime_cap"].__file__ or "").is_relative_to(EXAMPLE)
    assert [m.name for m in plugin.families] == ["cap"]
    assert plugin.equations == [LABEL]
    assert plugin.families[0].doc.startswith("Δt · Σ_k b_u(k) ≤ max_hours_u")
    assert not plugin.default_active


def test_mission_schema_has_the_section(registry: Registry) -> None:
    schema = mission_schema(registry)
    section = schema["properties"]["airtime_cap"]
    assert section["description"].startswith("Plugin `airtime_cap`:")
    config = schema["definitions"]["AirtimeCapConfig"]
    assert config["required"] == ["max_hours"]
    assert config["additionalProperties"] is False
    assert config["properties"]["max_hours"]["description"].startswith("Most hours a UAV")
    assert {"$ref": "#/definitions/CapTable"} in config["properties"]["max_hours"]["anyOf"]
    assert set(schema["definitions"]["CapTable"]["properties"]) == {"default", "types", "uavs"}


def test_the_cap_costs_a_waypoint(registry: Registry) -> None:
    free = solve(registry)
    capped = solve(registry, f"airtime_cap: {{max_hours: {CAP}}}\n")
    dt = free.solution.time_grid.dt

    (u_free,) = free.solution.uavs
    assert [v.waypoint for v in u_free.visits] == ["near", "mid", "far"]
    assert sum(u_free.airborne) * dt > CAP + 1e-9  # the cap would bind: the test means something
    assert "airtime_cap" not in free.built.mission.active

    (u_cap,) = capped.solution.uavs
    assert len(u_cap.visits) < len(u_free.visits)
    # 0.4 h do suffice for two: airborne on k = 1..4 and `mid` seen at 0.3 h is a flight that
    # `uavdsl verify` accepts. Fewer visits here means some row cuts off feasible flights.
    assert sorted(v.waypoint for v in u_cap.visits) == ["mid", "near"]
    assert sum(u_cap.airborne) * dt <= CAP + 1e-9
    assert u_cap.series["airtime_cap.airborne_hours"][-1] == pytest.approx(sum(u_cap.airborne) * dt)

    rec = next(r for r in capped.built.records if r.full_name == "airtime_cap.cap")
    assert rec.components == ["cap"] and rec.replaced_by is None
    cap = capped.built.model.airtime_cap.cap
    assert list(cap) == ["UAV-1"]
    assert cap.doc.startswith(LABEL)


def test_derived_and_per_uav_table(registry: Registry) -> None:
    mission = load(
        registry, "airtime_cap: {max_hours: {default: 0.7, types: {heron-tp: 24 min}}}\n"
    )
    derived = derived_parameters(mission)["UAV-1"]["airtime_cap"]
    assert derived == {"max_hours": pytest.approx(0.4), "max_airborne_steps": 4}


def test_a_cap_that_cannot_bind_builds_no_row(registry: Registry) -> None:
    # 9 flyable coarse steps (the first and last are on the ground): 0.9 h cannot be exceeded.
    built = build_model(load(registry, "airtime_cap: {max_hours: 0.9}\n"))
    assert len(built.model.airtime_cap.cap) == 0
    built = build_model(load(registry, "airtime_cap: {max_hours: 0.8}\n"))
    assert len(built.model.airtime_cap.cap) == 1


def test_check_names_the_unknown_uav(registry: Registry) -> None:
    with pytest.raises(MissionError) as exc:
        load(registry, "airtime_cap:\n  max_hours: {uavs: {NOPE: 1}}\n")
    (problem,) = exc.value.problems
    assert format_path(problem.path) == "airtime_cap.max_hours.uavs.NOPE"
    assert "no UAV id 'NOPE'" in problem.message
    assert problem.line == MISSION.count("\n") + 2  # placed on the YAML line of the key
    assert "airtime_cap.max_hours.uavs.NOPE" in str(exc.value)


def test_check_unknown_type_and_negative_cap(registry: Registry) -> None:
    with pytest.raises(MissionError) as exc:
        load(registry, "airtime_cap:\n  max_hours: {types: {rq-5a-hunter: 1}}\n")
    assert [format_path(p.path) for p in exc.value.problems] == [
        "airtime_cap.max_hours.types.rq-5a-hunter"
    ]
    with pytest.raises(MissionError) as exc:
        load(registry, "airtime_cap: {max_hours: -1}\n")
    assert any(">= 0" in p.message for p in exc.value.problems)


def test_a_cap_shorter_than_one_step_warns(registry: Registry) -> None:
    mission = load(registry, "airtime_cap: {max_hours: 3 min}\n")
    (warn,) = mission.warnings
    assert format_path(warn.path) == "uavs[0]"
    assert "shorter than one time step" in warn.message
    assert mission.config("airtime_cap").max_hours == pytest.approx(0.05)


class NeedsAirtimeCap(Plugin):
    """A plugin that builds on ``airtime_cap`` and so activates it without a section."""

    name = "needs_airtime_cap"
    requires = ("airtime_cap",)
    default_active = True


def test_activated_without_a_section_caps_nobody(site: Path) -> None:
    reg = discover(extra=[NeedsAirtimeCap])
    mission = load(reg)
    assert mission.active == ("core", "airtime_cap", "needs_airtime_cap", "operating_range")
    assert mission.config("airtime_cap").max_hours.references() == []
    built = build_model(mission)
    assert len(built.model.airtime_cap.cap) == 0


def test_cli_lists_the_plugin(site: Path) -> None:
    """In a process of its own (the entry points of the fake distribution), into a pipe: the
    plugin's block in plain text, and with ``--json`` its distribution and version."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(
        [str(site), str(EXAMPLE), *filter(None, [env.get("PYTHONPATH")])]
    )
    env.pop("COLUMNS", None)

    def plugins(*args: str) -> str:
        proc = subprocess.run(
            [sys.executable, "-m", "uavdsl.cli", "plugins", *args],
            env=env,
            capture_output=True,
            text=True,
            timeout=120,
            check=False,
        )
        assert proc.returncode == 0, proc.stderr
        return proc.stdout

    text = plugins()
    assert all(len(line) <= 80 for line in text.splitlines())  # COLUMNS unset: 80
    (block,) = [b for b in text.split("\n\n") if b.startswith("airtime_cap\n")]
    assert "extension" in block  # its equation label
    assert f"origin        {ENTRY_POINT}" in block  # the entry point, whole
    (entry,) = [p for p in json.loads(plugins("--json")) if p["name"] == "airtime_cap"]
    assert entry["distribution"] == "uavdsl-airtime-cap"
    assert entry["version"] == "0.1.0"
    assert entry["origin"] == f"entry point {ENTRY_POINT}"
    assert entry["section"] == "airtime_cap"
    assert [f["name"] for f in entry["families"]] == ["airtime_cap.cap"]
