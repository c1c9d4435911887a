"""One altitude reference (issue 19): every geographic altitude says what it is measured from.

AMSL wherever the mission has an ``origin`` unless it says ``AGL`` or ``above origin``; the
origin's own altitude is AMSL only; ``[x, y, z]`` and ``area: {min, max}`` stay in the local
frame; an unqualified restricted-zone limit is read so that the zone does not shrink, and warned
about; out-of-area errors of a geographic mission speak latitude and longitude.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
import yaml

from uavdsl.loading.loader import load_mission, load_mission_data, load_mission_text
from uavdsl.mission.altitude import Altitude, amsl_km, parse_altitude
from uavdsl.mission.geo import LocalFrame, box_data
from uavdsl.mission.problems import MissionError, Problem
from uavdsl.mission.shapes import PrismSpec

MISSIONS = Path(__file__).resolve().parents[1] / "missions"

#: The survey planner's airfield of issue 19.
ORIGIN = "origin: {lat: 48.0814, lon: 11.2831, alt: 593 m}\n"


def geo_mission(area: str = "ceiling: 14 km AGL", extra: str = "", origin: str = ORIGIN) -> str:
    return (
        "name: alt\n"
        + origin
        + "time: {steps: 8, dt: 6 min, fine_steps: 0}\n"
        + f"area: {{south: 47.9, west: 11.0, north: 48.3, east: 11.6, {area}}}\n"
        + "uavs:\n  - {id: U1, type: heron-tp, start: {lat: 48.0814, lon: 11.2831}}\n"
        + extra
    )


def errors_of(text: str) -> list[Problem]:
    with pytest.raises(MissionError) as caught:
        load_mission_text(text)
    return [p for p in caught.value.problems if p.is_error]


def prism(text: str, index: int = 0) -> PrismSpec:
    zone = load_mission_text(text).configs["airspaces"].zones[index]
    assert zone.prism is not None
    return zone.prism


def zone_section(limits: str, footprint: str = "[[5, 5], [10, 5], [10, 10]]") -> str:
    return f"airspaces:\n  zones:\n    - {{id: R, prism: {{footprint: {footprint}, {limits}}}}}\n"


# --- parse_altitude -----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "km", "reference"),
    [
        ("2500 m", 2.5, None),
        ("8000 ft AMSL", 8000 * 0.3048 / 1000, "AMSL"),
        ("3500 ft MSL", 3500 * 0.3048 / 1000, "AMSL"),
        ("1500 m agl", 1.5, "AGL"),
        ("0.3 km above  origin", 0.3, "above origin"),
        (1.2, 1.2, None),
    ],
)
def test_altitudes_read_their_length_and_reference(text: Any, km: float, reference: Any) -> None:
    got = parse_altitude(text)
    assert got.km == pytest.approx(km) and got.reference == reference
    again = parse_altitude(got.text())  # text() writes it so that it reads back
    assert again.km == pytest.approx(km) and again.reference == reference


def test_the_local_z_of_each_reference() -> None:
    assert Altitude(3.0).z(0.593) == pytest.approx(2.407)  # AMSL by default with an origin
    assert Altitude(3.0, "AMSL").z(0.593) == pytest.approx(2.407)
    assert Altitude(1.5, "AGL").z(0.593) == 1.5
    assert Altitude(1.5, "above origin").z(0.593) == 1.5
    assert Altitude(3.0).z(None) == 3.0  # no origin: the local z
    with pytest.raises(ValueError, match="AMSL needs the mission's top-level `origin"):
        Altitude(3.0, "AMSL").z(None)


# --- the area -----------------------------------------------------------------------------


def test_an_unqualified_ceiling_of_a_lat_lon_area_is_amsl() -> None:
    """The issue: ``ceiling: 3000 m`` put waypoints at 3,593 m AMSL; it is 3000 m AMSL now."""
    area = load_mission_text(geo_mission("ceiling: 3000 m")).spec.area
    assert area.max[2] == pytest.approx(2.407)
    assert area.min[2] == 0.0  # the default floor is the ground


@pytest.mark.parametrize(
    ("limits", "floor", "ceiling"),
    [
        ("ceiling: 1500 m AGL", 0.0, 1.5),
        ("ceiling: 1.5 km above origin", 0.0, 1.5),
        ("ceiling: 2093 m AMSL", 0.0, 1.5),
        ("floor: 793 m, ceiling: 4 km AGL", 0.2, 4.0),
        ("floor: 300 m AGL, ceiling: 6000 m MSL", 0.3, 5.407),
    ],
)
def test_the_area_limits_say_what_they_are_measured_from(
    limits: str, floor: float, ceiling: float
) -> None:
    box = yaml.safe_load(f"{{south: 47.9, west: 11.0, north: 48.3, east: 11.6, {limits}}}")
    area = box_data(box, LocalFrame(48.0814, 11.2831, 0.593))
    assert (area["min"][2], area["max"][2]) == pytest.approx((floor, ceiling))


def test_a_floor_not_below_the_ceiling_names_both_and_the_origin() -> None:
    (problem,) = errors_of(geo_mission("floor: 1000 m, ceiling: 0.3 km AGL"))
    assert problem.path == ("area",)
    assert "floor 1000 m must lie below ceiling 300 m AGL" in problem.message
    assert "593 m AMSL" in problem.message


def test_a_min_max_area_stays_in_the_local_frame() -> None:
    text = geo_mission().replace(
        "area: {south: 47.9, west: 11.0, north: 48.3, east: 11.6, ceiling: 14 km AGL}",
        "area: {min: [-30, -30, 0], max: [30, 30, 14]}",
    )
    area = load_mission_text(text).spec.area
    assert area.min == (-30.0, -30.0, 0.0) and area.max == (30.0, 30.0, 14.0)


# --- positions and the origin -------------------------------------------------------------


@pytest.mark.parametrize(
    ("alt", "z"),
    [
        ("alt: 1093 m", 0.5),
        ("alt: 1093 m AMSL", 0.5),
        ("alt: 500 m AGL", 0.5),
        ("alt: 0.5 km above origin", 0.5),
        ("alt: 1.093", 0.5),  # a plain number: km AMSL
    ],
)
def test_a_geographic_position_altitude_is_amsl_unless_it_says_otherwise(
    alt: str, z: float
) -> None:
    text = geo_mission(
        extra=f"waypoints:\n  - {{id: W, position: {{lat: 48.1, lon: 11.3, {alt}}}}}\n"
    )
    (w,) = load_mission_text(text).spec.waypoints
    assert w.position[2] == pytest.approx(z, abs=1e-9)


def test_a_km_vector_stays_in_the_local_frame() -> None:
    text = geo_mission(extra="waypoints:\n  - {id: W, position: [3, 4, 0.5]}\n")
    (w,) = load_mission_text(text).spec.waypoints
    assert w.position == (3.0, 4.0, 0.5)


@pytest.mark.parametrize("alt", ["500 m AGL", "0.5 km above origin"])
def test_the_origin_altitude_is_amsl_only(alt: str) -> None:
    problems = errors_of(
        geo_mission(origin=f"origin: {{lat: 48.0814, lon: 11.2831, alt: {alt}}}\n")
    )
    assert [p.path for p in problems] == [("origin", "alt")]
    assert "the origin's altitude is above mean sea level (AMSL)" in problems[0].message


def test_the_origin_altitude_may_say_amsl() -> None:
    spec = load_mission_text(
        geo_mission(origin="origin: {lat: 48.0814, lon: 11.2831, alt: 1945.5 ft AMSL}\n")
    ).spec
    assert spec.origin is not None and spec.origin.alt == pytest.approx(0.59299, abs=1e-5)
    assert amsl_km("593 m MSL") == pytest.approx(0.593)


# --- restricted zones ---------------------------------------------------------------------


def test_an_unqualified_zone_ceiling_warns_and_the_zone_does_not_shrink() -> None:
    mission = load_mission_text(geo_mission(extra=zone_section("ceiling: 3.5 km")))
    zone = mission.configs["airspaces"].zones[0].prism
    assert zone.ceiling == pytest.approx(3.5)  # not 3.5 − 0.593: the higher reading
    (warn,) = [w for w in mission.warnings if w.path[:2] == ("airspaces", "zones")]
    assert warn.path == ("airspaces", "zones", 0, "prism", "ceiling")
    assert "read as 3500 m above the origin (4093 m AMSL)" in warn.message
    assert "write '4093 m AMSL' or '3500 m above origin'" in warn.message


def test_an_unqualified_zone_floor_is_read_at_the_lower_reading_and_warns() -> None:
    mission = load_mission_text(geo_mission(extra=zone_section("floor: 1 km, ceiling: 5 km AGL")))
    zone = mission.configs["airspaces"].zones[0].prism
    assert (zone.floor, zone.ceiling) == pytest.approx((1.0 - 0.593, 5.0))
    (warn,) = [w for w in mission.warnings if w.path[:2] == ("airspaces", "zones")]
    assert (
        warn.path[-1] == "floor" and "read as 407 m above the origin (1000 m AMSL)" in warn.message
    )


def test_a_zone_floor_at_the_ground_needs_no_reference() -> None:
    mission = load_mission_text(geo_mission(extra=zone_section("floor: 0, ceiling: 4 km AGL")))
    assert not [w for w in mission.warnings if w.path[:2] == ("airspaces", "zones")]


@pytest.mark.parametrize(
    ("limits", "floor", "ceiling"),
    [
        ("floor: 793 m AMSL, ceiling: 3593 m AMSL", 0.2, 3.0),
        ("floor: 200 m AGL, ceiling: 3 km AGL", 0.2, 3.0),
        ("floor: 0.2 km above origin, ceiling: 3 km above origin", 0.2, 3.0),
    ],
)
def test_explicit_zone_limits_are_read_as_written_without_a_warning(
    limits: str, floor: float, ceiling: float
) -> None:
    mission = load_mission_text(geo_mission(extra=zone_section(limits)))
    zone = mission.configs["airspaces"].zones[0].prism
    assert (zone.floor, zone.ceiling) == pytest.approx((floor, ceiling))
    assert not [w for w in mission.warnings if w.path[:2] == ("airspaces", "zones")]


def local_mission(extra: str) -> str:
    return (
        "name: loc\ntime: {steps: 8, dt: 6 min, fine_steps: 0}\n"
        "area: {min: [-30, -30, 0], max: [30, 30, 14]}\n"
        "uavs:\n  - {id: U1, type: heron-tp, start: [0, 0, 0]}\n" + extra
    )


def test_without_an_origin_zone_limits_are_the_local_z_and_amsl_is_refused() -> None:
    mission = load_mission_text(local_mission(zone_section("floor: 0.5, ceiling: 3 km")))
    zone = mission.configs["airspaces"].zones[0].prism
    assert (zone.floor, zone.ceiling) == (0.5, 3.0) and not mission.warnings
    (problem,) = errors_of(local_mission(zone_section("ceiling: 3000 m AMSL")))
    assert problem.path[:3] == ("airspaces", "zones", 0)
    assert "ceiling: 3000 m AMSL: AMSL needs the mission's top-level `origin" in problem.message


def test_the_embedded_mission_reloads_zone_limits_unchanged_and_silently() -> None:
    mission = load_mission_text(geo_mission(extra=zone_section("floor: 1 km, ceiling: 3.5 km")))
    data = json.loads(json.dumps(mission.normalised()))
    written = data["airspaces"]["zones"][0]["prism"]
    assert written["ceiling"] == "3.5 km above origin"  # says what it is measured from
    again = load_mission_data(data)
    before = mission.configs["airspaces"].zones[0].prism
    after = again.configs["airspaces"].zones[0].prism
    assert (after.floor, after.ceiling) == (before.floor, before.ceiling)
    assert not [w for w in again.warnings if w.path[:2] == ("airspaces", "zones")]


def test_emmen_survey_keeps_its_zone_and_its_area() -> None:
    mission = load_mission(MISSIONS / "emmen-survey.yaml")
    zone = mission.configs["airspaces"].zones[0].prism
    assert zone.floor <= 0.0 and zone.ceiling >= 3.5  # at least as large as before
    assert mission.spec.area.max[2] == pytest.approx(14.0)  # 14 km above the runway
    assert not mission.warnings


# --- out-of-area errors -------------------------------------------------------------------


def test_an_out_of_area_error_speaks_lat_lon_and_names_the_area_line() -> None:
    text = geo_mission().replace(
        "area: {south: 47.9, west: 11.0, north: 48.3, east: 11.6, ceiling: 14 km AGL}",
        "area: {south: 47.1, west: 10.8, north: 47.9, east: 11.9, ceiling: 14 km AGL}",
    )
    (problem,) = errors_of(text)
    assert problem.path == ("uavs", 0, "start")
    assert problem.message.startswith("start 48.0814 N, 11.2831 E, 593 m AMSL lies outside")
    assert "47.09" in problem.message and "N, 10.7" in problem.message and " E, " in problem.message
    assert "593–14593 m AMSL (area: line 4)" in problem.message


def test_an_out_of_area_error_of_a_local_mission_keeps_km() -> None:
    (problem,) = errors_of(local_mission("waypoints:\n  - {id: W, position: [40, 0, 0]}\n"))
    assert problem.message == (
        "position [40, 0, 0] lies outside the area [-30, -30, 0]–[30, 30, 14] (area: line 3)"
    )


def test_the_area_description_reads_back_its_corners() -> None:
    frame = LocalFrame(48.0814, 11.2831, 0.593)
    assert frame.describe_point((0.0, 0.0, 0.0)) == "48.0814 N, 11.2831 E, 593 m AMSL"
    lo = frame.to_local(47.5, 11.0)
    hi = frame.to_local(48.5, 11.5)
    text = frame.describe_box((lo[0], lo[1], 0.0), (hi[0], hi[1], 1.0))
    assert text.startswith("47.") and " N, 10." in text and text.endswith(" E, 593–1593 m AMSL")
    south = LocalFrame(-33.95, 151.18, 0.006).describe_point((0.0, 0.0, 0.1))
    assert south == "33.9500 S, 151.1800 E, 106 m AMSL"
