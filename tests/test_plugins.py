"""The plugin system: registry, activation, replacement of core families, slots, --disable."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pyomo.environ as pyo
import pytest

from uavdsl.assembly.builder import build_model
from uavdsl.assembly.stats import family_stats
from uavdsl.contract.build import BuildContext
from uavdsl.contract.plugin import Plugin, family, objective_term
from uavdsl.contract.registry import PluginError, discover
from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.base import Section
from uavdsl.mission.problems import MissionError
from uavdsl.pipeline import solve_loaded
from uavdsl.testing import Invoke, variant

#: One Heron TP and one waypoint, 8 coarse steps of one fine step each.
HERON = Path(__file__).parent / "missions" / "one-heron.yaml"
MISSION = variant(HERON, replace={"steps: 10": "steps: 8"})


class NoFuelConfig(Section):
    """Fuel stays constant (test plugin)."""

    level: float = 1.0


class NoFuel(Plugin):
    """Replaces the core fuel balance by 'fuel never changes' and drops the fuel objective."""

    name = "nofuel"
    Config = NoFuelConfig

    @family("constant fuel", replaces=("core.fuel_balance", "core.objective.fuel"))
    def constant(self, ctx: BuildContext, m: Any, cfg: NoFuelConfig) -> None:
        """g(t+1) = g(t)."""
        core = ctx.block("core")
        m.constant = pyo.Constraint(
            [(u, t) for u in ctx.uavs for t in ctx.grid.T_f_minus],
            rule=lambda _m, u, t: core.fuel[u, t + 1] == core.fuel[u, t],
            doc="test: constant fuel",
        )


class AlsoFuel(Plugin):
    name = "alsofuel"
    Config = NoFuelConfig

    @family("something else", replaces="core.fuel_balance")
    def other(self, ctx: BuildContext, m: Any, cfg: NoFuelConfig) -> None:
        """Builds nothing."""


class BuildsOnNoFuel(Plugin):
    name = "onnofuel"
    Config = NoFuelConfig
    requires = ("nofuel",)

    @family("the dependent's version", replaces="core.fuel_balance")
    def mine(self, ctx: BuildContext, m: Any, cfg: NoFuelConfig) -> None:
        """Builds nothing."""


class SlowDown(Plugin):
    """Uses the speed-cap slot and adds an objective term."""

    name = "slowdown"
    Config = NoFuelConfig

    def contribute(self, ctx: BuildContext, block: Any, cfg: NoFuelConfig) -> None:
        core = ctx.block("core")
        bounds = {(u, t): 150.0 * core.b[u, ctx.grid.coarse(t)] for u, t in core.speed}
        ctx.slots.add_speed_cap(self.name, "cap", "test", bounds)

    @objective_term("test")
    def bonus(self, ctx: BuildContext, m: Any, cfg: NoFuelConfig) -> Any:
        """A constant bonus."""
        return 0.5


def registry(*extra: type[Plugin]) -> Any:
    return discover(extra=extra)


def test_builtin_plugins_register_through_entry_points() -> None:
    reg = discover()
    assert {"core", "operating_range", "airspaces"} <= set(reg.names())
    assert reg.names()[0] == "core"
    assert reg.origins["core"] == "entry point uavdsl_plugins.core:CorePlugin"


def test_name_collision_is_an_error() -> None:
    class Dup(Plugin):
        name = "airspaces"

    with pytest.raises(PluginError, match="registered twice"):
        registry(Dup)


def test_replaced_family_is_not_built_and_stats_say_who_replaced_it() -> None:
    reg = registry(NoFuel)
    mission = load_mission_text(MISSION + "nofuel: {}\n", registry=reg)
    built = build_model(mission)
    assert not hasattr(built.model.core, "fuel_balance")
    assert hasattr(built.model.nofuel, "constant")
    stats = {f"{f.plugin}.{f.family}": f for f in family_stats(built)}
    assert stats["core.fuel_balance"].replaced_by == "nofuel: constant fuel constant"
    assert stats["core.fuel_balance"].rows == 0
    assert stats["nofuel.constant"].rows == 2 * 8
    assert "core.objective.fuel" not in built.objective_terms
    sol = solve_loaded(mission).solution
    assert sol.status == "optimal"
    assert sol.uavs[0].fuel == pytest.approx([2000.0] * len(sol.uavs[0].t))  # never burns


def test_two_plugins_replacing_one_family_is_an_error_unless_one_requires_the_other() -> None:
    reg = registry(NoFuel, AlsoFuel, BuildsOnNoFuel)
    with pytest.raises(PluginError, match=r"both replace 'core\.fuel_balance'"):  # at load
        load_mission_text(MISSION + "nofuel: {}\nalsofuel: {}\n", registry=reg)
    chained = load_mission_text(MISSION + "onnofuel: {}\n", registry=reg)
    assert chained.active == ("core", "nofuel", "onnofuel", "operating_range")  # required: on
    built = build_model(chained)
    record = next(r for r in built.records if r.full_name == "core.fuel_balance")
    assert record.replaced_by == "onnofuel: the dependent's version mine"


def test_speed_cap_slot_and_objective_term_of_a_plugin() -> None:
    reg = registry(SlowDown)
    mission = load_mission_text(MISSION + "slowdown: {}\n", registry=reg)
    solved = solve_loaded(mission)
    assert hasattr(solved.built.model.slowdown, "cap")
    assert solved.solution.objective_terms["slowdown.objective.bonus"] == 0.5
    tr = solved.solution.uavs[0]
    speeds = [(vx**2 + vy**2) ** 0.5 for vx, vy in zip(tr.vx, tr.vy, strict=True)]
    assert max(speeds) <= 150.0 + 1e-6  # the cap binds (loiter speed is 130)
    assert max(speeds) > 100


def test_disable_turns_a_default_plugin_off_and_core_cannot_be_disabled() -> None:
    mission = load_mission_text(MISSION, disabled=["operating_range"])
    assert mission.active == ("core",)
    built = build_model(mission)
    assert not hasattr(built.model, "operating_range")
    with pytest.raises(MissionError, match="core plugin cannot be disabled"):
        load_mission_text(MISSION, disabled=["core"])
    with pytest.raises(MissionError, match="no plugin of that name"):
        load_mission_text(MISSION, disabled=["nosuch"])


def test_disabling_a_required_plugin_is_an_error() -> None:
    reg = registry(NoFuel, BuildsOnNoFuel)
    with pytest.raises(MissionError, match="requires 'nofuel', which is disabled"):
        load_mission_text(MISSION + "onnofuel: {}\n", registry=reg, disabled=["nofuel"])


def test_cli_plugins_lists_sections_equations_and_dependencies(invoke: Invoke) -> None:
    result = invoke("plugins")
    assert result.exit_code == 0
    for text in ("core", "operating_range", "airspaces", "(2.20)", "(2.15')", "(2.3)"):
        assert text in result.output


def test_cli_build_disable(tmp_path: Path, invoke: Invoke) -> None:
    path = tmp_path / "m.yaml"
    path.write_text(MISSION)
    on = invoke("build", path, "--stats")
    off = invoke("build", path, "--stats", "--disable", "operating_range")
    assert on.exit_code == 0 and off.exit_code == 0
    assert "range_limit" in on.output and "range_limit" not in off.output
