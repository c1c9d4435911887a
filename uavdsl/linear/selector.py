"""Choosing one of K alternatives with binaries: one-hot (K binaries) or logarithmic (⌈log₂K⌉).

A disjunction "row e holds for the chosen e" is written ``row_e ≥ … − M·off_e`` where ``off_e``
is 0 exactly when alternative ``e`` is chosen and at least 1 otherwise:

* one-hot: binaries ``h_e`` with ``Σ h_e = 1`` (or ``= b``), ``off_e = 1 − h_e``;
* logarithmic: binaries ``z_l``, alternative ``e`` has the reflected Gray code ``γ(e)``, and
  ``off_e = Σ_l (z_l if γ_l(e) = 0 else 1 − z_l)`` — the Hamming distance of ``z`` to ``γ(e)``.
  Neighbouring alternatives (adjacent polygon edges) differ in one bit, so a fractional ``z`` in
  the LP relaxation stays between neighbours. Codes beyond ``K`` are cut off by no-good rows.
"""

from __future__ import annotations

import math
from typing import Any


def bits(k: int) -> int:
    """Binaries of the logarithmic encoding of ``k`` alternatives."""
    return max(1, math.ceil(math.log2(k)))


def gray_code(e: int, width: int) -> tuple[int, ...]:
    """Reflected binary Gray code of ``e`` as ``width`` bits (least significant first)."""
    g = e ^ (e >> 1)
    return tuple((g >> i) & 1 for i in range(width))


def hamming_expr(z: list[Any], code: tuple[int, ...]) -> Any:
    """``Σ_l |z_l − code_l|`` for binaries ``z``: 0 exactly at ``code``."""
    return sum(z[i] if bit == 0 else 1 - z[i] for i, bit in enumerate(code))


def unused_codes(k: int) -> list[tuple[int, ...]]:
    """Codes of the ``2^bits(k)`` that no alternative uses (to be excluded)."""
    width = bits(k)
    used = {gray_code(e, width) for e in range(k)}
    return [
        code
        for code in (tuple((n >> i) & 1 for i in range(width)) for n in range(2**width))
        if code not in used
    ]
