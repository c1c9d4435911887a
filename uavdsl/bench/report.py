"""The report of a bench: summary table, bound check and figures like the paper's Fig. 6.

Everything here is computed from ``results.csv`` alone, so a report can be regenerated
(``uavdsl bench SPEC -o DIR --report-only``) at any time. Medians count an unproven run as
slower than every proven one (its time to proof is "> limit"), as Fig. 6 counts them.
"""

from __future__ import annotations

import math
import statistics
from collections import defaultdict
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from uavdsl.bench.run import read_rows
from uavdsl.bench.spec import BenchSpec

#: Objective tolerance of the bound check (HiGHS's absolute gap plus rounding in the CSV).
BOUND_TOL = 1e-4
#: Largest documentation page whose tables ``--doc`` refills.
MAX_DOC_BYTES = 8 * 2**20
#: A plan counts for the anytime target when its score equals the best within this.
SCORE_TOL = 1e-6

Row = dict[str, str]


def _float(v: str | None) -> float | None:
    if v is None or v == "":
        return None
    try:
        return float(v)
    except ValueError:
        return None


@dataclass(frozen=True)
class Group:
    setting: str
    fine_steps: str
    uavs: str
    steps: str
    family: bool
    model: str = ""
    """``extended``/``basic`` (empty in results of older benches and for files)."""
    types: str = ""
    """The family's UAV types (``+``-joined), empty for the default."""


@dataclass
class GroupStats:
    runs: int
    proven: int
    median_proof: float | None
    """Median time to proof; ``inf`` when half or more are unproven."""
    max_proof: float | None
    median_gap: float | None
    median_first_plan: float | None
    verified: int
    with_plan: int
    best_score: int
    """Runs whose plan scores the best known score of their mission."""


def best_scores(rows: list[Row]) -> dict[str, float]:
    """Per mission the best score of a verified plan over every run."""
    best: dict[str, float] = {}
    for r in rows:
        score = _float(r.get("score"))
        if score is not None and r.get("verified") == "True":
            best[r["mission"]] = max(best.get(r["mission"], -math.inf), score)
    return best


def bound_violations(rows: list[Row]) -> list[str]:
    """Runs whose bound lies below the best verified objective of their mission: each such
    bound is wrong (the bound of a maximisation caps every feasible plan)."""
    best: dict[str, float] = {}
    for r in rows:
        obj = _float(r.get("objective"))
        if obj is not None and r.get("verified") == "True":
            best[r["mission"]] = max(best.get(r["mission"], -math.inf), obj)
    out = []
    for r in rows:
        bound, top = _float(r.get("bound")), best.get(r["mission"])
        if bound is not None and top is not None and bound < top - BOUND_TOL * max(1.0, abs(top)):
            out.append(
                f"{r['mission']} / {r['setting']}: bound {bound:.6g} < best verified "
                f"objective {top:.6g}"
            )
    return out


def _median(values: Iterable[float]) -> float | None:
    vals = list(values)
    return statistics.median(vals) if vals else None


def group_stats(rows: list[Row]) -> dict[Group, GroupStats]:
    best = best_scores(rows)
    groups: dict[Group, list[Row]] = defaultdict(list)
    for r in rows:
        family = r.get("seed", "") != ""
        key = Group(
            r["setting"],
            r.get("fine_steps", ""),
            r.get("uavs", ""),
            r.get("steps", ""),
            family,
            r.get("model", ""),
            "" if r.get("types", "") in ("", "heron-tp") else r.get("types", ""),
        )
        groups[key if family else Group(r["setting"], r["mission"], "", "", False)].append(r)
    out = {}
    for key, rs in groups.items():
        proofs = [
            _float(r.get("proof_seconds")) if r.get("status") == "optimal" else math.inf for r in rs
        ]
        times = [p if p is not None else math.inf for p in proofs]
        finite = [t for t in times if math.isfinite(t)]
        gaps = [g for g in (_float(r.get("gap")) for r in rs) if g is not None]
        firsts = [f for f in (_float(r.get("first_plan_seconds")) for r in rs) if f is not None]
        with_plan = [r for r in rs if _float(r.get("score")) is not None]
        out[key] = GroupStats(
            runs=len(rs),
            proven=len(finite),
            median_proof=_median(times),
            max_proof=max(times) if times else None,
            median_gap=_median(gaps),
            median_first_plan=_median(firsts),
            verified=sum(r.get("verified") == "True" for r in with_plan),
            with_plan=len(with_plan),
            best_score=sum(
                abs((_float(r.get("score")) or 0.0) - best.get(r["mission"], math.inf)) <= SCORE_TOL
                for r in with_plan
            ),
        )
    return out


def _s(x: float | None, digits: int = 1) -> str:
    if x is None:
        return "–"
    if math.isinf(x):
        return "> limit"
    return f"{x:.{digits}f}"


def summary_markdown(rows: list[Row]) -> str:
    """The summary table (markdown) with the bound check and the peak build rate."""
    stats = group_stats(rows)
    lines = [
        "| setting | mission / n_f | UAVs | T | runs | proven | median proof (s) | max proof (s) "
        "| median gap | median first plan (s) | best score | verified |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for key in sorted(
        stats,
        key=lambda g: (not g.family, g.model, g.types, g.fine_steps, g.uavs, g.steps, g.setting),
    ):
        s = stats[key]
        what = f"n_f = {key.fine_steps}" if key.family else key.fine_steps
        what += "".join(f", {x}" for x in (key.model, key.types) if x and key.family)
        gap = "–" if s.median_gap is None else f"{100 * s.median_gap:.1f} %"
        lines.append(
            f"| {key.setting} | {what} | {key.uavs or '–'} | {key.steps or '–'} | {s.runs} "
            f"| {s.proven} | {_s(s.median_proof)} | {_s(s.max_proof)} | {gap} "
            f"| {_s(s.median_first_plan)} | {s.best_score}/{s.with_plan} "
            f"| {s.verified}/{s.with_plan} |"
        )
    errors = [r for r in rows if r.get("status") == "error"]
    bad = bound_violations(rows)
    rates = [
        (_float(r.get("nonzeros_per_second")) or 0.0, int(_float(r.get("nonzeros")) or 0), r)
        for r in rows
    ]
    lines.append("")
    if rates:
        rate, nnz, r = max(rates, key=lambda x: x[1])
        lines.append(
            f"Largest model: {r['mission']} with {nnz} nonzeros, built and loaded into HiGHS "
            f"at {rate / 1e6:.2f} M nonzeros/s; peak memory "
            f"{max(_float(x.get('peak_rss_mb')) or 0.0 for x in rows):.0f} MiB."
        )
    lines.append(
        "Bounds: every reported bound is at least the best verified objective of its mission."
        if not bad
        else "Bounds below the best verified objective: " + "; ".join(bad)
    )
    if errors:
        lines.append(f"Failed runs: {len(errors)} (see results.csv).")
    return "\n".join(lines) + "\n"


def write_figures(rows: list[Row], folder: Path, title: str) -> list[Path]:
    """Time to proof and gap against n_f per setting (the paper's Fig. 6) for family runs;
    nothing without matplotlib (``pip install 'uavdsl[plot]'``)."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return []
    fam = [r for r in rows if r.get("seed", "") != "" and r.get("fine_steps", "") != ""]
    if not fam:
        return []
    from uavdsl.results.files import write_bytes_atomic

    folder.mkdir(parents=True, exist_ok=True)
    by: dict[str, dict[int, list[Row]]] = defaultdict(lambda: defaultdict(list))
    for r in fam:
        by[r["setting"]][int(r["fine_steps"])].append(r)
    from matplotlib.ticker import MaxNLocator

    fig, (ax_t, ax_g) = plt.subplots(1, 2, figsize=(11, 4))
    styles = [("o", "-"), ("s", "--"), ("^", ":"), ("D", "-.")]
    for n, (setting, per_nf) in enumerate(sorted(by.items())):
        marker, line = styles[n % len(styles)]
        nfs = sorted(per_nf)
        med = []
        for nf in nfs:
            times = [
                _float(r.get("proof_seconds")) or math.inf
                if r.get("status") == "optimal"
                else _float(r.get("time_limit")) or math.inf
                for r in per_nf[nf]
            ]
            med.append(statistics.median(times))
        gaps = [
            100 * statistics.mean([_float(r.get("gap")) or 0.0 for r in per_nf[nf]]) for nf in nfs
        ]
        style = {"marker": marker, "linestyle": line, "label": setting, "alpha": 0.85}
        ax_t.plot(nfs, med, **style)
        ax_g.plot(nfs, gaps, **style)
    ax_t.set(
        xlabel="fine steps n_f",
        ylabel="median time to proof (s; the limit if unproven)",
        yscale="log",
        title=f"{title}: solution time",
    )
    ax_g.set(
        xlabel="fine steps n_f",
        ylabel="mean relative gap (%)",
        yscale="symlog",
        title=f"{title}: gap",
    )
    for ax in (ax_t, ax_g):
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.grid(alpha=0.3)
        ax.legend()
    fig.tight_layout()
    import io

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    plt.close(fig)
    path = folder / "time-gap-vs-fine-steps.png"
    write_bytes_atomic(path, buf.getvalue())
    return [path]


def fill_doc(doc: Path, name: str, table: str) -> None:
    """Replace the text between ``<!-- bench:NAME -->`` and ``<!-- /bench:NAME -->``."""
    from uavdsl.mission.problems import MissionError, Problem
    from uavdsl.results.files import write_text_atomic
    from uavdsl.safe_read import read_text_limited

    text = read_text_limited(doc, MAX_DOC_BYTES, "a documentation page")
    start, end = f"<!-- bench:{name} -->", f"<!-- /bench:{name} -->"
    if start not in text or end not in text:
        raise MissionError(str(doc), [Problem((), f"no `{start}` … `{end}` markers to fill")])
    head, rest = text.split(start, 1)
    _, tail = rest.split(end, 1)
    write_text_atomic(doc, f"{head}{start}\n{table}{end}{tail}")


def write_report(spec: BenchSpec, folder: Path, doc: Path | None = None) -> str:
    """summary.md and figures into ``folder`` (and the table into ``doc``); the summary."""
    from uavdsl.results.files import write_text_atomic

    rows = read_rows(folder / "results.csv")
    table = summary_markdown(rows)
    write_text_atomic(folder / "summary.md", f"# Bench {spec.name}\n\n{table}")
    write_figures(rows, folder / "figures", spec.name)
    if doc is not None:
        fill_doc(doc, spec.name, table)
    return table
