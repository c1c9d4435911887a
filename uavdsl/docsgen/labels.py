"""Equation labels as the plugins write them in their members' ``equations`` strings.

A label is the paper's number in parentheses: ``(2.8)``, ``(2.8'')``, ``(2.20iv)``, ``(3')``.
Strings may list several (``"(2.8), (2.29)"``), give ranges (``"(2.27)–(2.29)"``) or use
typographic primes (``(2.8′′)``); :func:`equation_labels` turns them into plain labels.
"""

from __future__ import annotations

import re

_LABEL = re.compile(r"\(\s*(\d+)(?:\.(\d+))?((?:i|ii|iii|iv|v|vi|vii|viii|ix|x)?)('*)\s*\)")
_RANGE_SEPARATORS = {"–", "-", "—", "--", "to"}
_ROMAN = ("i", "ii", "iii", "iv", "v", "vi", "vii", "viii", "ix", "x")


def _normalise_primes(text: str) -> str:
    return text.replace("″", "''").replace("′", "'").replace("’", "'")


def equation_labels(text: str) -> list[str]:
    """The equation labels in a member's ``equations`` string, ranges expanded.

    ``"(2.8), (2.29)"`` → ``["(2.8)", "(2.29)"]``; ``"(2.20i)–(2.20iv)"`` → the four labels;
    ``"(2.27)–(2.29)"`` → ``(2.27), (2.28), (2.29)``; ``"(2.5)/(2.5')"`` → both.
    """
    text = _normalise_primes(text)
    matches = list(_LABEL.finditer(text))
    out: list[str] = []
    for i, m in enumerate(matches):
        between = text[matches[i - 1].end() : m.start()].strip() if i else ""
        if i and between in _RANGE_SEPARATORS:
            out.extend(_expand_range(matches[i - 1], m)[1:])
        else:
            out.append(_label(m))
    return list(dict.fromkeys(out))


def is_label(text: str) -> bool:
    """Whether ``text`` is exactly one label in its plain form (``"(2.8'')"``, not ``"2.8"``
    or ``"(2.8′′)"``)."""
    m = _LABEL.fullmatch(text)
    return m is not None and _label(m) == text


def _label(m: re.Match[str]) -> str:
    major, minor, roman, primes = m.groups()
    return f"({major}{'.' + minor if minor else ''}{roman}{primes})"


def _expand_range(a: re.Match[str], b: re.Match[str]) -> list[str]:
    """Labels from ``a`` to ``b`` inclusive; just both ends when the range is not regular."""
    a_major, a_minor, a_roman, a_primes = a.groups()
    b_major, b_minor, b_roman, b_primes = b.groups()
    prefix = f"{a_major}." if a_minor else ""
    if a_major == b_major and a_primes == b_primes and a_roman and b_roman and a_minor == b_minor:
        lo, hi = _ROMAN.index(a_roman), _ROMAN.index(b_roman)
        if lo <= hi:
            return [f"({prefix}{a_minor}{r}{a_primes})" for r in _ROMAN[lo : hi + 1]]
    if not a_roman and not b_roman and a_primes == b_primes:
        if a_minor and b_minor and a_major == b_major and int(a_minor) <= int(b_minor):
            return [f"({a_major}.{n}{a_primes})" for n in range(int(a_minor), int(b_minor) + 1)]
        if not a_minor and not b_minor and int(a_major) <= int(b_major):
            return [f"({n}{a_primes})" for n in range(int(a_major), int(b_major) + 1)]
    return [_label(a), _label(b)]
