"""Exported legs keep clear of restricted airspace (:mod:`uavdsl.exports.clearance`).

An autopilot flies straight from item to item; the model's trajectory bends at the fine steps.
Where the straight coarse leg would cut (or come within a turn radius of) an exclusion zone, or
a loiter would circle into one, the export writes the fine points the model planned instead.
"""

from __future__ import annotations

from uavdsl.exports.clearance import Obstacle, circle_clear, leg_clear, obstacles, refine
from uavdsl.mission.shapes import prism_halfspaces
from uavdsl.mission.zones import MapZone

#: A square 1 km wide around (2, 0), from the ground to 5 km.
SQUARE = [(1.5, -0.5), (2.5, -0.5), (2.5, 0.5), (1.5, 0.5)]


def _zone(**properties: object) -> MapZone:
    return MapZone("R", "airspace", SQUARE, 0.0, 5.0, exclusion=True, properties=dict(properties))


def _obstacle(**properties: object) -> Obstacle:
    (o,) = obstacles([_zone(**properties)])
    return o


def test_only_exclusion_zones_are_obstacles() -> None:
    wind = MapZone("W", "wind", SQUARE, 0.0, 5.0)
    assert obstacles([wind]) == []
    (o,) = obstacles([wind, _zone()])
    assert o.id == "R" and o.halfspaces == prism_halfspaces(SQUARE, 0.0, 5.0)


def test_a_leg_through_a_zone_is_not_clear() -> None:
    o = [_obstacle()]
    assert not leg_clear(o, (0, 0, 1), 0.0, (4, 0, 1), 0.1, 0.0)
    assert leg_clear(o, (0, 1, 1), 0.0, (4, 1, 1), 0.1, 0.4)  # 0.5 km north of it
    assert not leg_clear(o, (0, 1, 1), 0.0, (4, 1, 1), 0.1, 0.6)  # within the turn radius
    assert leg_clear(o, (0, 0, 6), 0.0, (4, 0, 6), 0.1, 0.5)  # 1 km above its ceiling


def test_a_zone_counts_while_it_exists_and_where_it_has_moved() -> None:
    leg = ((0.0, 0.0, 1.0), 1.0, (4.0, 0.0, 1.0), 1.1)
    assert leg_clear([_obstacle(active_h=[2.0, 3.0])], *leg, 0.0)
    assert not leg_clear([_obstacle(active_h=[1.05, 3.0])], *leg, 0.0)
    # moving north at 10 km/h it is 10 km away by the hour the leg is flown ...
    assert leg_clear([_obstacle(velocity_kmh=[0.0, 10.0, 0.0])], *leg, 0.0)
    # ... and a leg 10 km north at that hour runs through it
    north = ((0.0, 10.0, 1.0), 1.0, (4.0, 10.0, 1.0), 1.1)
    assert not leg_clear([_obstacle(velocity_kmh=[0.0, 10.0, 0.0])], *north, 0.0)


def test_a_loiter_circle_keeps_out() -> None:
    o = [_obstacle()]
    assert circle_clear(o, (2.0, 1.0, 1.0), 0.0, 0.1, 0.4)  # 0.5 km north, radius 0.4
    assert not circle_clear(o, (2.0, 1.0, 1.0), 0.0, 0.1, 0.6)
    moving = [_obstacle(velocity_kmh=[0.0, 2.0, 0.0])]  # 0.2 km closer by the loiter's end
    assert not circle_clear(moving, (2.0, 1.0, 1.0), 0.0, 0.1, 0.4)


# A dogleg round the square: coarse points 0, 4, 8; fine points 1–3 bend north of the square.
PATH = [(0, 0), (1, 1.5), (2, 2), (3, 1.5), (4, 0), (5, 0), (6, 0), (7, 0), (8, 0)]


def _refine(obs: list[Obstacle], pad: float = 0.0, wait_blocked: bool = False) -> list[int]:
    return refine(
        [4, 8],
        0,
        lambda i: (float(PATH[i][0]), float(PATH[i][1]), 1.0),
        lambda i: i / 60.0,
        lambda a, b: wait_blocked,
        lambda a, b: pad,
        obs,
    )


def test_a_leg_that_cuts_a_zone_is_written_as_its_fine_points() -> None:
    assert _refine([]) == [4, 8]
    assert _refine([_obstacle()]) == [1, 2, 3, 4, 8]
    assert _refine([_obstacle(active_h=[5.0, 6.0])]) == [4, 8]  # not there yet


def test_a_leg_near_a_zone_or_a_wait_into_one_is_refined() -> None:
    far = [Obstacle("F", prism_halfspaces([(2, 3), (3, 3), (3, 4), (2, 4)], 0, 5), (0, 0, 0), None)]
    assert _refine(far, pad=0.5) == [4, 8]
    assert _refine(far, pad=3.5) == [1, 2, 3, 4, 5, 6, 7, 8]
    assert _refine(far, wait_blocked=True) == [1, 2, 3, 4, 5, 6, 7, 8]
