"""A time-expanded routing layer over the visit binaries (an extended valid formulation).

Per UAV a flow of one unit runs from a source through the visits it flies to a sink, on a
DAG over coarse steps: a visit node ``v(w, k)`` carries exactly ``d_{u,w}(k)``, a state node
``s(w, k)`` means "the last visit was ``w``, it is now step ``k``" (loiter arcs
``s(w, k) → s(w, k+1)``), and a travel arc ``s(w₁, k) → v(w₂, k + gap)`` needs the fewest
steps that cover ``‖p₁ − p₂‖ − δ₁ − δ₂`` at the envelope's ground speed (the same bound as the
visit conflicts, :mod:`uavdsl_plugins.core.conflicts`). Visits at one step (gap 0) are ordered
by id, so the graph has no cycle; against that order such a pair travels in one step (which
loitering extends to any later step).

Every flyable plan sends its unit through its visits in time order, so the rows cut no plan;
with integral visits the unit passes through every visited node, so the visits are one chain
of pairwise reachable steps. The LP relaxation is then a convex combination of such chains:
its visit count is at most the longest chain's, where the bare model counts visits no route
can join.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

Node = tuple[str, str, int]
"""``("v" | "s", waypoint, step)``; ``("src", "", 0)`` and ``("snk", "", 0)`` end the flow."""

SOURCE: Node = ("src", "", 0)
SINK: Node = ("snk", "", 0)


@dataclass
class RouteGraph:
    arcs: list[tuple[Node, Node]] = field(default_factory=list)
    visits: list[tuple[str, int]] = field(default_factory=list)


def route_graph(
    visits: Sequence[tuple[str, int]], gaps: Mapping[tuple[str, str], int], last_step: int
) -> RouteGraph:
    """The DAG of one UAV; ``gaps`` from :func:`~uavdsl_plugins.core.conflicts.pair_gaps`
    (pairs left out there may be visited at one step)."""
    steps: dict[str, set[int]] = {}
    for w, k in visits:
        steps.setdefault(w, set()).add(k)
    ids = sorted(steps)
    arcs: list[tuple[Node, Node]] = [(SOURCE, SINK)]
    for w, k in visits:
        arcs.append((SOURCE, ("v", w, k)))
        arcs.append((("v", w, k), ("s", w, k)))
    for w in ids:
        first = min(steps[w])
        for k in range(first, last_step + 1):
            here = ("s", w, k)
            if k < last_step:
                arcs.append((here, ("s", w, k + 1)))
            arcs.append((here, SINK))
            for w2 in ids:
                if w2 == w:
                    continue
                gap = gaps.get((min(w, w2), max(w, w2)), 0)
                if gap == 0 and w2 < w:
                    gap = 1  # same-step visits in id order only (no cycle); later ones freely
                if k + gap in steps[w2]:
                    arcs.append((here, ("v", w2, k + gap)))
    return RouteGraph(arcs, list(visits))
