"""Route 1 (multiple roots of the separating polynomials) and route 2 (rank drop of the momentum
map on the reversor slices) of the bifurcation diagrams (Figures k1, gb1; Sections 2.2, 3.2).

Conventions: see :mod:`symtop.theory.bifurcation`.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from functools import cache

import sympy as sp

from symtop.bodies.tops import goryachev_chaplygin, kovalevskaya
from symtop.theory.bifurcation.common import (
    GC_II,
    GC_III,
    IV_H,
    IV_K2,
    M1,
    M2,
    M3,
    PARABOLA,
    X6,
    Q,
    a_,
    b_,
    c,
    f,
    g1,
    g2,
    g3,
    h,
    irreducible_factors,
    jacobian,
    k,
    k2,
    mod_circle,
    p_,
    prim,
    s,
    slice_phi,
    t,
    u,
    v,
)

# --- Route 1: the discriminant locus ---------------------------------------------------------------


@dataclass(frozen=True)
class Locus:
    """A union of branches: class name -> normalised irreducible polynomial (in ``gens``)."""

    gens: tuple
    branches: dict
    extra: tuple = ()  # factors no class accounts for (a disagreement if non-empty)
    seconds: float = 0.0
    detail: dict = field(default_factory=dict)

    def polys(self) -> list[sp.Poly]:
        return list(self.branches.values()) + list(self.extra)


def multiple_root_factors(P: sp.Expr, var: sp.Symbol, gens) -> tuple[list[sp.Poly], dict]:
    """Factors over Q of the multiple-root locus of P(var): discriminants of P's irreducible
    factors in ``var`` and their pairwise resultants (the discriminant of a product)."""
    _, fl = sp.factor_list(sp.expand(P), var, *gens)
    parts = [sp.Poly(fa, var) for fa, _ in fl if sp.Poly(fa, var).degree() > 0]
    detail = {"factors in s": [str(p.as_expr()) for p in parts]}
    loci: list[sp.Poly] = []
    for _fa, m in fl:
        if m > 1 and sp.Poly(_fa, var).degree() > 0:  # a square factor: everything is critical
            loci.append(prim(sp.Integer(0), gens))
    for i, A in enumerate(parts):
        if A.degree() > 1:
            for q in irreducible_factors(sp.discriminant(A.as_expr(), var), gens):
                if q not in loci:
                    loci.append(q)
        for B in parts[i + 1 :]:
            for q in irreducible_factors(sp.resultant(A.as_expr(), B.as_expr(), var), gens):
                if q not in loci:
                    loci.append(q)
    return loci, detail


def name_kovalevskaya(q: sp.Poly) -> str | None:
    """Appelrot class of a factor in (h, c, k2), by the *printed* branch equations:
    I: k² = 0; II ∪ III: (h − c²)² = k²; IV: contains the curve g2p4f*."""
    gens = (h, c, k2)
    if q == prim(k2, gens):
        return "I"
    if q == prim(PARABOLA, gens):
        return "II+III"
    on_iv = sp.together(q.as_expr().subs({h: IV_H, k2: IV_K2}, simultaneous=True))
    if sp.expand(sp.numer(on_iv)) == 0:
        return "IV"
    return None


def kovalevskaya_route1(P: sp.Expr | None = None) -> Locus:
    """The multiple-root locus of the proven quintic P(s) (``separation.kovalevskaya_P``)."""
    t0 = time.perf_counter()
    if P is None:
        from symtop.theory.kovalevskaya_variables import kovalevskaya_P

        P = kovalevskaya_P(h, c, k2)
    gens = (h, c, k2)
    loci, detail = multiple_root_factors(P, s, gens)
    br, extra = {}, []
    for q in loci:
        name = name_kovalevskaya(q)
        if name is None or name in br:
            extra.append(q)
        else:
            br[name] = q
    return Locus(gens, br, tuple(extra), time.perf_counter() - t0, detail)


def name_chaplygin(q: sp.Poly) -> str | None:
    """GC class of a factor in (h, f): I f = 0; II, III the printed parametrisations (x = 1)."""
    gens = (h, f)
    if q == prim(f, gens):
        return "I"
    for name, (hh, ff) in (("II", GC_II), ("III", GC_III)):
        if sp.expand(q.as_expr().subs({h: hh, f: ff}, simultaneous=True)) == 0:
            return name
    return None


def chaplygin_route1(P1: sp.Expr | None = None, P2: sp.Expr | None = None) -> Locus:
    """Multiple roots of the proven P1(u), P2(v) (``separation.chaplygin_P1/P2``, x = 1)."""
    t0 = time.perf_counter()
    if P1 is None or P2 is None:
        from symtop.theory.chaplygin_variables import chaplygin_P1, chaplygin_P2

        P1 = chaplygin_P1(u, h, f, 1)
        P2 = chaplygin_P2(v, h, f, 1)
    gens = (h, f)
    l1, d1 = multiple_root_factors(P1, u, gens)
    l2, d2 = multiple_root_factors(P2, v, gens)
    br, extra = {}, []
    for q in l1 + [q for q in l2 if q not in l1]:
        name = name_chaplygin(q)
        if name is None or name in br:
            if q not in extra and q not in br.values():
                extra.append(q)
        else:
            br[name] = q
    return Locus(
        gens,
        br,
        tuple(extra),
        time.perf_counter() - t0,
        {
            "P1": d1,
            "P2": d2,
            "P1 locus": [str(q.as_expr()) for q in l1],
            "P2 locus": [str(q.as_expr()) for q in l2],
        },
    )


# --- Route 2: rank drop of the Jacobian on the reversor slices ---------------------------------------


@dataclass(frozen=True)
class Component:
    """A factor of Φ on a slice, the parametrisation of its critical points, and its image."""

    slice: str
    equation: sp.Expr  # the factor of Φ (phase variables)
    parametrisation: dict  # phase variable -> expression in the parameters
    params: tuple
    on_component: bool  # the factor vanishes identically on the parametrisation (mod |γ| = 1)
    image: sp.Poly | None  # the implicit equation of the image, eliminated from the parametrisation
    image_dim: int  # exact rank of parameters -> integrals at a rational sample point
    what: str = ""


def _implicit(values: list, params: tuple, gens: tuple, extra: list = ()) -> list[sp.Poly]:
    """Eliminate the parameters from g_i = value_i (and extra = 0) by resultants (python-flint;
    the circle's b first): every point of the image is a zero of each returned factor's product."""
    import flint

    from symtop.algebra.flint import flint_to_expr, to_flint

    ren = {x_: sp.Symbol(str(x_) + "_p") for x_ in params if x_ in gens}
    values = [sp.sympify(V).subs(ren) for V in values]
    extra = [sp.sympify(e).subs(ren) for e in extra]
    params = tuple(ren.get(x_, x_) for x_ in params)
    order = [b_] + [x_ for x_ in params if x_ != b_] if b_ in params else list(params)
    names = tuple(str(x_) for x_ in order) + tuple(str(g) for g in gens)
    ctx = flint.fmpq_mpoly_ctx.get(names, "lex")
    eqs = [sp.numer(sp.together(V - g)) for V, g in zip(values, gens)] + list(extra)
    eqs = [to_flint(sp.expand(e), ctx) for e in eqs if sp.expand(e) != 0]
    for x_ in order:
        n = str(x_)
        i = names.index(n)
        with_x = [e for e in eqs if e.degrees()[i] > 0]
        rest = [e for e in eqs if e.degrees()[i] == 0]
        if not with_x:
            continue
        with_x.sort(key=lambda e: (e.degrees()[i], len(e)))
        piv = with_x[0]
        eqs = rest + [piv.resultant(e, n) for e in with_x[1:]]
        eqs = [e for e in eqs if e != 0]
    facs: list[sp.Poly] = []
    for e in eqs:
        _, fl = e.factor()
        for fa, _m in fl:
            P = prim(flint_to_expr(fa), gens)
            if P.total_degree() > 0 and P not in facs:
                facs.append(P)
    return facs


def _pick(facs, values, params, gens, samples):
    hits = set(range(len(facs)))
    for pt in samples:
        img = {g: sp.together(V.subs(pt)) for V, g in zip(values, gens)}
        hits &= {i for i, q in enumerate(facs) if sp.together(q.as_expr().subs(img)) == 0}
    return facs[hits.pop()] if len(hits) == 1 else None


def _dim(values, params, pt) -> int:
    return jacobian(values, list(params)).subs(pt).rank()


def _component(
    slice_name, comp, zero, par, params, values_full, gens, samples, what, implicit=True, extra=()
):
    pt = {**zero, **par}
    on = mod_circle(comp.subs(pt)) == 0
    vals = [mod_circle(V.subs(pt)) for V in values_full]
    if implicit:
        facs = _implicit(vals, params, gens, extra)
        image = _pick(facs, vals, params, gens, samples)
    else:
        image = None
    dim = max(_dim(vals, params, sm) for sm in samples)
    return Component(slice_name, comp, pt, params, on, image, dim, what)


@cache
def kovalevskaya_route2() -> dict:
    """Rank drop of Kovalevskaya's (H, F3, F1, F2) on the reversor slices S and S''.

    Φ is computed from the Jacobian and factored; every factor must be one of the five known
    components below, each with a covering parametrisation (no solution lost: see the notes),
    from which the image is eliminated by resultants.
    """
    t0 = time.perf_counter()
    top = kovalevskaya(1)
    H, F3 = top.H.as_expr(), top.integrals["F3"].as_expr()
    F1 = M1 * g1 + M2 * g2 + M3 * g3
    F2 = g1**2 + g2**2 + g3**2
    funcs = (H, F3, F1, F2)
    gens = (h, c, k2)
    out = {"slices": {}, "components": [], "unmatched": []}
    specs = {
        "S": ({M2: 0, g2: 0}, (M1, M3, g1, g3), {g1: a_, g3: b_}),
        "S''": ({M3: 0, g3: 0}, (M1, M2, g1, g2), {g1: a_, g2: b_}),
    }
    for name, (zero, keep, circ) in specs.items():
        phi, rows = slice_phi(funcs, zero, keep)
        zero_rows = all(all(sp.expand(e) == 0 for e in r) for r in rows)
        _, fl = sp.factor_list(phi)
        comps = [fa for fa, _m in fl if sp.Poly(fa, *keep).total_degree() > 0]
        out["slices"][name] = {"rows_vanish": zero_rows, "phi": phi, "components": comps}
        for comp in comps:
            cc = mod_circle(comp.subs(circ))
            if cc.is_number and cc != 0:
                continue  # |γ|² on the circle: a unit
            res = _kovalevskaya_component(name, comp, zero, circ, (H, F1, F3), gens)
            if res is None:
                out["unmatched"].append((name, comp))
            else:
                out["components"].append(res)
    out["seconds"] = time.perf_counter() - t0
    return out


_SMP = [
    {c: Q(3, 2), a_: Q(3, 5), b_: Q(4, 5), t: Q(5, 4)},
    {c: Q(-2, 3), a_: Q(-5, 13), b_: Q(12, 13), t: Q(-7, 3)},
    {c: Q(1, 3), a_: Q(8, 17), b_: Q(15, 17), t: Q(2, 5)},
]
_CIRCLE = a_**2 + b_**2 - 1
_DELONE_SAMPLES = [
    {M1: Q(1, 2), M3: Q(2, 3), b_: Q(3, 7)},
    {M1: Q(-1, 3), M3: Q(1, 5), b_: Q(1, 9)},
]
# the known components of Φ on each slice: (factor, parametrisation, parameters, samples, what,
# extra equations for the elimination)
_KNOWN = {
    "S": (
        (
            M1**2 + 2 * g1,  # 2k1 = 0 (then F3 = k1² = 0)
            {g1: -(M1**2) / 2, g3: b_},
            (M1, M3, b_),
            _DELONE_SAMPLES,
            "I: k1 = 0 on S, so F3 = k1² = 0 (Delone)",
            [M1**4 / 4 + b_**2 - 1],
        ),
        (
            M1 * M3 + g3,  # γ3 = −M1 M3 (Bobylev–Steklov), M1 = t
            {M1: t, M3: -b_ / t, g1: a_, g3: b_},
            (t, a_, b_),
            _SMP,
            "IV: γ3 = −M1M3, M1 = t (Bobylev–Steklov)",
            [_CIRCLE],
        ),
        (
            M3 * g1 - M1 * g3,  # (M1, M3) ∥ (γ1, γ3): M = c γ
            {M1: c * a_, M3: c * b_, g1: a_, g3: b_},
            (c, a_, b_),
            _SMP,
            "II+III: M = cγ in the (1,3)-plane",
            [_CIRCLE],
        ),
    ),
    "S''": (
        (
            M2,  # M2 = M3 = γ3 = 0, M1 = t
            {M1: t, M2: 0, g1: a_, g2: b_},
            (t, a_, b_),
            _SMP,
            "IV: M2 = 0 on S'' (M1 = t)",
            [_CIRCLE],
        ),
    ),
}


def _is_psi(e: sp.Expr) -> bool:
    """Ψ: with z = w(c + ip) (z = M1 + iM2, w = γ1 + iγ2, |w| = 1), Ψ ≡ cp − γ2 mod |w|² = 1."""
    par = {M1: c * a_ - p_ * b_, M2: c * b_ + p_ * a_, g1: a_, g2: b_}
    psi = mod_circle(e.subs(par))
    return prim(psi, (c, p_, a_, b_)) == prim(c * p_ - b_, (c, p_, a_, b_))


def _kovalevskaya_component(name, comp, zero, circ, values, gens):
    """Match the factor of Φ with a covering parametrisation of its zero set on the slice."""
    e = sp.expand(comp)
    for factor, par, params, samples, what, extra in _KNOWN[name]:
        if prim(e, X6) == prim(factor, X6):
            extra = [sp.expand(x_) for x_ in extra]
            return _component(
                name, comp, zero, par, params, values, gens, samples, what, extra=extra
            )
    if name == "S''" and _is_psi(e):
        par2 = {M1: c * a_ - b_**2 / c, M2: c * b_ + a_ * b_ / c, g1: a_, g2: b_}
        what = "II+III: Ψ ≡ cp − γ2, p = γ2/c (c ≠ 0)"
        return _component(
            name, comp, zero, par2, (c, a_, b_), values, gens, _SMP, what, extra=[_CIRCLE]
        )
    return None


def route2_locus(components) -> list[sp.Poly]:
    """The distinct image factors of the route-2 components (2-dimensional images only)."""
    out = []
    for comp in components:
        if comp.image is not None and comp.image_dim >= 2 and comp.image not in out:
            out.append(comp.image)
    return out


@cache
def chaplygin_route2() -> dict:
    """Rank drop of (H, F, F1, F2) for Goryachev–Chaplygin on S = {M2 = γ2 = 0}, level F1 = 0."""
    t0 = time.perf_counter()
    top = goryachev_chaplygin(1)
    H, F = top.H.as_expr(), top.integrals["F"].as_expr()
    F1 = M1 * g1 + M2 * g2 + M3 * g3
    F2 = g1**2 + g2**2 + g3**2
    zero = {M2: 0, g2: 0}
    xs = (M1, M3, g1, g3)
    phi, rows = slice_phi((H, F, F1, F2), zero, xs)
    zero_rows = all(all(sp.expand(e) == 0 for e in r) for r in rows)
    gens = (h, f)
    rho = sp.Symbol("rho")
    # the level (M, γ) = 0 on the slice: (M1, M3) = ρ(−γ3, γ1), γ = (a, 0, b)
    par = {M1: -rho * b_, M3: rho * a_, g1: a_, g3: b_}
    phi_r = sp.factor(mod_circle(phi.subs(par)))
    _, fl = sp.factor_list(phi_r)
    comps = [fa for fa, _m in fl if sp.Poly(fa, rho, a_, b_).total_degree() > 0]
    vals = [mod_circle(V.subs(zero).subs(par)) for V in (H, F)]
    components, out_f = [], []
    for comp in comps:
        if sp.expand(comp - b_) == 0:
            components.append(_gc_component_I(comp, par, vals, rho, gens))
        else:
            cp, out_f = _gc_component_II_III(comp, par, vals, rho, gens)
            components.append(cp)
    return {
        "phi": phi,
        "rows_vanish": zero_rows,
        "components": components,
        "phi_on_level": phi_r,
        "factors_of_eliminant": out_f,
        "seconds": time.perf_counter() - t0,
    }


def _gc_component_I(comp, par, vals, rho, gens) -> Component:
    """γ3 = 0 on the level: γ = (±1, 0, 0), M = (0, 0, ±ρ): f = 0, h = 2ρ² ∓ 1."""
    pt = {**par, b_: 0}
    vv = [sp.expand(V.subs({b_: 0, a_: sg})) for V in vals for sg in (1, -1)]
    img = prim(f, gens) if vv[2] == 0 and vv[3] == 0 else None
    dim = jacobian(vv[:1], [rho]).subs({rho: Q(1, 2)}).rank()
    return Component(
        "S, (M, γ) = 0", comp, pt, (rho, a_), True, img, dim, "I: γ3 = 0 (f = 0 along it)"
    )


def _gc_component_II_III(comp, par, vals, rho, gens) -> tuple[Component, list]:
    """The second factor of Φ: eliminate (ρ, a, b) from it, the circle and the values; it is
    linear in a = γ1 (a = A(ρ)), and h depends on (ρ, a) only (b² = 1 − a²)."""
    facs = _implicit(vals, (b_, a_, rho), gens, [comp, a_**2 + b_**2 - 1])
    samples = _gc_samples(comp, rho)
    img = _pick(facs, vals, (rho, a_, b_), gens, samples) if samples else None
    Pa = sp.Poly(comp, a_)
    dim = 0
    if Pa.degree() == 1:
        A = -Pa.nth(0) / Pa.LC()
        dim = int(sp.cancel(sp.diff(sp.together(vals[0].subs(a_, A)), rho)) != 0)
    what = "II, III: the second factor of Φ"
    return Component("S, (M, γ) = 0", comp, par, (rho, a_, b_), True, img, dim, what), facs


def _gc_samples(comp, rho) -> list[dict]:
    """Exact points of comp = 0 on the circle: a rational, b² = 1 − a², solve comp for ρ² when
    comp depends on b only through b² (rational roots only)."""
    pts = []
    y = sp.Symbol("y")
    for r in (Q(1, 2), Q(2, 3), Q(3, 4), Q(1, 3), Q(4, 5), Q(5, 4)):
        e = mod_circle(comp.subs(rho, r))
        if sp.Poly(e, b_).degree() > 0:
            continue
        for root in sp.Poly(e, a_).ground_roots():
            if root.is_rational and abs(root) <= 1:
                bb = sp.sqrt(1 - root**2)
                pts.append({rho: r, a_: root, b_: bb})
        if len(pts) >= 3:
            break
    del y
    return pts


def branch_latex(locus: Locus) -> dict[str, str]:
    """LaTeX of every branch equation of a route-1 locus (``name: poly = 0``)."""
    ksym = sp.Symbol("k")
    return {n: sp.latex(sp.Eq(q.as_expr().subs(k2, ksym**2), 0)) for n, q in locus.branches.items()}


def agreement(route1: list[sp.Poly], route2: list[sp.Poly]) -> dict:
    """Which factors each route sees; equal sets = the two routes agree (polynomial identities)."""
    only1 = [q for q in route1 if q not in route2]
    only2 = [q for q in route2 if q not in route1]
    return {
        "agree": not only1 and not only2,
        "only_route1": only1,
        "only_route2": only2,
        "common": [q for q in route1 if q in route2],
    }


def to_k2(p: sp.Poly) -> sp.Poly:
    """A polynomial in (h, c, k) (k = k1 signed on S) → the polynomial in (h, c, k2) of its
    zero set under k² = k2: p itself if even in k, else p(k)·p(−k)."""
    e = p.as_expr()
    if sp.expand(e.subs(k, -k) - e) == 0:
        return prim(e.subs(k, sp.sqrt(k2)), (h, c, k2))
    return prim(sp.expand(e * e.subs(k, -k)).subs(k, sp.sqrt(k2)), (h, c, k2))


__all__ = [
    "Component",
    "Locus",
    "agreement",
    "branch_latex",
    "chaplygin_route1",
    "chaplygin_route2",
    "kovalevskaya_route1",
    "kovalevskaya_route2",
    "multiple_root_factors",
    "name_chaplygin",
    "name_kovalevskaya",
    "route2_locus",
    "to_k2",
]
