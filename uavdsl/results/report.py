"""Violations, the report and the tolerances every check shares.

The solver holds rows to ~1e-6 (coefficients up to ~2e4) and the solution file rounds every
value to 9 decimals, so equalities get an absolute floor plus a part relative to the size of the
terms involved; inequalities on true norms only need a small absolute slack because the
inscribed polygons already keep the true norm inside the limit.
"""

from __future__ import annotations

from dataclasses import dataclass, field

#: Absolute slack of the difference equations (2.5)–(2.7), (2.20) (km, km/h or kg).
DYNAMICS_ABS_TOL = 1e-4
#: Relative slack of those equations, times the largest absolute term of the row.
DYNAMICS_REL_TOL = 1e-6
#: Start / end position (km).
POSITION_TOL = 1e-4
#: Speed limits and the speed band of (2.22) (km/h).
SPEED_TOL = 1e-4
#: Relative slack of the acceleration limits, times the limit.
ACCELERATION_REL_TOL = 1e-6
#: Absolute slack of the acceleration limits (km/h²); also "zero" for a grounded UAV.
ACCELERATION_ABS_TOL = 1e-4
#: Climb / descent rate limits (km/h).
RATE_TOL = 1e-6
#: Altitude limits (km); also "on the ground" means ``z ≤ ALTITUDE_TOL``.
ALTITUDE_TOL = 1e-6
#: Fuel never below ``-FUEL_TOL`` and never above the tank (kg).
FUEL_TOL = 1e-6
#: Visit distance (2.13), operating range (2.3), airspace depth (2.15') (km).
DISTANCE_TOL = 1e-6
#: Zone membership (2.30)–(2.32): a point this close to a face counts as on it (km).
ZONE_TOL = 1e-5
#: The visit's reported ``distance`` against the recomputed one (km).
DISTANCE_MATCH_TOL = 1e-6
#: Times (h): the solution's time series against the mission's grid, window edges.
TIME_TOL = 1e-9
#: A reported series (drift, speed θ) against its recomputed value (km/h).
SERIES_TOL = 1e-4
#: An objective term, the objective and the gap against their recomputed values (relative).
OBJECTIVE_TOL = 1e-6
#: A segment or arc crosses an airspace when the parameter interval inside is longer than this.
SEGMENT_MIN_LENGTH = 1e-9
#: A number of trajectory.csv against solution.json (absolute part, and relative to the value):
#: the writer prints every float exactly (``repr``), so this only forgives a re-print of the
#: file with 9 decimals (the precision of solution.json) or 12 significant digits.
CSV_ABS_TOL = 1e-9
CSV_REL_TOL = 1e-11
#: Violation lines printed by :meth:`VerifyReport.lines` before "… N more".
MAX_VIOLATION_LINES = 50


def dyn_tol(*terms: float) -> float:
    """Slack of one difference equation whose terms are ``terms``."""
    return DYNAMICS_ABS_TOL + DYNAMICS_REL_TOL * max((abs(x) for x in terms), default=0.0)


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
        return f"{head}: {self.message} (+{fmt_g(self.excess)})"


@dataclass
class VerifyReport:
    """Everything the verification found.

    ``checks`` counts the items each check looked at (so a check that silently checked nothing is
    visible), in the order the checks ran; ``skipped`` says which checks, or parts of them, did
    not apply and why.
    """

    violations: list[Violation] = field(default_factory=list)
    checks: dict[str, int] = field(default_factory=dict)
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
                status = f"{bad} violation{plural}, worst +{fmt_g(worst[name])}"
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


def fmt_g(x: float) -> str:
    """A number in messages (4 significant digits)."""
    return f"{x:.4g}"


def fmt_v(x: float) -> str:
    """A value in messages (6 significant digits)."""
    return f"{x:.6g}"


def fmt_pt(p: tuple[float, ...] | list[float]) -> str:
    """A point in messages."""
    return "(" + ", ".join(f"{x:.4f}" for x in p) + ")"
