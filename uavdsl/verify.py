"""Independent physics check of a solution: ``uavdsl verify``.

The model only ever sees *linearised* norms (inscribed polygons and polyhedra), big-M
disjunctions and a solver that stops at a feasibility tolerance. This module replays the plain
data of a :class:`~uavdsl.results.solution.Solution` against its mission with **true Euclidean
norms** and the paper's discrete dynamics, so that a modelling bug (a wrong sign, a missing row,
a polygon that is not inscribed) shows up as a violation instead of hiding behind the solver's
"optimal". It deliberately never touches Pyomo or the built model: everything is recomputed from
the mission file and the numbers in ``solution.json``.

Indices follow the paper: fine step ``t ∈ 0..N`` with ``N = (n_f+1)T``, coarse index
``k = t // (n_f+1)``; controls (``ax, ay, climb, descent``) act on ``[t, t+1)``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from uavdsl.mission.fleet import UavParams
from uavdsl.mission.loader import LoadedMission, load_mission_data
from uavdsl.mission.shapes import HalfSpace3, halfspaces_per_step, signed_depth
from uavdsl.results.solution import Solution, UavTrajectory
from uavdsl.timegrid import TimeGrid

# --- tolerances ------------------------------------------------------------------------------
# The solver holds rows to ~1e-6 (coefficients up to ~2e4) and the solution file rounds every
# value to 9 decimals, so equalities get an absolute floor plus a part relative to the size of
# the terms involved; inequalities on true norms only need a small absolute slack because the
# inscribed polygons already keep the true norm inside the limit.

#: Absolute slack of the difference equations (2.5)–(2.7), (2.20) (km, km/h or kg).
DYNAMICS_ABS_TOL = 1e-4
#: Relative slack of those equations, times the largest absolute term of the row.
DYNAMICS_REL_TOL = 1e-6
#: Start / end position (km).
POSITION_TOL = 1e-4
#: Speed limits and the speed band of (2.22) (km/h).
SPEED_TOL = 1e-4
#: Relative slack of the acceleration limit (2.9), times ``ā_u``.
ACCELERATION_REL_TOL = 1e-6
#: Absolute slack of the acceleration limit (km/h²); also "zero" for a grounded UAV.
ACCELERATION_ABS_TOL = 1e-4
#: Climb / descent rate limits (km/h).
RATE_TOL = 1e-6
#: Altitude limits (km); also "on the ground" means ``z ≤ ALTITUDE_TOL``.
ALTITUDE_TOL = 1e-6
#: Fuel never below ``-FUEL_TOL`` and never above the tank (kg).
FUEL_TOL = 1e-6
#: Visit distance (2.13), operating range (2.3), airspace depth (2.15') (km).
DISTANCE_TOL = 1e-6
#: The visit's reported ``distance`` against the recomputed one (km).
DISTANCE_MATCH_TOL = 1e-6
#: Times (h): visit time against its coarse step, window edges.
TIME_TOL = 1e-9
#: A segment crosses an airspace when the open parameter interval inside is longer than this.
SEGMENT_MIN_LENGTH = 1e-9
#: Violation lines printed by :meth:`VerifyReport.lines` before "… N more".
MAX_VIOLATION_LINES = 50

#: Every check, in report order.
CHECKS = (
    "format",
    "start_end",
    "motion",
    "velocity",
    "vertical",
    "speed",
    "acceleration",
    "climb",
    "altitude",
    "area",
    "fuel",
    "airborne",
    "visits",
    "range",
    "airspaces",
    "airspace_margin",
    "airspace_segments",
    "collision",  # collision section below
    "mass",
    "wind_zones",
)


@dataclass(frozen=True)
class Violation:
    """One broken rule: which check, which UAV, when (hours) and by how much."""

    check: str
    uav: str | None
    t: float | None
    """Time in hours (``None``: not tied to one instant)."""
    message: str
    excess: float
    """How far the value lies beyond its limit (in the unit of the message; ≥ 0)."""

    def line(self) -> str:
        """``UAV-1 t=0.300 h speed: |v| = 240.1 km/h > v_max 232 km/h (+8.1)``."""
        where = " ".join(
            part
            for part in (self.uav, None if self.t is None else f"t={self.t:.3f} h")
            if part is not None
        )
        head = f"{where} {self.check}" if where else self.check
        return f"{head}: {self.message} (+{_g(self.excess)})"


@dataclass
class VerifyReport:
    """Everything :func:`verify_solution` found.

    ``checks`` counts the items each check looked at (so a check that silently checked nothing is
    visible); ``skipped`` says which checks, or parts of them, did not apply and why.
    """

    violations: list[Violation] = field(default_factory=list)
    checks: dict[str, int] = field(default_factory=lambda: dict.fromkeys(CHECKS, 0))
    skipped: dict[str, str] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        """No violation at all (skipped checks do not count against it)."""
        return not self.violations

    def of(self, check: str) -> list[Violation]:
        """The violations of one check."""
        return [v for v in self.violations if v.check == check]

    def lines(self, limit: int = MAX_VIOLATION_LINES) -> list[str]:
        """Human-readable report: violations (at most ``limit``), one summary line per check."""
        out = [v.line() for v in self.violations[:limit]]
        if len(self.violations) > limit:
            out.append(f"… {len(self.violations) - limit} more")
        counts: dict[str, int] = {}
        worst: dict[str, float] = {}
        for v in self.violations:
            counts[v.check] = counts.get(v.check, 0) + 1
            worst[v.check] = max(worst.get(v.check, 0.0), v.excess)
        for name in dict.fromkeys([*self.checks, *counts, *self.skipped]):
            n = self.checks.get(name, 0)
            bad = counts.get(name, 0)
            note = f" ({self.skipped[name]})" if name in self.skipped else ""
            if bad:
                plural = "s" if bad != 1 else ""
                status = f"{bad} violation{plural}, worst +{_g(worst[name])}"
            elif n == 0 and name in self.skipped:
                out.append(f"{name}: skipped{note}")
                continue
            else:
                status = "ok"
            out.append(f"{name}: {n} checked, {status}{note}")
        total = sum(self.checks.values())
        if self.ok:
            out.append(f"verification passed: {total} items checked")
        else:
            n = len(self.violations)
            out.append(f"verification FAILED: {n} violation{'s' if n != 1 else ''}")
        return out


def _g(x: float) -> str:
    return f"{x:.4g}"


def _v(x: float) -> str:
    return f"{x:.6g}"


# --- geometry helpers (public: tested on their own) -----------------------------------------


def segment_interior(
    halfspaces: Sequence[HalfSpace3],
    p0: Sequence[float],
    p1: Sequence[float],
    shrink: float = 0.0,
) -> tuple[float, float] | None:
    """The open interval of ``s ∈ (0, 1)`` where ``p0 + s (p1 − p0)`` lies strictly inside.

    Inside means ``n_i · p(s) < o_i − shrink`` for every half-space (``shrink`` > 0 ignores
    grazing contacts within that distance, as the point check does). ``None`` when the straight
    segment does not pass through the (shrunk) interior, i.e. when the interval is empty or
    shorter than :data:`SEGMENT_MIN_LENGTH`. Sampling the end points alone cannot see a segment
    cutting a corner between two outside points; this clipping can.
    """
    lo, hi = 0.0, 1.0
    d = [p1[a] - p0[a] for a in range(3)]
    for n, o in halfspaces:
        slope = sum(n[a] * d[a] for a in range(3))
        room = o - shrink - sum(n[a] * p0[a] for a in range(3))  # need slope · s < room
        if abs(slope) < 1e-15:
            if room <= 0.0:
                return None
        elif slope > 0.0:
            hi = min(hi, room / slope)
        else:
            lo = max(lo, room / slope)
        if hi - lo <= SEGMENT_MIN_LENGTH:
            return None
    return (lo, hi)


def segment_depth(
    halfspaces: Sequence[HalfSpace3], p0: Sequence[float], p1: Sequence[float]
) -> float:
    """``min_{s∈[0,1]} signed_depth(p(s))``: how deep the segment gets (negative: inside).

    ``signed_depth`` along the segment is a maximum of affine functions of ``s``, hence convex
    and piecewise linear: its minimum lies at an end or where two of the pieces cross.
    """
    d = [p1[a] - p0[a] for a in range(3)]
    lines = [
        (sum(n[a] * d[a] for a in range(3)), sum(n[a] * p0[a] for a in range(3)) - o)
        for n, o in halfspaces
    ]
    candidates = [0.0, 1.0]
    for i, (a1, c1) in enumerate(lines):
        for a2, c2 in lines[i + 1 :]:
            if abs(a1 - a2) > 1e-15:
                s = (c2 - c1) / (a1 - a2)
                if 0.0 < s < 1.0:
                    candidates.append(s)
    return min(max(a * s + c for a, c in lines) for s in candidates)


# --- the checker -----------------------------------------------------------------------------


def _dyn_tol(*terms: float) -> float:
    return DYNAMICS_ABS_TOL + DYNAMICS_REL_TOL * max((abs(x) for x in terms), default=0.0)


@dataclass
class _Uav:
    """One UAV's trajectory together with what the checks need from the mission."""

    traj: UavTrajectory
    params: UavParams
    bands: list[tuple[int, int] | None]
    """Resolved (altitude, throttle) band indices per coarse step (``None``: none / unknown)."""


class _Checker:
    def __init__(self, sol: Solution, mission: LoadedMission) -> None:
        self.sol = sol
        self.mission = mission
        self.grid: TimeGrid = mission.grid
        self.report = VerifyReport()

    # --- bookkeeping -------------------------------------------------------------------------
    def count(self, check: str, n: int = 1) -> None:
        self.report.checks[check] = self.report.checks.get(check, 0) + n

    def fail(self, check: str, uav: str | None, t: int | None, message: str, excess: float) -> None:
        time = None if t is None else self.grid.time(t)
        self.report.violations.append(Violation(check, uav, time, message, max(excess, 0.0)))

    def fail_at_hours(
        self, check: str, uav: str | None, hours: float | None, message: str, excess: float
    ) -> None:
        self.report.violations.append(Violation(check, uav, hours, message, max(excess, 0.0)))

    def skip(self, check: str, reason: str) -> None:
        self.report.skipped[check] = reason

    # --- driver ------------------------------------------------------------------------------
    def run(self) -> VerifyReport:
        uavs = self.check_format()
        for u in uavs:
            self.check_start_end(u)
            self.check_dynamics(u)
            self.check_speed(u)
            self.check_acceleration(u)
            self.check_climb(u)
            self.check_altitude(u)
            self.check_area(u)
            self.check_fuel(u)
            self.check_airborne(u)
        self.check_visits(uavs)
        self.check_range(uavs)
        self.check_airspaces(uavs)
        check_collision(self, uavs)  # collision section below
        for u in uavs:
            self.check_mass(u)
        self.check_wind_zones(uavs)
        return self.report

    # --- format: is there anything to check, and does it fit the mission? --------------------
    def check_format(self) -> list[_Uav]:
        """Grid, UAV ids, types and series lengths; a UAV that does not fit is not replayed."""
        sol, grid = self.sol, self.grid
        tg = sol.time_grid
        self.count("format")
        if (tg.steps, tg.fine_steps) != (grid.steps, grid.fine_steps) or not math.isclose(
            tg.dt, grid.dt, rel_tol=1e-12
        ):
            self.fail(
                "format",
                None,
                None,
                f"time grid T={tg.steps}, dt={tg.dt:g} h, n_f={tg.fine_steps} differs from the "
                f"mission's T={grid.steps}, dt={grid.dt:g} h, n_f={grid.fine_steps}",
                1.0,
            )
            return []
        if not sol.uavs:
            self.fail("format", None, None, f"no trajectories to verify (status {sol.status})", 1.0)
            return []
        out: list[_Uav] = []
        n_fine, n_coarse = grid.n_fine + 1, grid.steps + 1
        seen: set[str] = set()
        for traj in sol.uavs:
            self.count("format")
            params = self.mission.uavs.get(traj.id)
            if params is None:
                self.fail("format", traj.id, None, "UAV is not part of the mission", 1.0)
                continue
            if traj.id in seen:
                self.fail("format", traj.id, None, "UAV appears twice in the solution", 1.0)
                continue
            seen.add(traj.id)
            if traj.type != params.type_name:
                self.fail(
                    "format",
                    traj.id,
                    None,
                    f"type {traj.type!r} differs from the mission's {params.type_name!r}",
                    1.0,
                )
                continue
            fine_names = ("t", "x", "y", "z", "vx", "vy", "climb", "descent", "ax", "ay", "fuel")
            bad = [
                f"{name} has {len(getattr(traj, name))}"
                for name in (*fine_names, "speed")
                if len(getattr(traj, name)) != n_fine
            ]
            bad += [
                f"{name} has {len(getattr(traj, name))}"
                for name in ("airborne", "band")
                if len(getattr(traj, name)) != n_coarse
            ]
            if bad:
                self.fail(
                    "format",
                    traj.id,
                    None,
                    f"series lengths do not fit the grid ({n_fine} fine, {n_coarse} coarse "
                    f"steps): {', '.join(bad)}",
                    1.0,
                )
                continue
            bands: list[tuple[int, int] | None] = []
            for k, b in enumerate(traj.band):
                if b is None:
                    bands.append(None)
                elif b.altitude in params.band_names and b.throttle in params.throttle_names:
                    bands.append(
                        (
                            params.band_names.index(b.altitude),
                            params.throttle_names.index(b.throttle),
                        )
                    )
                else:
                    bands.append(None)
                    self.fail(
                        "format",
                        traj.id,
                        grid.fine_of(k),
                        f"band {b.altitude}/{b.throttle} is not a band of type {params.type_name}",
                        1.0,
                    )
            out.append(_Uav(traj, params, bands))
        for uid in self.mission.uavs:
            if uid not in seen:
                self.fail("format", uid, None, "UAV of the mission has no trajectory", 1.0)
        return out

    # --- (2.1), (2.2) ------------------------------------------------------------------------
    def check_start_end(self, u: _Uav) -> None:
        """The trajectory begins at ``R^0_u`` and ends at ``R^T_u``."""
        tr, p = u.traj, u.params
        for t, target, what in ((0, p.start, "start"), (self.grid.n_fine, p.end, "end")):
            self.count("start_end")
            pos = (tr.x[t], tr.y[t], tr.z[t])
            dist = math.dist(pos, target)
            if dist > POSITION_TOL:
                self.fail(
                    "start_end",
                    tr.id,
                    t,
                    f"position {_pt(pos)} is {_v(dist)} km from the {what} {_pt(target)}",
                    dist,
                )

    # --- (2.5'), (2.6), (2.7) -----------------------------------------------------------------
    def check_dynamics(self, u: _Uav) -> None:
        """Replay the discrete equations of motion step by step.

        ``x(t+1) = x(t) + Δt_f (v(t) + w̃(t)) + Δt_f²/2 a(t)``, ``v(t+1) = v(t) + Δt_f a(t)``,
        ``z(t+1) = z(t) + Δt_f (v^{z,+}(t) − v^{z,-}(t))``. The drift ``w̃`` is the sum of every
        plugin series named ``*drift_x`` / ``*drift_y`` (e.g. a wind plugin's), 0 without one.
        """
        tr, dt = u.traj, self.grid.dt_fine
        drift_x = _drift(tr, "drift_x")
        drift_y = _drift(tr, "drift_y")
        for t in range(self.grid.n_fine):
            self.count("motion")
            self.count("velocity")
            self.count("vertical")
            for axis, pos, vel, acc, drift in (
                ("x", tr.x, tr.vx, tr.ax, drift_x),
                ("y", tr.y, tr.vy, tr.ay, drift_y),
            ):
                w = drift(t)
                terms = (pos[t], dt * vel[t], dt * w, dt * dt / 2 * acc[t])
                predicted = sum(terms)
                res = pos[t + 1] - predicted
                if abs(res) > _dyn_tol(pos[t + 1], *terms):
                    self.fail(
                        "motion",
                        tr.id,
                        t + 1,
                        f"{axis} = {_v(pos[t + 1])} km, the motion from "
                        f"t={self.grid.time(t):.3f} h gives {_v(predicted)} km",
                        abs(res),
                    )
                predicted_v = vel[t] + dt * acc[t]
                res = vel[t + 1] - predicted_v
                if abs(res) > _dyn_tol(vel[t + 1], vel[t], dt * acc[t]):
                    self.fail(
                        "velocity",
                        tr.id,
                        t + 1,
                        f"v{axis} = {_v(vel[t + 1])} km/h, the acceleration gives "
                        f"{_v(predicted_v)} km/h",
                        abs(res),
                    )
            rate = dt * (tr.climb[t] - tr.descent[t])
            predicted_z = tr.z[t] + rate
            res = tr.z[t + 1] - predicted_z
            if abs(res) > _dyn_tol(tr.z[t + 1], tr.z[t], dt * tr.climb[t], dt * tr.descent[t]):
                self.fail(
                    "vertical",
                    tr.id,
                    t + 1,
                    f"z = {_v(tr.z[t + 1])} km, climb and descent give {_v(predicted_z)} km",
                    abs(res),
                )

    # --- (2.8), (2.22) -----------------------------------------------------------------------
    def check_speed(self, u: _Uav) -> None:
        """True ``‖v‖`` against ``v̄_u``, the band speed ``θ`` while airborne, 0 on the ground.

        The polygonal linearisation of (2.22) with ``K`` directions pins ``v`` onto the boundary
        of the inscribed ``K``-gon of radius ``θ``, so the true speed may lie anywhere in
        ``[θ cos(π/K), θ]`` — that documented tolerance is what is accepted here, nothing more.
        """
        tr, p, g = u.traj, u.params, self.grid
        factor = math.cos(math.pi / self.mission.spec.linearization.directions)
        for t in range(g.n_fine + 1):
            self.count("speed")
            k = g.coarse(t)
            speed = math.hypot(tr.vx[t], tr.vy[t])
            if speed > p.max_speed + SPEED_TOL:
                self.fail(
                    "speed",
                    tr.id,
                    t,
                    f"|v| = {_v(speed)} km/h > v_max {_v(p.max_speed)} km/h",
                    speed - p.max_speed,
                )
            band = u.bands[k]
            if tr.airborne[k] != 1:
                if speed > SPEED_TOL:
                    self.fail("speed", tr.id, t, f"|v| = {_v(speed)} km/h on the ground", speed)
                continue
            if band is None:
                continue  # reported by `airborne` / `format`
            i, j = band
            theta = tr.speed[t]
            allowed = {p.throttle_speeds[j], p.band_speeds[i][j]}
            if all(abs(theta - a) > SPEED_TOL for a in allowed):
                self.fail(
                    "speed",
                    tr.id,
                    t,
                    f"speed θ = {_v(theta)} km/h is not the speed of band "
                    f"{p.band_names[i]}/{p.throttle_names[j]} "
                    f"({' or '.join(_v(a) for a in sorted(allowed))} km/h)",
                    min(abs(theta - a) for a in allowed),
                )
            if speed > theta + SPEED_TOL:
                self.fail(
                    "speed",
                    tr.id,
                    t,
                    f"|v| = {_v(speed)} km/h > band speed θ {_v(theta)} km/h",
                    speed - theta,
                )
            elif speed < theta * factor - SPEED_TOL:
                self.fail(
                    "speed",
                    tr.id,
                    t,
                    f"|v| = {_v(speed)} km/h < θ cos(π/K) = {_v(theta * factor)} km/h "
                    f"(θ {_v(theta)} km/h)",
                    theta * factor - speed,
                )

    # --- (2.9) with the take-off-roll gate ---------------------------------------------------
    def check_acceleration(self, u: _Uav) -> None:
        """True ``‖a‖ ≤ ā_u`` on every step, and ``a = 0`` where the UAV may not move.

        The core gates the acceleration with ``b(⟦t⟧)``, except on the last fine step before a
        coarse step, where the take-off roll may accelerate: there it is 1 when the UAV is
        airborne on either of the two coarse steps (see the module doc of the core plugin).
        """
        tr, p, g = u.traj, u.params, self.grid
        limit = p.max_acceleration
        for t in range(g.n_fine):
            self.count("acceleration")
            k = g.coarse(t)
            acc = math.hypot(tr.ax[t], tr.ay[t])
            if acc > limit * (1 + ACCELERATION_REL_TOL) + ACCELERATION_ABS_TOL:
                self.fail(
                    "acceleration",
                    tr.id,
                    t,
                    f"|a| = {_v(acc)} km/h² > a_max {_v(limit)} km/h²",
                    acc - limit,
                )
            movable = tr.airborne[k] == 1 or (
                g.is_last_fine_of_coarse(t) and k + 1 <= g.steps and tr.airborne[k + 1] == 1
            )
            if not movable and acc > ACCELERATION_ABS_TOL:
                self.fail(
                    "acceleration",
                    tr.id,
                    t,
                    f"|a| = {_v(acc)} km/h² on the ground, outside a take-off roll",
                    acc,
                )

    # --- climb / descent bounds --------------------------------------------------------------
    def check_climb(self, u: _Uav) -> None:
        """``0 ≤ v^{z,+} ≤ v̄^{z,+}_u`` and ``0 ≤ v^{z,-} ≤ v̄^{z,-}_u``; with ``flight_dynamics``
        the band's rates (2.25), (2.26) and the lowest band's descent rate in the phases."""
        tr, p = u.traj, u.params
        banded = "flight_dynamics" in self.mission.active
        for t in range(self.grid.n_fine):
            self.count("climb")
            k = self.grid.coarse(t)
            climb_top, descent_top = p.max_climb_rate, p.max_descent_rate
            if banded:
                band = u.bands[k]
                if band is not None:
                    climb_top = min(climb_top, p.climb_rates[band[0]][band[1]])
                    descent_top = p.descent_rates[band[0]][band[1]]
                elif tr.airborne[k] == 1:
                    climb_top = min(climb_top, p.initial_climb_rate)
                    descent_top = max(p.descent_rates[0])
                else:
                    climb_top, descent_top = min(climb_top, p.initial_climb_rate), 0.0
            for name, value, top in (
                ("climb", tr.climb[t], climb_top),
                ("descent", tr.descent[t], descent_top),
            ):
                if value < -RATE_TOL:
                    self.fail("climb", tr.id, t, f"{name} rate {_v(value)} km/h < 0", -value)
                elif value > top + RATE_TOL:
                    self.fail(
                        "climb",
                        tr.id,
                        t,
                        f"{name} rate {_v(value)} km/h > max {_v(top)} km/h",
                        value - top,
                    )

    # --- (2.4), (2.23) -----------------------------------------------------------------------
    def check_altitude(self, u: _Uav) -> None:
        """On the ground ``z = 0``; airborne ``z`` within the chosen altitude band and below
        ``min(h̄_u, area max z)``."""
        tr, p, g = u.traj, u.params, self.grid
        ceiling = min(p.max_altitude, self.mission.spec.area.max[2])
        for t in range(g.n_fine + 1):
            self.count("altitude")
            k = g.coarse(t)
            z = tr.z[t]
            if tr.airborne[k] != 1:
                if z > ALTITUDE_TOL:
                    self.fail("altitude", tr.id, t, f"z = {_v(z)} km on the ground", z)
                continue
            if z > ceiling + ALTITUDE_TOL:
                self.fail(
                    "altitude", tr.id, t, f"z = {_v(z)} km > ceiling {_v(ceiling)} km", z - ceiling
                )
            band = u.bands[k]
            if band is None:
                top = p.band_ceilings[0]  # take-off / landing phase: within the lowest band
                if k in self.phase_steps(u) and z > top + ALTITUDE_TOL:
                    self.fail(
                        "altitude",
                        tr.id,
                        t,
                        f"z = {_v(z)} km above the lowest band ({_v(top)} km) in a take-off or "
                        "landing phase",
                        z - top,
                    )
                continue
            i = band[0]
            lo, hi = p.band_floors[i], p.band_ceilings[i]
            if z < lo - ALTITUDE_TOL:
                self.fail(
                    "altitude",
                    tr.id,
                    t,
                    f"z = {_v(z)} km < floor {_v(lo)} km of {p.band_names[i]}",
                    lo - z,
                )
            elif z > hi + ALTITUDE_TOL:
                self.fail(
                    "altitude",
                    tr.id,
                    t,
                    f"z = {_v(z)} km > ceiling {_v(hi)} km of {p.band_names[i]}",
                    z - hi,
                )

    def check_area(self, u: _Uav) -> None:
        """Every position lies inside the mission box (the core's variable bounds)."""
        tr = u.traj
        lo, hi = self.mission.spec.area.min, self.mission.spec.area.max
        for t in range(self.grid.n_fine + 1):
            self.count("area")
            pos = (tr.x[t], tr.y[t], tr.z[t])
            out = max(max(lo[a] - pos[a], pos[a] - hi[a]) for a in range(3))
            if out > DISTANCE_TOL:
                self.fail(
                    "area",
                    tr.id,
                    t,
                    f"position {_pt(pos)} lies outside the area {_pt(lo)}–{_pt(hi)}",
                    out,
                )

    # --- (2.19), (2.20) ----------------------------------------------------------------------
    def check_fuel(self, u: _Uav) -> None:
        """Full tank at the start, the balance (2.20) on every step, never empty, never overfull.

        A ``mass_dynamics`` plugin replaces (2.19)–(2.20) with its own fuel model, which this
        module does not know; then only the bounds are checked.
        """
        tr, p, g = u.traj, u.params, self.grid
        if "mass_dynamics" in self.mission.active:
            self.check_mass_fuel(u)
        else:
            self.count("fuel")
            if abs(tr.fuel[0] - p.fuel_capacity) > _dyn_tol(p.fuel_capacity):
                self.fail(
                    "fuel",
                    tr.id,
                    0,
                    f"fuel {_v(tr.fuel[0])} kg at the start, "
                    f"the tank holds {_v(p.fuel_capacity)} kg",
                    abs(tr.fuel[0] - p.fuel_capacity),
                )
            dt = g.dt_fine
            for t in range(g.n_fine):
                k = g.coarse(t)
                band = u.bands[k]
                if tr.airborne[k] == 1 and band is None:
                    continue  # unknown burn; reported by `airborne`
                burn = 0.0 if band is None else p.fuel_flow[band[0]][band[1]]
                self.count("fuel")
                climb_burn = dt * p.climb_fuel * tr.climb[t]
                predicted = tr.fuel[t] - climb_burn - dt * burn
                res = tr.fuel[t + 1] - predicted
                if abs(res) > _dyn_tol(tr.fuel[t + 1], tr.fuel[t], climb_burn, dt * burn):
                    self.fail(
                        "fuel",
                        tr.id,
                        t + 1,
                        f"fuel {_v(tr.fuel[t + 1])} kg, the balance from t={g.time(t):.3f} h "
                        f"gives {_v(predicted)} kg",
                        abs(res),
                    )
        for t in range(g.n_fine + 1):
            self.count("fuel")
            f = tr.fuel[t]
            if f < -FUEL_TOL:
                self.fail("fuel", tr.id, t, f"fuel {_v(f)} kg < 0", -f)
            elif f > p.fuel_capacity + FUEL_TOL:
                self.fail(
                    "fuel",
                    tr.id,
                    t,
                    f"fuel {_v(f)} kg > tank {_v(p.fuel_capacity)} kg",
                    f - p.fuel_capacity,
                )

    def phase_steps(self, u: _Uav) -> set[int]:
        """Coarse steps of the take-off and landing phases of ``flight_dynamics`` (Sect. 2.1):
        the first and last ``t̄_u`` airborne steps, where no band and no minimum speed apply."""
        if "flight_dynamics" not in self.mission.active:
            return set()
        from uavdsl_plugins.flight_dynamics.plugin import min_speed_steps

        ones = [k for k, b in enumerate(u.traj.airborne) if b == 1]
        if not ones:
            return set()
        steps = min_speed_steps(u.params, self.grid, self.mission.config("flight_dynamics"))
        return set(ones[:steps]) | set(ones[-steps:] if steps else [])

    def check_mass_fuel(self, u: _Uav) -> None:
        """(2.20i)–(2.20iv): airborne ``g(t+1) = g(t) − Δt_f (ξ v^{z,+} + η + φ^fuel g(t))``,
        on the ground constant; the take-off fuel is free ((2.19) is dropped)."""
        from uavdsl_plugins.mass_dynamics.plugin import MassParams

        tr, p, g = u.traj, u.params, self.grid
        mp = MassParams(p, self.mission.config("mass_dynamics"))
        dt = g.dt_fine
        for t in range(g.n_fine):
            k = g.coarse(t)
            self.count("fuel")
            if tr.airborne[k] != 1:
                predicted = tr.fuel[t]
            else:
                band = u.bands[k]
                eta = 0.0 if band is None else p.fuel_flow[band[0]][band[1]]
                burn = p.climb_fuel * tr.climb[t] + eta + mp.phi_fuel * tr.fuel[t]
                predicted = tr.fuel[t] - dt * burn
            res = tr.fuel[t + 1] - predicted
            if abs(res) > _dyn_tol(tr.fuel[t + 1], tr.fuel[t]):
                self.fail(
                    "fuel",
                    tr.id,
                    t + 1,
                    f"fuel {_v(tr.fuel[t + 1])} kg, (2.20i)–(2.20iv) give {_v(predicted)} kg",
                    abs(res),
                )

    def check_mass(self, u: _Uav) -> None:
        """``mass_dynamics``: ceiling (2.27), speed caps (2.28) (and the share of ``v̄_u`` in the
        take-off/landing phases), acceleration cap (2.29), all at the solution's fuel."""
        if "mass_dynamics" not in self.mission.active:
            self.skip("mass", "mass_dynamics is not active")
            return
        from uavdsl_plugins.mass_dynamics.plugin import MassParams

        tr, p, g = u.traj, u.params, self.grid
        mp = MassParams(p, self.mission.config("mass_dynamics"))
        for t in range(g.n_fine + 1):
            k = g.coarse(t)
            if tr.airborne[k] != 1:
                continue
            self.count("mass")
            fuel = tr.fuel[t]
            ceiling = min(p.max_altitude, mp.ceiling(fuel))
            if tr.z[t] > ceiling + ALTITUDE_TOL:
                self.fail(
                    "mass",
                    tr.id,
                    t,
                    f"z = {_v(tr.z[t])} km > (2.27) ceiling {_v(ceiling)} km at {_v(fuel)} kg",
                    tr.z[t] - ceiling,
                )
            band = u.bands[k]
            top = mp.factor(fuel) * (p.band_max_speeds[band[0]] if band else p.max_speed)
            speed = math.hypot(tr.vx[t], tr.vy[t])
            if speed > top + SPEED_TOL:
                self.fail(
                    "mass",
                    tr.id,
                    t,
                    f"|v| = {_v(speed)} km/h > (2.28) cap {_v(top)} km/h at {_v(fuel)} kg",
                    speed - top,
                )
            if t < g.n_fine:
                acc_top = mp.factor(fuel) * mp.acceleration
                acc = math.hypot(tr.ax[t], tr.ay[t])
                if acc > acc_top * (1 + ACCELERATION_REL_TOL) + ACCELERATION_ABS_TOL:
                    self.fail(
                        "mass",
                        tr.id,
                        t,
                        f"|a| = {_v(acc)} km/h² > (2.29) cap {_v(acc_top)} km/h² at {_v(fuel)} kg",
                        acc - acc_top,
                    )

    def check_wind_zones(self, uavs: Sequence[_Uav]) -> None:
        """Wind zones: a zone flag 1 means every fine point of that step lies inside the zone
        (the corrected (2.30)–(2.32)), 0 means none lies strictly inside; no drift on the ground."""
        cfg = self.mission.config("wind") if "wind" in self.mission.active else None
        if cfg is None or not getattr(cfg, "zones", None):
            self.skip("wind_zones", "no wind zones")
            return
        from uavdsl.mission.shapes import halfspaces_at_step, signed_depth

        g = self.grid
        for u in uavs:
            tr = u.traj
            for zone in cfg.zones:
                flags = tr.series.get(f"wind.zone_{zone.id}")
                if flags is None:
                    continue
                for k, flag in enumerate(flags):
                    hs = halfspaces_at_step(zone, g, k)
                    for t in g.fine_in(k):
                        self.count("wind_zones")
                        depth = 0.0 if hs is None else signed_depth(hs, (tr.x[t], tr.y[t], tr.z[t]))
                        if flag and (hs is None or depth > DISTANCE_TOL):
                            self.fail(
                                "wind_zones",
                                tr.id,
                                t,
                                f"flagged inside zone {zone.id} but {_v(depth)} km outside",
                                depth,
                            )
                        elif not flag and depth < -DISTANCE_TOL:
                            self.fail(
                                "wind_zones",
                                tr.id,
                                t,
                                f"{_v(-depth)} km inside zone {zone.id} without its wind",
                                -depth,
                            )
            drift_x, drift_y = _drift(tr, "drift_x"), _drift(tr, "drift_y")
            for t in range(g.n_fine):
                k = g.coarse(t)
                grounded = tr.airborne[k] != 1 and tr.airborne[min(k + 1, g.steps)] != 1
                drift = math.hypot(drift_x(t), drift_y(t))
                if grounded and drift > SPEED_TOL:
                    self.fail(
                        "wind_zones", tr.id, t, f"drift {_v(drift)} km/h on the ground", drift
                    )

    # --- (2.10)–(2.12), (2.21) ---------------------------------------------------------------
    def check_airborne(self, u: _Uav) -> None:
        """One flight: the flags read ``0…0 1…1 0…0``; a band is set exactly while airborne."""
        tr, g = u.traj, self.grid
        self.count("airborne")
        flags = tr.airborne
        odd = [k for k, b in enumerate(flags) if b not in (0, 1)]
        for k in odd:
            self.fail(
                "airborne", tr.id, g.fine_of(k), f"airborne flag {flags[k]} is not 0 or 1", 1.0
            )
        ones = [k for k, b in enumerate(flags) if b == 1]
        if ones:
            gaps = [k for k in range(ones[0], ones[-1] + 1) if flags[k] != 1]
            if gaps:
                self.fail(
                    "airborne",
                    tr.id,
                    g.fine_of(gaps[0]),
                    f"lands and takes off again: airborne {''.join(map(str, flags))} has a gap at "
                    f"coarse step(s) {', '.join(map(str, gaps))}",
                    float(len(gaps)),
                )
        phases = self.phase_steps(u)
        for k in range(g.steps + 1):
            self.count("airborne")
            has_band = tr.band[k] is not None
            if flags[k] == 1 and not has_band and k not in phases:
                self.fail("airborne", tr.id, g.fine_of(k), "airborne without a band", 1.0)
            elif flags[k] != 1 and has_band:
                self.fail("airborne", tr.id, g.fine_of(k), "band set on the ground", 1.0)

    # --- (2.13), (2.14) ----------------------------------------------------------------------
    def check_visits(self, uavs: Sequence[_Uav]) -> None:
        """Each visit: a known waypoint, inside its window, within ``δ_{u,w}`` (true 3-D distance)
        at its coarse step, reported distance and score correct; every waypoint at most once."""
        g, spec = self.grid, self.mission.spec
        index = {w.id: i for i, w in enumerate(spec.waypoints)}
        by_waypoint: dict[str, list[str]] = {}
        for u in uavs:
            tr = u.traj
            for visit in tr.visits:
                self.count("visits")
                by_waypoint.setdefault(visit.waypoint, []).append(tr.id)
                if visit.waypoint not in index:
                    self.fail_at_hours(
                        "visits",
                        tr.id,
                        visit.time,
                        f"waypoint {visit.waypoint!r} does not exist",
                        1.0,
                    )
                    continue
                wi = index[visit.waypoint]
                wp = spec.waypoints[wi]
                k = visit.step
                if not 0 <= k <= g.steps:
                    self.fail_at_hours(
                        "visits", tr.id, visit.time, f"{wp.id}: step {k} outside 0..{g.steps}", 1.0
                    )
                    continue
                at = g.coarse_time(k)
                if abs(visit.time - at) > TIME_TOL:
                    self.fail(
                        "visits",
                        tr.id,
                        g.fine_of(k),
                        f"{wp.id}: time {visit.time:g} h is not the time {at:g} h of step {k}",
                        abs(visit.time - at),
                    )
                opens, closes = wp.window or (0.0, g.horizon)
                if at < opens - TIME_TOL or at > closes + TIME_TOL:
                    self.fail(
                        "visits",
                        tr.id,
                        g.fine_of(k),
                        f"{wp.id}: visited outside its window [{opens:g}, {closes:g}] h",
                        max(opens - at, at - closes),
                    )
                t = g.fine_of(k)
                pos = (tr.x[t], tr.y[t], tr.z[t])
                dist = math.dist(pos, wp.position)
                radius = _sensor_radius(self.mission, wi, u.params)
                if dist > radius + DISTANCE_TOL:
                    self.fail(
                        "visits",
                        tr.id,
                        t,
                        f"{wp.id}: distance {_v(dist)} km > radius {_v(radius)} km",
                        dist - radius,
                    )
                if abs(visit.distance - dist) > DISTANCE_MATCH_TOL:
                    self.fail(
                        "visits",
                        tr.id,
                        t,
                        f"{wp.id}: reported distance {_v(visit.distance)} km, true {_v(dist)} km",
                        abs(visit.distance - dist),
                    )
                if abs(visit.score - wp.score) > 1e-9:
                    self.fail(
                        "visits",
                        tr.id,
                        t,
                        f"{wp.id}: reported score {visit.score:g}, the waypoint's is {wp.score:g}",
                        abs(visit.score - wp.score),
                    )
        for w, who in by_waypoint.items():
            if len(who) > 1:
                self.fail(
                    "visits",
                    None,
                    None,
                    f"{w} visited {len(who)} times (by {', '.join(who)})",
                    len(who) - 1,
                )

    # --- (2.3), (2.3') -----------------------------------------------------------------------
    def check_range(self, uavs: Sequence[_Uav]) -> None:
        """Horizontal distance to the ground station within the range at every fine point:
        ``ϱ_u`` (mode ``constant``, (2.3)) or ``ϱ^alt z + ϱ̃^init`` at the point's altitude
        (mode ``altitude``, (2.3'))."""
        if "operating_range" not in self.mission.active:
            self.skip("range", "operating_range is not active")
            return
        cfg = self.mission.config("operating_range")
        mode = getattr(cfg, "mode", "constant")
        if mode not in ("constant", "altitude"):
            self.skip("range", f"mode {mode!r} is not checked")
            return
        from uavdsl_plugins.operating_range.plugin import (  # type: ignore[import-not-found]
            range_at,
        )

        for u in uavs:
            tr, p = u.traj, u.params
            gs = p.ground_station
            for t in range(self.grid.n_fine + 1):
                self.count("range")
                rho = float(range_at(cfg, p.id, p.type_name, tr.z[t]))
                d = math.hypot(tr.x[t] - gs[0], tr.y[t] - gs[1])
                if d > rho + DISTANCE_TOL:
                    at = f" at altitude {_v(tr.z[t])} km" if mode == "altitude" else ""
                    self.fail(
                        "range",
                        tr.id,
                        t,
                        f"{_v(d)} km from the ground station > range {_v(rho)} km{at}",
                        d - rho,
                    )

    # --- (2.15'), (2.16') --------------------------------------------------------------------
    def check_airspaces(self, uavs: Sequence[_Uav]) -> None:
        """No fine point inside a restricted airspace, none inside its margin and, with
        ``inter_sample``, no straight segment between consecutive fine points through it."""
        if "airspaces" not in self.mission.active:
            for name in ("airspaces", "airspace_margin", "airspace_segments"):
                self.skip(name, "airspaces is not active")
            return
        from uavdsl_plugins.airspaces.plugin import (  # type: ignore[import-not-found]
            margin_for,
        )

        cfg = self.mission.config("airspaces")
        g = self.grid
        # Time-varying airspaces (11): fine point t and the segment [t, t+1] are checked against
        # the shape of coarse step ⌊t⌋ (what the model holds them to); absent there: no check.
        zones = [(q.id, halfspaces_per_step(q, g)) for q in cfg.zones]
        segments = bool(cfg.inter_sample)
        if not segments:
            self.skip("airspace_segments", "inter_sample is off (the paper's formulation)")
        n = g.n_fine
        for u in uavs:
            tr, p = u.traj, u.params
            pad = float(margin_for(cfg, p.max_acceleration, g.dt_fine))
            if pad <= 0:
                self.skip("airspace_margin", "no margin configured")
            pts = [(tr.x[t], tr.y[t], tr.z[t]) for t in range(n + 1)]
            for qid, steps in zones:
                for t, pos in enumerate(pts):
                    hs = steps[g.coarse(t)]
                    if hs is None:
                        continue
                    self.count("airspaces")
                    depth = signed_depth(hs, pos)
                    if depth < -DISTANCE_TOL:
                        self.fail(
                            "airspaces",
                            tr.id,
                            t,
                            f"position {_pt(pos)} lies {_v(-depth)} km inside airspace {qid}",
                            -depth,
                        )
                    elif pad > 0:
                        self.count("airspace_margin")
                        if depth < pad - DISTANCE_TOL:
                            self.fail(
                                "airspace_margin",
                                tr.id,
                                t,
                                f"position {_pt(pos)} is {_v(depth)} km from airspace {qid}, "
                                f"within its margin {_v(pad)} km",
                                pad - depth,
                            )
                if not segments:
                    continue
                for t in range(n):
                    hs = steps[g.coarse(t)]
                    if hs is None:
                        continue
                    self.count("airspace_segments")
                    if segment_interior(hs, pts[t], pts[t + 1], shrink=DISTANCE_TOL) is None:
                        continue
                    depth = segment_depth(hs, pts[t], pts[t + 1])
                    self.fail(
                        "airspace_segments",
                        tr.id,
                        t,
                        f"segment to t={g.time(t + 1):.3f} h passes {_v(-depth)} km deep "
                        f"through airspace {qid}",
                        -depth,
                    )


def _pt(p: Sequence[float]) -> str:
    return "(" + ", ".join(f"{x:.4f}" for x in p) + ")"


def _drift(tr: UavTrajectory, suffix: str) -> Callable[[int], float]:
    """Sum of every plugin series whose name ends with ``suffix`` (0 where absent or null)."""
    series = [values for name, values in tr.series.items() if name.endswith(suffix)]

    def at(t: int) -> float:
        total = 0.0
        for values in series:
            if t < len(values) and values[t] is not None:
                total += float(values[t])
        return total

    return at


def _sensor_radius(mission: LoadedMission, w_index: int, u: UavParams) -> float:
    """``δ_{u,w}``, resolved exactly as the core plugin does (waypoint, UAV id, type, default)."""
    from uavdsl_plugins.core.plugin import sensor_radius  # type: ignore[import-not-found]

    return float(sensor_radius(mission, w_index, u))


# --- collision: (2.17), (2.18) ---------------------------------------------------------------
# Kept apart from the checks above: owned by the ``collision`` plugin.

#: Safety box (2.17): an axis counts as separated when ``|Δ| ≥ ε_axis − COLLISION_TOL`` (km).
COLLISION_TOL = 1e-6


def check_collision(checker: _Checker, uavs: Sequence[_Uav]) -> None:
    """(2.17)–(2.18): every pair the ``collision`` section names keeps the safety box at every
    fine point where both are airborne (``airborne[k] = 1`` for both): on at least one axis the
    true coordinate difference is at least ``ε_axis``. Between fine points nothing is checked
    (the plugin does not enforce it either)."""
    mission = checker.mission
    if "collision" not in mission.active:
        checker.skip("collision", "collision is not active")
        return
    from uavdsl_plugins.collision.plugin import (  # type: ignore[import-not-found]
        pair_list,
    )

    cfg = mission.config("collision")
    eps = [float(e) for e in cfg.safety]
    g = checker.grid
    by_id = {u.traj.id: u.traj for u in uavs}
    for a, b in pair_list(cfg, [u.id for u in mission.spec.uavs]):
        if a not in by_id or b not in by_id:
            continue  # reported by `format`
        ta, tb = by_id[a], by_id[b]
        for t in range(g.n_fine + 1):
            k = g.coarse(t)
            if ta.airborne[k] != 1 or tb.airborne[k] != 1:
                continue
            checker.count("collision")
            gap = [
                abs(pa - pb)
                for pa, pb in zip(
                    (ta.x[t], ta.y[t], ta.z[t]), (tb.x[t], tb.y[t], tb.z[t]), strict=True
                )
            ]
            if any(gap[i] >= eps[i] - COLLISION_TOL for i in range(3)):
                continue
            checker.fail(
                "collision",
                a,
                t,
                f"{b} within the safety box: |Δ| = {_pt(gap)} km, ε = {_pt(eps)} km",
                min(eps[i] - gap[i] for i in range(3)),
            )


def verify_solution(sol: Solution, mission: LoadedMission | None = None) -> VerifyReport:
    """Replay ``sol`` against ``mission`` (default: the mission embedded in the solution).

    Raises :class:`~uavdsl.mission.problems.MissionError` when the embedded mission does not
    load any more (e.g. a plugin it used is not installed).
    """
    loaded = mission if mission is not None else load_mission_data(sol.mission)
    return _Checker(sol, loaded).run()


__all__ = [
    "CHECKS",
    "VerifyReport",
    "Violation",
    "segment_depth",
    "segment_interior",
    "verify_solution",
]
