"""``uavdsl rcp bench``: the benchmark of Sect. 4.3 — many random instances per fleet size,
the sequential method on each, a CSV and figures like the paper's Fig. 12, 13 and 15.

Instances run in parallel through :mod:`uavdsl.batch`, one HiGHS thread each.
"""

from __future__ import annotations

import csv
import io
import statistics
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from uavdsl.plugin import Done, Job, run_batch, write_bytes_atomic, write_text_atomic
from uavdsl_plugins.rcp.generate import RcpFamily, generate

COLUMNS = (
    "uavs",
    "seed",
    "dim",
    "t_lower",
    "t_min",
    "t_best",
    "t_upper",
    "t_construction",
    "status",
    "seconds",
    "iteration_seconds",
    "error",
)


def instance_row(
    uavs: int, seed: int, dim: int, time_limit: float, folder: str, threads: int
) -> dict[str, Any]:
    """Generate one instance into ``folder``/missions, run the sequential method, one CSV row."""
    from uavdsl_plugins.rcp.sequential import solve_sequential

    family = RcpFamily(uavs=uavs, seed=seed, dim=dim)
    path = Path(folder) / "missions" / f"{family.name}.yaml"
    write_text_atomic(path, generate(family))
    res = solve_sequential(path, time_limit, threads=threads, keep_going=True)
    return {
        "uavs": uavs,
        "seed": seed,
        "dim": dim,
        "t_lower": res.t_lower,
        "t_min": res.t_min,
        "t_best": res.t_best,
        "t_upper": res.t_upper,
        "t_construction": res.t_construction,
        "status": res.status,
        "seconds": round(res.seconds, 2),
        "iteration_seconds": " ".join(
            f"{it.t}:{it.status[0]}:{it.seconds:.1f}" for it in res.iterations
        ),
        "error": "",
    }


def run_bench(
    sizes: Sequence[int],
    instances: int,
    dim: int,
    time_limit: float,
    folder: Path,
    workers: int | None = None,
    on_row: Callable[[dict[str, Any]], None] | None = None,
) -> list[dict[str, Any]]:
    """Every (size, seed ``1..instances``) through the batch runner; rows sorted by size, seed.
    ``workers`` processes of one solver thread each (default: one per core)."""
    (folder / "missions").mkdir(parents=True, exist_ok=True)
    jobs = [
        Job((n, s), instance_row, (n, s, dim, time_limit, str(folder), 1))
        for n in sizes
        for s in range(1, instances + 1)
    ]
    rows = []
    for done in run_batch(jobs, workers):
        row = done.value if done.ok else _failed(done, dim)
        rows.append(row)
        if on_row is not None:
            on_row(row)
        write_text_atomic(folder / "rcp-bench.csv", to_csv(rows))  # progress survives a stop
    rows.sort(key=lambda r: (r["uavs"], r["seed"]))
    write_text_atomic(folder / "rcp-bench.csv", to_csv(rows))
    return rows


def _failed(done: Done, dim: int) -> dict[str, Any]:
    key: tuple[int, int] = done.key  # type: ignore[assignment]
    n, s = key
    row: dict[str, Any] = dict.fromkeys(COLUMNS, "")
    row.update(uavs=n, seed=s, dim=dim, status="error", error=done.error)
    return row


def to_csv(rows: Sequence[dict[str, Any]]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=COLUMNS, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in COLUMNS})
    return buf.getvalue()


def summary(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per fleet size: instances, solved share, median seconds of the solved, min / median
    ``T^min`` and median bound (the tables of docs/rcp.md)."""
    out = []
    for n in sorted({r["uavs"] for r in rows}):
        group = [r for r in rows if r["uavs"] == n]
        solved = [r for r in group if r["status"] == "solved"]
        planned = [r for r in group if r["status"] in ("solved", "feasible")]
        t_min = [int(r["t_min"]) for r in solved]
        out.append(
            {
                "uavs": n,
                "instances": len(group),
                "solved": len(solved),
                "solved_share": len(solved) / len(group),
                "planned": len(planned),
                "median_first_plan_seconds": statistics.median(float(r["seconds"]) for r in planned)
                if planned
                else None,
                "median_seconds": statistics.median(float(r["seconds"]) for r in solved)
                if solved
                else None,
                "t_min_min": min(t_min) if t_min else None,
                "t_min_median": statistics.median(t_min) if t_min else None,
                "t_upper_median": statistics.median(
                    int(r["t_upper"]) for r in group if r["t_upper"] != ""
                ),
                "t_lower": int(group[0]["t_lower"]) if group[0]["t_lower"] != "" else None,
            }
        )
    return out


def figures(rows: Sequence[dict[str, Any]], folder: Path, dim: int) -> list[Path]:
    """``rcp-bench-solved.png`` (Fig. 12/15: solved instances and median solve time per size)
    and ``rcp-bench-tmin.png`` (Fig. 13: minimum / median ``T^min`` against the bound)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    table = summary(rows)
    sizes = [t["uavs"] for t in table]
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    a.bar(sizes, [100 * t["solved_share"] for t in table], color="tab:blue")
    a.set_xlabel("UAVs")
    a.set_ylabel("solved instances (%)")
    a.set_ylim(0, 105)
    b.plot(sizes, [t["median_seconds"] for t in table], "o-", color="tab:orange")
    b.set_xlabel("UAVs")
    b.set_ylabel("median seconds to T^min (solved)")
    fig.suptitle(f"RCP {dim}-D: sequential method with HiGHS")
    fig.tight_layout()
    out = [folder / "rcp-bench-solved.png"]
    _save(fig, out[0])
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(sizes, [t["t_min_min"] for t in table], "v-", label="min T^min")
    ax.plot(sizes, [t["t_min_median"] for t in table], "o-", label="median T^min")
    ax.plot(sizes, [t["t_upper_median"] for t in table], "s--", label="median bound (Prop. 4/5)")
    ax.plot(sizes, [t["t_lower"] for t in table], ":", color="grey", label="T_lower")
    ax.set_xlabel("UAVs")
    ax.set_xticks(sizes)
    ax.set_ylabel("coarse steps")
    ax.legend()
    fig.tight_layout()
    out.append(folder / "rcp-bench-tmin.png")
    _save(fig, out[1])
    plt.close(fig)
    return out


def _save(fig: Any, path: Path) -> None:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=120)
    write_bytes_atomic(path, buf.getvalue())
