"""Writing the generated Markdown: table-cell text, code spans, anchors, the Jinja environment
(``uavdsl/templates/*.md.j2``) and the final tidy-up that makes every page deterministic."""

from __future__ import annotations

import re

import jinja2

_CODE = re.compile(r"(`+)(.+?)\1")
_ROLE = re.compile(r":[a-z]+:`([^`]+)`")


def md(text: object) -> str:
    """Inline Markdown safe inside a table cell: one line, ``|`` escaped, RST roles as code."""
    s = " ".join(str(text).split())
    s = _ROLE.sub(lambda m: f"`{m.group(1).lstrip('~')}`", s)
    out: list[str] = []
    pos = 0
    for m in _CODE.finditer(s):
        out.append(_escape_plain(s[pos : m.start()]))
        out.append(m.group(0).replace("|", "\\|"))
        pos = m.end()
    out.append(_escape_plain(s[pos:]))
    return "".join(out)


def _escape_plain(s: str) -> str:
    return s.replace("\\", "\\\\").replace("|", "\\|").replace("*", "\\*").replace("<", "&lt;")


def code(text: object) -> str:
    """``text`` as an inline code span (safe in a table cell)."""
    s = str(text).replace("|", "\\|")
    fence = "``" if "`" in s else "`"
    pad = " " if fence == "``" else ""
    return f"{fence}{pad}{s}{pad}{fence}"


def slug(text: str) -> str:
    """An anchor-safe form of ``text``: lower case, runs of other characters as ``-``."""
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")


def environment() -> jinja2.Environment:
    """The templates' environment, with the filters ``md`` and ``code``."""
    env = jinja2.Environment(
        loader=jinja2.PackageLoader("uavdsl", "templates"),
        autoescape=False,  # Markdown, escaped by the `md` filter where needed
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        undefined=jinja2.StrictUndefined,
    )
    env.filters["md"] = md
    env.filters["code"] = code
    return env


def tidy(text: str) -> str:
    """No trailing spaces, at most one blank line in a row, exactly one final newline."""
    lines = [line.rstrip() for line in text.splitlines()]
    out: list[str] = []
    for line in lines:
        if line or (out and out[-1]):
            out.append(line)
    return "\n".join(out).strip("\n") + "\n"
