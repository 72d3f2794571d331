"""Bifurcation diagrams (Section 2.2, 2.3, 3.2; Figures k1, gb1): two independent routes, stability.

Conventions (stated once, here): x = 1, μ = 1, |γ| = 1, c = (M, γ) = F1, F2 = γ² = 1,
h = H, k² = F3 (Def8), Goryachev–Chaplygin on the level (M, γ) = 0 with f = F.

* **Route 1, discriminant** (:func:`kovalevskaya_route1`, :func:`chaplygin_route1`): the
  multiple-root locus of the *proven* separating polynomials imported from
  :mod:`symtop.theory.kovalevskaya_variables` (never retyped): discriminants of the factors of P(s) and their
  resultant, factored over Q, each factor named by its Appelrot class.
* **Route 2, rank drop** (:func:`kovalevskaya_route2`, :func:`chaplygin_route2`): the points where
  dH, dF3 (dF), dF1, dF2 are linearly dependent (Lagrange: λ0 dH + λ dF3 + μ dF1 + ν dF2 = 0),
  computed on the fixed sets of the reversing involutions of the flow (every symmetric periodic
  solution crosses them).  On such a slice two rows of the 6×4 Jacobian vanish identically (checked),
  so the rank drops iff one 4×4 determinant Φ vanishes; Φ is factored into components, each
  component's image in (h, c, k²) is eliminated by resultants, identified with one irreducible
  factor by exact sample points, and shown to be 2-dimensional (exact Jacobian rank), so its Zariski
  closure *is* that factor's surface.

  Kovalevskaya slices: S = {M2 = γ2 = 0} (fixed by (M1, −M2, M3, γ1, −γ2, γ3; −t)) and
  S'' = {M3 = γ3 = 0} (fixed by (M1, M2, −M3, γ1, γ2, −γ3; −t)); Goryachev–Chaplygin: S.
  What is proven is stated precisely in the claims: the critical points *on these slices*.
* **Stability**: at a rank-one critical point with K = λ0 H + λ F3 and X_K = 0, the linearisation
  J = DX_K has eigenvalues 0, 0, 0, 0, ±β (J maps into the tangent space of the leaf and kills X_H),
  so β² = tr(J²)/2: β² < 0 elliptic (stable, solid), β² > 0 hyperbolic (unstable, dashed).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from functools import cache

import sympy as sp

from symtop.algebra.rings import PHASE
from symtop.bodies.tops import goryachev_chaplygin, kovalevskaya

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


def _prim(p: sp.Expr, gens) -> sp.Poly:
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
        P = _prim(fac, gens)
        if P.total_degree() > 0 and P not in out:
            out.append(P)
    return out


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
            loci.append(_prim(sp.Integer(0), gens))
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
    if q == _prim(k2, gens):
        return "I"
    if q == _prim(PARABOLA, gens):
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
    if q == _prim(f, gens):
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


def _jacobian(funcs, xs) -> sp.Matrix:
    return sp.Matrix([[sp.diff(F, x_) for F in funcs] for x_ in xs])


def slice_phi(funcs, zero: dict, keep: tuple) -> tuple[sp.Expr, list]:
    """Φ = det of the rows ``keep`` of the 6×4 Jacobian on the slice ``zero``; returns Φ and the
    other rows (each must vanish identically on the slice for Φ = 0 to be the rank drop)."""
    J = _jacobian(funcs, X6).subs(zero)
    idx = [X6.index(x_) for x_ in keep]
    others = [J.row(i) for i in range(6) if i not in idx]
    return sp.expand(J.extract(idx, list(range(4))).det(method="berkowitz")), others


a_, b_, p_ = sp.symbols("a b p")  # a² + b² = 1 on the circle of the slice; p: see below


def _red_b(p: sp.Expr) -> sp.Expr:
    P = sp.Poly(sp.expand(p), b_)
    return sp.expand(sum(co * (1 - a_**2) ** (d // 2) * b_ ** (d % 2) for (d,), co in P.terms()))


def _mod_circle(e: sp.Expr) -> sp.Expr:
    """e (a rational function) with b² replaced by 1 − a² (a, b: the circle of the slice).
    Used for zero tests of numerators and for values (the denominator is kept)."""
    n, d = sp.fraction(sp.together(e))
    return _red_b(n) / _red_b(d)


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
            P = _prim(flint_to_expr(fa), gens)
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
    return _jacobian(values, list(params)).subs(pt).rank()


def _component(
    slice_name, comp, zero, par, params, values_full, gens, samples, what, implicit=True, extra=()
):
    pt = {**zero, **par}
    on = _mod_circle(comp.subs(pt)) == 0
    vals = [_mod_circle_frac(V.subs(pt)) for V in values_full]
    if implicit:
        facs = _implicit(vals, params, gens, extra)
        image = _pick(facs, vals, params, gens, samples)
    else:
        image = None
    dim = max(_dim(vals, params, sm) for sm in samples)
    return Component(slice_name, comp, pt, params, on, image, dim, what)


_mod_circle_frac = _mod_circle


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
            cc = _mod_circle(comp.subs(circ))
            if cc.is_number and cc != 0:
                continue  # |γ|² on the circle: a unit
            res = _kovalevskaya_component(name, comp, zero, circ, (H, F1, F3), gens)
            if res is None:
                out["unmatched"].append((name, comp))
            else:
                out["components"].append(res)
    out["seconds"] = time.perf_counter() - t0
    return out


def _kovalevskaya_component(name, comp, zero, circ, values, gens):
    """Match the factor of Φ with a covering parametrisation of its zero set on the slice."""
    e = sp.expand(comp)
    q = Q
    smp = [
        {c: q(3, 2), a_: q(3, 5), b_: q(4, 5), t: q(5, 4)},
        {c: q(-2, 3), a_: q(-5, 13), b_: q(12, 13), t: q(-7, 3)},
        {c: q(1, 3), a_: q(8, 17), b_: q(15, 17), t: q(2, 5)},
    ]
    if name == "S":
        if _prim(e, X6) == _prim(M1**2 + 2 * g1, X6):  # 2k1 = 0 (then F3 = k1² = 0)
            sm = [{M1: q(1, 2), M3: q(2, 3), b_: q(3, 7)}, {M1: q(-1, 3), M3: q(1, 5), b_: q(1, 9)}]
            comp_ = _component(
                name,
                comp,
                zero,
                {g1: -(M1**2) / 2, g3: b_},
                (M1, M3, b_),
                values,
                gens,
                sm,
                "I: k1 = 0 on S, so F3 = k1² = 0 (Delone)",
                extra=[sp.expand(M1**4 / 4 + b_**2 - 1)],
            )
            return comp_
        if _prim(e, X6) == _prim(M1 * M3 + g3, X6):  # γ3 = −M1 M3 (Bobylev–Steklov), M1 = t
            return _component(
                name,
                comp,
                zero,
                {M1: t, M3: -b_ / t, g1: a_, g3: b_},
                (t, a_, b_),
                values,
                gens,
                smp,
                "IV: γ3 = −M1M3, M1 = t (Bobylev–Steklov)",
                extra=[a_**2 + b_**2 - 1],
            )
        if _prim(e, X6) == _prim(M3 * g1 - M1 * g3, X6):  # (M1, M3) ∥ (γ1, γ3): M = c γ
            return _component(
                name,
                comp,
                zero,
                {M1: c * a_, M3: c * b_, g1: a_, g3: b_},
                (c, a_, b_),
                values,
                gens,
                smp,
                "II+III: M = cγ in the (1,3)-plane",
                extra=[a_**2 + b_**2 - 1],
            )
    if name == "S''":
        if _prim(e, X6) == _prim(M2, X6):  # M2 = M3 = γ3 = 0, M1 = t
            return _component(
                name,
                comp,
                zero,
                {M1: t, M2: 0, g1: a_, g2: b_},
                (t, a_, b_),
                values,
                gens,
                smp,
                "IV: M2 = 0 on S'' (M1 = t)",
                extra=[a_**2 + b_**2 - 1],
            )
        # Ψ: with z = w(c + ip) (z = M1 + iM2, w = γ1 + iγ2, |w| = 1), Ψ ≡ cp − γ2 mod |w|² = 1
        par = {M1: c * a_ - p_ * b_, M2: c * b_ + p_ * a_, g1: a_, g2: b_}
        psi = _mod_circle(e.subs(par))
        if _prim(psi, (c, p_, a_, b_)) == _prim(c * p_ - b_, (c, p_, a_, b_)):
            par2 = {M1: c * a_ - b_**2 / c, M2: c * b_ + a_ * b_ / c, g1: a_, g2: b_}
            return _component(
                name,
                comp,
                zero,
                par2,
                (c, a_, b_),
                values,
                gens,
                smp,
                "II+III: Ψ ≡ cp − γ2, p = γ2/c (c ≠ 0)",
                extra=[a_**2 + b_**2 - 1],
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
    phi_r = sp.factor(_mod_circle(phi.subs(par)))
    _, fl = sp.factor_list(phi_r)
    comps = [fa for fa, _m in fl if sp.Poly(fa, rho, a_, b_).total_degree() > 0]
    vals = [_mod_circle(V.subs(zero).subs(par)) for V in (H, F)]
    components = []
    for comp in comps:
        if sp.expand(comp - b_) == 0:  # γ3 = 0: γ = (±1, 0, 0), M = (0, 0, ±ρ): f = 0, h = 2ρ² ∓ 1
            pt = {**par, b_: 0}
            vv = [sp.expand(V.subs({b_: 0, a_: sg})) for V in vals for sg in (1, -1)]
            img = _prim(f, gens) if vv[2] == 0 and vv[3] == 0 else None
            components.append(
                Component(
                    "S, (M, γ) = 0",
                    comp,
                    pt,
                    (rho, a_),
                    True,
                    img,
                    _jacobian(vv[:1], [rho]).subs({rho: Q(1, 2)}).rank(),
                    "I: γ3 = 0 (f = 0 along it)",
                )
            )
            continue
        # the other factor is quadratic in a (= γ1): solve it for a? it is linear in ρ²-coefficients;
        # eliminate (ρ, a, b) from comp, the circle and the values
        facs = _implicit(vals, (b_, a_, rho), gens, [comp, a_**2 + b_**2 - 1])
        samples = _gc_samples(comp, rho)
        img = _pick(facs, vals, (rho, a_, b_), gens, samples) if samples else None
        # the factor is linear in a = γ1: a = A(ρ); h depends on (ρ, a) only (b² = 1 − a²)
        Pa = sp.Poly(comp, a_)
        dim = 0
        if Pa.degree() == 1:
            A = -Pa.nth(0) / Pa.LC()
            dim = int(sp.cancel(sp.diff(sp.together(vals[0].subs(a_, A)), rho)) != 0)
        components.append(
            Component(
                "S, (M, γ) = 0",
                comp,
                par,
                (rho, a_, b_),
                True,
                img,
                dim,
                "II, III: the second factor of Φ",
            )
        )
        out_f = facs
    return {
        "phi": phi,
        "rows_vanish": zero_rows,
        "components": components,
        "phi_on_level": phi_r,
        "factors_of_eliminant": out_f,
        "seconds": time.perf_counter() - t0,
    }


def _gc_samples(comp, rho) -> list[dict]:
    """Exact points of comp = 0 on the circle: a rational, b² = 1 − a², solve comp for ρ² when
    comp depends on b only through b² (rational roots only)."""
    pts = []
    y = sp.Symbol("y")
    for r in (Q(1, 2), Q(2, 3), Q(3, 4), Q(1, 3), Q(4, 5), Q(5, 4)):
        e = _mod_circle(comp.subs(rho, r))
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
        return _prim(e.subs(k, sp.sqrt(k2)), (h, c, k2))
    return _prim(sp.expand(e * e.subs(k, -k)).subs(k, sp.sqrt(k2)), (h, c, k2))


# --- stability ---------------------------------------------------------------------------------


def _vector_field_exprs(K: sp.Expr) -> list:
    """ẋ = {x, K} for the e(3) bracket of symtop.bodies.brackets (sign irrelevant for tr(J²))."""
    from symtop.algebra.rings import phase_ring, to_poly
    from symtop.bodies.brackets import LiePoisson

    names = sorted({str(sy) for sy in K.free_symbols} - set(PHASE))
    R = phase_ring(*names)
    field_ = LiePoisson(R, 0).vector_field(to_poly(K, R))
    return [p.as_expr() for p in field_]


def trace_J2(K: sp.Expr) -> sp.Expr:
    """tr(J²) for J = DX_K (6×6): 2β² at a rank-one critical point where X_K = 0."""
    Xf = _vector_field_exprs(K)
    J = _jacobian(Xf, X6).T  # J[i, j] = ∂X_i/∂x_j
    return sp.expand(sum(J[i, j] * J[j, i] for i in range(6) for j in range(6)))


@cache
def kovalevskaya_families() -> dict:
    """Explicit real critical families (from the components of route 2), with multipliers.

    Each: phase point as functions of parameters, K (with X_K = 0 on the family), β² = tr(J²)/2.
    """
    top = kovalevskaya(1)
    H, F3 = top.H.as_expr(), top.integrals["F3"].as_expr()
    a = sp.Symbol("a")  # γ1 on the family
    b = sp.Symbol("b")  # γ3 (resp. γ2) with a² + b² = 1
    fams = {
        # S, factor M3 g1 − M1 g3: M = c γ (in the (1,3)-plane); K = H + F3/(2 k1)
        "II+III (S)": {
            "point": {M1: c * a, M2: 0, M3: c * b, g1: a, g2: 0, g3: b},
            "l0": 1,
            "lam": 1 / (2 * (c**2 * a**2 / 2 + a)),
            "params": (c, a, b),
        },
        # S'', factor Ψ = cp − γ2 with z = w(c + ip): M1 = c a − p b, M2 = c b + p a, p = b/c
        "II+III (S'')": {
            "point": {M1: c * a - b**2 / c, M2: c * b + a * b / c, M3: 0, g1: a, g2: b, g3: 0},
            "l0": None,
            "lam": None,
            "params": (c, a, b),
        },
        # S, factor M1 M3 + γ3 (Bobylev–Steklov, M1 = t): K = H − F3/t²
        "IV (S)": {
            "point": {M1: t, M2: 0, M3: -b / t, g1: a, g2: 0, g3: b},
            "l0": 1,
            "lam": -1 / t**2,
            "params": (t, a, b),
        },
        # S'', factor M2 (M2 = M3 = γ3 = 0, M1 = t): K = H − F3/t²
        "IV (S'')": {
            "point": {M1: t, M2: 0, M3: 0, g1: a, g2: b, g3: 0},
            "l0": 1,
            "lam": -1 / t**2,
            "params": (t, a, b),
        },
    }
    T = trace_J2(H + lam * F3)
    T0 = trace_J2(F3)
    XK = _vector_field_exprs(H + lam * F3)  # X_K must vanish at every family point
    out = {}
    for name, d in fams.items():
        pt = d["point"]
        lam_v = d["lam"] if d["lam"] is not None else _solve_lambda(H, F3, pt)
        circle = {b**2: 1 - a**2}
        beta2 = sp.factor(_reduce_circle(sp.together(T.subs(pt).subs(lam, lam_v) / 2), a, b))
        crit = all(_mod_circle(sp.together(X.subs(pt).subs(lam, lam_v))) == 0 for X in XK)
        out[name] = {
            "point": pt,
            "lam": lam_v,
            "beta2": beta2,
            "params": d["params"],
            "circle": circle,
            "critical": crit,
        }
    out["I (k1 = k2 = 0)"] = {"point": None, "lam": None, "beta2": None, "T0": T0, "params": ()}
    return out


def _reduce_circle(e: sp.Expr, a, b) -> sp.Expr:
    n, d = sp.fraction(sp.together(e))

    def red(p):
        P = sp.Poly(sp.expand(p), b)
        out = 0
        for (deg,), co in P.terms():
            out += co * (1 - a**2) ** (deg // 2) * b ** (deg % 2)
        return sp.expand(out)

    return red(n) / red(d)


def _solve_lambda(H, F3, pt, after: dict | None = None) -> sp.Expr:
    """λ with d(H + λF3) ∈ span(dF1, dF2) at pt (least-structure exact linear solve)."""
    F1 = M1 * g1 + M2 * g2 + M3 * g3
    F2 = g1**2 + g2**2 + g3**2
    mu, nu = sp.symbols("mu nu")
    eqs = [sp.together(sp.diff(H + lam * F3 + mu * F1 + nu * F2, x_).subs(pt)) for x_ in X6]
    a, b = sp.Symbol("a"), sp.Symbol("b")
    eqs = [sp.numer(sp.together(_reduce_circle(e, a, b))) for e in eqs]
    if after:
        eqs = [sp.numer(sp.together(sp.expand(e).subs(after))) for e in eqs]
    sol = sp.solve([e for e in eqs if e != 0], [lam, mu, nu], dict=True)
    if not sol:
        raise ArithmeticError("no multipliers: the point is not critical")
    return sp.factor(_reduce_circle(sol[0][lam], a, b))


# --- special values, ranges, energy intervals ------------------------------------------------------


def iv_implicit() -> sp.Poly:
    """The implicit equation of the printed g2p4f* curve: Res_t(t h − t³/2 + c, k2 − 1 − tc − t⁴/4)."""
    r = sp.resultant(sp.expand(t * h - t**3 / 2 + c), sp.expand(k2 - IV_K2), t)
    return _prim(r, (h, c, k2))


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


# --- Goryachev–Chaplygin stability ---------------------------------------------------------------


@cache
def chaplygin_families() -> dict:
    """GC critical families on S, level (M, γ) = 0: (M1, M3) = ρ(−γ3, γ1), γ = (a, 0, b), with
    a solved from the factor of Φ; K = H + λF with X_K = 0; β² = tr(J²)/2."""
    top = goryachev_chaplygin(1)
    H, F = top.H.as_expr(), top.integrals["F"].as_expr()
    rho = sp.Symbol("rho")
    fams = {"II": (1 + rho**2) / (3 * rho**2 - 1), "III": (1 - rho**2) / (3 * rho**2 + 1)}
    T = trace_J2(H + lam * F)
    out = {}
    for name, A in fams.items():
        pt = {M1: -rho * b_, M2: 0, M3: rho * a_, g1: a_, g2: 0, g3: b_}
        lam_v = _gc_lambda(H, F, pt, A)
        beta2 = sp.factor(_mod_circle(sp.together(T.subs(pt).subs(lam, lam_v) / 2)))
        beta2_rho = sp.factor(sp.together(beta2.subs(a_, A)))
        XK = _vector_field_exprs(H + lam * F)
        crit = all(
            sp.expand(
                sp.numer(
                    sp.together(_mod_circle(sp.together(X.subs(pt).subs(lam, lam_v))).subs(a_, A))
                )
            )
            == 0
            for X in XK
        )
        out[name] = {
            "point": pt,
            "a": A,
            "lam": lam_v,
            "beta2": beta2,
            "beta2_rho": beta2_rho,
            "lam_rho": sp.factor(sp.together(sp.sympify(lam_v).subs(a_, A))),
            "critical": crit,
        }
    return out


def _gc_lambda(H, F, pt, A) -> sp.Expr:
    """λ with ∇(H + λF) + μ∇F1 + ν∇F2 = 0 at the GC family point (rows M1, γ1, γ3 solved,
    the row M3 checked to vanish modulo the circle)."""
    F1 = M1 * g1 + M2 * g2 + M3 * g3
    F2 = g1**2 + g2**2 + g3**2
    Jm = _jacobian((H, F, F1, F2), X6).subs(pt)
    rows = [X6.index(M1), X6.index(g1), X6.index(g3)]
    Asys = Jm.extract(rows, [1, 2, 3])
    rhs = -Jm.extract(rows, [0])
    sol = Asys.LUsolve(rhs)
    lam_v = _mod_circle(sp.together(sol[0]))
    check = Jm[X6.index(M3), 0] + sum(Jm[X6.index(M3), j + 1] * sol[j] for j in range(3))
    chk = sp.together(_mod_circle(sp.together(check)).subs(a_, A))
    if sp.expand(sp.numer(chk)) != 0:
        raise ArithmeticError("the GC family point is not critical")
    return sp.factor(lam_v)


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
