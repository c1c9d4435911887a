"""Visit conflicts: visits one UAV cannot both fly, and cliques of them (valid inequalities).

A UAV that visits ``w₁`` at coarse step ``k₁`` is within ``δ₁`` of ``p₁`` then, and within
``δ₂`` of ``p₂`` at ``k₂``; in between it moves at most ``v_g |k₂ − k₁| Δt`` horizontally (the
envelope's ground speed bounds every fine step's move, see :mod:`uavdsl_plugins.core.reach`).
So the two visits conflict when ``|k₂ − k₁| < gap(w₁, w₂)``, the fewest coarse steps that
cover ``‖p₁ − p₂‖ − δ₁ − δ₂`` at that speed. With (2.14) (one visit per waypoint) every visit
of a set ``C`` of waypoints in a window of ``L`` steps is then pairwise exclusive when every
pair of ``C`` has ``gap ≥ L``: ``Σ_{w ∈ C} Σ_{k ∈ window} d_{u,w}(k) ≤ 1``.

The LP relaxation otherwise spreads fractional visits over waypoints that no route can join
(its bound counts far more visits than any flyable plan); these rows cut exactly that. We
enumerate, per UAV, window start and length ``L``, the maximal cliques of the graph of pairs
with ``gap ≥ L`` among the waypoints that have visit binaries in the window, and keep a row
only if no other row's visits contain its visits.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import networkx as nx

from uavdsl.plugin import pair_gaps

__all__ = ["MAX_WINDOW", "clique_window", "conflict_cliques", "pair_gaps"]

Visit = tuple[str, int]
"""(waypoint, coarse step)."""


#: Longest window (coarse steps) of a clique row. Longer windows tighten the root bound of the
#: 15-waypoint benchmark further (12.6 → 11.7 → 10.7 visits for no / 4-step / all windows),
#: but on a two-UAV mission (tests/data/cli/big.yaml) 4-step windows stalled HiGHS's root LP
#: (> 80 s without a bound against 10 s), while 2-step windows kept it at 10 s and the
#: quickstart's 7.1 s → 4.8 s of all windows.
MAX_WINDOW = 2


def clique_window(n_uavs: int) -> int:
    """The longest clique window for a fleet: any length for a single UAV (its rows are one
    UAV's and the root LP stays fast: 15 waypoints, T = 40 in seconds), :data:`MAX_WINDOW` for
    a fleet, where every UAV's long windows together stalled the root LP."""
    return 10**6 if n_uavs == 1 else MAX_WINDOW


def conflict_cliques(
    visits: Sequence[Visit],
    gaps: Mapping[tuple[str, str], int],
    max_rows: int = 20_000,
    max_window: int = MAX_WINDOW,
) -> list[list[Visit]]:
    """The undominated clique rows over one UAV's visit binaries (each a list of visits of
    which at most one can be flown), windows of at most ``max_window`` steps; at most
    ``max_rows`` of the largest."""
    steps: dict[str, set[int]] = {}
    for w, k in visits:
        steps.setdefault(w, set()).add(k)
    if len(steps) < 2 or not gaps:
        return []
    lo = min(k for _, k in visits)
    hi = max(k for _, k in visits)
    longest = min(max(gaps.values()), max_window)
    rows: set[frozenset[Visit]] = set()
    for length in range(1, longest + 1):
        graph = nx.Graph()
        graph.add_edges_from(pair for pair, g in gaps.items() if g >= length)
        for a in range(lo, hi - length + 2):
            window = range(a, a + length)
            active = [w for w in graph.nodes if any(k in steps[w] for k in window)]
            if len(active) < 2:
                continue
            for clique in nx.find_cliques(graph.subgraph(active)):
                if len(clique) < 2:
                    continue
                row = frozenset((w, k) for w in clique for k in window if k in steps[w])
                rows.add(row)
    kept: list[frozenset[Visit]] = []
    holding: dict[Visit, list[int]] = {}  # visit → kept rows that contain it
    for row in sorted(rows, key=lambda r: (-len(r), sorted(r))):
        probe = min(row)
        if any(row <= kept[i] for i in holding.get(probe, ())):
            continue
        for v in row:
            holding.setdefault(v, []).append(len(kept))
        kept.append(row)
        if len(kept) >= max_rows:
            break
    return [sorted(r) for r in kept]
