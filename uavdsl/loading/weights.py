"""(29)–(30): the subordinate objective terms must not outweigh the smallest waypoint score."""

from __future__ import annotations

from uavdsl.contract.resolved import PluginSet
from uavdsl.mission.loaded import LoadedMission
from uavdsl.mission.problems import Problem, warning
from uavdsl.results.objective import bounds_sum


def objective_weight_problems(mission: LoadedMission, plugins: PluginSet) -> list[Problem]:
    """(29)–(30): warn when the subordinate objective terms could outweigh the smallest score.

    Each active plugin reports the largest penalty and reward of its terms; terms another
    plugin replaces (e.g. the fuel term of (3) by that of (3')) do not count.
    """
    if not mission.spec.waypoints:
        return []
    bounds = plugins.objective_bounds
    totals = bounds_sum(bounds) or (0.0, 0.0)
    smallest = min(w.score for w in mission.spec.waypoints)
    out = []
    for side, (kind, eq) in enumerate((("penalties", "(29)"), ("rewards", "(30)"))):
        parts = {term: pair[side] for term, pair in bounds.items()}
        total = totals[side]
        if total >= smallest:
            detail = ", ".join(f"{t.split('.')[-1]} {v:.3g}" for t, v in parts.items() if v)
            out.append(
                warning(
                    ("objective",),
                    f"the subordinate {kind} can add up to {total:.3g} ({detail}), not less than "
                    f"the smallest waypoint score {smallest:g} {eq}: a waypoint may be skipped "
                    "to save them; raise the M weights",
                )
            )
    return out
