"""Plugin ``wind``: horizontal wind drift ``w̃_u(t)`` of (2.5') from three sources that add up.

* ``uniform`` — the paper's (2.5): one wind everywhere, ``w̄(t) b_u(⟦t⟧)``;
* ``bands`` — (12): wind per altitude interval, mapped onto each UAV type's own altitude bands
  ``l`` and selected by the band binaries, ``Σ_{l,j} (1−μ) w_l(⟦t⟧) s_{u,l,j}(⟦t⟧) + μ w_l(⌈t⌉)
  s_{u,l,j}(⌈t⌉)``;
* ``zones`` — (13), (2.30)–(2.34): polyhedral wind zones (which may move or exist only for a
  while, see :mod:`uavdsl.mission.shapes`), ``Σ_p (1−μ) w_p(⌊t⌋) ω_{u,p}(⌊t⌋) + μ w_p(⌈t⌉)
  ω_{u,p}(⌈t⌉)``.

Wind vectors are constant or given per coarse step; between coarse steps they are blended by
``μ(t)`` like the paper's binaries. Every wind adds to the UAV's ground speed, so ``derive``
raises each envelope's ``max_ground_speed`` by the strongest wind the UAV can meet (the reach
boxes, and every big-M derived from them, stay valid).

**A correction of the paper's zones.** (2.30)–(2.32) force the UAV outside a zone when
``ω_{u,p} = 0``, but nothing forces it inside when ``ω = 1``: a UAV could take a zone's tailwind
anywhere. ``zone_inside`` adds ``n_{p,i}·r_u(t) ≤ n^{rhs}_{p,i} + M(1 − ω_{u,p}(k))`` on the fine
points of step ``k``, so ``ω = 1`` means inside. Hence on every coarse step all fine points are
inside a zone or all outside one of its faces: a zone boundary is crossed between the last fine
point of a step and the next coarse point. (2.31) is relaxed by ``1 − b_u(k)`` so that a UAV
parked on the ground inside a zone (no wind by (2.33)) stays feasible, and (2.33) is written
``Σ_p ω_{u,p} ≤ b_u`` (zones share no interior volume, checked at validation), so a UAV on a
shared face takes at most one zone's wind.

Components: ``drift_x, drift_y[u,t]`` (w̃, km/h) with ``drift[u,t,axis]`` defining them;
zone binaries ``outside[u,p,k,i]`` (``1 − w_{u,p,i}``: the shared disjunction
:class:`uavdsl.assembly.outside.OutsideOneFace`) and ``omega[u,p,k]`` (``ω_{u,p}``), rows
``zone_sides`` (2.30), ``zone_inside`` (correction), ``zone_outside`` (2.31), ``zone_all_sides``
(2.32), ``zone_airborne`` (2.33). (u, p, k) on which the zone does not exist, the UAV cannot be
airborne, or whose reach boxes lie outside the zone get no variables (``ω ≡ 0``).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Annotated, Any

import pyomo.environ as pyo
from pydantic import Discriminator, Field, Tag, model_validator

from uavdsl.plugin import (
    BuildContext,
    HalfSpace3,
    HeldPoint,
    Identifier,
    Km,
    LoadedMission,
    MapZone,
    ModelSize,
    OutsideOneFace,
    Plugin,
    Problem,
    Section,
    ShapeSpec,
    Speed,
    TimeGrid,
    UavParams,
    VerifyContext,
    Views,
    Violation,
    box_max_dot,
    error,
    family,
    halfspaces_per_step,
    interior_volume,
    shape_zone,
    warning,
)
from uavdsl_plugins.wind.size import wind_size

# --- the section --------------------------------------------------------------------------------


class WindFrom(Section):
    """A wind given the meteorological way: its speed and the direction it blows from."""

    speed: Annotated[Speed, Field(ge=0)]
    """Wind speed (km/h, or a string such as ``"20 kn"``)."""
    from_deg: float
    """Direction the wind comes FROM, degrees clockwise from north (+y): 270 is a westerly
    wind, which blows towards +x. The vector is ``−speed · (sin θ, cos θ)``."""


def _vector_kind(value: Any) -> str:
    return "from" if isinstance(value, dict | WindFrom) else "xy"


def _value_kind(value: Any) -> str:
    """A list of lists / mappings is one wind per step; anything else is one wind (so that a
    mistake is reported by the form it was meant to be, not by every form at once)."""
    many = (
        isinstance(value, list)
        and bool(value)
        and isinstance(value[0], list | tuple | dict | WindFrom)
    )
    return "per_step" if many else "one"


WindVector = Annotated[
    Annotated[tuple[Speed, Speed], Tag("xy")] | Annotated[WindFrom, Tag("from")],
    Discriminator(_vector_kind),
]
"""``[wx, wy]`` (km/h or unit strings) or ``{speed, from_deg}``."""
WindValue = Annotated[
    Annotated[WindVector, Tag("one")] | Annotated[list[WindVector], Tag("per_step")],
    Discriminator(_value_kind),
]
"""One wind for the whole horizon, or a list of ``T + 1`` winds, one per coarse step ``k``."""


def _any_of(schema: dict[str, Any]) -> None:
    """Show the discriminated unions as ``anyOf`` (their branches exclude each other anyway), the
    form editors and ``uavdsl docs`` render as "A or B"."""
    for key, value in list(schema.items()):
        if isinstance(value, dict):
            _any_of(value)
        elif isinstance(value, list):
            for item in value:
                if isinstance(item, dict):
                    _any_of(item)
        if key == "oneOf":
            schema["anyOf"] = schema.pop("oneOf")


def _wind_field(**kwargs: Any) -> Any:
    return Field(json_schema_extra=_any_of, **kwargs)


class WindBand(Section):
    """Wind in an altitude interval (12)."""

    floor: Km
    """Bottom of the interval (km)."""
    ceiling: Km
    """Top of the interval (km)."""
    wind: WindValue = _wind_field()
    """Wind ``w_l`` in the interval: ``[wx, wy]`` (km/h), ``{speed, from_deg}``, or a list of
    ``T + 1`` of them, one per coarse step (blended by ``μ`` in between)."""

    @model_validator(mode="after")
    def _ordered(self) -> WindBand:
        if not self.floor < self.ceiling:
            raise ValueError("floor must lie below ceiling")
        return self


class WindZone(ShapeSpec):
    """A polyhedral wind zone (13): an id, one convex shape (which may move or exist only during
    ``active``) and the wind inside it."""

    id: Identifier
    """Unique name; the solution's series ``wind.zone_<id>`` flags the steps a UAV is inside."""
    wind: WindValue = _wind_field()
    """Wind ``w_p`` inside the zone: ``[wx, wy]`` (km/h), ``{speed, from_deg}``, or a list of
    ``T + 1`` of them, one per coarse step (blended by ``μ`` in between)."""


class WindConfig(Section):
    """Horizontal wind (Sect. 2.5). ``uniform``, ``bands`` and ``zones`` may be combined; their
    drifts add up (usually give one of them)."""

    uniform: WindValue | None = _wind_field(default=None)
    """The paper's (2.5): the same wind everywhere while airborne, ``[wx, wy]`` (km/h),
    ``{speed, from_deg}``, or a list of ``T + 1`` of them, one per coarse step."""
    bands: list[WindBand] = Field(default_factory=list)
    """(12): wind per altitude interval. Intervals must not overlap; above, below and between
    them there is no wind. Every altitude band of every UAV type must lie in one interval of
    uniform wind (calm counts as one): its binaries ``s_{u,l,j}`` select the band's wind."""
    zones: list[WindZone] = Field(default_factory=list)
    """(13), (2.30)–(2.34): polyhedral wind zones. Zones must not share interior volume (shared
    faces are fine); a UAV takes a zone's wind on the coarse steps all its fine points are inside,
    and only while airborne."""


# --- wind values --------------------------------------------------------------------------------

Vec = tuple[float, float]


def _vector(w: Any) -> Vec:
    """The wind as ``(wx, wy)`` km/h; components that are rounding noise of the trigonometry
    (``cos 90°`` = 6e-17) are 0, so they never reach the model as coefficients."""
    if isinstance(w, WindFrom):
        rad = math.radians(w.from_deg)
        x, y = -w.speed * math.sin(rad), -w.speed * math.cos(rad)
        noise = 1e-12 * w.speed
        return (0.0 if abs(x) <= noise else x, 0.0 if abs(y) <= noise else y)
    return (float(w[0]), float(w[1]))


def wind_series(value: Any, grid: TimeGrid) -> list[Vec]:
    """The wind per coarse index ``k = 0..T`` (km/h); a per-step list must have ``T + 1`` items."""
    if isinstance(value, list):
        return [_vector(w) for w in value]
    return [_vector(value)] * len(grid.K)


def _length_problem(value: Any, grid: TimeGrid, path: tuple[str | int, ...]) -> list[Problem]:
    if isinstance(value, list) and len(value) != len(grid.K):
        return [
            error(
                path,
                f"a wind per coarse step needs {len(grid.K)} entries (T + 1 = "
                f"{grid.steps} + 1), got {len(value)}",
            )
        ]
    return []


def _strongest(series: Sequence[Vec]) -> float:
    return max((math.hypot(*w) for w in series), default=0.0)


def _same(a: Sequence[Vec], b: Sequence[Vec], tol: float = 1e-9) -> bool:
    """Two wind series (one vector per coarse step) agree."""
    return all(
        abs(p[0] - q[0]) <= tol and abs(p[1] - q[1]) <= tol for p, q in zip(a, b, strict=True)
    )


@dataclass(frozen=True)
class _Piece:
    """A part ``[lo, hi]`` of a UAV band and the wind band covering it (``None``: calm)."""

    lo: float
    hi: float
    band: int | None


def band_pieces(cfg: WindConfig, floor: float, ceiling: float) -> list[_Piece]:
    """How the wind intervals cover the altitude band ``[floor, ceiling]`` (positive lengths)."""
    eps = 1e-9
    cuts = sorted(
        {floor, ceiling}
        | {x for b in cfg.bands for x in (b.floor, b.ceiling) if floor + eps < x < ceiling - eps}
    )
    out: list[_Piece] = []
    for lo, hi in itertools.pairwise(cuts):
        mid = (lo + hi) / 2
        j = next((j for j, b in enumerate(cfg.bands) if b.floor < mid < b.ceiling), None)
        if out and out[-1].band == j:
            out[-1] = _Piece(out[-1].lo, hi, j)
        else:
            out.append(_Piece(lo, hi, j))
    return out


def band_winds(cfg: WindConfig, u: UavParams, grid: TimeGrid) -> list[list[Vec] | None]:
    """``w_l(k)`` per altitude band ``l`` of UAV ``u`` (``None``: calm); assumes ``check`` passed
    (each band lies in one interval of uniform wind)."""
    out: list[list[Vec] | None] = []
    for lo, hi in zip(u.band_floors, u.band_ceilings, strict=True):
        winds = [
            wind_series(cfg.bands[p.band].wind, grid)
            for p in band_pieces(cfg, lo, hi)
            if p.band is not None
        ]
        out.append(winds[0] if winds and _strongest(winds[0]) > 0 else None)
    return out


# --- build state --------------------------------------------------------------------------------


@dataclass
class WindState:
    """What ``derive`` and ``declare`` prepared for the families (``ctx.state_of``)."""

    uniform: list[Vec] | None
    bands: dict[str, list[list[Vec] | None]]
    """Per UAV: ``w_l(k)`` per altitude band (``None``: calm)."""
    zone_wind: dict[str, list[Vec]]
    zone_shapes: dict[str, list[list[HalfSpace3] | None]]
    max_wind: dict[str, float]
    """Per UAV: the strongest wind it can meet (km/h), a bound of w̃."""
    groups: list[tuple[str, str, int]] = field(default_factory=list)
    """(u, p, k) with a variable ``ω_{u,p}(k)``."""
    outside: OutsideOneFace = field(default_factory=OutsideOneFace)
    """(2.30)–(2.31) as the shared disjunction: on (u, p, k) with ω = 0 the fine points lie
    outside one face of the zone."""
    inside_rows: dict[tuple[str, str, int, int, int], float] = field(default_factory=dict)
    """(u, p, i, k, t) → big-M of the correction ``ω = 1 ⇒ inside``."""
    drift: dict[tuple[str, int], list[tuple[Vec, Any]]] = field(default_factory=dict)
    """(u, t) → terms ``(w, var)`` of ``w̃_u(t) = Σ w · var`` (var a binary, or 1)."""
    carry_band: list[tuple[str, str, str, int]] = field(default_factory=list)
    """(u, band, throttle, k) with ``carry_band = s_{u,band,throttle}(k+1) · b_u(k)``."""
    carry_zone: list[tuple[str, str, int]] = field(default_factory=list)
    """(u, p, k) with ``carry_zone = ω_{u,p}(k+1) · b_u(k)``."""


def _zone_shapes(cfg: WindConfig, grid: TimeGrid) -> dict[str, list[list[HalfSpace3] | None]]:
    return {
        z.id: halfspaces_per_step(z, grid) if z.varies else [z.halfspaces_list()] * len(grid.K)
        for z in cfg.zones
    }


def max_wind(cfg: WindConfig, u: UavParams, grid: TimeGrid) -> float:
    """The strongest wind UAV ``u`` can meet: uniform + its bands' + the zones' (km/h)."""
    total = _strongest(wind_series(cfg.uniform, grid)) if cfg.uniform is not None else 0.0
    total += max((_strongest(w) for w in band_winds(cfg, u, grid) if w), default=0.0)
    total += max((_strongest(wind_series(z.wind, grid)) for z in cfg.zones), default=0.0)
    return total


class WindPlugin(Plugin):
    """Wind: uniform (2.5), altitude-band (12) and polyhedral zones (2.30)-(2.34)."""

    name = "wind"
    Config = WindConfig
    requires = ("core",)
    summary = "wind drift of (2.5'): uniform (2.5), altitude bands (12), zones (13), (2.30)-(2.34)"

    # --- checks -----------------------------------------------------------------------------
    def check(self, mission: LoadedMission, cfg: WindConfig) -> list[Problem]:
        grid, root = mission.grid, ("wind",)
        out: list[Problem] = []
        if cfg.uniform is None and not cfg.bands and not cfg.zones:
            out.append(warning(root, "no wind given: add uniform, bands or zones"))
        if cfg.uniform is not None:
            out += _length_problem(cfg.uniform, grid, (*root, "uniform"))
        for j, b in enumerate(cfg.bands):
            out += _length_problem(b.wind, grid, (*root, "bands", j, "wind"))
        for j, z in enumerate(cfg.zones):
            out += _length_problem(z.wind, grid, (*root, "zones", j, "wind"))
        if any(p.is_error for p in out):
            return out
        out += self._check_bands(mission, cfg)
        out += self._check_zones(mission, cfg)
        return out

    def _check_bands(self, mission: LoadedMission, cfg: WindConfig) -> list[Problem]:
        """Wind intervals do not overlap; no UAV band straddles intervals of different wind."""
        out: list[Problem] = []
        order = sorted(range(len(cfg.bands)), key=lambda j: cfg.bands[j].floor)
        for a, b in itertools.pairwise(order):
            if cfg.bands[b].floor < cfg.bands[a].ceiling - 1e-9:
                out.append(
                    error(
                        ("wind", "bands", b),
                        f"wind band {_interval(cfg.bands[b])} overlaps wind band "
                        f"{_interval(cfg.bands[a])} (bands[{a}])",
                    )
                )
        if out or not cfg.bands:
            return out
        grid = mission.grid
        seen: set[tuple[str, str, float, float]] = set()
        for u in mission.uavs.values():
            for name, lo, hi in zip(u.band_names, u.band_floors, u.band_ceilings, strict=True):
                if (u.type_name, name, lo, hi) in seen:
                    continue
                seen.add((u.type_name, name, lo, hi))
                pieces = band_pieces(cfg, lo, hi)
                calm = [(0.0, 0.0)] * len(grid.K)
                winds = [
                    calm if p.band is None else wind_series(cfg.bands[p.band].wind, grid)
                    for p in pieces
                ]
                if all(_same(winds[0], w) for w in winds[1:]):
                    continue
                parts = " and ".join(
                    f"no wind in [{p.lo:g}, {p.hi:g}] km"
                    if p.band is None
                    else f"wind band {_interval(cfg.bands[p.band])} (bands[{p.band}])"
                    for p in pieces
                )
                out.append(
                    error(
                        ("wind", "bands"),
                        f"altitude band {name} [{lo:g}, {hi:g}] km of UAV type {u.type_name} "
                        f"straddles {parts}, whose winds differ; the band binaries s_(u,l,j) can "
                        "only select one wind per band: split the wind bands at the type's "
                        "band limits",
                    )
                )
        return out

    def _check_zones(self, mission: LoadedMission, cfg: WindConfig) -> list[Problem]:
        """Unique ids; every zone reaches into the area; no two zones share interior volume."""
        out: list[Problem] = []
        area, grid = mission.spec.area, mission.grid
        shapes = _zone_shapes(cfg, grid)
        seen: set[str] = set()
        for j, z in enumerate(cfg.zones):
            if z.id in seen:
                out.append(
                    error(("wind", "zones", j, "id"), f"wind zone id {z.id!r} is used twice")
                )
            seen.add(z.id)
            if not any(
                hs is not None and interior_volume(hs, area.min, area.max) for hs in shapes[z.id]
            ):
                when = " while it is active" if z.varies else ""
                out.append(
                    warning(
                        ("wind", "zones", j),
                        f"wind zone {z.id} has no volume inside the mission area{when}",
                    )
                )
        if out and any(p.is_error for p in out):
            return out
        for a in range(len(cfg.zones)):
            for b in range(a + 1, len(cfg.zones)):
                za, zb = cfg.zones[a], cfg.zones[b]
                steps = grid.K if za.varies or zb.varies else grid.K[:1]
                for k in steps:
                    ha, hb = shapes[za.id][k], shapes[zb.id][k]
                    if ha is None or hb is None:
                        continue
                    if interior_volume([*ha, *hb], area.min, area.max):
                        when = f" at t = {grid.coarse_time(k):g} h" if len(steps) > 1 else ""
                        out.append(
                            error(
                                ("wind", "zones", b),
                                f"wind zones {za.id} and {zb.id} share interior volume{when}; "
                                "their winds would add up: make them disjoint (shared faces "
                                "are fine)",
                            )
                        )
                        break
        return out

    # --- build ------------------------------------------------------------------------------
    def size(self, mission: LoadedMission, cfg: WindConfig) -> ModelSize:
        """The drift, and per UAV and zone the steps it may come near the zone."""
        return wind_size(mission, cfg)

    def derive(self, ctx: BuildContext, cfg: WindConfig) -> None:
        """Resolve the winds; raise every envelope's ground speed by the strongest wind."""
        grid = ctx.grid
        st = ctx.state_of(
            self.name,
            WindState,
            lambda: WindState(
                uniform=wind_series(cfg.uniform, grid) if cfg.uniform is not None else None,
                bands={uid: band_winds(cfg, u, grid) for uid, u in ctx.uavs.items()},
                zone_wind={z.id: wind_series(z.wind, grid) for z in cfg.zones},
                zone_shapes=_zone_shapes(cfg, grid),
                max_wind={uid: max_wind(cfg, u, grid) for uid, u in ctx.uavs.items()},
            ),
        )
        for uid, u in ctx.uavs.items():
            extra = st.max_wind[uid]
            ctx.envelopes[uid].max_ground_speed += extra
            ctx.record(
                self.name,
                uid,
                max_wind=extra,
                max_ground_speed=ctx.envelopes[uid].max_ground_speed,
                band_wind_max={
                    name: 0.0 if w is None else _strongest(w)
                    for name, w in zip(u.band_names, st.bands[uid], strict=True)
                },
            )

    def declare(self, ctx: BuildContext, block: Any, cfg: WindConfig) -> None:
        """Zone binaries for the (u, p, k) that need them, then w̃ variables where wind can act."""
        st = ctx.state_of(self.name, WindState)
        core, grid = ctx.core, ctx.grid
        flyable = ctx.index.flyable
        for uid in ctx.uavs:
            for pid, steps in st.zone_shapes.items():
                for k in grid.K:
                    hs = steps[k]
                    if hs is None or k not in flyable[uid]:  # no zone / grounded: ω ≡ 0
                        continue
                    pts = list(grid.fine_in(k))
                    held = [HeldPoint(t, ctx.reach[uid][t]) for t in pts]
                    if st.outside.add((uid, pid, k), hs, held) == "outside":
                        continue  # never inside on this step: ω ≡ 0
                    st.groups.append((uid, pid, k))
                    for i, (n, o) in enumerate(hs):
                        for t in pts:
                            big_m = box_max_dot(n, *ctx.reach[uid][t]) - o
                            if big_m > 1e-9:
                                st.inside_rows[(uid, pid, i, k, t)] = big_m
        st.outside.declare(
            block, "outside", "(2.30) 1 - w_{u,p,i}: outside zone p beyond half-space i"
        )
        block.omega = pyo.Var(st.groups, domain=pyo.Binary, doc="(2.31) ω_{u,p}: inside zone p")

        # w̃_u(t) as terms (wind vector, variable): uniform (2.5), bands (12), zones (2.34).
        # The μ-blend takes the next step's wind only while the UAV is airborne on this step:
        # on the ground nothing may drift (the paper's (12)/(2.34) slide a UAV waiting for
        # take-off by the next step's wind). A UAV that starts airborne is airborne on k
        # whenever on k+1; otherwise the next step's binary is multiplied by b_u(k) (``carry``).
        omega = set(st.groups)
        carry_band: set[tuple[str, str, str, int]] = set()
        carry_zone: set[tuple[str, str, int]] = set()
        for uid, u in ctx.uavs.items():
            starts_airborne = 0 in flyable[uid]
            for t in grid.T_f_minus:
                k, mu = grid.coarse(t), grid.mu(t)
                if k not in flyable[uid]:
                    continue  # grounded for the whole step: no drift at all
                terms: list[tuple[Vec, Any]] = []
                if st.uniform is not None:
                    w = _blend(st.uniform, k, mu)
                    terms.append((w, core.b[uid, k]))
                for kk, weight in ((k, 1 - mu), (k + 1, mu)):
                    if weight <= 0 or kk not in flyable[uid]:
                        continue
                    carried = kk == k + 1 and not starts_airborne
                    for i, j in u.bands:
                        wl = st.bands[uid][i]
                        if wl is None or abs(wl[kk][0]) + abs(wl[kk][1]) <= 1e-12:
                            continue
                        key = (uid, u.band_names[i], u.throttle_names[j], kk)
                        if carried:
                            carry_band.add((*key[:3], k))
                        var = ("band", (*key[:3], k)) if carried else core.s[key]
                        terms.append(((weight * wl[kk][0], weight * wl[kk][1]), var))
                    for pid, wp in st.zone_wind.items():
                        if (uid, pid, kk) in omega:
                            if carried:
                                carry_zone.add((uid, pid, k))
                            var = ("zone", (uid, pid, k)) if carried else block.omega[uid, pid, kk]
                            terms.append(((weight * wp[kk][0], weight * wp[kk][1]), var))
                terms = [(w, v) for w, v in terms if abs(w[0]) > 1e-12 or abs(w[1]) > 1e-12]
                if terms:
                    st.drift[(uid, t)] = terms
        st.carry_band, st.carry_zone = sorted(carry_band), sorted(carry_zone)
        block.carry_band = pyo.Var(
            st.carry_band,
            bounds=(0, 1),
            doc="s_{u,i,j}(k+1) b_u(k): the next step's band wind, only while airborne on k",
        )
        block.carry_zone = pyo.Var(
            st.carry_zone,
            bounds=(0, 1),
            doc="omega_{u,p}(k+1) b_u(k): the next step's zone wind, only while airborne on k",
        )
        resolved = {"band": block.carry_band, "zone": block.carry_zone}
        for ut, terms in st.drift.items():
            st.drift[ut] = [
                (w, resolved[v[0]][v[1]] if isinstance(v, tuple) else v) for w, v in terms
            ]
        vmax = st.max_wind
        block.drift_x = pyo.Var(
            list(st.drift), bounds=lambda _m, u, t: (-vmax[u], vmax[u]), doc="(2.5') w̃^x (km/h)"
        )
        block.drift_y = pyo.Var(
            list(st.drift), bounds=lambda _m, u, t: (-vmax[u], vmax[u]), doc="(2.5') w̃^y (km/h)"
        )

    def contribute(self, ctx: BuildContext, block: Any, cfg: WindConfig) -> None:
        """w̃_u(t) into the core's motion equation (2.5')."""
        for u, t in ctx.state_of(self.name, WindState).drift:
            ctx.slots.add_drift(u, t, block.drift_x[u, t], block.drift_y[u, t])

    # --- families ---------------------------------------------------------------------------
    @family("(2.5), (2.5'), (12), (2.34)")
    def drift(self, ctx: BuildContext, m: Any, cfg: WindConfig) -> None:
        """w̃_u(t) = w̄(t) b_u(⟦t⟧) + Σ_{l,j} blend_μ(w_l s_{u,l,j}) + Σ_p blend_μ(w_p ω_{u,p}).

        ``blend_μ(x) = (1−μ) x(⟦t⟧) + μ x(⌈t⌉)`` as in (12) and (2.34); the uniform wind
        ``w̄(t) = blend_μ(w)`` is gated by ``b_u(⟦t⟧)`` as in (2.5). One variable pair per (u, t)
        where any wind can act, so the drift is one number in the solution and in LP exports.
        """
        terms = ctx.state_of(self.name, WindState).drift
        var = (m.drift_x, m.drift_y)
        m.drift = pyo.Constraint(
            [(u, t, a) for u, t in terms for a in (0, 1)],
            rule=lambda _m, u, t, a: var[a][u, t] == sum(w[a] * v for w, v in terms[(u, t)]),
            doc="(2.5), (2.5'), (12), (2.34) wind drift w̃_u(t): uniform + altitude bands + zones",
        )

    @family("extension (not in the paper)")
    def grounded_calm(self, ctx: BuildContext, m: Any, cfg: WindConfig) -> None:
        """carry = x(k+1) · b_u(k) (exact for binaries): the μ-blend of (12) and (2.34) brings in
        the next step's wind only while the UAV is airborne on this one, so a UAV on the ground
        never drifts (the paper's blend slides it by ``μ w(k+1)`` before take-off)."""
        st = ctx.state_of(self.name, WindState)
        core = ctx.core

        sides = ("le_next", "le_airborne", "ge_both")

        def product(carry: Any, nxt: Any, b: Any, side: str) -> Any:
            if side == "le_next":
                return carry <= nxt
            if side == "le_airborne":
                return carry <= b
            return carry >= nxt + b - 1

        m.grounded_calm_band = pyo.Constraint(
            [(*key, side) for key in st.carry_band for side in sides],
            rule=lambda _m, u, i, j, k, side: product(
                m.carry_band[u, i, j, k], core.s[u, i, j, k + 1], core.b[u, k], side
            ),
            doc="extension (not in the paper) next step's band wind only while airborne",
        )
        m.grounded_calm_zone = pyo.Constraint(
            [(*key, side) for key in st.carry_zone for side in sides],
            rule=lambda _m, u, p, k, side: product(
                m.carry_zone[u, p, k], m.omega[u, p, k + 1], core.b[u, k], side
            ),
            doc="extension (not in the paper) next step's zone wind only while airborne",
        )

    @family("(13), (2.30)")
    def zone_sides(self, ctx: BuildContext, m: Any, cfg: WindConfig) -> None:
        """n_{p,i}(⌊t⌋)·r_u(t) ≥ n^{rhs}_{p,i}(⌊t⌋) − M(1 − outside_{u,p,i}): outside side i.

        ``outside = 1 − w_{u,p,i}`` of the paper (whose ``w = 1`` means "inside regarding i").
        """
        core = ctx.core
        ctx.state_of(self.name, WindState).outside.build_rows(
            m,
            "zone_sides",
            m.outside,
            lambda key, t: (core.x[key[0], t], core.y[key[0], t], core.z[key[0], t]),
            "(2.30) outside half-space i of zone p when outside_{u,p,i} = 1",
        )

    @family("extension (not in the paper)")
    def zone_inside(self, ctx: BuildContext, m: Any, cfg: WindConfig) -> None:
        """n_{p,i}(⌊t⌋)·r_u(t) ≤ n^{rhs}_{p,i}(⌊t⌋) + M(1 − ω_{u,p}(⌊t⌋)): ω = 1 only inside."""
        st = ctx.state_of(self.name, WindState)
        rows = st.inside_rows

        def rule(_m: Any, u: str, p: str, i: int, k: int, t: int) -> Any:
            n, o = _plane(st, p, i, k)
            return _dot(ctx, n, u, t) <= o + rows[(u, p, i, k, t)] * (1 - m.omega[u, p, k])

        m.zone_inside = pyo.Constraint(
            list(rows),
            rule=rule,
            doc="extension (not in the paper) omega = 1 only inside the zone (fixes (2.30)-(2.32))",
        )

    @family("(2.31)")
    def zone_outside(self, ctx: BuildContext, m: Any, cfg: WindConfig) -> None:
        """Σ_i outside_{u,p,i} ≥ b_u − ω_{u,p}: airborne with ω = 0 ⇒ outside a side.

        The paper's ``Σ_i w_{u,p,i} ≤ N_p − 1 + ω_{u,p}`` with ``w = 1 − outside``; the sum runs
        over the half-spaces the UAV can be outside of at every fine point of step k (the others
        have no binary: they cannot be the way out). ``b_u`` instead of 1 is not in the paper: on
        the ground ω = 0 by (2.33), and a parked UAV may be inside a zone.
        """
        core = ctx.core
        ctx.state_of(self.name, WindState).outside.build_cover(
            m,
            "zone_outside",
            m.outside,
            lambda key: core.b[key[0], key[2]] - m.omega[key],
            "(2.31) not inside every half-space unless omega (airborne)",
        )

    @family("(2.32)")
    def zone_all_sides(self, ctx: BuildContext, m: Any, cfg: WindConfig) -> None:
        """Σ_i outside_{u,p,i}(k) ≤ N_p (1 − ω_{u,p}(k)): inside the zone ⇒ no face chosen.

        The paper's ``Σ_i w ≥ N_p ω``. Only ties the binaries (``zone_inside`` puts the UAV
        inside when ω = 1); ``N_p`` as in (2.31).
        """
        plan = ctx.state_of(self.name, WindState).outside

        def rule(_m: Any, u: str, p: str, k: int) -> Any:
            d = plan.decisions[(u, p, k)]
            chosen = sum(m.outside[u, p, k, d.labels[i]] for i in d.sides)
            return chosen <= len(d.sides) * (1 - m.omega[u, p, k])

        m.zone_all_sides = pyo.Constraint(
            list(plan.decisions), rule=rule, doc="(2.32) omega = 1 chooses no half-space"
        )

    @family("(2.33)")
    def zone_airborne(self, ctx: BuildContext, m: Any, cfg: WindConfig) -> None:
        """Σ_p ω_{u,p}(k) ≤ b_u(k): zone wind only while airborne, one zone at a time."""
        core = ctx.core
        by_uk: dict[tuple[str, int], list[str]] = {}
        for u, p, k in ctx.state_of(self.name, WindState).groups:
            by_uk.setdefault((u, k), []).append(p)
        m.zone_airborne = pyo.Constraint(
            sorted(by_uk),
            rule=lambda _m, u, k: sum(m.omega[u, p, k] for p in by_uk[(u, k)]) <= core.b[u, k],
            doc="(2.33) wind zones only while airborne (zones share no interior)",
        )

    # --- output -----------------------------------------------------------------------------
    def series(
        self, ctx: BuildContext, block: Any, cfg: WindConfig
    ) -> dict[str, dict[str, list[Any]]]:
        """Per UAV: ``drift_x``, ``drift_y`` per fine step t ∈ T_f (w̃_u(t) in km/h, 0 at the last
        step and wherever no wind can act) and ``zone_<id>`` per coarse step k (ω_{u,p}(k))."""
        st = ctx.state_of(self.name, WindState)
        grid = ctx.grid
        out: dict[str, dict[str, list[Any]]] = {}
        for uid in ctx.uavs:
            values: dict[str, list[Any]] = {}
            for name, var in (("drift_x", block.drift_x), ("drift_y", block.drift_y)):
                values[name] = [
                    _value(var[uid, t]) if (uid, t) in st.drift else 0.0 for t in grid.T_f
                ]
            for z in cfg.zones:
                values[f"zone_{z.id}"] = [
                    round(_value(block.omega[uid, z.id, k])) if (uid, z.id, k) in block.omega else 0
                    for k in grid.K
                ]
            out[uid] = values
        return out

    def draw(self, mission: LoadedMission, solution: Any, cfg: WindConfig, views: Views) -> None:
        """The shapes' footprints on the top view (``draw.py``: needs matplotlib)."""
        from uavdsl_plugins.wind.draw import draw

        draw(mission, solution, cfg, views)

    def map_zones(self, mission: LoadedMission, cfg: WindConfig) -> list[MapZone]:
        """Every wind zone, its wind as written (km/h vector, from-direction or series)."""
        area = (mission.spec.area.min, mission.spec.area.max)
        zones = (
            shape_zone(z, z.id, "wind", area, properties={"wind": _plain(z.wind)})
            for z in cfg.zones
        )
        return [z for z in zones if z is not None]

    # --- verification ------------------------------------------------------------------------
    def replay(self, vctx: VerifyContext, cfg: WindConfig) -> None:
        from uavdsl_plugins.wind import verify as checks

        checks.replay(vctx, cfg)

    def verify(self, vctx: VerifyContext, cfg: WindConfig) -> list[Violation]:
        from uavdsl_plugins.wind import verify as checks

        return checks.verify(vctx, cfg)


def _interval(b: WindBand) -> str:
    return f"[{b.floor:g}, {b.ceiling:g}] km"


def _blend(series: Sequence[Vec], k: int, mu: float) -> Vec:
    """``(1−μ) w(k) + μ w(k+1)``."""
    if mu <= 0:
        return series[k]
    a, b = series[k], series[k + 1]
    return ((1 - mu) * a[0] + mu * b[0], (1 - mu) * a[1] + mu * b[1])


def _plane(st: WindState, p: str, i: int, k: int) -> HalfSpace3:
    hs = st.zone_shapes[p][k]
    assert hs is not None
    return hs[i]


def _dot(ctx: BuildContext, n: Sequence[float], u: str, t: int) -> Any:
    core = ctx.core
    pos = (core.x[u, t], core.y[u, t], core.z[u, t])
    return sum(c * v for c, v in zip(n, pos, strict=True) if abs(c) > 1e-12)


def _value(var: Any) -> float:
    v = pyo.value(var, exception=False)
    return 0.0 if v is None else float(v)


def _plain(value: Any) -> Any:
    """A wind value as plain JSON (a pydantic section as its dict, tuples as lists)."""
    if hasattr(value, "model_dump"):
        return value.model_dump(mode="json")
    if isinstance(value, tuple | list):
        return [_plain(v) for v in value]
    return value
