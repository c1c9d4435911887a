"""The plugin contract is checked when a plugin registers and when its hooks run.

Misspelt hooks, wrong signatures, retired attributes and replacement targets that are no member
names fail registration with a message naming the plugin and the method; a hook returning the
wrong type, and a crash inside a family, name the plugin and the hook or family. A broken
installed plugin makes every command that loads plugins exit 2 (``uavdsl plugins`` included).
"""

from __future__ import annotations

import importlib
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from uavdsl.assembly.builder import build_model
from uavdsl.contract.plugin import Plugin, PluginCrash, PluginError, family
from uavdsl.contract.registry import discover
from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.base import Section
from uavdsl.verify import verify_solution

MISSION = """
name: contract
time: {steps: 3, dt: 0.1, fine_steps: 0}
area: {min: [0, 0, 0], max: [100, 100, 14]}
uavs:
  - {id: U, type: heron-tp, start: [20, 20, 0]}
"""


class Empty(Section):
    """A section without settings (test plugin)."""


def _register(cls: type[Plugin]) -> Any:
    return discover(extra=[cls])


def test_a_misspelt_hook_fails_registration_naming_plugin_and_method() -> None:
    class Typo(Plugin):
        name = "typo"

        def contibute(self, ctx: Any, block: Any, cfg: Any) -> None:
            """Meant to be ``contribute``: would silently never run."""

    with pytest.raises(PluginError, match=r"'typo'.*`contibute` looks like the hook `contribute`"):
        _register(Typo)


def test_helpers_that_do_not_look_like_hooks_are_fine() -> None:
    class Helpers(Plugin):
        name = "helpers"

        def band_sum(self, x: int) -> int:
            return x

        def _contibute(self, ctx: Any) -> None:
            """Private: not a hook."""

    assert "helpers" in _register(Helpers)


@pytest.mark.parametrize(
    ("body", "message"),
    [
        ("def verify(self, vctx):\n        return []", r"hook `verify` must take \(vctx, cfg\)"),
        (
            "@family('(x)')\n    def rows(self, ctx, cfg):\n        pass",
            r"member `rows` must take \(ctx, block, cfg\)",
        ),
        ("replaces = {'core.fuel_balance': 'x'}", r"`replaces` is no longer part of the contract"),
        (
            "@family('(x)', replaces='fuel_balance')\n    def rows(self, ctx, block, cfg):\n"
            "        pass",
            r"replaces 'fuel_balance', which is not a member name",
        ),
        ("Config = dict", r"Config must be a pydantic model class or None"),
    ],
    ids=["hook-signature", "family-signature", "retired", "bad-target", "config"],
)
def test_contract_violations_fail_registration(body: str, message: str) -> None:
    namespace: dict[str, Any] = {"Plugin": Plugin, "family": family}
    exec(f"class Bad(Plugin):\n    name = 'bad'\n    {body}\n", namespace)
    with pytest.raises(PluginError, match=r"plugin 'bad'.*" + message):
        _register(namespace["Bad"])


def test_a_hook_returning_the_wrong_type_names_plugin_and_hook() -> None:
    class WrongCheck(Plugin):
        name = "wrongcheck"
        Config = Empty

        def check(self, mission: Any, cfg: Any) -> Any:
            return "all fine"  # must be a list of problems

    reg = _register(WrongCheck)
    with pytest.raises(PluginError, match=r"'wrongcheck': hook check must return list\[Problem\]"):
        load_mission_text(MISSION + "wrongcheck: {}\n", registry=reg)


def test_a_crash_inside_a_family_names_plugin_and_family() -> None:
    class Crashes(Plugin):
        name = "crashes"
        Config = Empty

        @family("(x)")
        def rows(self, ctx: Any, block: Any, cfg: Any) -> None:
            """Has a bug."""
            raise KeyError("UAV-9")

    reg = _register(Crashes)
    mission = load_mission_text(MISSION + "crashes: {}\n", registry=reg)
    with pytest.raises(PluginCrash, match=r"'crashes' failed in family crashes.rows: KeyError"):
        build_model(mission)


def test_a_crash_inside_verify_names_plugin_and_hook() -> None:
    from uavdsl.pipeline import solve_loaded

    class BadVerify(Plugin):
        name = "badverify"
        Config = Empty

        def verify(self, vctx: Any, cfg: Any) -> Any:
            return [1 / 0]

    reg = _register(BadVerify)
    mission = load_mission_text(MISSION + "badverify: {}\n", registry=reg)
    solved = solve_loaded(mission)
    with pytest.raises(PluginCrash, match=r"'badverify' failed in verify: ZeroDivisionError"):
        verify_solution(solved.solution, mission, reg)


BROKEN = '''
from uavdsl.contract.plugin import Plugin


class Broken(Plugin):
    name = "broken"

    def declar(self, ctx, block, cfg):
        """Meant to be declare."""
'''


def test_every_command_exits_2_when_an_installed_plugin_breaks_the_contract(
    tmp_path: Path,
) -> None:
    """A package registering a plugin with a misspelt hook, seen through entry points like a
    pip-installed one: ``uavdsl plugins`` and ``uavdsl validate`` refuse with exit 2 and name
    the plugin and the method, without a traceback."""
    (tmp_path / "broken_plugin.py").write_text(BROKEN, encoding="utf-8")
    info = tmp_path / "broken_plugin-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: broken-plugin\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text("[uavdsl.plugins]\nbroken = broken_plugin:Broken\n")
    mission = tmp_path / "m.yaml"
    mission.write_text(MISSION, encoding="utf-8")
    env = {"PYTHONPATH": str(tmp_path), "PATH": "/usr/bin:/bin"}
    importlib.invalidate_caches()
    for args in (["plugins"], ["validate", str(mission)]):
        run = subprocess.run(
            [sys.executable, "-m", "uavdsl.cli", *args],
            capture_output=True,
            text=True,
            env=env,
            timeout=120,
        )
        assert run.returncode == 2, run.stderr
        assert "'broken'" in run.stderr and "`declar` looks like the hook `declare`" in run.stderr
        assert "Traceback" not in run.stderr


def test_an_installed_class_passed_again_is_registered_once() -> None:
    """``uavdsl.testing`` passes a plugin class next to the installed ones; the class of an
    installed entry point again is no collision, another class of the same name is."""
    installed = type(discover()["airspaces"])
    assert type(discover(extra=[installed])["airspaces"]) is installed

    class Impostor(Plugin):
        name = "airspaces"

    with pytest.raises(PluginError, match="registered twice"):
        discover(extra=[Impostor])
