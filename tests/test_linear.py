"""Polygonal / polyhedral norm linearisations and their documented error bounds."""

import math
import random

import pytest

from uavdsl.linear import (
    NormPolytope,
    boundary_radius,
    box_max_dot,
    box_min_dot,
    directions_for,
    inscribed_factor,
    polygon_for_loss,
)


@pytest.mark.parametrize("k", [3, 4, 8, 12, 16, 32])
def test_polygon_factor_is_cos_pi_over_k(k: int) -> None:
    assert NormPolytope.polygon(k).inner_factor == pytest.approx(math.cos(math.pi / k))


@pytest.mark.parametrize("k", [4, 8, 12, 16])
def test_inscribed_polygon_never_admits_more_than_the_bound(k: int) -> None:
    """Any x with d_k·x ≤ c·R for all k has true norm ≤ R; anything with norm ≤ c·R is admitted."""
    p = NormPolytope.polygon(k)
    rng = random.Random(k)
    for _ in range(2000):
        ang = rng.uniform(0, 2 * math.pi)
        r = rng.uniform(0, 1.2)
        x = (r * math.cos(ang), r * math.sin(ang))
        admitted = all(p.dot(e, *x) <= p.factor * 1.0 + 1e-12 for e in range(p.size))
        if admitted:
            assert math.hypot(*x) <= 1.0 + 1e-9
        if r <= p.factor:
            assert admitted
    # the polygon's vertices reach the circle exactly: the bound is tight
    vertex = (math.cos(math.pi / k) ** -1 * p.factor, 0.0)
    rot = math.pi / k
    v = (vertex[0] * math.cos(rot), vertex[0] * math.sin(rot))
    assert math.hypot(*v) == pytest.approx(1.0)


@pytest.mark.parametrize("k", [4, 8, 12])
def test_polyhedron_error_bound_holds(k: int) -> None:
    p = NormPolytope.polyhedron(k)
    assert 0.6 < p.inner_factor < 1
    rng = random.Random(k)
    worst_inside = 0.0
    for _ in range(5000):
        v = [rng.gauss(0, 1) for _ in range(3)]
        n = math.sqrt(sum(c * c for c in v))
        x = [c / n for c in v]
        gauge = p.approx_norm(*x)  # scale at which x reaches the boundary
        # true norm on the boundary lies in [c, 1]
        assert p.factor - 1e-9 <= 1.0 / gauge <= 1.0 + 1e-9
        worst_inside = max(worst_inside, 1.0 / gauge)
    assert worst_inside == pytest.approx(1.0, abs=0.02)
    assert p.relative_error == pytest.approx(1 - p.inner_factor)


def test_inscribed_factor_of_the_cube_directions() -> None:
    axes = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    assert inscribed_factor(axes) == pytest.approx(1 / math.sqrt(3))


def test_circumscribed_polygon_keeps_the_whole_disc() -> None:
    p = NormPolytope.polygon(8, inscribed=False)
    assert p.factor == 1.0
    for e in range(p.size):
        assert p.dot(e, 1.0, 0.0) <= 1.0 + 1e-12


def test_ge_big_m_makes_the_row_vacuous() -> None:
    p = NormPolytope.polygon(8)
    m = p.ge_big_m(r_max=232.0, x_max=232.0)
    for e in range(p.size):
        # worst case: speed bound 232 and x pointing opposite to d_e
        assert (
            p.dot(e, -232 * p.directions[e][0], -232 * p.directions[e][1])
            >= p.factor * 232 - m - 1e-9
        )


def test_box_dot_bounds() -> None:
    assert box_min_dot((1, -2), (0, 0), (1, 1)) == -2
    assert box_max_dot((1, -2), (0, 0), (1, 1)) == 1


@pytest.mark.parametrize(
    "k",
    [
        8,
        10,
        12,
        16,
        pytest.param(20, marks=pytest.mark.slow),
        pytest.param(24, marks=pytest.mark.slow),
    ],
)
def test_tabulated_sphere_factors_are_the_exact_ones(k: int) -> None:
    """The table behind ``sphere_directions: auto`` equals the exact vertex enumeration."""
    from uavdsl.linear.norms import SPHERE_FACTORS, sphere_directions

    assert SPHERE_FACTORS[k] == pytest.approx(inscribed_factor(sphere_directions(k)), abs=1e-12)
    assert NormPolytope.polyhedron(k).inner_factor == SPHERE_FACTORS[k]


def test_boundary_radius_keeps_the_interval_and_says_when_it_cannot() -> None:
    c = math.cos(math.pi / 8)
    assert boundary_radius(130, 130, 232, c) == pytest.approx(130 / c)  # outward: never stalls
    assert boundary_radius(232, 130, 232, c) == 232  # the fastest stays at v̄
    assert boundary_radius(180, 130, 232, c) == 180  # in between: θ itself
    with pytest.raises(ValueError):
        boundary_radius(200, 200, 210, c)  # 200/c = 216.5 > 210
    assert directions_for(200, 210) == 11
    assert 200 / math.cos(math.pi / 11) <= 210 < 200 / math.cos(math.pi / 10)


def test_polygon_for_loss_gives_the_fewest_multiple_of_eight() -> None:
    k = polygon_for_loss(185.0, 0.25)
    assert k % 8 == 0 and 185 * (1 - math.cos(math.pi / k)) <= 0.25
    assert 185 * (1 - math.cos(math.pi / (k - 8))) > 0.25
