"""Plugin ``airspaces``: convex polyhedral restricted airspaces, (2.15')–(2.16').

An airspace ``q`` is ``{x : c_{q,i} · x ≤ c^{rhs}_{q,i}}``. Binary ``side[u,q,i,k]`` = 1 says
that on coarse step ``k`` the UAV is on the outer side of half-space ``i``; at least one side
per (u, q, k) must be chosen (2.16'), and every fine point of step ``k`` must then lie on that
side (2.15').

``inter_sample`` (default on) keeps the **flown arc** outside, not just the samples — no corner
cutting, the paper's open problem. Between fine points ``t`` and ``t+1`` the UAV flies the
parabola ``r(τ) = r_t + (v_t + w̃_t) τ + a_t τ²/2`` (z linear), a quadratic Bézier curve with
control points ``r_t``, ``P_t = r_t + (v_t + w̃_t) Δt_f/2`` (z: the midpoint) and ``r_{t+1}``; it
lies in their triangle. Coarse step ``k``'s sides hold its fine points, the first fine point of
step ``k+1`` and every ``P_t`` of its fine steps (``arc_sides``): all three corners of each
triangle lie in one outer half-space, which is convex, so the whole arc stays outside — with no
extra binaries. ``margin`` (km, or ``auto`` = ``ā_u Δt_f²/8``, the most an arc leaves its chord)
enlarges every airspace as a physical buffer. ``inter_sample: false`` is the paper's
formulation exactly (samples only).

Airspaces may change with time, (11) ``c_{q,i}(⌊t⌋)``: a shape's ``active`` window and
``velocity`` (:mod:`uavdsl.mission.shapes`) give its half-spaces per coarse step ``k``; a step on
which it does not exist gets no binaries and no rows, and the fine points of step ``k`` (with
``inter_sample`` also the first of ``k+1``) are held to step ``k``'s half-spaces.

Index pruning from the reach boxes: (u, q, k) whose reach boxes lie outside one half-space (or
whose bounding box the airspace does not reach into) get no binaries; sides that the UAV can
never be on get none; rows that hold anywhere in the box are left out; every big-M is
``c^{rhs} − min_{box} c·x``.

The disjunction is the shared :class:`uavdsl.assembly.outside.OutsideOneFace`. Components:
``airspaces.side[u,q,k,i]``, ``airspaces.sides[u,q,k,i,t]`` (2.15') at the fine points,
``airspaces.arc_sides[u,q,k,i,t]`` (2.15') at the arcs' control points,
``airspaces.outside[u,q,k]`` (2.16').
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any, ClassVar, Literal

from pydantic import (
    AfterValidator,
    ConfigDict,
    Field,
    ModelWrapValidatorHandler,
    PrivateAttr,
    SerializerFunctionWrapHandler,
    ValidationError,
    ValidationInfo,
    model_serializer,
    model_validator,
)

from uavdsl.plugin import (
    AREA_KEY,
    BASE_KEY,
    FRAME_KEY,
    BuildContext,
    BuildError,
    HalfSpace3,
    Identifier,
    Km,
    LoadedMission,
    LocalFrame,
    MapZone,
    ModelSize,
    OutsideOneFace,
    PlanningHints,
    Plugin,
    PrismSpec,
    Problem,
    Section,
    ShapeSpec,
    VerifyContext,
    Views,
    Violation,
    arc_control,
    error,
    family,
    flight_points,
    footprint,
    given_endpoints,
    halfspaces_per_step,
    interior_volume,
    note_warning,
    position,
    shape_zone,
    signed_depth,
    warning,
)
from uavdsl_plugins.airspaces.imports import AirspaceImport, import_airspaces
from uavdsl_plugins.airspaces.limits import (
    explicit,
    explicit_text,
    limit_warnings,
    prism_limits,
)
from uavdsl_plugins.airspaces.raw_zones import ImportFailure
from uavdsl_plugins.airspaces.size import airspaces_size


class ZonePrism(PrismSpec):
    """A zone's prism, whose ``floor`` and ``ceiling`` may name their reference
    (``limits.py``); after validation they are the local ``z`` (km)."""

    _limit_warnings: list[tuple[str, str]] = PrivateAttr(default_factory=list)
    """``(key, message)`` of each limit that named no reference in a mission with an origin:
    :class:`AirspacesConfig` reports them at the zone (a field validator knows no path)."""

    @model_validator(mode="wrap")
    @classmethod
    def _limits(
        cls, data: Any, handler: ModelWrapValidatorHandler[ZonePrism], info: ValidationInfo
    ) -> ZonePrism:
        frame = _frame(info)
        prism = handler(prism_limits(data, frame))
        prism._limit_warnings = [(k, m) for k, m in limit_warnings(data, frame)]
        return prism


def _frame(info: ValidationInfo) -> LocalFrame | None:
    context = info.context if isinstance(info.context, dict) else {}
    frame = context.get(FRAME_KEY)
    return frame if isinstance(frame, LocalFrame) else None


class Airspace(ShapeSpec):
    """A restricted airspace: an id and one convex shape."""

    id: Identifier
    """Unique name."""
    source: str | None = None
    """Where an imported airspace comes from (``file:line``), set by ``import``."""
    prism: ZonePrism | None = None  # type: ignore[assignment]
    """Vertical prism over a convex polygon. Its ``floor`` and ``ceiling`` say what they are
    measured from: ``"3926 m AMSL"`` (needs ``origin``), ``"3500 m AGL"`` (above the ground,
    flat at the origin's altitude) or ``"3.5 km above origin"`` (the local ``z``). Without a
    reference they are the local ``z`` in a mission without ``origin``; with one they are read
    the way that keeps the zone largest (a ceiling at the higher, a floor at the lower of the
    AMSL and above-origin readings), with a warning."""

    @model_serializer(mode="wrap")
    def _explicit_limits(self, handler: SerializerFunctionWrapHandler) -> Any:
        """The prism's limits written ``"… km above origin"``: the mission embedded in
        ``solution.json`` reloads them as they were solved, with or without an origin."""
        out = handler(self)
        prism = out.get("prism") if isinstance(out, dict) else None
        if isinstance(prism, dict):
            out["prism"] = {
                **prism,
                **{
                    k: explicit_text(float(prism[k]))
                    for k in ("floor", "ceiling")
                    if isinstance(prism.get(k), int | float)
                },
            }
        return out


def _import_entry(spec: AirspaceImport, info: ValidationInfo) -> AirspaceImport:
    """Read one ``import`` entry into airspaces as it is validated, so that a refusal is placed
    at the entry (``airspaces.import[i]``), not at the section; once per file version (the
    import is cached)."""
    context = info.context if isinstance(info.context, dict) else {}
    base = context.get(BASE_KEY) or Path.cwd()
    try:
        result = import_airspaces(spec, base, context.get(FRAME_KEY), context.get(AREA_KEY))
    except ImportFailure as exc:
        raise ValueError(str(exc)) from None
    added: list[Airspace] = []
    for e in result.entries:
        limits = {k: explicit(v) for k, v in e["prism"].items() if k in ("floor", "ceiling")}
        try:
            entry = {**e, "prism": {**e["prism"], **limits}}  # z already: say so
            added.append(Airspace.model_validate(entry, context=info.context))
        except ValidationError as exc:  # a bug of the import, still a message
            reason = exc.errors()[0]["msg"] if exc.errors() else str(exc)
            raise ValueError(f"{e.get('source')}: prism {e.get('id')}: {reason}") from None
    return spec.with_result(added, result.warnings)


class AirspacesConfig(Section):
    """Restricted airspaces that no UAV may enter."""

    model_config = ConfigDict(populate_by_name=True)

    inter_sample: bool = True
    """Keep the flown arc between fine points outside, not only the points (no corner cutting):
    each arc's control triangle is held to one outer side. ``false``: the paper's (2.15'),
    samples only."""
    margin: Km | Literal["auto"] = 0.0
    """A physical buffer: enlarge every airspace by this distance (km); ``auto`` = ``ā_u Δt_f²/8``
    per UAV, the most a flown arc can leave the straight line between samples."""
    zones: list[Airspace] = Field(default_factory=list)
    """The airspaces."""
    imports: list[Annotated[AirspaceImport, AfterValidator(_import_entry)]] = Field(
        default_factory=list, alias="import"
    )
    """Airspace files (GeoJSON, OpenAir, ED-269) whose zones are added to ``zones`` as convex
    prisms when the mission is loaded (``imports.py``; needs ``origin``)."""

    @model_validator(mode="after")
    def _limit_references(self, info: ValidationInfo) -> AirspacesConfig:
        """Warn about every hand-written prism limit that names no reference in a mission
        with an origin (``limits.py``: read so that the zone is no smaller), at the limit.
        An *after* validator: a *before* one would hand the rest of the section to strict
        validation as Python data, where lists are no tuples."""
        for i, zone in enumerate(self.zones):
            for key, message in zone.prism._limit_warnings if zone.prism else ():
                note_warning(info.context, ("airspaces", "zones", i, "prism", key), message)
        return self

    @model_validator(mode="after")
    def _imported(self, info: ValidationInfo) -> AirspacesConfig:
        """Merge the airspaces every ``import`` gave (:func:`_import_entry`) into ``zones``:
        what is solved (and embedded in solution.json) holds the prisms, not the files. A
        validator can only raise errors, so the imports' warnings (repairs, clipping) go
        through ``note_warning``, placed at each import."""
        if not self.imports:
            return self
        for i, spec in enumerate(self.imports):
            for message in spec.warnings:  # repairs, clipping: the user must hear of them
                note_warning(info.context, ("airspaces", "import", i), message)
        added = [a for spec in self.imports for a in spec.airspaces]  # Airspace, each
        return self.model_copy(update={"zones": [*self.zones, *added], "imports": []})


def margin_for(cfg: AirspacesConfig, max_acceleration: float, dt_fine: float) -> float:
    """The safety margin of one UAV (km)."""
    return max_acceleration * dt_fine**2 / 8 if cfg.margin == "auto" else float(cfg.margin)


Steps = list[list[HalfSpace3] | None]
"""A shape's half-spaces per coarse index ``k`` (``None``: it does not exist on that step)."""


def effective_zones(cfg: AirspacesConfig, mission: LoadedMission) -> dict[str, Steps]:
    """Per airspace that reaches into the mission area (enlarged by the largest margin) on some
    coarse step: its half-spaces per step, ``None`` on the steps where it is absent or outside."""
    pad = max(
        (margin_for(cfg, u.max_acceleration, mission.grid.dt_fine) for u in mission.uavs.values()),
        default=0.0,
    )
    area = mission.spec.area

    def inside(hs: list[HalfSpace3] | None) -> bool:
        return hs is not None and interior_volume([(n, o + pad) for n, o in hs], area.min, area.max)

    out: dict[str, Steps] = {}
    for q in cfg.zones:
        if q.varies:
            steps = [hs if inside(hs) else None for hs in halfspaces_per_step(q, mission.grid)]
        else:
            hs = q.halfspaces_list()
            steps = [hs if inside(hs) else None] * len(mission.grid.K)
        if any(hs is not None for hs in steps):
            out[q.id] = steps
    return out


@dataclass
class AirspacesState:
    """What ``derive`` and ``declare`` prepared for the families (``ctx.state_of``)."""

    shapes: dict[str, Steps]
    plan: OutsideOneFace = field(default_factory=OutsideOneFace)
    """The disjunctions per (u, q, k): points (kind ``point``) and arc control points
    (kind ``arc``) held to one face."""


class AirspacesPlugin(Plugin):
    """Restricted airspaces (2.15')–(2.16')."""

    name = "airspaces"
    Config = AirspacesConfig
    summary = "convex polyhedral restricted airspaces, (2.15')-(2.16'), without corner cutting"
    example: ClassVar[dict[str, Any]] = {
        "zones": [{"id": "Q1", "box": {"min": [50, 50, 0], "max": [70, 70, 14]}}]
    }

    def check(self, mission: LoadedMission, cfg: AirspacesConfig) -> list[Problem]:
        out: list[Problem] = []
        seen: set[str] = set()
        inside_area = effective_zones(cfg, mission)
        for qi, q in enumerate(cfg.zones):
            path = ("airspaces", "zones", qi)
            if q.id in seen:
                out.append(error((*path, "id"), f"airspace id {q.id!r} is used twice"))
            seen.add(q.id)
            if q.id not in inside_area:
                when = " while it is active" if q.varies else ""
                out.append(
                    warning(path, f"airspace {q.id} has no volume inside the mission area{when}")
                )
                continue
            out += self._check_points(cfg, mission, q.id, inside_area[q.id])
        return out

    def _check_points(
        self, cfg: AirspacesConfig, mission: LoadedMission, qid: str, steps: Steps
    ) -> list[Problem]:
        """Start and end outside the airspace (on the steps they are at); waypoints seeable."""
        out: list[Problem] = []
        grid = mission.grid

        def depth(k: int, p: Sequence[float]) -> float:
            hs = steps[k]
            return math.inf if hs is None else signed_depth(hs, p)

        for ui, u in enumerate(mission.spec.uavs):
            params = mission.uavs[u.id]
            pad = margin_for(cfg, params.max_acceleration, grid.dt_fine) - 1e-9
            for key, p in given_endpoints(u):
                # The start (end) is there on the first (last) step. On the ground, the first
                # (last) airborne point is right above it: blocked if the airspace is there always.
                at = 0 if key == "start" else grid.steps
                lifted = (p[0], p[1], max(p[2], params.min_altitude))
                inside = depth(at, p) < pad
                if inside or all(depth(k, lifted) < pad for k in grid.K):
                    where = "inside" if inside else "right under"
                    out.append(
                        error(
                            ("uavs", ui, key),
                            f"{key} [{', '.join(f'{c:g}' for c in p)}] lies {where} airspace {qid}",
                        )
                    )
                elif p[2] < params.min_altitude and depth(at, lifted) < pad:
                    free = [k for k in grid.K if depth(k, lifted) >= pad]
                    when = (
                        f"cannot take off before t = {grid.coarse_time(free[0]):g} h"
                        if key == "start"
                        else f"must land by t = {grid.coarse_time(free[-1]):g} h"
                    )
                    out.append(
                        warning(
                            ("uavs", ui, key),
                            f"airspace {qid} covers the ground {key} "
                            f"[{', '.join(f'{c:g}' for c in p)}] at t = "
                            f"{grid.coarse_time(at):g} h: UAV {u.id} {when}",
                        )
                    )
        for wi, w in enumerate(mission.spec.waypoints):
            opens, closes = w.window or (0.0, grid.horizon)
            ks = grid.coarse_in_window(opens, closes) or list(grid.K)
            if all(depth(k, w.position) < 0 for k in ks):
                out.append(
                    warning(
                        ("waypoints", wi, "position"),
                        f"waypoint {w.id} lies inside airspace {qid}; "
                        "it can only be seen from outside",
                    )
                )
        return out

    def planning_hints(
        self, mission: LoadedMission, cfg: AirspacesConfig
    ) -> dict[str, PlanningHints]:
        """Footprints of the static airspaces a UAV can neither overfly nor underfly."""
        area = mission.spec.area
        shapes = [q.halfspaces_list() for q in cfg.zones if not q.varies]
        prints = [footprint(hs, area.min, area.max) for hs in shapes]
        out = {}
        for uid, u in mission.uavs.items():
            top = min(u.max_altitude, area.max[2])
            out[uid] = PlanningHints(
                forbidden=[
                    poly
                    for poly, low, high in prints
                    if len(poly) >= 3 and low <= u.min_altitude + 1e-9 and high >= top - 1e-9
                ]
            )
        return out

    def size(self, mission: LoadedMission, cfg: AirspacesConfig) -> ModelSize:
        """Per UAV and zone, the rows and binaries of the steps it may come near the zone."""
        return airspaces_size(mission, cfg)

    def derive(self, ctx: BuildContext, cfg: AirspacesConfig) -> None:
        dt = ctx.grid.dt_fine
        ctx.state_of(
            self.name, AirspacesState, lambda: AirspacesState(effective_zones(cfg, ctx.mission))
        )
        for uid, u in ctx.uavs.items():
            ctx.record(
                self.name,
                uid,
                margin=margin_for(cfg, u.max_acceleration, dt),
                arc_deviation_bound=u.max_acceleration * dt * dt / 8,
            )

    def declare(self, ctx: BuildContext, block: Any, cfg: AirspacesConfig) -> None:
        """Plan one disjunction per (UAV, airspace, step) that can be inside: the fine points of
        the step (with ``inter_sample`` also the next step's first and every arc's control
        point) on the outer side of one face; the side binaries ``side[u, q, k, i]``."""
        index = ctx.state_of(self.name, AirspacesState)
        for uid, u in ctx.uavs.items():
            pad = margin_for(cfg, u.max_acceleration, ctx.grid.dt_fine)
            for qid, steps in index.shapes.items():
                for k in ctx.grid.K:
                    hs = steps[k]
                    if hs is None:  # the airspace does not exist on this step
                        continue
                    points = flight_points(ctx, uid, k, arcs=cfg.inter_sample)
                    padded = [(n, o + pad) for n, o in hs]
                    if index.plan.add((uid, qid, k), padded, points) == "impossible":
                        raise BuildError(
                            f"UAV {uid} cannot keep out of airspace {qid} at t = "
                            f"{ctx.grid.coarse_time(k):g} h: every position it can reach then "
                            "lies inside"
                        )
        rows = index.plan.big_m()
        for uid in ctx.uavs:
            ms = [v for key, v in rows.items() if key[0] == uid]
            ctx.record(self.name, uid, side_big_m_max_km=max(ms, default=0.0))
        index.plan.declare(block, "side", "outside airspace q via half-space i on step k")

    @family("(2.15')")
    def sides(self, ctx: BuildContext, m: Any, cfg: AirspacesConfig) -> None:
        """c_{q,i} · r_u(t) ≥ c^{rhs}_{q,i} − M(1 − side) on the fine points of step k (+ next)."""
        ctx.state_of(self.name, AirspacesState).plan.build_rows(
            m, "sides", m.side, position(ctx), "(2.15') outside the chosen half-space"
        )

    @family("(2.15')")
    def arc_sides(self, ctx: BuildContext, m: Any, cfg: AirspacesConfig) -> None:
        """c_{q,i} · P_t ≥ c^{rhs}_{q,i} − M(1 − side): the control point of the arc t → t+1.

        ``P_t = r_t + (v_t + w̃_t) Δt_f/2`` horizontally, ``(z_t + z_{t+1})/2`` vertically; with
        both ends of the arc held by (2.15'), its control triangle — and the arc in it — lies on
        the outer side of the chosen half-space.
        """
        ctx.state_of(self.name, AirspacesState).plan.build_rows(
            m,
            "arc_sides",
            m.side,
            arc_control(ctx),
            "(2.15') the flown arc's control point outside as well",
            kind="arc",
        )

    @family("(2.16')")
    def outside(self, ctx: BuildContext, m: Any, cfg: AirspacesConfig) -> None:
        """Σ_i side_{u,q,i}(k) ≥ 1: outside at least one half-space of every airspace."""
        ctx.state_of(self.name, AirspacesState).plan.build_cover(
            m, "outside", m.side, lambda key: 1, "(2.16') outside every airspace"
        )

    def draw(
        self, mission: LoadedMission, solution: Any, cfg: AirspacesConfig, views: Views
    ) -> None:
        """The shapes' footprints on the top view (``draw.py``: needs matplotlib)."""
        from uavdsl_plugins.airspaces.draw import draw

        draw(mission, solution, cfg, views)

    def map_zones(self, mission: LoadedMission, cfg: AirspacesConfig) -> list[MapZone]:
        """Every airspace as a no-fly zone (a geofence exclusion for ground stations)."""
        area = (mission.spec.area.min, mission.spec.area.max)
        zones = (shape_zone(z, z.id, "airspace", area, exclusion=True) for z in cfg.zones)
        return [z for z in zones if z is not None]

    # --- verification ------------------------------------------------------------------------
    def verify(self, vctx: VerifyContext, cfg: AirspacesConfig) -> list[Violation]:
        from uavdsl_plugins.airspaces import verify as checks

        return checks.verify(vctx, cfg)
