"""``uavdsl rcp bench``: the benchmark of Sect. 4.3 — many random instances per fleet size,
the search for ``T^min`` on each (:mod:`.search`; ``method="sequential"``: the paper's walk),
a CSV and figures like the paper's Fig. 12, 13 and 15.

Instances run in parallel through :mod:`uavdsl.batch` (processes, or a ``dask.distributed``
cluster), one HiGHS thread each. The CSV is rewritten after every instance, and a rerun into
the same folder keeps the rows it finds for the same dimension, budget and method: an
interrupted benchmark resumes where it stopped.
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
    "interval_low",
    "status",
    "seconds",
    "first_plan_seconds",
    "time_limit",
    "method",
    "iteration_seconds",
    "error",
)


INT_COLUMNS = (
    "uavs", "seed", "dim", "t_lower", "t_min", "t_best", "t_upper", "t_construction",
    "interval_low",
)  # fmt: skip


def instance_row(
    uavs: int,
    seed: int,
    dim: int,
    time_limit: float,
    folder: str,
    threads: int,
    method: str = "search",
) -> dict[str, Any]:
    """Generate one instance into ``folder``/missions, search ``T^min`` within ``time_limit``
    seconds in all, one CSV row."""
    from uavdsl_plugins.rcp.search import search
    from uavdsl_plugins.rcp.sequential import solve_sequential

    family = RcpFamily(uavs=uavs, seed=seed, dim=dim)
    path = Path(folder) / "missions" / f"{family.name}.yaml"
    write_text_atomic(path, generate(family))
    if method == "search":
        found = search(path, time_limit, threads=threads)
        steps = " ".join(
            f"{a.t}:{a.side[0]}:{a.outcome[0]}:{a.seconds:.1f}" for a in found.attempts
        )
        first, clock = None, 0.0
        for a in found.attempts:
            clock += a.seconds
            if a.outcome == "plan":
                first = round(clock, 2)
                break
        return {
            "uavs": uavs,
            "seed": seed,
            "dim": dim,
            "t_lower": found.t_lower,
            "t_min": found.t_min,
            "t_best": found.t_best,
            "t_upper": found.t_upper,
            "t_construction": found.t_construction,
            "interval_low": found.interval[0],
            "status": found.status,
            "seconds": round(found.seconds, 2),
            "first_plan_seconds": first,
            "time_limit": time_limit,
            "method": method,
            "iteration_seconds": steps,
            "error": "",
        }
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
        "interval_low": res.interval[0],
        "status": res.status,
        "seconds": round(res.seconds, 2),
        "first_plan_seconds": round(res.seconds, 2) if res.t_best is not None else None,
        "time_limit": time_limit,
        "method": method,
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
    method: str = "search",
    dask: str | None = None,
) -> list[dict[str, Any]]:
    """Every (size, seed ``1..instances``) through the batch runner; rows sorted by size, seed.
    ``workers`` processes of one solver thread each (default: one per core). Rows of an earlier
    run in ``folder`` with the same ``dim``, ``time_limit`` and ``method`` are kept, not rerun."""
    (folder / "missions").mkdir(parents=True, exist_ok=True)
    rows = kept_rows(folder / "rcp-bench.csv", dim, time_limit, method)
    done_keys = {(int(r["uavs"]), int(r["seed"])) for r in rows}
    jobs = [
        Job((n, s), instance_row, (n, s, dim, time_limit, str(folder), 1, method))
        for n in sizes
        for s in range(1, instances + 1)
        if (n, s) not in done_keys
    ]
    for done in run_batch(jobs, workers, dask=dask):
        row = done.value if done.ok else _failed(done, dim)
        rows.append(row)
        if on_row is not None:
            on_row(row)
        write_text_atomic(folder / "rcp-bench.csv", to_csv(rows))  # progress survives a stop
    rows.sort(key=lambda r: (r["uavs"], r["seed"]))
    write_text_atomic(folder / "rcp-bench.csv", to_csv(rows))
    return rows


def kept_rows(path: Path, dim: int, time_limit: float, method: str) -> list[dict[str, Any]]:
    """The finished rows of an earlier run (same dimension, budget and method) in ``path``."""
    if not path.exists():
        return []
    with path.open(encoding="utf-8", newline="") as f:
        rows = list(csv.DictReader(f))
    out = []
    for r in rows:
        try:
            same = (
                int(r["dim"]) == dim
                and float(r["time_limit"]) == time_limit
                and r["method"] == method
            )
        except (KeyError, TypeError, ValueError):
            continue  # a CSV of another version: rerun
        if same and r["status"] != "error":
            out.append({k: _typed(k, v) for k, v in r.items()})
    return out


def _typed(key: str, value: str) -> Any:
    """A CSV cell back as the row had it (ints, floats, ``None`` for empty)."""
    if value == "":
        return None if key not in ("error", "iteration_seconds") else ""
    if key in INT_COLUMNS:
        return int(value)
    if key in ("seconds", "time_limit", "first_plan_seconds"):
        return float(value)
    return value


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
        best = [int(r["t_best"]) for r in planned]
        firsts = [
            float(r["first_plan_seconds"]) for r in planned if _given(r, "first_plan_seconds")
        ]
        out.append(
            {
                "uavs": n,
                "instances": len(group),
                "solved": len(solved),
                "solved_share": len(solved) / len(group),
                "planned": len(planned),
                "median_first_plan_seconds": statistics.median(firsts) if firsts else None,
                "max_first_plan_seconds": max(firsts) if firsts else None,
                "t_best_median": statistics.median(best) if best else None,
                "median_seconds": statistics.median(float(r["seconds"]) for r in solved)
                if solved
                else None,
                "t_min_min": min(t_min) if t_min else None,
                "t_min_median": statistics.median(t_min) if t_min else None,
                "t_upper_median": statistics.median(
                    int(r["t_upper"]) for r in group if _given(r, "t_upper")
                )
                if any(_given(r, "t_upper") for r in group)
                else None,
                "t_lower": int(group[0]["t_lower"]) if _given(group[0], "t_lower") else None,
            }
        )
    return out


def _given(row: dict[str, Any], key: str) -> bool:
    return row.get(key) not in (None, "")


def figures(rows: Sequence[dict[str, Any]], folder: Path, dim: int) -> list[Path]:
    """``rcp-bench-solved.png`` (Fig. 12/15: solved instances and median solve time per size)
    and ``rcp-bench-tmin.png`` (Fig. 13: minimum / median ``T^min`` against the bound)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    table = summary(rows)
    sizes = [t["uavs"] for t in table]
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    bars = a.bar(sizes, [100 * t["solved_share"] for t in table], color="tab:blue")
    for bar, t in zip(bars, table, strict=True):  # the counts per column, as in Fig. 12
        a.annotate(
            f"{t['solved']}/{t['instances']}",
            (bar.get_x() + bar.get_width() / 2, bar.get_height()),
            ha="center", va="bottom", fontsize=8, xytext=(0, 2), textcoords="offset points",
        )  # fmt: skip
    a.set_xticks(sizes)
    a.set_xlabel("UAVs")
    a.set_ylabel("solved instances (%)")
    a.set_ylim(0, 105)
    b.plot(sizes, [t["median_seconds"] for t in table], "o-", color="tab:orange")
    b.set_xticks(sizes)
    b.set_xlabel("UAVs")
    b.set_ylabel("median seconds to T^min (solved)")
    methods = sorted({str(r.get("method") or "sequential") for r in rows})
    fig.suptitle(f"RCP {dim}-D: {', '.join(methods)} with HiGHS, T^min proven")
    fig.tight_layout()
    out = [folder / "rcp-bench-solved.png"]
    _save(fig, out[0])
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(sizes, [t["t_min_min"] for t in table], "v-", label="min T^min")
    ax.plot(sizes, [t["t_min_median"] for t in table], "o-", label="median T^min")
    ax.plot(sizes, [t["t_best_median"] for t in table], "x:", label="median best plan")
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
