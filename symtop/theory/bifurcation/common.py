"""Shared objects of the bifurcation diagrams: symbols, the paper's printed branch equations (used
only to *name* factors), normalised factors over Q, Jacobians, the circle of a reversor slice.

Conventions: see :mod:`symtop.theory.bifurcation`.
"""

from __future__ import annotations

import sympy as sp

from symtop.algebra.rings import PHASE

M1, M2, M3, g1, g2, g3 = sp.symbols(PHASE)
h, c, k2, k, t, f, s, u, v = sp.symbols("h c k2 k t f s u v")
lam = sp.Symbol("lam")
X6 = (M1, M2, M3, g1, g2, g3)
Q = sp.Rational

# --- the paper's printed branch equations (transcriptions, used only to *name* factors) -----------
PARABOLA = (h - c**2) ** 2 - k2  # classes II and III, "(h − c²)² = k²"
IV_K2 = 1 + t * c + t**4 / 4  # g2p4f*
IV_H = t**2 / 2 - c / t
GC_II = (Q(3, 2) * t**2 + 1, t**3)  # (h, f)
GC_III = (Q(3, 2) * t**2 - 1, t**3)


def prim(p: sp.Expr, gens) -> sp.Poly:
    """Primitive, sign-normalised polynomial (the unit-free form used to compare factors)."""
    P = sp.Poly(p, *gens, domain="QQ")
    if P.is_zero:
        return P
    _, P = P.clear_denoms(convert=True)
    P = P.primitive()[1]
    if P.LC() < 0:
        P = -P
    return P.set_domain("QQ")


def irreducible_factors(p: sp.Expr, gens) -> list[sp.Poly]:
    """Distinct non-constant irreducible factors over Q, normalised (multiplicities dropped)."""
    _, fl = sp.factor_list(sp.expand(p), *gens)
    out = []
    for fac, _m in fl:
        P = prim(fac, gens)
        if P.total_degree() > 0 and P not in out:
            out.append(P)
    return out


def jacobian(funcs, xs) -> sp.Matrix:
    return sp.Matrix([[sp.diff(F, x_) for F in funcs] for x_ in xs])


def slice_phi(funcs, zero: dict, keep: tuple) -> tuple[sp.Expr, list]:
    """Φ = det of the rows ``keep`` of the 6×4 Jacobian on the slice ``zero``; returns Φ and the
    other rows (each must vanish identically on the slice for Φ = 0 to be the rank drop)."""
    J = jacobian(funcs, X6).subs(zero)
    idx = [X6.index(x_) for x_ in keep]
    others = [J.row(i) for i in range(6) if i not in idx]
    return sp.expand(J.extract(idx, list(range(4))).det(method="berkowitz")), others


a_, b_, p_ = sp.symbols("a b p")  # a² + b² = 1 on the circle of the slice; p: see below


def _red_b(p: sp.Expr) -> sp.Expr:
    P = sp.Poly(sp.expand(p), b_)
    return sp.expand(sum(co * (1 - a_**2) ** (d // 2) * b_ ** (d % 2) for (d,), co in P.terms()))


def mod_circle(e: sp.Expr) -> sp.Expr:
    """e (a rational function) with b² replaced by 1 − a² (a, b: the circle of the slice).
    Used for zero tests of numerators and for values (the denominator is kept)."""
    n, d = sp.fraction(sp.together(e))
    return _red_b(n) / _red_b(d)


# --- algebra behind the diagram's sign certificates (builders: symtop.algebra.certificates) ---


def even_in(e, var: sp.Symbol, new: sp.Symbol) -> sp.Expr | None:
    """e (rational in ``var``) as a rational function of new = var², or None if e is not even."""
    n_, d_ = sp.fraction(sp.cancel(sp.together(e)))
    out = []
    for q in (n_, d_):
        P = sp.Poly(sp.expand(q), var)
        if any(m[0] % 2 for m in P.monoms()):
            return None
        out.append(sum(cf * new ** (m[0] // 2) for m, cf in zip(P.monoms(), P.coeffs())))
    return out[0] / out[1]


def square_times(e, gens=None):
    """e = u·g²/D with g² the even-multiplicity part of the numerator: returns (u, g, D) and the
    polynomial numer(e) − u·g² (zero by construction; stored in an identity certificate)."""
    n_, d_ = sp.fraction(sp.cancel(sp.together(e)))
    lc, facs = sp.factor_list(sp.expand(n_), *(gens or ()))
    g_, u_ = sp.Integer(1), lc
    for q, m in facs:
        g_ *= q ** (m // 2)
        u_ *= q ** (m % 2)
    return u_, g_, d_, sp.expand(n_ - u_ * g_**2)


__all__ = [
    "GC_II",
    "GC_III",
    "IV_H",
    "IV_K2",
    "M1",
    "M2",
    "M3",
    "PARABOLA",
    "X6",
    "Q",
    "a_",
    "b_",
    "c",
    "even_in",
    "f",
    "g1",
    "g2",
    "g3",
    "h",
    "irreducible_factors",
    "jacobian",
    "k",
    "k2",
    "lam",
    "mod_circle",
    "p_",
    "prim",
    "s",
    "slice_phi",
    "square_times",
    "t",
    "u",
    "v",
]
