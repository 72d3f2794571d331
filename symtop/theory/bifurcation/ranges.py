"""Special values, the physical part of class IV and the energy intervals of the Kovalevskaya
diagram (Sections 2.2, 2.3).

Conventions: see :mod:`symtop.theory.bifurcation`.
"""

from __future__ import annotations

import sympy as sp

from symtop.theory.bifurcation.common import IV_H, IV_K2, c, h, irreducible_factors, k2, prim, t

# --- special values, ranges, energy intervals ------------------------------------------------------


def iv_implicit() -> sp.Poly:
    """The implicit equation of the printed g2p4f* curve: Res_t(t h − t³/2 + c, k2 − 1 − tc − t⁴/4)."""
    r = sp.resultant(sp.expand(t * h - t**3 / 2 + c), sp.expand(k2 - IV_K2), t)
    return prim(r, (h, c, k2))


def iv_physical(tv, cv) -> bool:
    """Is the class-IV point with parameter t realised by a real critical state (route-2 families)?

    On S'' (M2 = M3 = γ3 = 0, M1 = t): γ1 = c/t, needs |c| ≤ |t|.  On S (γ3 = −M1M3, M1 = t,
    γ2 = 0): γ1 is a root of q(a) = a² + t²a − (1 + ct) in [−1, 1]; q(±1) and the vertex
    a = −t²/2 (q = −k²) decide it exactly.
    """
    tv, cv = sp.nsimplify(tv), sp.nsimplify(cv)
    if tv == 0:
        return False
    if abs(cv) <= abs(tv):
        return True
    q = lambda x_: x_**2 + tv**2 * x_ - (1 + cv * tv)
    if q(-1) * q(1) <= 0:
        return True
    vert = -(tv**2) / 2
    return bool(-1 <= vert <= 1 and q(vert) <= 0 and (q(-1) >= 0 or q(1) >= 0))


def special_energies(cval) -> list[tuple]:
    """The energies where the line h = const meets a special point of the physical diagram
    (exact numbers, each with what it is): branch ends, the vertex, the III–IV tangency, the
    crossings of IV with the parabola and with k² = 0, the cusp of IV, IV self-crossings.
    For c = 0 the class-IV locus is the line k² = 1 (h ≥ −1) and the curve h² = k² − 1 (h ≥ 0)."""
    cv = sp.nsimplify(cval)
    out = []
    if cv == 0:
        # parabola h² = k² (II: −1 ≤ h ≤ 0, III: h ≥ 0), k² = 1 (h ≥ −1), h² = k² − 1 (h ≥ 0), k² = 0 (h ≥ 0)
        out.append((sp.Integer(-1), "II lower end (γ1 = 1) = start of k² = 1"))
        out.append((sp.Integer(0), "vertex h = c² = 0; k² = 1 meets h² = k² − 1"))
        for hv in sp.solve([h**2 - k2, k2 - 1], [h, k2], dict=True):
            out.append((hv[h], "k² = 1 crosses the parabola"))
        for hv in sp.solve([h**2 - k2 + 1, k2], [h, k2], dict=True):
            if hv[h].is_real:
                out.append((hv[h], "h² = k² − 1 meets k² = 0"))
        for hv in sp.solve([h**2 - k2 + 1, h**2 - k2], [h, k2], dict=True):
            out.append((hv[h], "h² = k² − 1 meets the parabola"))
    else:
        kmax = 1 / (2 * cv**2)
        out.append((cv**2 / 2 - 1, "II lower end = IV end (t = c)"))
        out.append((cv**2, "vertex h = c²"))
        out.append((cv**2 + kmax, "III upper end = III–IV tangency (t = −1/c)"))
        # IV crosses the parabola at k = c²/2 − 1 (h = c²/2 + 1): physical if on II/III's range
        kk = cv**2 / 2 - 1
        if -kmax <= kk <= cv**2 / 2 + 1:
            for tv in sp.Poly(t * (cv**2 / 2 + 1) - t**3 / 2 + cv, t).ground_roots():
                if (
                    tv.is_real
                    and iv_physical(tv, cv)
                    and sp.expand(1 + tv * cv + tv**4 / 4 - kk**2) == 0
                ):
                    out.append((cv**2 / 2 + 1, "IV crosses the parabola"))
                    break
        # cusp: t³ = −c; physical iff k² ≥ 0 there
        tc = -sp.root(cv, 3) if cv > 0 else sp.root(-cv, 3)
        if 1 + cv * tc + tc**4 / 4 >= 0 and iv_physical(tc, cv):
            out.append((sp.nsimplify(tc**2 / 2 - cv / tc), "cusp of IV (t³ = −c)"))
        # IV ∩ {k² = 0}: real t with 1 + ct + t⁴/4 = 0, physical
        for tv in sp.real_roots(sp.Poly(4 + 4 * cv * t + t**4, t)):
            if iv_physical(tv, cv):
                out.append((tv**2 / 2 - cv / tv, "IV meets the Delone line k² = 0"))
        # IV self-crossings: t1 ≠ t2 with equal (h, k²)
        t1, t2 = sp.symbols("t1 t2")
        e1 = sp.cancel((IV_H.subs(t, t1) - IV_H.subs(t, t2)) * t1 * t2 / (t1 - t2)).subs(c, cv)
        e2 = sp.cancel((IV_K2.subs(t, t1) - IV_K2.subs(t, t2)) / (t1 - t2)).subs(c, cv)
        r = sp.resultant(sp.numer(sp.together(e1)), sp.numer(sp.together(e2)), t2)
        for tv in sp.real_roots(sp.Poly(r, t1)) if sp.Poly(r, t1).degree() > 0 else []:
            on_diag = _zero_at(e1.subs({t1: t, t2: t}), tv) and _zero_at(
                e2.subs({t1: t, t2: t}), tv
            )
            if not on_diag and iv_physical(tv, cv):  # t2 ≠ t1: a genuine double point of the curve
                out.append((IV_H.subs({t: tv, c: cv}), "IV self-crossing"))
    return out


def _zero_at(e: sp.Expr, root) -> bool:
    """Does the rational function e(t) vanish at the real algebraic number ``root``?  Exact: the
    numerator's remainder modulo the minimal polynomial of the root."""
    num = sp.expand(sp.numer(sp.together(e)))
    return sp.rem(num, sp.minimal_polynomial(root, t), t) == 0


def _equal_algebraic(v, u) -> bool:
    """Exact equality of two algebraic numbers: the minimal polynomial of v − u is X."""
    X = sp.Symbol("X")
    return sp.minimal_polynomial(v - u, X) == X


def count_intervals(cval) -> tuple[int, list]:
    """The number of energy intervals above the minimum energy separated by the special energies
    (distinct values: equal iff the minimal polynomial of the difference is X)."""
    pts = special_energies(cval)
    vals: list = []
    for v, w in pts:
        if not any(_equal_algebraic(v, u) for u, _ in vals):
            vals.append((v, w))
    vals.sort(key=lambda p: sp.N(p[0], 30))
    return len(vals), [(str(v), w) for v, w in vals]


# --- real-point statements about the class-IV parameter t (decided for every c) ----------------

IV_DISC = t**4 + 4 * c * t + 4  # = 4k²(t): the discriminant of q(a) = a² + t²a − (1 + ct)
IV_POLYS = (t, t - c, t + c, t**2 - 2, IV_DISC)


def iv_physical_signs(sg) -> bool:
    """Is the class-IV parameter t realised by a real state of the route-2 families, from the exact
    signs ``sg(p)`` of the polynomials :data:`IV_POLYS` at (c, t)?

    S'' (M2 = M3 = γ3 = 0, M1 = t): γ1 = c/t, real iff t² ≥ c².  S (γ3 = −M1M3, M1 = t, γ2 = 0):
    γ1 is a root of q(a) = a² + t²a − (1 + ct) in [−1, 1]; for a monic quadratic this holds iff
    q(−1)q(1) ≤ 0, or q(±1) > 0 with the vertex −t²/2 in [−1, 1] (t² ≤ 2) and discriminant
    t⁴ + 4ct + 4 ≥ 0.  Here q(1) = t(t − c), q(−1) = −t(t + c).
    """
    st, sm, sp_, s2, sd = (sg(p) for p in IV_POLYS)
    if st == 0:
        return False
    if sm * sp_ >= 0:  # t² − c² = (t − c)(t + c) ≥ 0
        return True
    q1, qm = st * sm, -st * sp_
    if q1 * qm <= 0:
        return True
    return q1 > 0 and qm > 0 and s2 <= 0 and sd >= 0


def holds_at(b, sg) -> bool:
    """Truth of a SymPy boolean combination of (in)equalities between polynomials, from the exact
    sign ``sg(lhs − rhs)`` of each; no floating point."""
    if b is sp.true or b is True:
        return True
    if b is sp.false or b is False:
        return False
    if isinstance(b, sp.And):
        return all(holds_at(a, sg) for a in b.args)
    if isinstance(b, sp.Or):
        return any(holds_at(a, sg) for a in b.args)
    if isinstance(b, sp.Not):
        return not holds_at(b.args[0], sg)
    ops = {
        sp.StrictLessThan: lambda z: z < 0,
        sp.LessThan: lambda z: z <= 0,
        sp.StrictGreaterThan: lambda z: z > 0,
        sp.GreaterThan: lambda z: z >= 0,
        sp.Eq: lambda z: z == 0,
        sp.Ne: lambda z: z != 0,
    }
    for cls, op in ops.items():
        if isinstance(b, cls):
            return op(sg(sp.expand(b.lhs - b.rhs)))
    raise TypeError(f"not a polynomial condition: {b}")


def condition_polys(b) -> list[sp.Expr]:
    """The polynomials lhs − rhs of every (in)equality in a boolean condition."""
    return [sp.expand(r.lhs - r.rhs) for r in b.atoms(sp.core.relational.Relational)]


def projection_energies(cval) -> dict:
    """The energies where the horizontal line h = const meets the diagram non-generically, from
    the projection onto h of the branch polynomials at c = cval (discriminants in k², pairwise
    resultants, leading coefficients of the irreducible factors of IV(h, c, k²), of the parabola
    and of k²): its irreducible factors, their real roots (exact), a Sturm certificate of each
    count, and which listed special energies they are.  A root that is not a special energy is an
    event of an unrealised part of the complexified curves (e.g. for c = 2 the cusp, where k² < 0,
    and IV ∩ {k² = 0} at t ∈ (−c, −√2)); the projection alone does not decide those."""
    from symtop.theory.bifurcation import cad

    cv = sp.nsimplify(cval)
    polys = [q.as_expr() for q in irreducible_factors(iv_implicit().as_expr().subs(c, cv), (h, k2))]
    polys += [sp.expand((h - cv**2) ** 2 - k2), k2]
    proj = cad.projection(polys, h, k2)
    specials = [v for v, _w in special_energies(cv)]
    roots, certs, missing = [], [], []
    for P in proj:
        B_ = cad.cauchy_bound(P)
        n, cer = cad.sturm_count(P, -B_, B_)
        certs.append(cer)
        rs = list(dict.fromkeys(sp.real_roots(P)))
        if len(rs) != n:
            raise ArithmeticError("Sturm count and root isolation disagree")
        for r in rs:
            roots.append(r)
            if not any(cad.sign_of(r - v) == 0 for v in specials):
                missing.append(r)
    unmatched = [v for v in specials if not any(cad.sign_of(r - v) == 0 for r in roots)]
    return {
        "factors": [P.as_expr() for P in proj],
        "roots": roots,
        "certificates": certs,
        "not_special": missing,
        "not_projected": unmatched,
    }


__all__ = [
    "IV_DISC",
    "IV_POLYS",
    "condition_polys",
    "count_intervals",
    "holds_at",
    "iv_implicit",
    "iv_physical",
    "iv_physical_signs",
    "projection_energies",
    "special_energies",
]
