"""The final approach of a landing UAV: the glide-slope rows (not in the paper; docs/model.md).

An autopilot lands a fixed-wing aircraft on a straight final approach no steeper than its glide
slope ``γ_u``. The rows hold on the last ``N = approach_steps(u, Δt_f)`` fine steps before the
touchdown point ``τ_L`` (the first grounded coarse point after the flight). With ``b⁻``
non-increasing, "touchdown within ``(t, t + N]``" is ``b⁻(⟦t⟧) − b⁻(K(t))`` with
``K(t) = ⌊(t + N)/(n_f + 1)⌋``: one indicator per fine step, no new binaries.

* **Glide slope** (``glide_slope``): for every edge ``e`` of the speed polygon (unit normal
  ``d_e``), ``v^{z,-}(t) ≤ tan γ_u · d_e·(r(t+1) − r(t))/Δt_f``, void unless the velocity lies
  on edge ``e`` at ``t``. ``d_e`` times the chord is at most its length whatever the wind, the
  speed or the phase, so every approach leg descends no steeper than ``γ_u``; on the chosen
  edge it is nearly the whole chord.
* **Straight in** (``glide_slope_straight``): on consecutive approach points the velocity keeps
  its edge, so the projections add up: the straight line from the approach's first point to
  the touchdown (the exported approach waypoint → ``NAV_LAND``) descends no steeper either.
* **Below stall** (``glide_slope_edgeless``, one-hot encoding only): with no edge chosen
  (``flight_dynamics``' landing phase) an approach step may not descend, except the last
  ``h̲_u`` at touchdown.

``uavdsl verify`` checks the legs and the whole approach against ``tan γ_u`` from the
trajectory.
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
    """Makes a row void off the approach or off the edge: the largest descent rate plus
    ``tan γ_u`` times the fastest ground speed ``v̄_u + w̄_u`` (the largest backward advance)."""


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
    big_m = u.max_descent_rate + slope * (u.max_speed + strongest_wind)
    return Approach(descent, straight, slope, big_m)
