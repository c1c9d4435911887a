"""The ``size`` hook: every active plugin estimates its own share of the model, and the size guard
(``solver.max_model``) sums the shares — a third-party plugin's rows count like the built-in
ones', and the engine (``uavdsl.loading.size``) names no plugin."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pytest

from uavdsl.contract.plugin import HOOKS, PluginError, call
from uavdsl.contract.registry import Registry, discover
from uavdsl.loading.loader import load_mission, load_mission_text
from uavdsl.loading.size import estimate_size, size_problems
from uavdsl.mission.problems import MissionError
from uavdsl.plugin import LoadedMission, ModelSize, Plugin, Section

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests" / "data"

TINY = """\
name: size-hook
time: {steps: 4, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [100, 100, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}
waypoints:
  - {id: mast, position: [40, 30, 0], window: [0.1, 0.3]}
solver:
  max_model: {rows: 5000}
"""


class BigRowsConfig(Section):
    """Rows per UAV and fine point of the third-party feature."""

    per_point: int = 1000


class BigRowsPlugin(Plugin):
    """A third-party plugin whose families would be large: it says so in its ``size`` hook."""

    name = "big_rows"
    Config = BigRowsConfig
    summary = "many rows (a test of the size hook)"

    def size(self, mission: LoadedMission, cfg: BigRowsConfig) -> ModelSize:
        out = ModelSize()
        points = mission.grid.n_fine + 1
        out.add(rows=cfg.per_point * points * len(mission.uavs), per_row=3, binaries=points)
        return out


class WrongSizePlugin(Plugin):
    name = "wrong_size"
    summary = "a size hook returning the wrong type"

    def size(self, mission: LoadedMission, cfg: Any) -> Any:
        return {"rows": 1}


@pytest.fixture(scope="module")
def registry() -> Registry:
    return discover(extra=[BigRowsPlugin, WrongSizePlugin])


def test_the_hook_is_part_of_the_contract() -> None:
    spec = HOOKS["size"]
    assert spec.params == ("mission", "cfg")
    assert spec.annotation is ModelSize
    assert Plugin().size(load_mission_text(TINY), None) == ModelSize()  # 0 by default


def test_model_size_adds_up() -> None:
    a = ModelSize()
    a.add(rows=10, per_row=2.5, columns=3, binaries=4)
    assert a == ModelSize(rows=10, columns=7, binaries=4, nonzeros=25)
    assert a + ModelSize(1, 2, 3, 4) == ModelSize(11, 9, 7, 29)


def test_a_third_party_plugin_counts_for_the_guard(registry: Registry) -> None:
    plain = load_mission_text(TINY, registry=registry)  # the core alone fits in 5000 rows
    assert "big_rows" not in plain.plugins
    base = estimate_size(plain, plain.plugins)
    assert base.rows < 5000
    assert size_problems(plain, plain.plugins) == []

    text = TINY + "big_rows: {per_point: 1000}\n"
    with pytest.raises(MissionError) as exc:
        load_mission_text(text, registry=registry)
    (problem,) = [p for p in exc.value.problems if p.is_error]
    assert problem.path == ("solver", "max_model")
    assert "more than the limit of rows 5e+03" in problem.message

    # the same mission without the guard: the plugin's rows are in the estimate, exactly
    unguarded = load_mission_text(
        text.replace("max_model: {rows: 5000}", "max_model: {rows: null}"), registry=registry
    )
    assert "big_rows" in unguarded.plugins
    est = estimate_size(unguarded, unguarded.plugins)
    points = unguarded.grid.n_fine + 1
    assert est.rows == base.rows + 1000 * points
    assert est.nonzeros == base.nonzeros + 3 * 1000 * points
    assert (est.columns, est.binaries) == (base.columns + points, base.binaries + points)
    assert size_problems(unguarded, unguarded.plugins) == []  # null switched the limit off


def test_a_wrong_size_is_named(registry: Registry) -> None:
    mission = load_mission_text(TINY.replace("rows: 5000", "rows: null"), registry=registry)
    with pytest.raises(PluginError, match=r"'wrong_size': hook size must return ModelSize"):
        call(WrongSizePlugin(), "size", mission, None)


#: (rows, columns, binaries, nonzeros) the estimate gave before it was split into the hooks,
#: plus the final approach's rows of each landing UAV, one per polygon edge (issue 19:
#: ``core.glide_slope``).
BEFORE_HOOKS = {
    DATA / "all-plugins.yaml": (6755, 915, 465, 28332),
    DATA / "cli" / "tiny.yaml": (465, 186, 90, 3395),
    ROOT / "missions" / "quickstart.yaml": (2819, 816, 424, 18028),
    ROOT / "missions" / "altitude-range-small.yaml": (7210, 994, 560, 31823),
    ROOT / "missions" / "two-types-airspace.yaml": (7447, 1515, 883, 37286),
}


@pytest.mark.parametrize("path", list(BEFORE_HOOKS), ids=lambda p: p.name)
def test_the_estimate_is_the_sum_of_the_hooks(path: Path) -> None:
    mission = load_mission(path)
    shares = {p.name: p.size(mission, mission.configs[p.name]) for p in mission.plugins}
    total = sum(shares.values(), ModelSize())
    est = estimate_size(mission, mission.plugins)
    assert (est.rows, est.columns, est.binaries, est.nonzeros) == tuple(
        math.ceil(x) for x in (total.rows, total.columns, total.binaries, total.nonzeros)
    )
    assert (est.rows, est.columns, est.binaries, est.nonzeros) == BEFORE_HOOKS[path]
    assert shares["core"].rows > 0 and shares["core"].binaries > 0
    if path.name == "all-plugins.yaml":  # every built-in plugin but rcp: each has rows
        assert set(shares) == {
            "core",
            "operating_range",
            "airspaces",
            "flight_dynamics",
            "mass_dynamics",
            "wind",
            "collision",
        }
        assert all(share.rows > 0 and share.nonzeros > 0 for share in shares.values()), shares
