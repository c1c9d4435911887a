"""The two-level time grid of Sect. 2 / eq. (1)."""

import pytest

from uavdsl.timegrid import TimeGrid


def test_sets_match_table_1() -> None:
    g = TimeGrid(steps=3, dt=0.1, fine_steps=2)
    assert g.per_coarse == 3
    assert g.n_fine == 9
    assert g.T == (0, 3, 6, 9)
    assert g.T_minus == (0, 3, 6)
    assert g.T_f == tuple(range(10))
    assert g.T_f_minus == tuple(range(9))
    assert g.K == (0, 1, 2, 3)
    assert g.dt_fine == pytest.approx(0.1 / 3)
    assert g.horizon == pytest.approx(0.3)


def test_floor_ceil_mu_eq_1_and_sect_2_5() -> None:
    g = TimeGrid(steps=3, dt=0.1, fine_steps=2)
    assert [g.floor(t) for t in g.T_f] == [0, 0, 0, 3, 3, 3, 6, 6, 6, 9]
    assert [g.ceil(t) for t in range(6)] == [3, 3, 3, 6, 6, 6]
    assert [g.mu(t) for t in range(4)] == pytest.approx([0, 1 / 3, 2 / 3, 0])
    assert [g.coarse(t) for t in g.T_f] == [0, 0, 0, 1, 1, 1, 2, 2, 2, 3]
    assert [t for t in g.T_f if g.is_last_fine_of_coarse(t)] == [2, 5, 8]
    assert list(g.fine_in(1)) == [3, 4, 5]
    assert list(g.fine_in(3)) == [9]  # the last coarse step has no fine steps after it


def test_no_fine_steps_is_the_single_level_grid() -> None:
    g = TimeGrid(steps=4, dt=0.25, fine_steps=0)
    assert g.T == g.T_f == (0, 1, 2, 3, 4)
    assert all(g.floor(t) == t for t in g.T_f)
    assert all(g.mu(t) == 0 for t in g.T_f)
    assert all(g.is_last_fine_of_coarse(t) for t in g.T_f_minus)


def test_window_selects_coarse_steps() -> None:
    g = TimeGrid(steps=10, dt=0.1, fine_steps=1)
    assert g.coarse_in_window(0.2, 0.5) == [2, 3, 4, 5]
    assert g.coarse_in_window(0.25, 0.28) == []


@pytest.mark.parametrize(("steps", "dt", "nf"), [(0, 0.1, 0), (1, 0.0, 0), (1, 0.1, -1)])
def test_invalid_grids_are_rejected(steps: int, dt: float, nf: int) -> None:
    with pytest.raises(ValueError):
        TimeGrid(steps, dt, nf)
