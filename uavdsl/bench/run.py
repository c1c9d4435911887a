"""Run a bench spec through the batch runner: one row of ``results.csv`` per mission × setting.

Each run loads (or generates) its mission, builds, solves, writes its solution folder under
``runs/`` and replays the plan with the verifier, in a worker process of its own. Rows are
appended to the CSV as they arrive (rewritten atomically each time), so an interrupted
benchmark keeps every finished run and ``--resume`` only runs what is missing.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import os
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from uavdsl.batch import Done, Job, peak_rss_mb, run_batch
from uavdsl.bench.spec import BenchSpec, MissionRef, Setting

#: Columns of results.csv, in order.
#: Largest results.csv read back (--resume, reports): a row is about 300 bytes.
MAX_RESULTS_BYTES = 256 * 2**20

COLUMNS = (
    "mission",
    "setting",
    "seed",
    "model",
    "types",
    "fine_steps",
    "uavs",
    "steps",
    "formulation",
    "start",
    "race",
    "method",
    "time_limit",
    "status",
    "objective",
    "bound",
    "gap",
    "score",
    "visits",
    "verified",
    "first_plan_seconds",
    "score_proof_seconds",
    "score_ceiling",
    "proof_seconds",
    "solve_seconds",
    "build_seconds",
    "rows",
    "columns",
    "binaries",
    "nonzeros",
    "load_seconds",
    "nonzeros_per_second",
    "peak_rss_mb",
    "error",
)


@dataclass(frozen=True)
class RunArgs:
    """Everything a worker needs for one run (picklable)."""

    mission: MissionRef
    setting: Setting
    time_limit: float
    gap: float
    threads: int
    runs_dir: str


def run_key(mission: str, setting: str) -> str:
    return f"{mission}--{setting}"


def run_one(args: RunArgs) -> dict[str, Any]:
    """Load, build, solve, write and verify one run; its CSV row."""
    from uavdsl.assembly.builder import build_model
    from uavdsl.loading.loader import load_mission, load_mission_text
    from uavdsl.pipeline import settings_for
    from uavdsl.results.files import write_outputs
    from uavdsl.solver.extract import extract_solution, model_size
    from uavdsl.solver.start import solve_with_start
    from uavdsl.verify import verify_solution

    ref, s = args.mission, args.setting
    if ref.family is not None:
        from uavdsl.bench.family import mission_text

        text = mission_text(ref.family)
        if s.formulation is not None:
            text += f"formulation: {s.formulation}\n"
        mission = load_mission_text(text, file=f"{ref.name}.yaml")
    else:
        assert ref.path is not None
        mission = load_mission(ref.path, formulation=s.formulation)
    settings = settings_for(
        mission,
        time_limit=s.time_limit or args.time_limit,
        gap=s.gap if s.gap is not None else args.gap,
        threads=s.threads or args.threads,
        seed=s.seed,
        start=s.start,
        race=s.race,
        method=s.method,
    )
    if s.options:
        settings = dataclasses.replace(settings, options={**settings.options, **s.options})
    for knob in ("score_bound", "symmetry"):  # ablations of the solve engine
        if getattr(s, knob) is not None:
            settings = dataclasses.replace(settings, **{knob: getattr(s, knob)})
    t0 = time.perf_counter()
    built = build_model(mission)
    size = model_size(built)
    build_seconds = time.perf_counter() - t0
    outcome = solve_with_start(built, settings)
    solution = extract_solution(built, outcome, settings)
    folder = Path(args.runs_dir) / run_key(ref.name, s.name)
    folder.mkdir(parents=True, exist_ok=True)
    write_outputs(folder, solution, outcome.log)
    verified: bool | None = None
    if solution.status in ("optimal", "feasible"):
        verified = verify_solution(solution, mission).ok
    visited = solution.visited()
    scores = {w.id: w.score for w in mission.spec.waypoints}
    family = ref.family
    nnz = outcome.nonzeros or 0
    load = outcome.load_seconds or 0.0
    return {
        "mission": ref.name,
        "setting": s.name,
        "seed": family.seed if family else "",
        "model": family.model if family else "",
        "types": "+".join(family.types) if family else "",
        "fine_steps": mission.grid.fine_steps,
        "uavs": len(mission.uavs),
        "steps": mission.grid.steps,
        "formulation": mission.spec.formulation,
        "start": outcome.start or "none",
        "race": settings.race,
        "method": outcome.method,
        "time_limit": settings.time_limit,
        "status": solution.status,
        "objective": solution.objective,
        "bound": solution.bound,
        "gap": solution.gap,
        "score": sum(scores[w] for w in visited) if solution.objective is not None else None,
        "visits": len(visited) if solution.objective is not None else None,
        "verified": verified,
        "first_plan_seconds": outcome.first_plan_seconds,
        "score_proof_seconds": outcome.score_proof_seconds,
        "score_ceiling": outcome.score_ceiling,
        "proof_seconds": outcome.seconds if solution.status == "optimal" else None,
        "solve_seconds": outcome.seconds,
        "build_seconds": build_seconds,
        "rows": size.get("rows"),
        "columns": size.get("columns"),
        "binaries": size.get("binaries"),
        "nonzeros": nnz,
        "load_seconds": outcome.load_seconds,
        "nonzeros_per_second": nnz / (build_seconds + load) if nnz else None,
        "peak_rss_mb": peak_rss_mb(),
        "error": "",
    }


def read_rows(path: Path) -> list[dict[str, str]]:
    """The rows of a results.csv (empty when there is none)."""
    from uavdsl.safe_read import read_text_limited

    if not os.path.lexists(path):
        return []
    text = read_text_limited(path, MAX_RESULTS_BYTES, "a results table")
    return list(csv.DictReader(io.StringIO(text, newline="")))


def csv_text(rows: list[dict[str, Any]]) -> str:
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=COLUMNS, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: _cell(row.get(k)) for k in COLUMNS})
    return buf.getvalue()


def _cell(value: Any) -> Any:
    if value is None:
        return ""
    if isinstance(value, float):
        return f"{value:.6g}"
    return value


def jobs_of(
    spec: BenchSpec, missions: list[MissionRef], runs_dir: Path, done: set[str]
) -> list[Job]:
    """One job per mission × setting not in ``done`` (keys ``mission--setting``)."""
    out = []
    for ref in missions:
        for s in spec.settings:
            key = run_key(ref.name, s.name)
            if key in done:
                continue
            args = RunArgs(
                ref, s, s.time_limit or spec.time_limit, spec.gap, spec.threads, str(runs_dir)
            )
            out.append(Job(key, run_one, (args,)))
    return out


def run_bench(
    spec: BenchSpec,
    missions: list[MissionRef],
    out_dir: Path,
    workers: int | None = None,
    dask: str | None = None,
    on_row: Callable[[dict[str, Any]], None] | None = None,
) -> Iterator[Done]:
    """Run what ``out_dir/results.csv`` does not hold yet; yield each run as it finishes.

    The CSV is rewritten (temp file + rename) after every run, failures included (``status``
    ``error`` with the message), so nothing finished is lost.
    """
    from uavdsl.results.files import write_text_atomic

    results = out_dir / "results.csv"
    rows: list[dict[str, Any]] = list(read_rows(results))
    done = {run_key(r["mission"], r["setting"]) for r in rows if r.get("status") != "error"}
    rows = [r for r in rows if run_key(r["mission"], r["setting"]) in done]
    jobs = jobs_of(spec, missions, out_dir / "runs", done)
    by_key = {j.key: j for j in jobs}
    # a process per run, also with one worker: each run's peak memory is its own
    for result in run_batch(jobs, workers, dask=dask, isolate=True):
        if result.ok:
            row = dict(result.value)
        else:
            args: RunArgs = by_key[result.key].args[0]
            row = {
                "mission": args.mission.name,
                "setting": args.setting.name,
                "status": "error",
                "error": result.error,
            }
        rows.append(row)
        write_text_atomic(results, csv_text(rows))
        if on_row is not None:
            on_row(row)
        yield result
