"""Bench specs: which missions meet which solver settings (``uavdsl bench SPEC``).

A spec is a YAML file; each mission entry is a file (relative to the spec) or a product of the
Sect. 4.1.1 family's parameters; each setting overrides what a run asks of the model and the
solver. Every mission meets every setting: one run each, the job of the batch runner.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from pydantic import Field, ValidationError, model_validator

from uavdsl.bench.family import Family
from uavdsl.mission.base import Seconds, Section
from uavdsl.mission.model import Identifier
from uavdsl.mission.problems import MissionError, Problem

FamilyModel = Literal["extended", "basic"]
EXTENDED: FamilyModel = "extended"


class FamilyEntry(Section):
    """A product of Sect. 4.1.1 instances (every combination of the lists)."""

    seeds: list[int] = Field(min_length=1)
    """Instance seeds (``uavdsl generate --seed``)."""
    fine_steps: list[int] = Field(default_factory=lambda: [1], min_length=1)
    """``n_f`` values, 0–9 in the paper."""
    uavs: list[int] = Field(default_factory=lambda: [1], min_length=1)
    """Fleet sizes."""
    steps: list[int] = Field(default_factory=lambda: [40], min_length=1)
    """Horizons ``T``."""
    waypoints: int = Field(default=15, ge=0, le=200)
    """Waypoints per instance."""
    airspaces: int = Field(default=2, ge=0, le=10)
    """Restricted airspaces per instance."""
    types: list[str] = Field(default_factory=lambda: ["heron-tp"], min_length=1)
    """UAV types, cycled over the fleet."""
    models: list[FamilyModel] = Field(default_factory=lambda: [EXTENDED], min_length=1)
    """``extended`` (the paper's Sect. 4 model and objective (3')) and/or ``basic`` ((2), (3))."""

    @model_validator(mode="after")
    def _ranges(self) -> FamilyEntry:
        for name, values, lo, hi in (
            ("seeds", self.seeds, 0, 2**31 - 1),
            ("fine_steps", self.fine_steps, 0, 50),
            ("uavs", self.uavs, 1, 64),
            ("steps", self.steps, 8, 2000),
        ):
            bad = [v for v in values if not lo <= v <= hi]
            if bad:
                raise ValueError(f"{name} must lie in [{lo}, {hi}], got {bad[0]}")
        return self

    def instances(self) -> list[Family]:
        return [
            Family(s, f, u, t, self.waypoints, self.airspaces, tuple(self.types), model)
            for model, s, f, u, t in itertools.product(
                self.models, self.seeds, self.fine_steps, self.uavs, self.steps
            )
        ]


class MissionEntry(Section):
    """One mission: a ``file`` or a ``family``."""

    file: str | None = None
    """Mission file, relative to the spec."""
    family: FamilyEntry | None = None
    """Generated instances of the Sect. 4.1.1 family."""

    @model_validator(mode="after")
    def _one(self) -> MissionEntry:
        if (self.file is None) == (self.family is None):
            raise ValueError("give exactly one of `file` and `family`")
        return self


class Setting(Section):
    """How one run solves: overrides of the mission's formulation and ``solver`` section."""

    name: Identifier
    """Column ``setting`` of the results."""
    formulation: Literal["strong", "paper"] | None = None
    """The mission's ``formulation`` (``paper``: the baseline, no start unless ``start``)."""
    start: Literal["routes", "grounded", "none"] | None = None
    """Starting solution (default: the mission's, ``none`` under ``paper``)."""
    time_limit: Seconds | None = Field(default=None, gt=0)
    """Seconds per run (default: the spec's)."""
    gap: float | None = Field(default=None, ge=0)
    """Relative gap (default: the spec's)."""
    seed: int | None = Field(default=None, ge=0, le=2**31 - 1)
    """HiGHS random seed."""
    threads: int | None = Field(default=None, ge=1)
    """HiGHS threads per run (default: the spec's)."""
    method: Literal["auto", "direct", "lexicographic"] | None = None
    """Solve method (``solver.method``): score first, or one direct search on (3)."""
    race: int | None = Field(default=None, ge=1, le=64)
    """Racers per run (``solver.race``): each takes a core, so run fewer runs at once."""
    score_bound: bool | None = None
    """``solver.score_bound``: the route master's score bound (default: the mission's)."""
    symmetry: bool | None = None
    """``solver.symmetry``: ordering rows for identical UAVs (default: the mission's)."""
    options: dict[str, bool | int | float | str] = Field(default_factory=dict)
    """Raw HiGHS options."""


class BenchSpec(Section):
    """A benchmark: missions × settings, each run one solve of one mission."""

    name: Identifier
    """Name of the benchmark (figure titles)."""
    description: str | None = None
    """Free text."""
    time_limit: Seconds = Field(default=300.0, gt=0)
    """Default seconds per run."""
    gap: float = Field(default=1.0e-4, ge=0)
    """Default relative gap."""
    threads: int = Field(default=1, ge=1)
    """Default HiGHS threads per run; runs × threads should not exceed the cores."""
    missions: list[MissionEntry] = Field(min_length=1)
    """The missions."""
    settings: list[Setting] = Field(default_factory=lambda: [Setting(name="default")])
    """The settings every mission is run with."""


@dataclass(frozen=True)
class MissionRef:
    """A mission a run loads: a file, or a family instance generated in the worker."""

    name: str
    path: str | None = None
    family: Family | None = None


def load_spec(path: str | Path) -> tuple[BenchSpec, list[MissionRef]]:
    """Read and validate a spec; its missions resolved (files relative to the spec, each
    checked to exist). Raises :class:`MissionError` with file, line and YAML path."""
    from uavdsl.mission.source import read_document
    from uavdsl.mission.validation_errors import pydantic_problems

    doc = read_document(path)
    if doc.problems:
        raise MissionError(doc.file, [doc.source.place(p) for p in doc.problems])
    try:
        spec = BenchSpec.model_validate(doc.data)
    except ValidationError as exc:
        found = pydantic_problems(exc, doc.data, BenchSpec)
        raise MissionError(doc.file, [doc.source.place(p) for p in found]) from None
    base = Path(path).resolve().parent
    refs: list[MissionRef] = []
    problems: list[Problem] = []
    seen: set[str] = set()
    for i, s in enumerate(spec.settings):
        if s.name in seen:
            problems.append(Problem(("settings", i, "name"), f"setting {s.name!r} appears twice"))
        seen.add(s.name)
    seen.clear()
    for i, entry in enumerate(spec.missions):
        if entry.file is not None:
            file = (base / entry.file).resolve()
            if not file.is_file():
                problems.append(Problem(("missions", i, "file"), f"no such file: {file}"))
                continue
            entry_refs = [MissionRef(file.stem, path=str(file))]
        elif entry.family is not None:
            entry_refs = [MissionRef(f.name, family=f) for f in entry.family.instances()]
        for ref in entry_refs:
            if ref.name in seen:
                problems.append(Problem(("missions", i), f"mission {ref.name!r} appears twice"))
                break
            seen.add(ref.name)
        refs += entry_refs
    if problems:
        raise MissionError(doc.file, [doc.source.place(p) for p in problems])
    return spec, refs
