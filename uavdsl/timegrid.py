"""The paper's two-level time grid (Sect. 2, eq. (1), Table 1).

Fine steps ``t`` run over ``T_f = {0, 1, ..., (n_f+1)T}``; decisions (binaries) live on the
coarse steps ``T = {0, n_f+1, ..., (n_f+1)T}``. Inside the model we index coarse quantities by
the *coarse index* ``k = t / (n_f+1)`` in ``0..T`` so that Pyomo names read ``b[UAV-1,3]``;
:meth:`TimeGrid.fine_of` converts back to the paper's fine index.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property


@dataclass(frozen=True)
class TimeGrid:
    """Coarse steps ``T`` of length ``dt`` hours, each split into ``n_f + 1`` fine steps."""

    steps: int
    dt: float
    fine_steps: int

    def __post_init__(self) -> None:
        if self.steps < 1:
            raise ValueError("the grid needs at least one coarse step (T >= 1)")
        if self.fine_steps < 0:
            raise ValueError("n_f must be >= 0")
        if not self.dt > 0:
            raise ValueError("dt must be > 0")

    @property
    def per_coarse(self) -> int:
        """``n_f + 1``: fine steps per coarse step."""
        return self.fine_steps + 1

    @property
    def n_fine(self) -> int:
        """``(n_f+1)T``: index of the last fine step."""
        return self.per_coarse * self.steps

    @property
    def dt_fine(self) -> float:
        """``Δt_f = Δt / (n_f+1)`` in hours."""
        return self.dt / self.per_coarse

    @property
    def horizon(self) -> float:
        """``Δt·T`` in hours."""
        return self.dt * self.steps

    # --- the paper's sets -------------------------------------------------------------------
    @cached_property
    def T(self) -> tuple[int, ...]:
        """Coarse steps as fine indices ``{0, n_f+1, ..., (n_f+1)T}``."""
        return tuple(range(0, self.n_fine + 1, self.per_coarse))

    @cached_property
    def T_minus(self) -> tuple[int, ...]:
        """``T^- = T \\ {(n_f+1)T}``."""
        return self.T[:-1]

    @cached_property
    def T_f(self) -> tuple[int, ...]:
        """All fine steps ``{0, ..., (n_f+1)T}``."""
        return tuple(range(self.n_fine + 1))

    @cached_property
    def T_f_minus(self) -> tuple[int, ...]:
        """``T_f^- = T_f \\ {(n_f+1)T}``: fine steps that have a successor."""
        return self.T_f[:-1]

    @cached_property
    def K(self) -> tuple[int, ...]:
        """Coarse indices ``0..T`` (the model's index of everything that lives on ``T``)."""
        return tuple(range(self.steps + 1))

    # --- maps between the levels ------------------------------------------------------------
    def floor(self, t: int) -> int:
        """``⟦t⟧`` of eq. (1) as a fine index: the coarse step at or before ``t``."""
        return (t // self.per_coarse) * self.per_coarse

    def ceil(self, t: int) -> int:
        """``⌈t⌉ = ⟦t⟧ + n_f + 1`` as a fine index (Sect. 2.5): the next coarse step."""
        return self.floor(t) + self.per_coarse

    def coarse(self, t: int) -> int:
        """Coarse index ``k`` of ``⟦t⟧``."""
        return t // self.per_coarse

    def fine_of(self, k: int) -> int:
        """Fine index of coarse index ``k``."""
        return k * self.per_coarse

    def mu(self, t: int) -> float:
        """``μ(t) = (t mod (n_f+1)) / (n_f+1)``: blend weight of the next coarse step."""
        return (t % self.per_coarse) / self.per_coarse

    def is_last_fine_of_coarse(self, t: int) -> bool:
        """True for the fine step just before a coarse step (where take-off rolls happen)."""
        return (t + 1) % self.per_coarse == 0

    def fine_in(self, k: int) -> range:
        """Fine steps ``t`` with ``⟦t⟧`` = coarse ``k`` (just ``{N}`` for the last one)."""
        start = self.fine_of(k)
        return range(start, min(start + self.per_coarse, self.n_fine + 1))

    def time(self, t: int) -> float:
        """Time in hours of fine step ``t``."""
        return t * self.dt_fine

    def coarse_time(self, k: int) -> float:
        """Time in hours of coarse index ``k``."""
        return k * self.dt

    def coarse_in_window(self, start: float, end: float, tol: float = 1e-9) -> list[int]:
        """Coarse indices ``k`` whose time lies in ``[start, end]`` hours (the set ``T_w``)."""
        return [k for k in self.K if start - tol <= k * self.dt <= end + tol]
