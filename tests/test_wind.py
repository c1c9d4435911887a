"""The ``wind`` plugin: uniform wind (2.5), altitude-band wind (12) and wind zones (13),
(2.30)–(2.34), checked on solved values.

The missions are small (one Heron TP, 130–232 km/h, T = 10, Δt = 0.1 h, one fine step): a
waypoint 130 km east must be seen by t = 0.5 h, which airspeed alone cannot do (at most ~109 km
including the sensor radius) but a 100 km/h tailwind can. Ground tracks, zone flags and drifts
are recomputed from the solution's own numbers and the test's wind vectors, never from the model.
"""

from __future__ import annotations

import pytest

from uavdsl.assembly.builder import build_model
from uavdsl.loading.loader import load_mission_text
from uavdsl.mission.loaded import LoadedMission
from uavdsl.mission.problems import MissionError, format_path
from uavdsl.pipeline import settings_for, solve_loaded
from uavdsl.results.solution import Solution, UavTrajectory
from uavdsl.solver.extract import extract_solution
from uavdsl.solver.highs import solve_model
from uavdsl.timegrid import TimeGrid
from uavdsl.verify import verify_solution
from uavdsl_plugins.wind.plugin import WindFrom, wind_series

EAST = """
name: wind
time: {steps: 10, dt: 0.1, fine_steps: 1}
area: {min: [0, 0, 0], max: [300, 150, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, Y, 0], end: [170, Y, 0]}
waypoints:
  - {id: W, position: [150, Y, 0], window: [0, 0.5]}
"""
#: The tailwind corridor y ∈ [50, 100] from the ground up, and a zone far north of y = 20.
JET = {"lo": (0, 50, 0), "hi": (300, 100, 14), "wind": (100.0, 0.0)}
NORTH = {"lo": (0, 100, 0), "hi": (300, 150, 14), "wind": (100.0, 0.0)}
TOL = 1e-6


def east(y: float = 75, wind: str = "") -> str:
    return EAST.replace("Y", f"{y:g}") + (f"wind:\n{wind}" if wind else "")


def zone_yaml(zid: str, z: dict[str, tuple[float, ...]], extra: str = "") -> str:
    lo, hi, w = (list(z[k]) for k in ("lo", "hi", "wind"))
    return f"  zones:\n    - {{id: {zid}, box: {{min: {lo}, max: {hi}}}, wind: {w}{extra}}}\n"


def solve(text: str) -> tuple[LoadedMission, Solution]:
    mission = load_mission_text(text)
    sol = solve_loaded(mission).solution
    assert sol.status == "optimal"
    report = verify_solution(sol, mission)  # the verifier replays (2.5') with the drift series
    assert report.ok, "\n".join(report.lines())
    return mission, sol


def visited(sol: Solution) -> list[str]:
    return [v.waypoint for v in sol.uavs[0].visits]


def ground_track_residual(
    tr: UavTrajectory, grid: TimeGrid, drift: list[tuple[float, float]]
) -> float:
    """max |r(t+1) − r(t) − Δt_f (v(t) + w̃(t)) − Δt_f²/2 a(t)| over t and both axes (km)."""
    dt = grid.dt_fine
    worst = 0.0
    for t in range(grid.n_fine):
        for pos, vel, acc, axis in ((tr.x, tr.vx, tr.ax, 0), (tr.y, tr.vy, tr.ay, 1)):
            step = pos[t] + dt * (vel[t] + drift[t][axis]) + dt * dt / 2 * acc[t]
            worst = max(worst, abs(pos[t + 1] - step))
    return worst


def zone_blend(
    tr: UavTrajectory, grid: TimeGrid, zones: dict[str, tuple[float, float]]
) -> list[tuple[float, float]]:
    """(2.34) from the solution's zone flags: Σ_p (1−μ) w_p ω_p(⌊t⌋) + μ w_p ω_p(⌈t⌉) b(⌊t⌋)
    (the next step's wind only while airborne: nothing drifts on the ground)."""
    out = []
    for t in range(grid.n_fine):
        k, mu = grid.coarse(t), grid.mu(t)
        wx = wy = 0.0
        for zid, (ax, ay) in zones.items():
            flags = tr.series[f"wind.zone_{zid}"]
            share = (1 - mu) * flags[k] + (mu * flags[k + 1] * tr.airborne[k] if mu > 0 else 0.0)
            wx, wy = wx + share * ax, wy + share * ay
        out.append((wx, wy))
    return out


def series_drift(tr: UavTrajectory) -> list[tuple[float, float]]:
    return list(zip(tr.series["wind.drift_x"], tr.series["wind.drift_y"], strict=True))


def box_depth(p: tuple[float, float, float], lo: tuple[float, ...], hi: tuple[float, ...]) -> float:
    """Signed depth of p in the box: < 0 strictly inside, ≥ 0 outside or on a face."""
    return max(max(lo[a] - p[a], p[a] - hi[a]) for a in range(3))


def assert_flags_match_positions(
    tr: UavTrajectory, grid: TimeGrid, zid: str, boxes: list[tuple[tuple[float, ...], ...]]
) -> None:
    """Flag 1 ⇒ every fine point of the step inside the zone; airborne with flag 0 ⇒ none is
    strictly inside; on the ground the flag is 0. ``boxes[k]`` is the zone on step k."""
    flags = tr.series[f"wind.zone_{zid}"]
    for k in grid.K:
        depths = [box_depth((tr.x[t], tr.y[t], tr.z[t]), *boxes[k]) for t in grid.fine_in(k)]
        if flags[k] == 1:
            assert tr.airborne[k] == 1 and max(depths) <= TOL, (k, depths)
        elif tr.airborne[k] == 1:
            assert min(depths) >= -TOL, (k, depths)
        assert flags[k] in (0, 1)


# --- zones (13), (2.30)–(2.34) -----------------------------------------------------------------


@pytest.fixture(scope="module")
def jet() -> tuple[LoadedMission, Solution]:
    return solve(east(wind=zone_yaml("jet", JET)))


def test_tailwind_zone_makes_an_unreachable_waypoint_reachable(
    jet: tuple[LoadedMission, Solution],
) -> None:
    _, calm = solve(east())
    assert visited(calm) == []
    _, sol = jet
    assert visited(sol) == ["W"]
    assert sum(sol.uavs[0].series["wind.zone_jet"]) >= 3  # it rode the corridor


def test_ground_track_is_airspeed_plus_the_blend_of_the_zones_it_is_in(
    jet: tuple[LoadedMission, Solution],
) -> None:
    mission, sol = jet
    tr, grid = sol.uavs[0], mission.grid
    blend = zone_blend(tr, grid, {"jet": JET["wind"]})
    assert ground_track_residual(tr, grid, blend) < 1e-5
    assert series_drift(tr)[:-1] == [pytest.approx(w, abs=1e-6) for w in blend]
    assert series_drift(tr)[-1] == (0.0, 0.0)
    assert_flags_match_positions(tr, grid, "jet", [(JET["lo"], JET["hi"])] * len(grid.K))


def test_moving_zone_flags_follow_the_zone() -> None:
    """A storm cell drifting east at 150 km/h with a 100 km/h tailwind: the UAV keeps inside it
    where it is on each step (13), and the track is airspeed plus that wind."""
    cell = {"lo": (0, 50, 0), "hi": (60, 100, 14), "wind": (100.0, 0.0)}
    mission, sol = solve(east(wind=zone_yaml("cell", cell, ", velocity: [150, 0, 0]")))
    tr, grid = sol.uavs[0], mission.grid
    moved = [
        ((150 * grid.coarse_time(k), 50.0, 0.0), (60 + 150 * grid.coarse_time(k), 100.0, 14.0))
        for k in grid.K
    ]
    assert_flags_match_positions(tr, grid, "cell", moved)
    assert ground_track_residual(tr, grid, zone_blend(tr, grid, {"cell": (100, 0)})) < 1e-5
    assert sum(tr.series["wind.zone_cell"]) >= 2


def test_zone_active_only_later_does_not_help() -> None:
    """The same corridor, but it only exists from t = 0.5 h on: no zone wind before it appears."""
    _, sol = solve(east(wind=zone_yaml("jet", JET, ", active: [0.5, 2]")))
    tr = sol.uavs[0]
    assert visited(sol) == []
    assert tr.series["wind.zone_jet"][:5] == [0] * 5
    assert all(w == (0.0, 0.0) for w in series_drift(tr)[:9])  # w̃ before μ blends in k = 5


def test_uav_outside_a_zone_gets_none_of_its_wind() -> None:
    """The zone lies 80 km north of the route. Its tailwind would make W reachable; outside it the
    UAV gets none of it (flags 0, no drift), so W is missed. The paper's (2.30)–(2.32) alone,
    without the ``zone_inside`` correction, let ω = 1 far outside the zone and visit W."""
    text = east(y=20, wind=zone_yaml("north", NORTH))
    mission, sol = solve(text)
    tr = sol.uavs[0]
    assert visited(sol) == []
    assert_flags_match_positions(tr, mission.grid, "north", [(NORTH["lo"], NORTH["hi"])] * 11)
    assert all(w == (0.0, 0.0) for w in series_drift(tr))

    built = build_model(mission)
    built.model.wind.zone_inside.deactivate()  # the paper's literal formulation
    settings = settings_for(mission)
    paper = extract_solution(built, solve_model(built.model, settings), settings)
    flown = paper.uavs[0]
    assert visited(paper) == ["W"]
    assert max(flown.y) < NORTH["lo"][1]  # never near the zone ...
    assert sum(flown.series["wind.zone_north"]) >= 1  # ... yet it takes the zone's wind


def test_no_wind_on_the_ground() -> None:
    """A UAV waiting on the ground inside a zone (it must see W only at 0.6–0.8 h) gets no wind
    (2.33) and does not move; (2.31) is relaxed on the ground, so this is feasible at all."""
    text = EAST.replace("end: [170, Y, 0]", "end: [20, Y, 0]").replace(
        "[150, Y, 0], window: [0, 0.5]", "[70, Y, 0], window: [0.6, 0.8]"
    )
    mission, sol = solve(text.replace("Y", "75") + "wind:\n" + zone_yaml("jet", JET))
    tr, grid = sol.uavs[0], mission.grid
    assert visited(sol) == ["W"]
    drift = series_drift(tr)
    flags = tr.series["wind.zone_jet"]
    grounded = [k for k in grid.K if tr.airborne[k] == 0]
    assert grounded and 0 in grounded
    for k in grounded:
        assert flags[k] == 0
        for t in grid.fine_in(k):
            if t < grid.n_fine:
                assert drift[t] == (0.0, 0.0), t
    first = tr.airborne.index(1)  # up to the start of the take-off roll it stays put
    for t in range(grid.fine_of(first)):
        assert (tr.x[t], tr.y[t]) == (pytest.approx(20.0, abs=TOL), pytest.approx(75.0, abs=TOL))
    assert any(w[0] > 0 for w in drift)  # airborne, the zone's wind does act


# --- uniform (2.5) and altitude bands (12) ---------------------------------------------------


def test_uniform_wind_per_step_is_blended_and_gated_by_airborne() -> None:
    """A 100 km/h tailwind until t = 0.4 h, calm from 0.5 h: W is reached, and w̃(t) =
    ((1−μ) w(⌊t⌋) + μ w(⌈t⌉)) b(⌊t⌋) at every fine step."""
    winds = [[100, 0]] * 5 + [[0, 0]] * 6
    mission, sol = solve(east(wind=f"  uniform: {winds}\n"))
    tr, grid = sol.uavs[0], mission.grid
    assert visited(sol) == ["W"]
    expected = []
    for t in range(grid.n_fine):
        k, mu = grid.coarse(t), grid.mu(t)
        w = (1 - mu) * winds[k][0] + (mu * winds[k + 1][0] if mu > 0 else 0.0)
        expected.append((w * tr.airborne[k], 0.0))
    assert series_drift(tr)[:-1] == [pytest.approx(w, abs=1e-6) for w in expected]
    assert expected[9] == (50.0, 0.0)  # t = 0.45 h blends 100 (k = 4) and 0 (k = 5)
    assert ground_track_residual(tr, grid, expected) < 1e-5


BAND_WIND = "  bands:\n    - {floor: FLOOR, ceiling: CEILING, wind: [100, 0]}\n"


def band_wind(floor: float, ceiling: float) -> str:
    return BAND_WIND.replace("FLOOR", f"{floor:g}").replace("CEILING", f"{ceiling:g}")


def test_band_wind_blows_only_in_its_altitude_band() -> None:
    """(12): a tailwind in the lowest Heron band (up to 3.658 km) reaches W, the UAV keeps to that
    band and gets the wind exactly on the steps it flies there. The same wind in the top band
    (from 10.972 km, ~0.4 h of climbing away) comes too late: W is missed."""
    mission, sol = solve(east(wind=band_wind(0, 3.658)))
    tr, grid = sol.uavs[0], mission.grid
    assert visited(sol) == ["W"]
    in_band = [int(b is not None and b.altitude == "band-1") for b in tr.band]
    expected = []
    for t in range(grid.n_fine):
        k, mu = grid.coarse(t), grid.mu(t)
        share = (1 - mu) * in_band[k] + (mu * in_band[k + 1] * tr.airborne[k] if mu > 0 else 0.0)
        expected.append((100 * share, 0.0))
    assert series_drift(tr)[:-1] == [pytest.approx(w, abs=1e-6) for w in expected]
    assert ground_track_residual(tr, grid, expected) < 1e-5
    assert sum(in_band) >= 3
    assert all(tr.z[t] <= 3.658 + TOL for k in grid.K if in_band[k] for t in grid.fine_in(k))

    mission, high = solve(east(wind=band_wind(10.972, 14)))
    tr = high.uavs[0]
    assert visited(high) == []
    for t, (wx, _) in enumerate(series_drift(high.uavs[0])[:-1]):
        k = mission.grid.coarse(t)
        top = [b is not None and b.altitude == "band-4" for b in tr.band[k : k + 2]]
        assert wx == 0.0 or any(top), t


def test_wind_vectors_units_and_meteorological_direction() -> None:
    grid = TimeGrid(steps=2, dt=0.1, fine_steps=0)
    west = wind_series(WindFrom(speed=100, from_deg=270), grid)
    assert west[0] == pytest.approx((100.0, 0.0))  # a westerly blows towards +x
    assert wind_series(WindFrom(speed=50, from_deg=0), grid)[2] == pytest.approx((0.0, -50.0))
    mission = load_mission_text(east(wind='  uniform: {speed: "10 m/s", from_deg: 180}\n'))
    (w,) = set(wind_series(mission.config("wind").uniform, mission.grid))
    assert w == pytest.approx((0.0, 36.0))  # from the south: towards +y, 10 m/s = 36 km/h
    built = build_model(mission)
    ground = built.ctx.envelopes["UAV-1"].max_ground_speed
    assert ground == pytest.approx(mission.uavs["UAV-1"].max_speed + 36.0)


# --- validation ------------------------------------------------------------------------------


def problems(text: str) -> list[tuple[str, str]]:
    with pytest.raises(MissionError) as exc:
        load_mission_text(text)
    return [(format_path(p.path), p.message) for p in exc.value.problems if p.is_error]


def test_overlapping_zones_are_rejected_shared_faces_are_fine() -> None:
    a = "    - {id: A, box: {min: [0, 0, 0], max: [100, 150, 14]}, wind: [50, 0]}\n"
    b = "    - {id: B, box: {min: [90, 0, 0], max: [200, 150, 14]}, wind: [0, 50]}\n"
    ((path, message),) = problems(east(wind="  zones:\n" + a + b))
    assert path == "wind.zones[1]"
    assert "wind zones A and B share interior volume" in message
    load_mission_text(east(wind="  zones:\n" + a + b.replace("[90, 0, 0]", "[100, 0, 0]")))
    # B moves into A at 200 km/h: apart at t = 0, overlapping from t = 0.1 h
    moving = b.replace("[90, 0, 0]", "[105, 0, 0]").replace(
        "}, wind", "}, velocity: [-200, 0, 0], wind"
    )
    ((path, message),) = problems(east(wind="  zones:\n" + a + moving))
    assert path == "wind.zones[1]"
    assert message.startswith("wind zones A and B share interior volume at t = 0.1 h")


def test_a_uav_band_straddling_two_winds_is_rejected() -> None:
    """Heron band-2 is [3.658, 7.315] km: a wind interval ending at 5 km splits it."""
    ((path, message),) = problems(east(wind=band_wind(0, 5)))
    assert path == "wind.bands"
    assert "altitude band band-2 [3.658, 7.315] km of UAV type heron-tp" in message
    assert "wind band [0, 5] km (bands[0]) and no wind in [5, 7.315] km" in message
    # two intervals of the same wind meeting inside a band are fine; different ones are not
    same = band_wind(0, 5) + "    - {floor: 5, ceiling: 14, wind: [100, 0]}\n"
    load_mission_text(east(wind=same))
    other = band_wind(0, 5) + "    - {floor: 5, ceiling: 14, wind: [0, 100]}\n"
    ((path, message),) = problems(east(wind=other))
    assert path == "wind.bands" and "band-2" in message and "[5, 14] km (bands[1])" in message


def test_wind_band_and_list_errors() -> None:
    overlapping = band_wind(0, 7.315) + "    - {floor: 7, ceiling: 14, wind: [100, 0]}\n"
    ((path, message),) = problems(east(wind=overlapping))
    assert (path, message) == (
        "wind.bands[1]",
        "wind band [7, 14] km overlaps wind band [0, 7.315] km (bands[0])",
    )
    ((path, message),) = problems(east(wind="  uniform: [[100, 0], [90, 0]]\n"))
    assert path == "wind.uniform"
    assert message == "a wind per coarse step needs 11 entries (T + 1 = 10 + 1), got 2"
    found = problems(east(wind="  bands:\n    - {floor: 5, ceiling: 1, wind: [1, 0]}\n"))
    assert found == [("wind.bands[0]", "floor must lie below ceiling")]
    found = problems(east(wind="  uniform: [1 m, 0]\n"))
    assert found[0][0].startswith("wind.uniform"), found


GROUNDED = """
name: grounded-wind
time: {steps: 10, dt: 0.1, fine_steps: 4}
area: {min: [0, 0, 0], max: [300, 150, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 75, 0]}
waypoints:
  - {id: W, position: [70, 75, 0], window: [0.5, 0.6]}
"""
#: A strong wind over the whole area, from the ground up: as a zone, as an altitude band.
EVERYWHERE = {
    "zone": "  zones:\n    - {id: all, box: {min: [0, 0, 0], max: [300, 150, 14]}, "
    "wind: [100, 0]}\n",
    "band": "  bands:\n    - {floor: 0, ceiling: 14, wind: [100, 0]}\n",
}


@pytest.mark.parametrize("kind", sorted(EVERYWHERE))
def test_a_grounded_uav_never_drifts_at_four_fine_steps(kind: str) -> None:
    """n_f = 4 and a 100 km/h wind everywhere: the UAV waits on the ground for W's window and
    lands again early. On every grounded coarse step it stays exactly where it stands and its
    drift is 0 — the paper's μ-blend (12)/(2.34) would slide it by μ·w per fine step (0.4,
    0.8, 1.2, 1.6 km) towards the next step's wind before take-off."""
    mission, sol = solve(GROUNDED + "wind:\n" + EVERYWHERE[kind])
    tr, grid = sol.uavs[0], mission.grid
    assert visited(sol) == ["W"]
    ones = [k for k in grid.K if tr.airborne[k] == 1]
    assert ones[0] >= 2 and ones[-1] < grid.steps  # waits, and lands before the horizon
    drift = series_drift(tr)
    for k in grid.K:
        if tr.airborne[k] == 1:
            continue
        for t in grid.fine_in(k):
            assert (tr.x[t], tr.y[t], tr.z[t]) == (
                pytest.approx(20.0, abs=TOL),
                pytest.approx(75.0, abs=TOL),
                pytest.approx(0.0, abs=TOL),
            ), t
            if t < grid.n_fine:
                assert drift[t] == (0.0, 0.0), t
    # airborne the wind does act, blended by μ towards the next step
    assert any(abs(w[0] - 100.0) < 1e-6 for w in drift)
