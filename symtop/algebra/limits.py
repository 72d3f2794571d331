"""Bounded work for the formula parser (split out of :mod:`symtop.algebra.parse`).

:class:`Limits` is what one formula may cost; :class:`Size` (with :class:`Poly`) is the
estimate of an expanded form's size the parser keeps for every sub-formula before forming a
sum, product, quotient or power: terms of numerator and denominator, total degree, variables,
and a bound on the bit length of every coefficient.  The estimates are upper bounds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

__all__ = ["LIMITS", "RING_LIMITS", "Limits", "Poly", "Size"]


@dataclass(frozen=True)
class Limits:
    """What one formula may cost.  Past any of these the parser refuses (FormulaError)."""

    max_length: int = 20_000  # characters of text
    max_terms: int = 50_000  # terms of the expanded numerator or denominator of any part
    max_bits: int = 4_096  # bits of any coefficient (numerator and denominator)
    max_degree: int = 100_000  # total degree of any part
    max_exponent: int = 1_000  # |exponent| of a power, and its denominator


LIMITS = Limits()
"""The limits of typed formulas and of :func:`read_formula`."""
RING_LIMITS = Limits(max_length=50_000_000, max_bits=200_000, max_exponent=10_000)
"""The limits of :func:`parse_in_ring` (certificates: long, already expanded polynomials; the
term limit is raised to the length of the text, so a long expanded sum is always accepted)."""

MAX_LENGTH = LIMITS.max_length
MAX_EXPONENT = LIMITS.max_exponent


# --- sizes ---------------------------------------------------------------------------------------


def _bits(n: int) -> int:
    return abs(n).bit_length()


def _log2(n: int | Fraction) -> float:
    n = abs(n)
    if n == 0:
        return 0.0
    if isinstance(n, Fraction):
        return _log2(n.numerator) - _log2(n.denominator)
    b = n.bit_length()
    return b - 1 + math.log2(n / (1 << (b - 1))) if b < 1000 else float(b)


@dataclass(frozen=True)
class Poly:
    """A bound on an expanded polynomial: at most ``terms`` terms of total degree ≤ ``deg``,
    coefficients ``c / den`` with ``den`` dividing ``den`` and the ``c`` of absolute sum
    ≤ 2**``height``."""

    terms: int = 1
    deg: int = 0
    height: float = 0.0
    den: int = 1

    def bits(self) -> int:
        return math.ceil(self.height) + _bits(self.den)


ONE = Poly()


def _p_mul(a: Poly, b: Poly) -> Poly:
    return Poly(a.terms * b.terms, a.deg + b.deg, a.height + b.height, a.den * b.den)


def _p_add(a: Poly, b: Poly) -> Poly:
    den = a.den if a.den % b.den == 0 else b.den if b.den % a.den == 0 else math.lcm(a.den, b.den)
    ha, hb = a.height + _log2(den // a.den), b.height + _log2(den // b.den)
    hi, lo = max(ha, hb), min(ha, hb)
    return Poly(a.terms + b.terms, max(a.deg, b.deg), hi + math.log2(1 + 2.0 ** (lo - hi)), den)


@dataclass(frozen=True)
class Size:
    """An upper bound on the expanded form of a (sub)formula, numerator over denominator.

    ``value`` is the exact value of a rational constant, ``magnitude`` a bound on |value| of
    any constant (None when the part has variables), ``dkey`` identifies the denominator so
    that a sum over one denominator does not multiply it."""

    num: Poly = ONE
    den: Poly = ONE
    names: frozenset = frozenset()
    value: Fraction | None = None
    magnitude: float | None = None
    dkey: object = ""


def _const(q: Fraction) -> Size:
    return Size(
        num=Poly(1, 0, _log2(q.numerator), q.denominator),
        value=q,
        magnitude=float(abs(q)) if _bits(q.numerator) < 1000 else math.inf,
    )
