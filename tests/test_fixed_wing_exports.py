"""The exported MAVLink missions are flyable by a fixed-wing autopilot (issue 19).

Every shipped geographic mission, flown by each UAV type, is solved, exported as ``.plan`` and
``.waypoints`` through the CLI and read back (pymavlink for the WPL; the ``.plan``'s fixed-wing
landing pattern expanded as QGroundControl does). The items read back must take off at home to
the type's take-off altitude, end in ``DO_LAND_START``, the approach point and ``NAV_LAND`` at
home, all altitudes above mean sea level, and pass the kinematic check
(:mod:`uavdsl.exports.kinematics`). The check is of the export, so any verified plan will do:
the solves stop early, on a solution limit, never a clock (:data:`SOLVER`). Hand-made missions
show that the check fails where an autopilot would.
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from uavdsl import testing
from uavdsl.exports import kinematics
from uavdsl.exports.mavlink import (
    MAV_CMD_DO_CHANGE_SPEED,
    MAV_CMD_DO_LAND_START,
    MAV_CMD_NAV_LAND,
    MAV_CMD_NAV_LOITER_TIME,
    MAV_CMD_NAV_TAKEOFF,
    MAV_CMD_NAV_WAYPOINT,
    MAV_FRAME_GLOBAL,
    MAV_FRAME_MISSION,
    Item,
    PlannedMission,
    flights,
    planned_mission,
)
from uavdsl.exports.plan import GeoPlan, Track, geo_plan
from uavdsl.mission.fleet import UavParams
from uavdsl.mission.geo import distance_m
from uavdsl.mission.landing import approach_steps
from uavdsl.mission.zones import MapZone
from uavdsl.results.files import solution_json, write_text_atomic

SHIPPED = Path(__file__).resolve().parents[1] / "missions"
#: The shipped geographic missions (those with an ``origin``) and the UAV type they fly: each
#: is flown by every type of :data:`TYPES` in its place.
GEOGRAPHIC = {"emmen-survey.yaml": "heron-tp"}
TYPES = ("heron-tp", "rq-5a-hunter")
#: The catalogue's take-off altitudes (m above the field).
TAKEOFF_M = {"heron-tp": 150.0, "rq-5a-hunter": 100.0}
#: The solves stop at HiGHS's third improving solution, a verified plan that visits the sites,
#: in seconds. No clock decides anything: no time limit, and no start (the route start's
#: attempts have time budgets of their own), nor score bound; one thread.
SOLVER: dict[str, Any] = {"start": "none", "score_bound": False, "threads": 1, "time_limit": None}
OPTIONS = {"mip_max_improving_sols": 3}
POSITIONS = (MAV_CMD_NAV_WAYPOINT, MAV_CMD_NAV_LOITER_TIME)


def test_the_table_lists_every_shipped_geographic_mission() -> None:
    found = {p.name for p in SHIPPED.glob("*.yaml") if testing.load(p).spec.origin is not None}
    assert found == set(GEOGRAPHIC)


@dataclasses.dataclass
class Exported:
    plan: GeoPlan
    folder: Path
    output: str


@pytest.fixture(
    scope="module",
    params=[(m, t) for m in sorted(GEOGRAPHIC) for t in TYPES],
    ids=lambda p: f"{p[0].removesuffix('.yaml')}-{p[1]}",
)
def exported(
    request: pytest.FixtureRequest,
    tmp_path_factory: pytest.TempPathFactory,
    invoke: testing.Invoke,
) -> Exported:
    """The mission flown by ``uav_type`` instead of its own, solved, verified and exported."""
    from uavdsl.pipeline import settings_for, solve_loaded
    from uavdsl.verify import verify_solution

    name, uav_type = request.param
    base = GEOGRAPHIC[name]
    text = testing.variant(SHIPPED / name, replace={f"type: {base}": f"type: {uav_type}"})
    mission = testing.load(text)
    settings = settings_for(mission)
    settings = dataclasses.replace(settings, **SOLVER, options={**settings.options, **OPTIONS})
    sol = solve_loaded(mission, settings).solution
    assert sol.uavs and verify_solution(sol, mission).ok
    assert all(any(u.airborne) for u in sol.uavs), "every UAV flies"
    folder = tmp_path_factory.mktemp(f"fw-{uav_type}")
    write_text_atomic(folder / "solution.json", solution_json(sol))
    result = invoke("export-plan", folder, "-f", "qgc", "-f", "wpl")
    assert result.exit_code == 0, result.output
    return Exported(geo_plan(sol), folder, result.output)


def _files(exported: Exported, track: Track, suffix: str) -> Path:
    (path,) = [
        p
        for p in exported.folder.glob(f"*{suffix}")
        if len(exported.plan.tracks) == 1 or p.stem.endswith(f"-{track.uav}")
    ]
    return path


def _wpl(path: Path) -> tuple[Item, list[Item]]:
    """Home and the mission items of a ``.waypoints`` file, read by pymavlink."""
    from pymavlink import mavwp

    loader = mavwp.MAVWPLoader()
    count = loader.load(str(path))
    rows = [loader.wp(i) for i in range(count)]
    assert [r.seq for r in rows] == list(range(count))
    items = [
        Item(r.command, (r.param1, r.param2, r.param3, r.param4), r.x, r.y, r.z, r.frame)
        for r in rows
    ]
    return items[0], items[1:]


def _plan(path: Path) -> tuple[list[float], list[Item]]:
    """Planned home and the mission items QGroundControl sends for a ``.plan``: a fixed-wing
    landing pattern without loiter is ``DO_LAND_START``, a waypoint at the approach coordinate
    and ``NAV_LAND`` (QGroundControl's LandingComplexItem.cc); the ``DO_LAND_START`` is given
    the approach point, as uavdsl's ``.waypoints`` writes it."""
    doc = json.loads(path.read_text())
    mission = doc["mission"]
    assert mission["vehicleType"] == 1 and mission["globalPlanAltitudeMode"] == 2  # AMSL
    out: list[Item] = []
    for item in mission["items"]:
        if item["type"] == "SimpleItem":
            p = item["params"]
            out.append(Item(item["command"], tuple(p[:4]), p[4], p[5], p[6], item["frame"]))
            assert item["doJumpId"] == len(out)
            continue
        assert item["complexItemType"] == "fwLandingPattern" and not item["altitudesAreRelative"]
        approach, land = item["landingApproachCoordinate"], item["landCoordinate"]
        out += [
            Item(MAV_CMD_DO_LAND_START, (0, 0, 0, 0), *approach),
            Item(MAV_CMD_NAV_WAYPOINT, (0, 0, 0, 0), *approach),
            Item(MAV_CMD_NAV_LAND, (0, 0, 0, 0), *land),
        ]
    return mission["plannedHomePosition"], out


def _same(a: Item, b: Item) -> bool:
    return (
        a.command == b.command
        and distance_m((a.lat, a.lon), (b.lat, b.lon)) < 0.01
        and abs(a.alt - b.alt) < 1e-3
    )


@pytest.mark.slow
def test_the_exported_missions_take_off_land_and_fly_as_planned(exported: Exported) -> None:
    plan = exported.plan
    assert "warning:" not in exported.output  # the CLI's kinematic check agrees
    assert plan.frame is not None
    ground = plan.frame.alt * 1000.0  # the origin's altitude AMSL, local z = 0
    for track in plan.tracks:
        mission = planned_mission(plan, track)
        home, wpl = _wpl(_files(exported, track, ".waypoints"))
        planned_home, qgc = _plan(_files(exported, track, ".plan"))
        assert (home.lat, home.lon, home.alt) == pytest.approx(
            (track.lat[0], track.lon[0], ground), abs=1e-6
        )
        assert planned_home == pytest.approx([home.lat, home.lon, home.alt], abs=1e-3)
        assert len(wpl) == len(qgc) == len(mission.items)
        for w, q, item in zip(wpl, qgc, mission.items, strict=True):
            assert w.frame == item.frame
            assert w.params == pytest.approx(item.params, abs=1e-5)
            if item.command != MAV_CMD_DO_CHANGE_SPEED:
                assert _same(w, item) and _same(q, item)
            else:
                assert w.frame == MAV_FRAME_MISSION and q.command == item.command
        for items in (wpl, qgc):
            _assert_fixed_wing_mission(items, mission, plan, track, home)


def _assert_fixed_wing_mission(
    items: list[Item], mission: PlannedMission, plan: GeoPlan, track: Track, home: Item
) -> None:
    """One flight: take-off at home to ``takeoff_altitude``, the trajectory, the landing
    sequence to home; every position AMSL; no kinematic finding."""
    uav = plan.mission.uavs[track.uav]
    commands = [i.command for i in items]
    assert commands.count(MAV_CMD_NAV_TAKEOFF) == commands.count(MAV_CMD_NAV_LAND) == 1
    takeoff, land = items[0], items[-1]
    assert takeoff.command == MAV_CMD_NAV_TAKEOFF
    assert distance_m((takeoff.lat, takeoff.lon), (home.lat, home.lon)) < 1.0
    assert takeoff.alt == pytest.approx(home.alt + uav.takeoff_altitude * 1000.0, abs=1e-3)
    assert uav.takeoff_altitude * 1000.0 == pytest.approx(TAKEOFF_M[uav.type_name])
    assert commands[-3:] == [MAV_CMD_DO_LAND_START, MAV_CMD_NAV_WAYPOINT, MAV_CMD_NAV_LAND]
    assert distance_m((land.lat, land.lon), (home.lat, home.lon)) < 1.0
    assert land.alt == pytest.approx(home.alt, abs=1e-3)
    approach = items[-2]
    ((_, last),) = flights(track)
    back = last + 1 - approach_steps(uav, plan.solution.time_grid.dt_fine)
    assert track.z[last + 1] == pytest.approx(0, abs=1e-9) and track.z[back] > 0.05
    assert distance_m((approach.lat, approach.lon), (track.lat[back], track.lon[back])) < 1.0
    assert approach.alt == pytest.approx(plan.alt_msl_m(track.z[back]), abs=1e-3)
    assert all(i.frame == MAV_FRAME_GLOBAL for i in items if i.is_nav)
    assert all(home.alt <= i.alt for i in items if i.is_nav)
    assert MAV_CMD_DO_CHANGE_SPEED in commands and any(c in POSITIONS for c in commands[1:-2])
    found = kinematics.check(
        items, mission.times, uav, directions=plan.mission.spec.linearization.directions
    )
    assert found == [], "\n".join(map(str, found))
    margins = kinematics.measure(
        items, mission.times, uav, directions=plan.mission.spec.linearization.directions
    )
    assert {kinematics.TAKEOFF_CLIMB, kinematics.GLIDE_SLOPE, kinematics.LAND_START} <= {
        f.criterion for f in margins
    }


@pytest.mark.slow
def test_a_steep_landing_in_an_exported_mission_is_flagged(exported: Exported) -> None:
    """The approach point raised 1 km: the final approach is steeper than the glide slope."""
    plan = exported.plan
    track = plan.tracks[0]
    uav = plan.mission.uavs[track.uav]
    mission = planned_mission(plan, track)
    items = list(mission.items)
    n = len(items) - 2
    items[n] = dataclasses.replace(items[n], alt=items[n].alt + 1000.0)
    found = kinematics.check(
        items, mission.times, uav, directions=plan.mission.spec.linearization.directions
    )
    assert [f.criterion for f in found if f.item == len(items)] == [kinematics.GLIDE_SLOPE]
    assert "glide slope" in str(found[-1]) and found[-1].margin < 0


@pytest.mark.slow
def test_a_coarse_leg_through_a_zone_is_flown_on_its_fine_points(exported: Exported) -> None:
    """A small restricted zone on the middle of the longest coarse leg: the export writes that
    leg's fine points (the trajectory the model planned) rather than the straight line."""
    plan = exported.plan
    track = plan.tracks[0]
    n_coarse = len(track.airborne)
    legs = [
        (track.coarse(k), track.coarse(k + 1))
        for k in range(n_coarse - 1)
        if track.airborne[k] and track.airborne[k + 1] and track.z[track.coarse(k + 1)] > 0.05
    ]
    a, b = max(legs, key=lambda ab: math.dist(_xy(track, ab[0]), _xy(track, ab[1])))
    (mx, my), mz = _mid(_xy(track, a), _xy(track, b)), (track.z[a] + track.z[b]) / 2
    d = 0.01  # km: 20 m wide
    square = [(mx - d, my - d), (mx + d, my - d), (mx + d, my + d), (mx - d, my + d)]
    zone = MapZone("R-test", "airspace", square, mz - 0.5, mz + 0.5, exclusion=True)
    before = planned_mission(plan, track).items
    after = planned_mission(dataclasses.replace(plan, zones=[zone]), track).items

    def positions(items: list[Item]) -> set[tuple[float, float]]:
        return {(round(i.lat, 7), round(i.lon, 7)) for i in items if i.is_nav}

    fine = {(round(track.lat[i], 7), round(track.lon[i], 7)) for i in range(a + 1, b)}
    assert not fine & positions(before)
    assert fine <= positions(after)
    assert positions(before) <= positions(after) | fine


def _xy(track: Track, i: int) -> tuple[float, float]:
    return track.x[i], track.y[i]


def _mid(p: tuple[float, float], q: tuple[float, float]) -> tuple[float, float]:
    return (p[0] + q[0]) / 2, (p[1] + q[1]) / 2


# Hand-made missions (no solve): a Heron TP from (47.0 N, 8.0 E, 426 m AMSL) 12 km east at
# 1500 m, 10 km north climbing to 1800 m, onto a 3.4° approach from 5 km north of home.
HOME = (47.0, 8.0, 426.0)
SPEED = 40.0  # m/s


def _heron() -> UavParams:
    return testing.load(testing.TINY).uavs["UAV-1"]


def _at(east_m: float, north_m: float, alt: float, command: int = MAV_CMD_NAV_WAYPOINT) -> Item:
    from pyproj import Geod

    geod = Geod(ellps="WGS84")
    lon, lat, _ = geod.fwd(HOME[1], HOME[0], 90.0, east_m)
    lon, lat, _ = geod.fwd(lon, lat, 0.0, north_m)
    return Item(command, (0, 0, 0, 0), float(lat), float(lon), alt)


def _timed(items: list[Item]) -> tuple[list[Item], list[float | None]]:
    """The items and the times an aircraft at :data:`SPEED` keeps (plus the loiters)."""
    times: list[float | None] = []
    clock, prev = 0.0, None
    for item in items:
        if not item.is_nav:
            times.append(None)
            continue
        if prev is not None:
            clock += distance_m((prev.lat, prev.lon), (item.lat, item.lon)) / SPEED
        if item.command == MAV_CMD_NAV_LOITER_TIME:
            clock += item.params[0]
        times.append(clock / 3600.0)
        prev = item
    return items, times


def _mission() -> list[Item]:
    return [
        Item(MAV_CMD_NAV_TAKEOFF, (10, 0, 0, 0), HOME[0], HOME[1], HOME[2] + 150.0),
        Item(MAV_CMD_DO_CHANGE_SPEED, (0, SPEED, -1, 0), 0, 0, 0, MAV_FRAME_MISSION),
        _at(12_000, 0, 1500.0),
        _at(12_000, 10_000, 1800.0),
        _at(0, 5000, 726.0, MAV_CMD_DO_LAND_START),
        _at(0, 5000, 726.0),
        _at(0, 0, HOME[2], MAV_CMD_NAV_LAND),
    ]


def _check(items: list[Item], times: list[float | None] | None = None) -> list[str]:
    if times is None:
        items, times = _timed(items)
    found = kinematics.check(items, times, _heron(), directions=8)
    return sorted({f.criterion for f in found})


def test_a_hand_made_fixed_wing_mission_passes() -> None:
    items, times = _timed(_mission())
    assert _check(items, times) == []
    measured = {f.criterion for f in kinematics.measure(items, times, _heron(), directions=8)}
    assert measured == set(kinematics.CRITERIA) - {kinematics.LOITER_RADIUS}


def _replace(n: int, **changes: Any) -> Callable[[list[Item]], list[Item]]:
    def tamper(items: list[Item]) -> list[Item]:
        items[n] = dataclasses.replace(items[n], **changes)
        return items

    return tamper


def _drop(n: int) -> Callable[[list[Item]], list[Item]]:
    return lambda items: items[:n] + items[n + 1 :]


def _insert(n: int, *inserted: Item) -> Callable[[list[Item]], list[Item]]:
    return lambda items: [*items[:n], *inserted, *items[n:]]


def _loiter(radius: float) -> Callable[[list[Item]], list[Item]]:
    return _replace(3, command=MAV_CMD_NAV_LOITER_TIME, params=(30, 0, radius, 0))


@pytest.mark.parametrize(
    ("tamper", "criterion"),
    [
        (_replace(5, alt=1726.0), kinematics.GLIDE_SLOPE),  # 1 km higher: 14.6° to touchdown
        (_drop(4), kinematics.LAND_START),  # no DO_LAND_START
        (_replace(2, alt=3500.0), kinematics.TAKEOFF_CLIMB),  # 3 km up in 12 km at 8 m/s
        (_replace(3, alt=5500.0), kinematics.CLIMB),  # 4 km up in 10 km at 8 m/s
        (_insert(3, _at(12_300, 0, 1500.0), _at(12_000, 0, 1500.0)), kinematics.TURN),  # U-turn
        (_loiter(50.0), kinematics.LOITER_RADIUS),  # a 50 m circle at 40 m/s
        (_replace(1, params=(0, 20.0, -1, 0)), kinematics.LATE),  # half the planned speed
    ],
    ids=["glide", "land-start", "take-off", "climb", "turn", "loiter", "late"],
)
def test_the_kinematic_check_flags_what_an_autopilot_cannot_fly(
    tamper: Callable[[list[Item]], list[Item]], criterion: str
) -> None:
    """Each change fails its criterion and no other."""
    if criterion == kinematics.LATE:  # the plan keeps the times of 40 m/s
        items, times = _timed(_mission())
        assert _check(tamper(items), times) == [criterion]
    else:
        assert _check(tamper(_mission())) == [criterion]


def test_an_aircraft_that_arrives_early_is_flagged() -> None:
    """The plan gives the first waypoint a minute more than the flight takes: without a loiter
    the aircraft is there early (and keeps the rest of the plan a minute early)."""
    items, times = _timed(_mission())
    later = [t if t is None or n < 2 else t + 1 / 60 for n, t in enumerate(times)]
    assert _check(items, later) == [kinematics.EARLY]
