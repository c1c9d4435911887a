"""Benchmarks: the Sect. 4.1.1 generator, bench specs, the report and ``formulation: paper``.

The generator's files are checked from the file alone (geometry recomputed from the corners and
positions it writes); specs and the report functions with small files and synthetic CSV rows;
``formulation: paper`` by building the quickstart mission both ways. The slow tests run
benchmarks/smoke.yaml end to end: once through ``uavdsl bench`` on the local process pool
(shared by the tests that read its results, once per session even under xdist) and once on a
dask ``LocalCluster``, and solve the quickstart mission with ``--formulation paper``.
"""

from __future__ import annotations

import contextlib
import fcntl
import itertools
import json
import math
import os
import re
import shutil
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest
import yaml

from uavdsl.assembly.builder import PAPER_SKIPS_CUTS, BuiltModel, build_model
from uavdsl.bench.family import Family, FamilyError, mission_text
from uavdsl.bench.report import (
    BOUND_TOL,
    Group,
    best_scores,
    bound_violations,
    fill_doc,
    group_stats,
)
from uavdsl.bench.run import COLUMNS, read_rows, run_bench
from uavdsl.bench.spec import load_spec
from uavdsl.cli.support import EXIT_INVALID, EXIT_OK
from uavdsl.loading.loader import load_mission, load_mission_text
from uavdsl.mission.loaded import LoadedMission
from uavdsl.mission.problems import MissionError
from uavdsl.pipeline import settings_for
from uavdsl.testing import Invoke

ROOT = Path(__file__).resolve().parents[1]
SMOKE = ROOT / "benchmarks" / "smoke.yaml"
QUICKSTART = ROOT / "missions" / "quickstart.yaml"
SMOKE_MISSIONS = ["toptw-s1-f1-u1-t12", "toptw-s2-f1-u1-t12"]
SMOKE_SETTINGS = ["strong", "paper"]
HUB = (150.0, 150.0)
HORIZON = 4.0  # 40 steps of 0.1 h
#: Runs of the smoke bench at once. Its instances need up to ~4 s of one core against a 30 s
#: limit (16-step instances of ~16 s were left unproven at 31 s on a loaded CI machine); one at
#: a time, because the other xdist worker solves beside it.
BENCH_WORKERS = 1
#: Rounding of the generated coordinates (1 m) and windows.
EPS = 1e-6


# --- plane geometry (no shapely) --------------------------------------------------------------

Point = tuple[float, float]


def segment_distance(p: Point, a: Point, b: Point) -> float:
    ax, ay = b[0] - a[0], b[1] - a[1]
    length2 = ax * ax + ay * ay
    t = 0.0 if length2 == 0 else ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / length2
    t = min(1.0, max(0.0, t))
    return math.dist(p, (a[0] + t * ax, a[1] + t * ay))


def inside(p: Point, polygon: list[Point]) -> bool:
    """Even-odd ray casting."""
    hit = False
    for a, b in itertools.pairwise([*polygon, polygon[0]]):
        if (a[1] > p[1]) != (b[1] > p[1]):
            x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
            if x > p[0]:
                hit = not hit
    return hit


def polygon_distance(p: Point, polygon: list[Point]) -> float:
    """Distance from ``p`` to the polygon's boundary; negative when ``p`` lies inside."""
    d = min(segment_distance(p, a, b) for a, b in itertools.pairwise([*polygon, polygon[0]]))
    return -d if inside(p, polygon) else d


def circumcircle(a: Point, b: Point, c: Point) -> tuple[Point, float]:
    d = 2 * (a[0] * (b[1] - c[1]) + b[0] * (c[1] - a[1]) + c[0] * (a[1] - b[1]))
    sa, sb, sc = (q[0] ** 2 + q[1] ** 2 for q in (a, b, c))
    ux = (sa * (b[1] - c[1]) + sb * (c[1] - a[1]) + sc * (a[1] - b[1])) / d
    uy = (sa * (c[0] - b[0]) + sb * (a[0] - c[0]) + sc * (b[0] - a[0])) / d
    return (ux, uy), math.dist((ux, uy), a)


def zone_circle(corners: list[Point]) -> tuple[Point, float]:
    """The circle through the corners, from the best-conditioned triple (largest triangle)."""

    def area(t: tuple[Point, Point, Point]) -> float:
        a, b, c = t
        return abs((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]))

    return circumcircle(*max(itertools.combinations(corners, 3), key=area))


def test_geometry_helpers() -> None:
    square = [(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)]
    assert polygon_distance((5.0, 5.0), square) == pytest.approx(-5.0)
    assert polygon_distance((13.0, 14.0), square) == pytest.approx(5.0)
    assert polygon_distance((5.0, -2.0), square) == pytest.approx(2.0)
    centre, radius = circumcircle((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0))
    assert centre == pytest.approx((0.0, 0.0)) and radius == pytest.approx(1.0)


# --- 1. the generator -------------------------------------------------------------------------


def test_same_family_gives_the_same_bytes() -> None:
    assert mission_text(Family(3)) == mission_text(Family(3))
    assert mission_text(Family(3, fine_steps=4)) == mission_text(Family(3, fine_steps=4))
    assert mission_text(Family(3)).encode() == mission_text(Family(seed=3)).encode()


def test_fine_steps_change_only_the_grid_and_the_name() -> None:
    base = yaml.safe_load(mission_text(Family(5, fine_steps=1)))
    for nf in (0, 2, 9):
        data = yaml.safe_load(mission_text(Family(5, fine_steps=nf)))
        assert data["time"] == {**base["time"], "fine_steps": nf}
        assert data["name"] == f"toptw-s5-f{nf}-u1-t40" != base["name"]
        for key in ("waypoints", "airspaces", "uavs", "area", "solver"):
            assert data[key] == base[key], key
        assert set(data) == set(base)
        # the text differs in the comment, name, description and time lines only
        other = mission_text(Family(5, fine_steps=nf)).splitlines()
        differ = {
            a.split(":")[0]
            for a, b in zip(other, mission_text(Family(5)).splitlines(), strict=True)
            if a != b and not a.startswith("#")
        }
        assert differ == {"name", "description", "time"}


@pytest.fixture(scope="module")
def seed3() -> tuple[str, LoadedMission]:
    text = mission_text(Family(3))
    return text, load_mission_text(text, file="seed3.yaml")


def test_generated_file_loads_with_the_paper_sizes(seed3: tuple[str, LoadedMission]) -> None:
    _, m = seed3
    assert m.name == "toptw-s3-f1-u1-t40"
    assert len(m.spec.waypoints) == 15
    assert len(m.spec.airspaces.zones) == 2
    assert list(m.uavs) == ["UAV-1"]
    assert m.uavs["UAV-1"].type_name == "heron-tp"
    assert m.uavs["UAV-1"].start == (150.0, 150.0, 0.0)
    assert (m.grid.steps, m.grid.dt, m.grid.fine_steps) == (40, pytest.approx(0.1), 1)
    assert all(w.score == 1.0 for w in m.spec.waypoints)


@pytest.mark.parametrize("seed", [0, 3, 11, 2024])
def test_generated_geometry_and_windows(seed: int) -> None:
    m = load_mission_text(mission_text(Family(seed)), file=f"s{seed}.yaml")
    zones = [list(z.prism.footprint) for z in m.spec.airspaces.zones]
    assert len(zones) == 2
    circles = [zone_circle(c) for c in zones]
    for corners, (centre, radius) in zip(zones, circles, strict=True):
        assert 5 <= len(corners) <= 7
        assert 12.0 - 0.05 <= radius <= 25.0 + 0.05
        # every corner on one circle: a convex polygon inscribed in it
        assert all(abs(math.dist(c, centre) - radius) < 0.01 for c in corners)
        assert 35.0 - 0.05 <= math.dist(centre, HUB) <= 115.0 + 0.05
        assert polygon_distance(HUB, corners) > 10.0
    (c1, r1), (c2, r2) = circles
    assert math.dist(c1, c2) > r1 + r2  # pairwise apart
    for w in m.spec.waypoints:
        p = (w.position[0], w.position[1])
        assert w.position[2] == 0.0
        assert 20.0 - 1e-3 <= math.dist(p, HUB) <= 140.0 + 1e-3, w.id
        for corners, (centre, radius) in zip(zones, circles, strict=True):
            assert not inside(p, corners), w.id
            assert polygon_distance(p, corners) > 10.0, w.id
            assert math.dist(p, centre) > radius + 12.0 - 0.01, w.id
        lo, hi = w.window
        assert lo >= 0.0 and hi <= HORIZON - 0.3 + EPS, (w.id, w.window)
        assert hi - lo >= 0.5 - EPS, (w.id, w.window)


def test_different_seeds_give_different_files() -> None:
    texts = {s: mission_text(Family(s)) for s in range(6)}
    assert len(set(texts.values())) == 6
    positions = {
        s: [tuple(w["position"]) for w in yaml.safe_load(t)["waypoints"]] for s, t in texts.items()
    }
    for a, b in itertools.combinations(positions, 2):
        assert not set(positions[a]) & set(positions[b]), (a, b)


@pytest.mark.parametrize(
    ("family", "message"),
    [
        (Family(-1), "seed must be >= 0"),
        (Family(1, steps=7), "steps must be >= 8"),
        (Family(1, fine_steps=-1), "fine_steps must be >= 0"),
        (Family(1, uavs=0), "uavs must be >= 1"),
        (Family(1, types=()), "at least one UAV type"),
    ],
)
def test_family_errors(family: Family, message: str) -> None:
    with pytest.raises(FamilyError, match=re.escape(message)):
        mission_text(family)
    assert issubclass(FamilyError, ValueError)


def test_cli_generate_writes_refuses_and_forces(tmp_path: Path, invoke: Invoke) -> None:
    target = tmp_path / "instance.yaml"
    result = invoke("generate", "-o", target, "--seed", "3")
    assert result.exit_code == EXIT_OK, result.output
    assert target.read_text(encoding="utf-8") == mission_text(Family(3))
    assert "toptw-s3-f1-u1-t40" in result.stdout

    result = invoke("generate", "-o", target, "--seed", "4")
    assert result.exit_code == EXIT_INVALID, result.output
    assert "--force" in result.stderr
    assert "Traceback" not in result.output
    assert target.read_text(encoding="utf-8") == mission_text(Family(3))  # unchanged

    result = invoke("generate", "-o", target, "--seed", "4", "--force")
    assert result.exit_code == EXIT_OK, result.output
    assert target.read_text(encoding="utf-8") == mission_text(Family(4))


def test_cli_generate_rejects_a_family_without_room(tmp_path: Path, invoke: Invoke) -> None:
    target = tmp_path / "short.yaml"
    result = invoke("generate", "-o", target, "--steps", "4")
    assert result.exit_code == EXIT_INVALID, result.output
    assert "steps must be >= 8" in result.stderr
    assert not target.exists()


# --- 2. bench specs ---------------------------------------------------------------------------


def test_smoke_spec_loads() -> None:
    spec, missions = load_spec(SMOKE)
    assert spec.name == "smoke"
    assert [m.name for m in missions] == SMOKE_MISSIONS
    assert [s.name for s in spec.settings] == SMOKE_SETTINGS
    assert [s.formulation for s in spec.settings] == [None, "paper"]
    assert spec.time_limit == 30.0 and spec.threads == 1
    for ref, seed in zip(missions, (1, 2), strict=True):
        assert ref.path is None
        assert ref.family == Family(seed, 1, 1, 12, 4, 1, ("heron-tp",))


BAD_SPECS = {
    "unknown-key": (
        "name: bad\nmissions:\n  - family: {seeds: [1]}\nbogus: 3\n",
        4,
        "bogus: unknown key 'bogus'",
    ),
    "missing-file": (
        "name: bad\nmissions:\n  - family: {seeds: [1]}\n  - file: nowhere.yaml\n",
        4,
        "missions[1].file: no such file",
    ),
    "duplicate-settings": (
        "name: bad\nmissions:\n  - family: {seeds: [1]}\n"
        "settings:\n  - {name: a}\n  - {name: a, formulation: paper}\n",
        6,
        "settings[1].name: setting 'a' appears twice",
    ),
    "duplicate-missions": (
        "name: bad\nmissions:\n  - family: {seeds: [1, 1]}\n",
        3,
        "mission 'toptw-s1-f1-u1-t40' appears twice",
    ),
}


@pytest.mark.parametrize("case", list(BAD_SPECS))
def test_bad_spec_names_file_and_line(tmp_path: Path, case: str) -> None:
    text, line, message = BAD_SPECS[case]
    path = tmp_path / "spec.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(MissionError) as info:
        load_spec(path)
    exc = info.value
    assert len(exc.problems) == 1
    assert message in str(exc)
    where = re.search(r"spec\.yaml:(\d+):\d+: ", str(exc))
    assert where, str(exc)
    if line is not None:
        assert int(where.group(1)) == line, str(exc)


def test_cli_bench_bad_spec_exits_2_without_traceback(tmp_path: Path, invoke: Invoke) -> None:
    text, _, _ = BAD_SPECS["unknown-key"]
    path = tmp_path / "bad.yaml"
    path.write_text(text, encoding="utf-8")
    out = tmp_path / "out"
    result = invoke("bench", path, "-o", out)
    assert result.exit_code == EXIT_INVALID, result.output
    assert "Traceback" not in result.output
    assert re.search(r"bad\.yaml:4:1: bogus: unknown key", result.stderr), result.stderr
    assert "bad.yaml: 1 error" in result.stderr
    assert not out.exists()  # nothing started


# --- 3. the report from synthetic rows --------------------------------------------------------


def row(mission: str, setting: str, **cells: object) -> dict[str, str]:
    """A results.csv row as read back (every column a string, empty when missing)."""
    out = {c: "" for c in COLUMNS}
    out.update(mission=mission, setting=setting)
    out.update({k: str(v) for k, v in cells.items()})
    assert set(out) == set(COLUMNS)
    return out


def test_bound_violations_flag_a_bound_below_a_verified_objective() -> None:
    rows = [
        row("A", "s1", status="optimal", objective=10.0, bound=10.0, verified=True),
        row("A", "s2", status="feasible", objective=8.0, bound=9.5, verified=True),
        row("A", "s3", status="feasible", objective=8.0, bound=10.0 - 1e-5, verified=True),
        row("B", "s1", status="optimal", objective=5.0, bound=5.0, verified=True),
        row("B", "s2", status="no_solution", bound=6.0),
        row("B", "s3", status="error", error="RuntimeError: boom"),
    ]
    bad = bound_violations(rows)
    assert len(bad) == 1
    assert bad[0].startswith("A / s2: bound 9.5 < best verified objective 10")
    assert bound_violations([r for r in rows if r["setting"] != "s2"]) == []


def test_bound_violations_tolerance_scales_with_the_objective() -> None:
    top = 1000.0
    ok = top - 0.5 * BOUND_TOL * top
    low = top - 2 * BOUND_TOL * top
    rows = [
        row("A", "best", objective=top, bound=top, verified=True),
        row("A", "ok", objective=900, bound=ok, verified=True),
        row("A", "low", objective=900, bound=low, verified=True),
    ]
    assert [v.split(":")[0] for v in bound_violations(rows)] == ["A / low"]


def test_unverified_objectives_do_not_count() -> None:
    rows = [
        row("A", "s1", status="optimal", objective=10.0, bound=10.0, verified=False),
        row("A", "s2", status="feasible", objective=8.0, bound=9.5, verified=True),
        row("A", "s3", status="feasible", objective=12.0, bound=12.0, verified=""),
    ]
    assert bound_violations(rows) == []
    assert best_scores([{**r, "score": r["objective"]} for r in rows]) == {"A": 8.0}
    # once the objective 10 is verified, s2's bound is wrong
    rows[0]["verified"] = "True"
    assert [v.split(":")[0] for v in bound_violations(rows)] == ["A / s2"]


def _family_row(seed: int, status: str, proof: float | None) -> dict[str, str]:
    return row(
        f"m{seed}",
        "strong",
        seed=seed,
        fine_steps=1,
        uavs=1,
        steps=16,
        status=status,
        proof_seconds="" if proof is None else proof,
        solve_seconds=proof or 30.0,
        gap=0.0 if status == "optimal" else 0.25,
        objective=3.0,
        score=3,
        verified=True,
    )


def test_group_stats_median_proof_is_inf_when_most_runs_are_unproven() -> None:
    rows = [
        _family_row(1, "optimal", 2.0),
        _family_row(2, "feasible", None),
        _family_row(3, "feasible", None),
    ]
    stats = group_stats(rows)
    assert list(stats) == [Group("strong", "1", "1", "16", True)]
    s = stats[Group("strong", "1", "1", "16", True)]
    assert (s.runs, s.proven) == (3, 1)
    assert s.median_proof == math.inf
    assert s.max_proof == math.inf
    assert s.median_gap == pytest.approx(0.25)
    assert (s.verified, s.with_plan, s.best_score) == (3, 3, 3)


def test_group_stats_median_proof_is_finite_when_most_runs_are_proven() -> None:
    rows = [
        _family_row(1, "optimal", 2.0),
        _family_row(2, "optimal", 4.0),
        _family_row(3, "feasible", None),
    ]
    s = group_stats(rows)[Group("strong", "1", "1", "16", True)]
    assert (s.runs, s.proven) == (3, 2)
    assert s.median_proof == pytest.approx(4.0)
    assert s.max_proof == math.inf


def test_fill_doc_replaces_only_between_the_markers(tmp_path: Path) -> None:
    doc = tmp_path / "performance.md"
    head = "# Performance\n\nBefore.\n"
    other = "<!-- bench:other -->\nkeep me\n<!-- /bench:other -->\n"
    tail = "\nAfter.\n"
    doc.write_text(
        f"{head}<!-- bench:smoke -->\nold table\n<!-- /bench:smoke -->{tail}{other}",
        encoding="utf-8",
    )
    fill_doc(doc, "smoke", "| new | table |\n")
    assert doc.read_text(encoding="utf-8") == (
        f"{head}<!-- bench:smoke -->\n| new | table |\n<!-- /bench:smoke -->{tail}{other}"
    )
    fill_doc(doc, "smoke", "| again |\n")  # idempotent on its own output
    assert doc.read_text(encoding="utf-8") == (
        f"{head}<!-- bench:smoke -->\n| again |\n<!-- /bench:smoke -->{tail}{other}"
    )


@pytest.mark.parametrize(
    "text",
    [
        "# Performance\n\nno markers here\n",
        "<!-- bench:smoke -->\nonly the start\n",
        "only the end\n<!-- /bench:smoke -->\n",
        "<!-- bench:other -->\nx\n<!-- /bench:other -->\n",
    ],
)
def test_fill_doc_refuses_without_markers(tmp_path: Path, text: str) -> None:
    doc = tmp_path / "performance.md"
    doc.write_text(text, encoding="utf-8")
    with pytest.raises(MissionError) as info:
        fill_doc(doc, "smoke", "| table |\n")
    assert "<!-- bench:smoke -->" in str(info.value)
    assert doc.read_text(encoding="utf-8") == text


# --- 4. formulation: paper (build only) -------------------------------------------------------


@dataclass
class Built:
    mission: LoadedMission
    built: BuiltModel


@pytest.fixture(scope="module")
def quickstart() -> dict[str, Built]:
    out = {}
    for formulation in ("strong", "paper"):
        mission = load_mission(QUICKSTART, formulation=formulation)
        out[formulation] = Built(mission, build_model(mission))
    return out


def test_paper_skips_every_valid_inequality(quickstart: dict[str, Built]) -> None:
    paper = {r.full_name: r for r in quickstart["paper"].built.records}
    strong = {r.full_name: r for r in quickstart["strong"].built.records}
    assert set(paper) == set(strong)
    cuts = {n for n, r in paper.items() if r.member.is_cut}
    assert "core.visit_airborne" in cuts
    for name in cuts:
        assert paper[name].replaced_by == PAPER_SKIPS_CUTS, name
        assert paper[name].components == [], name
    assert strong["core.visit_airborne"].replaced_by is None
    assert strong["core.visit_airborne"].components  # built under strong
    # nothing else is left out for the paper's sake
    assert all(r.replaced_by != PAPER_SKIPS_CUTS for n, r in paper.items() if n not in cuts)
    assert all(r.replaced_by != PAPER_SKIPS_CUTS for r in strong.values())


def test_paper_prunes_nothing_by_reach(quickstart: dict[str, Built]) -> None:
    strong, paper = quickstart["strong"], quickstart["paper"]
    assert strong.mission.spec.formulation == "strong"
    assert paper.mission.spec.formulation == "paper"
    assert len(paper.built.model.core.d) >= len(strong.built.model.core.d) > 0
    area = paper.mission.spec.area
    top = min(area.max[2], paper.mission.uavs["UAV-1"].max_altitude)
    core = paper.built.model.core
    steps = len(paper.mission.grid.T_f)
    for axis, var, box in (
        (0, core.x, (area.min[0], area.max[0])),
        (1, core.y, (area.min[1], area.max[1])),
        (2, core.z, (area.min[2], top)),
    ):
        assert len(var) == steps, axis
        assert {(v.lb, v.ub) for v in var.values()} == {box}, axis
    # the strong model is pruned: the test would see a reach box
    assert any(v.ub < area.max[0] for v in strong.built.model.core.x.values())


def test_settings_start_follows_the_formulation(quickstart: dict[str, Built]) -> None:
    assert settings_for(quickstart["paper"].mission).start == "none"
    assert settings_for(quickstart["strong"].mission).start == "routes"
    assert settings_for(quickstart["paper"].mission, start="routes").start == "routes"


# --- 5. the smoke bench end to end (slow) -----------------------------------------------------


@dataclass
class BenchRun:
    folder: Path
    exit_code: int
    output: str

    @property
    def rows(self) -> list[dict[str, str]]:
        return read_rows(self.folder / "results.csv")


@contextlib.contextmanager
def _locked(path: Path) -> Iterator[None]:
    with path.open("w") as f:
        fcntl.flock(f, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(f, fcntl.LOCK_UN)


@pytest.fixture(scope="module")
def local_bench(tmp_path_factory: pytest.TempPathFactory, invoke: Invoke) -> BenchRun:
    """``uavdsl bench benchmarks/smoke.yaml -o DIR`` once per session, even over xdist workers
    (they share the parent of their temp folders; the first one runs it, the others read it)."""
    base = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        base = base.parent
    folder, record = base / "bench-smoke-local", base / "bench-smoke-local.json"
    with _locked(base / "bench-smoke-local.lock"):
        if not record.exists():
            result = invoke("bench", SMOKE, "-o", folder, "--workers", BENCH_WORKERS)
            record.write_text(
                json.dumps({"exit_code": result.exit_code, "output": result.output}),
                encoding="utf-8",
            )
    done = json.loads(record.read_text(encoding="utf-8"))
    return BenchRun(folder, done["exit_code"], done["output"])


def objectives(rows: list[dict[str, str]]) -> dict[tuple[str, str], float]:
    return {(r["mission"], r["setting"]): float(r["objective"]) for r in rows}


def assert_solved(rows: list[dict[str, str]]) -> None:
    assert sorted((r["mission"], r["setting"]) for r in rows) == sorted(
        itertools.product(SMOKE_MISSIONS, SMOKE_SETTINGS)
    )
    for r in rows:
        key = (r["mission"], r["setting"])
        assert r["status"] == "optimal", (key, r["status"], r["solve_seconds"], r["error"])
        assert r["verified"] == "True", key
        assert r["error"] == "", key
        assert r["formulation"] == ("paper" if r["setting"] == "paper" else "strong"), key
        # the strong setting starts from the route plan, or the grounded one where no route
        # plan flies (the optimum of seed 1 is a single visit the cautious plan misses)
        assert r["start"] in (("none",) if r["setting"] == "paper" else ("routes", "grounded")), key
        assert (r["fine_steps"], r["uavs"], r["steps"]) == ("1", "1", "12"), key
        assert float(r["time_limit"]) == 30.0, key
        assert float(r["solve_seconds"]) > 0, key  # measured; how long is the machine's business


@pytest.mark.slow
def test_smoke_bench_local(local_bench: BenchRun) -> None:
    assert local_bench.exit_code == EXIT_OK, local_bench.output
    rows = local_bench.rows
    assert len(rows) == 4
    assert list(rows[0]) == list(COLUMNS)
    assert_solved(rows)
    for mission in SMOKE_MISSIONS:
        assert f"{mission}--strong: optimal" in local_bench.output
        obj = objectives(rows)
        strong, paper = obj[(mission, "strong")], obj[(mission, "paper")]
        assert paper == pytest.approx(strong, rel=1e-3), mission
    # the paper model is the bigger one: nothing pruned, no valid inequalities
    by = {(r["mission"], r["setting"]): r for r in rows}
    for mission in SMOKE_MISSIONS:
        assert int(by[(mission, "paper")]["binaries"]) >= int(by[(mission, "strong")]["binaries"])
    summary = (local_bench.folder / "summary.md").read_text(encoding="utf-8")
    assert summary.startswith("# Bench smoke")
    for setting in ("strong", "paper"):  # the family's default model: the paper's extended one
        row = rf"^\| {setting} \| n_f = 1, extended \| 1 \| 12 \| 2 \| 2 \|"
        assert re.search(row, summary, re.M), summary
    assert "Bounds: every reported bound is at least the best verified objective" in summary
    for mission, setting in itertools.product(SMOKE_MISSIONS, SMOKE_SETTINGS):
        assert (local_bench.folder / "runs" / f"{mission}--{setting}" / "solution.json").is_file()


@pytest.mark.slow
def test_smoke_bench_bounds(local_bench: BenchRun) -> None:
    rows = local_bench.rows
    assert len(rows) == 4
    assert bound_violations(rows) == []
    best: dict[str, float] = {}
    for r in rows:
        if r["verified"] == "True":
            best[r["mission"]] = max(best.get(r["mission"], -math.inf), float(r["objective"]))
    assert set(best) == set(SMOKE_MISSIONS)
    for r in rows:
        bound, obj = float(r["bound"]), float(r["objective"])
        top = best[r["mission"]]
        assert bound >= top - BOUND_TOL * max(1.0, abs(top)), r
        assert bound >= obj - 1e-6 * max(1.0, abs(obj)), r
        assert float(r["gap"]) <= 1e-4 + 1e-9, r


@pytest.mark.slow
def test_smoke_bench_refuses_rerun_and_resumes(
    local_bench: BenchRun, tmp_path: Path, invoke: Invoke
) -> None:
    assert local_bench.exit_code == EXIT_OK, local_bench.output
    folder = tmp_path / "out"
    shutil.copytree(local_bench.folder, folder)
    csv_before = (folder / "results.csv").read_bytes()

    result = invoke("bench", SMOKE, "-o", folder)
    assert result.exit_code == EXIT_INVALID, result.output
    assert "--resume" in result.stderr and "Traceback" not in result.output
    assert (folder / "results.csv").read_bytes() == csv_before

    result = invoke("bench", SMOKE, "-o", folder, "--resume")
    assert result.exit_code == EXIT_OK, result.output
    assert "--strong:" not in result.output and "--paper:" not in result.output  # nothing ran
    rows = read_rows(folder / "results.csv")
    assert len(rows) == 4
    assert objectives(rows) == objectives(local_bench.rows)
    assert (folder / "results.csv").read_bytes() == csv_before
    assert "| strong |" in (folder / "summary.md").read_text(encoding="utf-8")


@pytest.mark.slow
def test_smoke_bench_on_dask(local_bench: BenchRun, tmp_path: Path) -> None:
    distributed = pytest.importorskip("distributed")
    spec, missions = load_spec(SMOKE)
    folder = tmp_path / "dask"
    folder.mkdir()
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0"
    ) as cluster:
        done = list(
            run_bench(spec, missions, folder, workers=BENCH_WORKERS, dask=cluster.scheduler_address)
        )
    assert len(done) == 4
    assert all(d.ok for d in done), [d.error for d in done]
    rows = read_rows(folder / "results.csv")
    assert len(rows) == 4
    assert_solved(rows)
    local = objectives(local_bench.rows)
    assert set(local) == set(objectives(rows))
    for key, value in objectives(rows).items():
        assert value == pytest.approx(local[key], rel=1e-3), key
    assert bound_violations(rows + local_bench.rows) == []


# --- 6. uavdsl solve --formulation paper (slow) -----------------------------------------------


@pytest.mark.slow
def test_cli_solve_paper_formulation(tmp_path: Path, invoke: Invoke) -> None:
    folder = tmp_path / "paper"
    result = invoke("solve", QUICKSTART, "--formulation", "paper", "-o", folder, "-q")
    assert result.exit_code == EXIT_OK, result.output
    sol: dict[str, Any] = json.loads((folder / "solution.json").read_text(encoding="utf-8"))
    assert sol["status"] == "optimal"
    solver = sol["solver"]
    assert solver["formulation"] == "paper"
    assert solver["start_used"] is None
    assert solver["start"] == "none"
    first = solver["first_plan_seconds"]
    assert isinstance(first, int | float) and not isinstance(first, bool)
    assert 0 < first <= sol["solve_seconds"]
    assert sol["mission"]["formulation"] == "paper"


@pytest.mark.slow
@pytest.mark.parametrize("method", ["lexicographic", "direct"])
def test_short_runs_report_bounds_valid_for_the_longer_runs(
    local_bench: BenchRun, tmp_path: Path, method: str
) -> None:
    """A run stopped early (either solve method) reports a bound that no plan can beat: never
    below the best verified objective the longer smoke runs found for the same mission. The
    runs are stopped by work, not by a clock: HiGHS explores no node beyond the root."""
    from uavdsl.bench.run import RunArgs, run_one
    from uavdsl.bench.spec import Setting

    spec, missions = load_spec(SMOKE)
    setting = Setting(name=f"short-{method}", method=method, options={"mip_max_nodes": 0})
    for ref in missions:
        row = run_one(RunArgs(ref, setting, spec.time_limit, spec.gap, 1, str(tmp_path / "runs")))
        assert row["method"] == method
        assert row["bound"] is not None, row
        cells = {k: "" if v is None else str(v) for k, v in row.items()}
        assert bound_violations([*local_bench.rows, cells]) == [], row


@pytest.mark.parametrize(
    "spec_file", sorted((Path(__file__).resolve().parents[1] / "benchmarks").glob("*.yaml"))
)
def test_every_shipped_spec_loads_and_its_missions_validate(spec_file: Path) -> None:
    """The shipped specs stay valid: the spec, and the first and last mission it names."""
    spec, missions = load_spec(spec_file)
    assert missions and spec.settings
    for ref in (missions[0], missions[-1]):
        if ref.family is not None:
            mission = load_mission_text(mission_text(ref.family), file=f"{ref.name}.yaml")
            assert mission.grid.fine_steps == ref.family.fine_steps
            assert len(mission.uavs) == ref.family.uavs
        else:
            assert ref.path is not None
            load_mission(ref.path)
