"""The final approach of a landing UAV: the glide-slope rows (not in the paper; docs/model.md).

An autopilot lands a fixed-wing aircraft on a straight final approach no steeper than its glide
slope ``γ_u``. The rows hold on the last ``N = approach_steps(u, Δt_f)`` fine steps before the
touchdown point ``τ_L`` (the first grounded coarse point after the flight). With ``b⁻``
non-increasing, "touchdown within ``(t, t + N]``" is ``b⁻(⟦t⟧) − b⁻(K(t))`` with
``K(t) = ⌊(t + N)/(n_f + 1)⌋``: one indicator per fine step, no new binaries.

* **Straight in**: on consecutive approach points the velocity stays on one edge ``e`` of the
  speed polygon (``heading`` binaries equal), so the mean velocity of a step has ``d_e · v̄ ≥
  v̲_u`` and every chord advances at least ``(v̲_u + d_e · w̃) Δt_f`` along ``d_e``. On the
  touchdown step the aircraft stops, the airspeed's share of the chord is half as long.
* **Glide slope**: the descent rate of an approach step is at most ``tan γ_u`` times the
  ground advance along ``d_e``, ``v̲_u + d_e · w̃(t)`` (the wind slot's drift of that step, so
  a headwind shortens the advance and a tailwind lengthens it; halved speed on the touchdown
  step), one row per edge, void off the chosen edge. So every leg and the whole approach, from
  its first point straight to the touchdown, descend no steeper than ``γ_u`` — what
  ``uavdsl verify`` checks and the exports fly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from uavdsl.plugin import TimeGrid, UavParams, approach_steps, glide_ratio


@dataclass(frozen=True)
class Approach:
    """Index lists of one landing UAV's approach rows."""

    descent: list[tuple[int, int, int]]
    """``(t, ⟦t⟧, K(t))`` for the fine steps that may be approach steps."""
    straight: list[tuple[int, int, int]]
    """``(t, a − 1, K(t))``: the pair ``(t, t + 1)`` is on the approach when touchdown falls in
    ``[a, K(t)]`` with ``a = ⌈(t + 2)/(n_f + 1)⌉``."""
    slope: float
    """``tan γ_u``."""
    big_m: float
    """Makes a row void off the approach or off the edge: at least the largest descent rate
    plus ``tan γ_u (v̲_u + w̄_u)``."""


def approach(u: UavParams, grid: TimeGrid, strongest_wind: float) -> Approach:
    """The rows' index lists and constants for a UAV that lands; ``strongest_wind`` bounds
    ``‖w̃‖`` (for the big-M)."""
    n, per = approach_steps(u, grid.dt_fine), grid.per_coarse
    descent, straight = [], []
    for t in grid.T_f_minus:
        last = min((t + n) // per, grid.steps)
        k = grid.coarse(t)
        if last > k:
            descent.append((t, k, last))
        first = math.ceil((t + 2) / per)
        if t + 1 < grid.n_fine and last >= first:
            straight.append((t, first - 1, last))
    slope = glide_ratio(u)
    big_m = u.max_descent_rate + slope * (u.min_speed + strongest_wind)
    return Approach(descent, straight, slope, big_m)
