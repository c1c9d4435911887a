"""The stable API for plugin authors: ``uavdsl.plugin`` and ``uavdsl.testing``."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import pyomo.environ as pyo

import uavdsl.plugin as api
from uavdsl.testing import TINY, build, rows, solve, tiny_mission

ROOT = Path(__file__).resolve().parents[1]


class LandHigh(api.Plugin):
    """A test plugin written against ``uavdsl.plugin`` only: at the middle fine step of the
    horizon the UAV flies at least ``km`` high — easy to see in rows and solutions."""

    name = "cruise_floor"

    class Config(api.Section):
        """Cruise no lower than this (test plugin)."""

        km: api.Km = 2.0

    @api.family("extension (not in the paper)")
    def floor(self, ctx: api.BuildContext, m: Any, cfg: Any) -> None:
        """z_u(N/2) ≥ km: at least ``km`` high at the middle fine step of the horizon."""
        core, t = ctx.block("core"), ctx.grid.n_fine // 2
        m.floor = pyo.Constraint(list(ctx.uavs), rule=lambda _m, u: core.z[u, t] >= cfg.km)

    def verify(self, vctx: api.VerifyContext, cfg: Any) -> list[api.Violation]:
        t = vctx.grid.n_fine // 2
        out = []
        for uid, u in vctx.uavs.items():
            vctx.count("cruise_floor")
            if u.traj.z[t] < cfg.km - 1e-6:
                msg = f"z = {u.traj.z[t]:g} km < {cfg.km:g} km"
                out.append(vctx.violation("cruise_floor", uid, t, msg, cfg.km - u.traj.z[t]))
        return out


def test_the_api_does_not_import_pyomo() -> None:
    code = (
        "import sys, uavdsl.plugin, uavdsl.testing; "
        "print(any(m.startswith('pyomo') for m in sys.modules))"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert run.stdout.strip() == "False", run.stderr


def test_every_name_of_the_api_is_importable() -> None:
    for name in api.__all__:
        assert getattr(api, name) is not None, name


def test_the_guide_lists_the_api() -> None:
    """The plugin guide's table of ``uavdsl.plugin`` names what the module exports, all of it."""
    guide = (ROOT / "docs" / "plugin-guide.md").read_text(encoding="utf-8")
    section = guide.split("## 1 The stable API", 1)[1].split("### ", 1)[0]
    rows = [line for line in section.splitlines() if line.startswith("| ") and "`" in line]
    listed = {n for row in rows for n in re.findall(r"`(\w+)`", row.split("|")[2])}
    assert listed - set(api.__all__) == set(), "listed but not exported"
    assert set(api.__all__) - listed == set(), "exported but not in the guide"


def test_the_api_does_not_import_typer_or_highs() -> None:
    code = (
        "import sys, uavdsl.plugin; "
        "print(sorted(m for m in ('typer', 'highspy', 'pyomo') if m in sys.modules))"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert run.stdout.strip() == "[]", run.stderr


def test_testing_helpers_build_row_text_and_solve() -> None:
    text = tiny_mission("cruise_floor: {km: 3}")
    assert text.startswith(TINY) and text.endswith("cruise_floor: {km: 3}\n")
    built = build(text, plugins=[LandHigh])
    assert rows(built, "cruise_floor.floor") == [
        "cruise_floor.floor[UAV-1]: +1 core.z[UAV-1,8] >= 3"
    ]
    solved = solve(text, plugins=[LandHigh])
    assert solved.solution.status == "optimal"
    assert solved.solution.uavs[0].z[8] >= 3 - 1e-6
    assert solved.report is not None and solved.report.ok
    assert solved.report.checks["cruise_floor"] == 1
