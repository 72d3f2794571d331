"""Sparse polynomial rings over Q in which all heavy algebra is done.

The phase variables are always the first six generators, in the order
``M1, M2, M3, g1, g2, g3`` (``g`` stands for the Poisson vector γ).  Parameters
(``x``, ``h``, ``c``, ``k2``, inertia, …) follow.  Expression trees
(``sympy.Expr``) are used only at the edges: transcription and display.
"""

from __future__ import annotations

import keyword
from functools import cache

import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.rings import PolyElement, PolyRing
from sympy.printing.str import StrPrinter

PHASE = ("M1", "M2", "M3", "g1", "g2", "g3")
M1, M2, M3, g1, g2, g3 = sp.symbols(PHASE)
M = (M1, M2, M3)
gamma = (g1, g2, g3)


@cache
def _ring(names: tuple[str, ...]) -> PolyRing:
    return PolyRing(names, QQ, "lex")


@cache
def _field(names: tuple[str, ...]):
    from sympy.polys.fields import FracField

    return FracField(names, QQ, "lex")


def field_of(names):
    """Q(names), the fraction field (cached)."""
    return _field(tuple(str(n) for n in names))


def phase_ring(*params: str) -> PolyRing:
    """Q[M1, M2, M3, g1, g2, g3, *params] (cached: the same names give the same ring)."""
    dup = set(params) & set(PHASE)
    if dup:
        raise ValueError(f"parameter names clash with phase variables: {sorted(dup)}")
    return _ring(PHASE + tuple(params))


def ring_of(names) -> PolyRing:
    """Q[names] for arbitrary generator names (cached)."""
    return _ring(tuple(str(n) for n in names))


def free_names(*exprs: sp.Expr) -> list[str]:
    """Sorted names of the free symbols of the expressions, phase variables excluded."""
    names: set[str] = set()
    for e in exprs:
        names |= {s.name for s in sp.sympify(e).free_symbols}
    return sorted(names - set(PHASE))


def ring_for(*exprs: sp.Expr, params: tuple[str, ...] = ()) -> PolyRing:
    """The phase ring extended by every parameter the expressions use."""
    extra = tuple(sorted(set(free_names(*exprs)) | set(params)))
    return phase_ring(*extra)


def to_poly(expr, R: PolyRing) -> PolyElement:
    """Convert a polynomial ``sympy.Expr`` (already built, never a string) into ``R``.

    Raises ``ValueError`` with the offending symbol or sub-expression when the
    expression is not a polynomial over Q in the generators of ``R``.
    """
    if isinstance(expr, PolyElement):
        if expr.ring == R:
            return expr
        expr = expr.as_expr()
    expr = sp.sympify(expr)
    unknown = {s.name for s in expr.free_symbols} - {str(g) for g in R.symbols}
    if unknown:
        raise ValueError(
            f"unknown symbol(s) {sorted(unknown)}; ring has {[str(s) for s in R.symbols]}"
        )
    try:
        return R.from_expr(expr)
    except Exception as exc:  # sympy raises several types for non-polynomials
        raise ValueError(
            f"not a polynomial over Q in {[str(s) for s in R.symbols]}: {expr}"
        ) from exc


def to_expr(p: PolyElement) -> sp.Expr:
    return p.as_expr()


def _safe_name(name: str) -> bool:
    return name.isidentifier() and not keyword.iskeyword(name) and name not in vars(sp)


class _SafeStr(StrPrinter):
    """``sstr`` that prints a symbol whose name is also a SymPy name (gamma, beta, E, I, …)
    as ``Symbol('gamma')``, so ``sympy.parse_expr`` reads the string back as written."""

    def _print_Symbol(self, expr):
        return expr.name if _safe_name(expr.name) else f"Symbol('{expr.name}')"


def expr_str(e) -> str:
    """A string that ``sympy.parse_expr`` and symtop's restricted parser both read back."""
    return _SafeStr({"order": "none"}).doprint(e)


def poly_str(p) -> str:
    """A string that ``sympy.parse_expr`` (and symtop's safe parser) reads back.

    Ring elements are printed term by term (fast, no expression tree)."""
    if isinstance(p, PolyElement):
        return _ring_str(p)
    return expr_str(p)


def _ring_str(p: PolyElement) -> str:
    if p == 0:
        return "0"
    names = [n if _safe_name(n) else f"Symbol('{n}')" for n in map(str, p.ring.symbols)]
    out = []
    for mon, c in p.terms():
        factors = [n if e == 1 else f"{n}**{e}" for n, e in zip(names, mon) if e]
        num, den = int(c.numerator), int(c.denominator)
        sign = "-" if num < 0 else "+"
        num = abs(num)
        coeff = f"{num}/{den}" if den != 1 else str(num)
        if factors:
            body = "*".join(factors) if (num, den) == (1, 1) else coeff + "*" + "*".join(factors)
        else:
            body = coeff
        out.append((sign, body))
    s = ("-" if out[0][0] == "-" else "") + out[0][1]
    return s + "".join(f" {sg} {b}" for sg, b in out[1:])
