"""The catalogue of the paper's Sect. 2: every numbered equation, in the paper's order.

The catalogue is data, ``paper-equations.yaml`` beside this module (a subsection title table
and one entry per equation); it is read and validated once, when this module is imported, into
:data:`SECT2_EQUATIONS` and :data:`SECTION_TITLES`. A malformed file is a :class:`ValueError`
naming the entry, so a typo never reaches the generated page silently.
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib.resources import files
from typing import Any

import yaml

from uavdsl.docsgen.labels import is_label

DATA_FILE = "paper-equations.yaml"


@dataclass(frozen=True)
class PaperEquation:
    """A numbered equation of the paper's Sect. 2."""

    label: str
    """As printed, with parentheses: ``(2.15')``."""
    section: str
    """Subsection: ``2`` (model (2)), ``2.1`` … ``2.5``."""
    description: str
    supersedes: tuple[str, ...] = ()
    """Equations of the paper that this one replaces."""
    derivation: bool = False
    """Only part of a proof: defines no constraint and no parameter."""


_FIELDS = {"label", "section", "description", "supersedes", "derivation"}
_REQUIRED = ("label", "section", "description")


def parse_catalogue(
    data: Any, source: str = DATA_FILE
) -> tuple[dict[str, str], tuple[PaperEquation, ...]]:
    """Section titles and equations from the catalogue's plain data; :class:`ValueError` when
    it is malformed (unknown or missing fields, a label that is not one plain label, a
    duplicate, an unknown section, ``supersedes`` naming no earlier equation)."""

    def fail(where: str, why: str) -> ValueError:
        return ValueError(f"{source}: {where}: {why}")

    if not isinstance(data, dict) or set(data) != {"sections", "equations"}:
        raise fail("top level", "must be a mapping with exactly `sections` and `equations`")
    sections = data["sections"]
    if not isinstance(sections, dict) or not sections:
        raise fail("sections", "must be a non-empty mapping of number → title")
    for number, title in sections.items():
        if not isinstance(number, str) or not isinstance(title, str) or not title.strip():
            raise fail(f"sections[{number!r}]", "number and title must be non-empty strings")
    entries = data["equations"]
    if not isinstance(entries, list) or not entries:
        raise fail("equations", "must be a non-empty list")

    out: list[PaperEquation] = []
    seen: set[str] = set()
    for i, entry in enumerate(entries):
        where = f"equations[{i}]"
        if not isinstance(entry, dict):
            raise fail(where, "must be a mapping")
        if isinstance(entry.get("label"), str):
            where += f" {entry['label']}"
        unknown = sorted(set(entry) - _FIELDS, key=str)
        if unknown:
            raise fail(where, f"unknown field(s) {', '.join(map(str, unknown))}")
        missing = [f for f in _REQUIRED if f not in entry]
        if missing:
            raise fail(where, f"missing field(s) {', '.join(missing)}")
        label, section, description = (entry[f] for f in _REQUIRED)
        if not isinstance(label, str) or not is_label(label):
            raise fail(where, f"label {label!r} is not one plain equation label such as (2.8')")
        if label in seen:
            raise fail(where, "label listed twice")
        if section not in sections:
            raise fail(where, f"section {section!r} is not one of {', '.join(sections)}")
        if not isinstance(description, str) or not description.strip() or "\n" in description:
            raise fail(where, "description must be one non-empty line")
        supersedes = entry.get("supersedes", [])
        if not isinstance(supersedes, list) or not all(isinstance(s, str) for s in supersedes):
            raise fail(where, "supersedes must be a list of labels")
        later = [s for s in supersedes if s not in seen]
        if later:
            raise fail(where, f"supersedes {', '.join(later)}, not an earlier equation")
        derivation = entry.get("derivation", False)
        if not isinstance(derivation, bool):
            raise fail(where, "derivation must be true or false")
        seen.add(label)
        out.append(PaperEquation(label, section, description, tuple(supersedes), derivation))
    return dict(sections), tuple(out)


def _load() -> tuple[dict[str, str], tuple[PaperEquation, ...]]:
    text = (files("uavdsl.docsgen") / DATA_FILE).read_text(encoding="utf-8")
    return parse_catalogue(yaml.safe_load(text))


SECTION_TITLES: dict[str, str]
"""Subsection number → title (``"2.4"`` → ``"restricted airspaces"``)."""
SECT2_EQUATIONS: tuple[PaperEquation, ...]
"""Every numbered equation of Sect. 2, in the paper's order."""
SECTION_TITLES, SECT2_EQUATIONS = _load()
