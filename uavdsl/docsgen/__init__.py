"""Generated documentation pages: ``docs/equations.md`` and ``docs/mission-reference.md``.

Both pages come from metadata only, so they cannot drift from the code:

* ``equations.md`` (:mod:`uavdsl.docsgen.equations`) maps the paper's equations to plugins,
  constraint families and the Pyomo components they build, read off a build of a small sample
  mission; the paper's Sect. 2 is the catalogue :mod:`uavdsl.docsgen.paper` (data:
  ``paper-equations.yaml``), equation labels are parsed by :mod:`uavdsl.docsgen.labels`;
* ``mission-reference.md`` (:mod:`uavdsl.docsgen.reference`) renders
  :func:`uavdsl.schema.mission_schema` as tables.

Markdown helpers and the template environment are :mod:`uavdsl.docsgen.markdown`. Output is
deterministic (no dates, timings or set iteration), so ``uavdsl docs --check`` and the tests
can compare the checked-in pages with :func:`render_pages`.
"""

from __future__ import annotations

from uavdsl.contract.registry import Registry, discover
from uavdsl.docsgen.equations import (
    NON_PLUGIN_IMPLEMENTATIONS,
    SAMPLE_MISSION,
    ComponentInfo,
    EquationRow,
    MemberRow,
    MemberTable,
    VariableRow,
    equation_rows,
    equations_page,
    member_rows,
)
from uavdsl.docsgen.labels import equation_labels
from uavdsl.docsgen.markdown import code, environment, md, tidy
from uavdsl.docsgen.paper import SECT2_EQUATIONS, SECTION_TITLES, PaperEquation
from uavdsl.docsgen.reference import (
    FieldRow,
    Section,
    TypeTable,
    reference_page,
    reference_sections,
)

__all__ = [
    "NON_PLUGIN_IMPLEMENTATIONS",
    "SAMPLE_MISSION",
    "SECT2_EQUATIONS",
    "SECTION_TITLES",
    "ComponentInfo",
    "EquationRow",
    "FieldRow",
    "MemberRow",
    "MemberTable",
    "PaperEquation",
    "Section",
    "TypeTable",
    "VariableRow",
    "code",
    "environment",
    "equation_labels",
    "equation_rows",
    "md",
    "member_rows",
    "reference_sections",
    "render_pages",
]


def render_pages(registry: Registry | None = None) -> dict[str, str]:
    """Page file name (relative to ``docs/``) → Markdown text."""
    registry = registry or discover()
    env = environment()
    pages = {
        "equations.md": equations_page(registry, env),
        "mission-reference.md": reference_page(registry, env),
    }
    return {name: tidy(text) for name, text in pages.items()}
