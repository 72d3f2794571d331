"""Section 2.2 (Figure k1, Appelrot classes) and 2.3 (energy intervals): the Kovalevskaya diagram.

Conventions: x = 1, |γ| = 1, c = (M, γ), k² = F3.  Route 1 = multiple roots of the proven P(s)
(imported from symtop.separation); route 2 = rank drop of (H, F3, F1, F2) on the reversor slices
S = {M2 = γ2 = 0}, S'' = {M3 = γ3 = 0} (see symtop.bifurcation).

Closing note — disagreements with the paper found here (Kovalevskaya and, in s3d, GC):

1. With the printed P(s) of g2p4f2 the multiple-root locus is *not* the diagram (its cubic factor
   gives k² = 4 and h² = k²/4 − 1 at c = 0); with the proven P (k²/16 → k²/4 twice) route 1 and
   route 2 agree exactly (diagram.routes, misprint).
2. The Delone contact value is c = (4/3)^{3/4} (27c⁴ = 64), not (3/4)^{3/4} (diagram.delone).
3. The c = 0 row "h² = k² + x²" of g2p4f* must read h² = k² − x² (diagram.g2p4f*.c0).
4. For c < 0 the t-range of g2p4f* is (−∞, c) ∪ (0, ∞), not "R minus {0}" (diagram.g2p4f*.t).
5. Class IV is not exactly "one stable and one unstable branch": β² = −4(1 + ct)(c + t³)/t⁵; the
   t < 0 branch is elliptic on the arc between the cusp t³ = −c and the III–IV tangency t = −1/c
   (diagram.stab4, recorded as a misprint of the text; the figure may show it).
6. Not claims (observations): the printed c > 0 range (−∞, 0) ∪ (c, ∞) still contains non-physical
   t: those with k² < 0 (c > (4/3)^{3/4}) and, for c² > 2, t ∈ (−c, −(2c)^{1/3}) where the
   Bobylev–Steklov level is empty although k² > 0.
   Class I's range is h ≥ c² (equality at the vertex), printed as h > c².
   The interval count 5 also holds for c = 1/2 with the same special-energy criterion.
"""

from __future__ import annotations

import sympy as sp

from .. import bifurcation as B
from ..algebra import certificates as cert
from ..algebra.rings import ring_of
from ..claims import Check, Claim, Formula, replace

h, c, k2, t, s = B.h, B.c, B.k2, B.t, B.s
a = B.a_
CONV = ("x = 1", "|γ| = 1", "c = (M, γ)", "k² = F3", "h = H")
GENS = ("h", "c", "k2")


def _poly_cert(expr, summary):
    """Identity certificate of ``expr`` (0: the identity holds) in the ring of its symbols."""
    e = sp.expand(expr)
    names = tuple(sorted({str(x_) for x_ in e.free_symbols} | set(GENS)))
    R = ring_of(names)
    return cert.identity(R.from_expr(e) if e != 0 else R.zero, summary)


def _route2_polys():
    return B.route2_locus(B.kovalevskaya_route2()["components"])


# --- routes agree ---------------------------------------------------------------------------------


def decide_routes(fm: Formula) -> Check:
    """Route 1 on the given P(s) versus route 2 (rank drop): the same irreducible factors."""
    L1 = B.kovalevskaya_route1(fm["P"])
    r1 = L1.polys()
    r2 = _route2_polys()
    ag = B.agreement(r1, r2)
    R = ring_of(GENS)
    prod1 = R.one
    for q in r1:
        prod1 *= R.from_expr(q.as_expr())
    prod2 = R.one
    for q in r2:
        prod2 *= R.from_expr(q.as_expr())
    summary = (
        "Route 1 factors "
        + "; ".join(f"{n}: {q.as_expr()}" for n, q in L1.branches.items())
        + (f"; unnamed: {[str(q.as_expr()) for q in L1.extra]}" if L1.extra else "")
        + ". Route 2 (rank drop on S, S'') image factors: "
        + "; ".join(str(q.as_expr()) for q in r2)
        + f". Only route 1: {[str(q.as_expr()) for q in ag['only_route1']]}; only route 2: "
        f"{[str(q.as_expr()) for q in ag['only_route2']]}. The products of the normalised factors "
        "differ by the polynomial shown (0: identical loci)."
    )
    return Check(
        ag["agree"] and set(L1.branches) == {"I", "II+III", "IV"},
        cert.identity(prod1 - prod2, summary),
    )


def _perturb_P(fm: Formula) -> Formula:
    """Change one coefficient of P(s): c²/16 → c²/8 in the cubic factor."""
    P = sp.expand(fm["P"])
    return fm.replace(P=sp.expand(P + sp.Poly(P, s).nth(0)))


def _P_proven():
    from ..separation import KOVALEVSKAYA_P_PRINTED, kovalevskaya_P

    return KOVALEVSKAYA_P_PRINTED, kovalevskaya_P(h, c, k2)


# --- g2p4f8 and class II ranges -------------------------------------------------------------------


def _fam_h(name):
    comp = [cp for cp in B.kovalevskaya_route2()["components"] if cp.what.startswith(name)]
    return comp


def _h_on(comp):
    from ..tops import kovalevskaya

    H = kovalevskaya(1).H.as_expr()
    return B._mod_circle(H.subs(comp.parametrisation))


def decide_f8(fm: Formula) -> Check:
    """(h − c²)² = k² is the route-2 II+III factor; on both II+III families of route 2,
    upper − h ≥ 0 as a perfect square in γ1 = a (discriminant 0, positive leading coefficient),
    its root a0 lies in [−1, 1] on S for c² ≥ 1 and on S'' for c² ≤ 1 (so the sup is attained)."""
    par_ok = B._prim(fm["branch"], (h, c, k2)) in _route2_polys()
    comps = [cp for cp in B.kovalevskaya_route2()["components"] if cp.what.startswith("II+III")]
    lines, ok, roots = [], par_ok, []
    for cp in comps:
        D = sp.together(fm["upper"] - _h_on(cp))
        n, d = sp.fraction(D)
        Pn = sp.Poly(sp.expand(n), a)
        disc = sp.factor(sp.discriminant(Pn)) if Pn.degree() == 2 else None
        lines.append(f"{cp.slice}: upper − h = ({sp.factor(n)})/({sp.factor(d)}), disc_a = {disc}")
        ok = ok and disc == 0 and sp.factor(Pn.LC() * d).could_extract_minus_sign() is False
        if Pn.degree() == 2:
            roots.append(-Pn.nth(1) / (2 * Pn.LC()))  # the double root a0
    # attained: some a0 in [−1, 1] for every c ≠ 0 ⇐ the product of (1 − a0²) over the families ≤ 0
    Cp = sp.Symbol("Cp", positive=True)
    if len(roots) == 2:
        prod = sp.factor(
            sp.together(((1 - roots[0] ** 2) * (1 - roots[1] ** 2)).subs(c, sp.sqrt(Cp)))
        )
        attained = bool(prod.is_nonpositive)
    else:
        prod, attained = None, False
    lines.append(f"double roots a0 = {roots}; (1 − a0²)·(1 − a0'²) = {prod} ≤ 0: one a0 ∈ [−1, 1]")
    ok = ok and attained
    return Check(
        bool(ok),
        _poly_cert(0 if ok else 1, "; ".join(lines) + f"; branch is a route-2 factor: {par_ok}"),
    )


def decide_class2(fm: Formula) -> Check:
    """On both II+III families: h(a = 1) = lower, h − lower = (1 − a)·g(a) with g > 0 on [−1, 1]
    (g linear in a, positive at a = ±1), and h ≤ upper = c² on the class-II part (k1 ≥ 0)."""
    comps = [cp for cp in B.kovalevskaya_route2()["components"] if cp.what.startswith("II+III")]
    ok, lines = True, []
    cr = sp.Symbol("c", positive=True)
    for cp in comps:
        hh = _h_on(cp)
        D = sp.factor(sp.together(hh - fm["lower"]))
        q, r = sp.div(sp.numer(sp.together(D)), 1 - a, a)
        g = sp.together(q / sp.denom(sp.together(D)))
        pos = all(sp.simplify(g.subs({a: e, c: cr})).is_positive for e in (-1, 1))
        lin = sp.Poly(sp.numer(g), a).degree() <= 1
        lines.append(f"{cp.slice}: h − lower = (1 − a)·({sp.factor(g)})")
        ok = ok and r == 0 and pos and lin
    vert = sp.expand(fm["upper"] - c**2) == 0
    return Check(bool(ok and vert), _poly_cert(0 if ok and vert else 1, "; ".join(lines)))


# --- g2p4f* and its c = 0 forms ---------------------------------------------------------------------


def decide_f_star(fm: Formula) -> Check:
    """The curve lies on the route-2 class-IV factor and is the image of the S'' family M2 = 0
    with γ1 = c/t (identities)."""
    iv = [q for q in _route2_polys() if B.name_kovalevskaya(q) == "IV"]
    if not iv:
        return Check(False, _poly_cert(1, "no class IV factor in route 2"))
    res = sp.numer(sp.together(iv[0].as_expr().subs({h: fm["h"], k2: fm["k2"]}, simultaneous=True)))
    comp = next(
        cp for cp in B.kovalevskaya_route2()["components"] if cp.what.startswith("IV: M2 = 0")
    )
    from ..tops import kovalevskaya

    top = kovalevskaya(1)
    vals = [
        B._mod_circle(V.subs(comp.parametrisation)).subs(a, c / t)
        for V in (top.H.as_expr(), top.integrals["F3"].as_expr())
    ]
    d1 = sp.expand(sp.numer(sp.together(vals[0] - fm["h"])))
    d2 = sp.expand(sp.numer(sp.together(vals[1] - fm["k2"])))
    res = sp.expand(res)
    return Check(
        res == 0 and d1 == 0 and d2 == 0,
        _poly_cert(
            sp.expand(res) + d1 + d2,
            "IV(h(t), c, k²(t)) numerator, and H, F3 on the "
            "family M2 = M3 = γ3 = 0, M1 = t, γ1 = c/t minus the printed h, k².",
        ),
    )


def decide_c0_forms(fm: Formula) -> Check:
    """Every printed c = 0 equation is a component of the c = 0 class-IV locus IV(h, 0, k²)."""
    iv = next(q for q in _route2_polys() if B.name_kovalevskaya(q) == "IV")
    comps = B.irreducible_factors(iv.as_expr().subs(c, 0), (h, k2))
    ok = all(B._prim(fm[kk], (h, k2)) in comps for kk in fm)
    return Check(
        ok,
        _poly_cert(
            0 if ok else 1,
            f"IV(h, 0, k²) has the components {[str(q.as_expr()) for q in comps]}; "
            f"printed: {[str(fm[kk]) for kk in fm]}",
        ),
    )


def decide_meet(fm: Formula) -> Check:
    """The two c = 0 components k² = 1 and h² = k² − 1 meet exactly at the printed point."""
    iv = next(q for q in _route2_polys() if B.name_kovalevskaya(q) == "IV")
    comps = B.irreducible_factors(iv.as_expr().subs(c, 0), (h, k2))
    sols = sp.solve([q.as_expr() for q in comps], [h, k2], dict=True)
    ok = sols == [{h: fm["h"], k2: fm["k2"]}]
    return Check(
        ok,
        _poly_cert(0 if ok else 1, f"common points of {[str(q.as_expr()) for q in comps]}: {sols}"),
    )


# --- special values of c ---------------------------------------------------------------------------


def decide_delone_contact(fm: Formula) -> Check:
    """c⁴ = the printed value is a root of the factor of disc_h IV(h, c, 0) (tangency of the
    class-IV curve with the Delone line k² = 0)."""
    iv = B.iv_implicit().as_expr()
    disc = sp.discriminant(sp.expand(iv.subs(k2, 0)), h)
    facs = B.irreducible_factors(disc, (c,))
    val = [q for q in facs if q.degree() > 1 and q.eval({c: fm["c4"] ** sp.Rational(1, 4)}) == 0]
    return Check(
        bool(val),
        _poly_cert(
            0 if val else 1, f"disc_h IV(h, c, 0) = {sp.factor(disc)}; printed c⁴ = {fm['c4']}"
        ),
    )


def decide_merge(fm: Formula) -> Check:
    """All branch polynomials vanish at (h, c², k²) = printed; IV(c², c, 0) has no other c² > 0."""
    pt = {h: fm["h"], c: sp.sqrt(fm["c2"]), k2: fm["k2"]}
    r = [sp.expand(q.as_expr().subs(pt)) for q in _route2_polys()]
    iv = B.iv_implicit().as_expr()
    at_vertex = sp.factor(iv.subs({h: c**2, k2: 0}))
    cc = sp.Symbol("C")  # C = c²
    roots = [
        rt
        for rt in sp.Poly(sp.expand(iv.subs({h: c**2, k2: 0})).subs(c**2, cc), cc).ground_roots()
        if rt.is_positive
    ]
    ok = all(x == 0 for x in r) and roots == [fm["c2"]]
    return Check(
        ok,
        _poly_cert(
            sum(abs(x) for x in r) if not ok else 0,
            f"branches at the point: {r}; IV at the vertex h = c², k² = 0: {at_vertex}",
        ),
    )


def decide_II_IV(fm: Formula) -> Check:
    """IV restricted to the parabola h = c² − k (k = k1) factors; its simple crossing k = c²/2 − 1
    lies on class II (k > 0) iff c² > printed value."""
    iv = B.iv_implicit().as_expr()
    k = sp.Symbol("k")
    on = sp.factor(iv.subs({h: c**2 - k, k2: k**2}))
    facs = B.irreducible_factors(on, (k, c))
    roots = []
    for q in facs:
        P = sp.Poly(q.as_expr(), k)
        if P.degree() == 1:
            roots.append(sp.solve(q.as_expr(), k)[0])
    crossing = [r for r in roots if sp.expand(r.subs(c**2, fm["c2"])) == 0]
    ok = bool(len(crossing) == 1 and sp.Poly(crossing[0], c).LC() > 0)
    return Check(
        ok, _poly_cert(0 if ok else 1, f"IV on the parabola: {on}; linear roots k = {roots}")
    )


# --- energy intervals ------------------------------------------------------------------------------


def decide_intervals(fm: Formula) -> Check:
    n, pts = B.count_intervals(fm["c"])
    ok = n == fm["n"]
    return Check(
        ok, _poly_cert(0 if ok else 1, f"special energies for c = {fm['c']}: {pts}; {n} intervals")
    )


# --- stability -------------------------------------------------------------------------------------


def decide_stability(fm: Formula) -> Check:
    """β² = tr(J²)/2 on the route-2 families, expressed through k1 (S) / h − c² (S''):
    class II (k1 > 0, h < c²) β² < 0 (elliptic), class III β² > 0 (hyperbolic)."""
    fam = B.kovalevskaya_families()
    b1 = fam["II+III (S)"]["beta2"]
    b2 = fam["II+III (S'')"]["beta2"]
    k1 = c**2 * a**2 / 2 + a
    hm = (1 - (a + c**2) ** 2) / (2 * c**2)  # h − c² on S''
    # β²·k1 = −2(c²a + 1)² and β²·(h − c²) = 2(a + c²)²: signs fixed by the class
    e1 = sp.factor(sp.together(b1 * k1))
    e2 = sp.factor(sp.together(b2 * hm))
    ok1 = sp.expand(e1 + 2 * (c**2 * a + 1) ** 2) == 0
    ok2 = sp.expand(e2 - 2 * (a + c**2) ** 2) == 0
    sign_II, sign_III = fm["II"], fm["III"]  # printed: "stable" = -1 (β² < 0), "unstable" = +1
    crit = fam["II+III (S)"]["critical"] and fam["II+III (S'')"]["critical"]  # X_K = 0 there
    ok = crit and ok1 and ok2 and sign_II == -1 and sign_III == 1
    return Check(
        ok,
        _poly_cert(
            0 if ok else 1,
            f"β²·k1 = {e1} on S; β²·(h − c²) = {e2} on S''; "
            "II: k1 > 0, h < c² → β² < 0 (elliptic); III: β² > 0 (hyperbolic).",
        ),
    )


def iv_beta2() -> sp.Expr:
    """β² on class IV from route 2 (S'' family, γ1 = c/t), checked equal on the S family."""
    fam = B.kovalevskaya_families()
    return sp.factor(fam["IV (S'')"]["beta2"].subs(a, c / t))


def decide_stability_iv(fm: Formula) -> Check:
    """For c > 0: β² < 0 (elliptic) on t > c; on t < 0, β² has the sign of (1 + ct)(c + t³), both
    factors increasing in t, so β² < 0 exactly between their roots −1/c and −c^{1/3} (the
    'arc') and β² > 0 elsewhere on t < 0.  The printed statement = the arc is empty."""
    fam = B.kovalevskaya_families()
    b2 = iv_beta2()
    crit = fam["IV (S'')"]["critical"] and fam["IV (S)"]["critical"]
    b_s = fam["IV (S)"]["beta2"]  # on S: c = (a² + t²a − 1)/t; must give the same β²
    same = sp.expand(sp.numer(sp.together(b_s - b2.subs(c, (a**2 + t**2 * a - 1) / t)))) == 0
    form = sp.expand(sp.numer(sp.together(b2 + 4 * (1 + c * t) * (c + t**3) / t**5))) == 0
    C, w = sp.Symbol("C", positive=True), sp.Symbol("w", positive=True)
    tpos = sp.factor(b2.subs({c: C}).subs(t, C * (1 + w))).is_negative  # t > c
    # the real roots of the increasing factors 1 + Ct and C + t³ (each has exactly one)
    ends = {-1 / C, -(C ** sp.Rational(1, 3))}
    roots_ok = all(
        sp.expand(fa.subs(t, e)) == 0
        for fa, e in zip((1 + C * t, C + t**3), (-1 / C, -(C ** sp.Rational(1, 3))))
    )
    arc = (
        sp.FiniteSet(*[e.subs(c, C) for e in fm["arc_ends"]])
        if fm["arc_ends"] != sp.S.EmptySet
        else sp.S.EmptySet
    )
    ok_arc = arc == sp.FiniteSet(*ends) if ends else arc == sp.S.EmptySet
    ok = bool(crit and same and form and tpos and ok_arc and roots_ok)
    return Check(
        ok,
        _poly_cert(
            0 if ok else 1,
            f"β² = {b2} on g2p4f* (same on S: {same}); t > c: β² < 0: "
            f"{tpos}; t < 0: β² < 0 exactly between {sorted(map(str, ends))} (printed arc "
            f"ends: {fm['arc_ends']}).",
        ),
    )


def decide_stability_I(fm: Formula) -> Check:
    """Class I (k1 = k2 = 0): K = F3, tr(J²) reduces on γ1 = −(M1² − M2²)/2, γ2 = −M1M2 to −8{k1,k2}²."""
    from ..tops import kovalevskaya

    top = kovalevskaya(1)
    F3 = top.integrals["F3"].as_expr()
    T = B.trace_J2(F3)
    sub = {B.g1: -(B.M1**2 - B.M2**2) / 2, B.g2: -B.M1 * B.M2}
    k1 = (B.M1**2 - B.M2**2) / 2 + B.g1
    kk = B.M1 * B.M2 + B.g2
    from ..algebra.rings import phase_ring, to_poly
    from ..brackets import LiePoisson

    R = phase_ring()
    br = LiePoisson(R, 0).bracket(to_poly(k1, R), to_poly(kk, R)).as_expr()
    d = sp.expand((T - fm["coef"] * br**2).subs(sub))
    return Check(
        d == 0,
        _poly_cert(d, "tr(J²) − coef·{k1,k2}² on the Delone set (k1 = k2 = 0 solved for γ1, γ2)."),
    )


def _claims():
    Pp, Pc = _P_proven()
    return [
        Claim(
            id="diagram.routes",
            label="k1",
            section="2.2",
            title="Appelrot classes: multiple roots of P(s) = rank drop of the momentum map",
            printed_latex=r"\text{the Appelrot classes defined by the multiplicity of the roots of polynomial "
            r"$P(s)=0$ coincide with the set of special Liouville tori on which integrals "
            r"$H,F_1,F_2,F_3$ are dependent}",
            printed=Formula(P=Pp),
            corrected=Formula(P=Pc),
            decide=decide_routes,
            perturb=_perturb_P,
            statement="The irreducible factors of the multiple-root locus of P(s) in (h, c, k²) are k², "
            "(h − c²)² − k² and the class-IV polynomial, and they are exactly the images of the "
            "rank-drop components on the reversor slices S, S''.",
            conventions=CONV,
            hypotheses=("route 2: critical points on S = {M2 = γ2 = 0} ∪ S'' = {M3 = γ3 = 0}",),
            method="factorisation over Q + resultant elimination; identity of the factor sets",
            expected="misprint",
            correction_note=r"use the proven P(s) of g2p4f2: k^2/16 \to k^2/4 (twice); with the printed P "
            r"the discriminant locus is not the diagram",
        ),
        Claim(
            id="diagram.g2p4f8",
            label="g2p4f8",
            section="2.2",
            title="Class III: the range of the upper branch",
            printed_latex=r"(h-c^2)^2=k^2, \q c^2\le h\le c^2 +\frac {1} {2c^2}",
            printed=Formula(branch=(h - c**2) ** 2 - k2, upper=c**2 + 1 / (2 * c**2)),
            decide=decide_f8,
            perturb=lambda fm: fm.replace(upper=c**2 + 1 / c**2),
            statement="On the class II+III critical families of route 2, h ≤ c² + 1/(2c²) with equality "
            "attained (on S for c² ≥ 1, on S'' for c² ≤ 1).",
            conventions=CONV,
            hypotheses=("c ≠ 0", "critical points on the slices S, S''"),
            method="perfect square in γ1 (discriminant zero)",
        ),
        Claim(
            id="diagram.classII",
            label=None,
            section="2.2",
            title="Class II: lower branch, ½c² − 1 ≤ h ≤ c²",
            printed_latex=r"\text{lower branch of parabola }{(h-c^2)^2=k^2}\text{, } \frac 12 c^2-1\le h\le c^2",
            printed=Formula(lower=c**2 / 2 - 1, upper=c**2),
            decide=decide_class2,
            perturb=lambda fm: fm.replace(lower=c**2 / 2 - 2),
            statement="On both II+III families h − (c²/2 − 1) = (1 − γ1)·g with g > 0, the minimum at γ1 = 1.",
            conventions=CONV,
            hypotheses=("c ≠ 0",),
            method="exact factorisation",
        ),
        Claim(
            id="diagram.g2p4f*",
            label="g2p4f*",
            section="2.2",
            title="Class IV: parametric equations",
            printed_latex=r"k^2=1+tc +\frac {t^4} {4}, \qq h =\frac {t^2} {2} -\frac ct",
            printed=Formula(k2=1 + t * c + t**4 / 4, h=t**2 / 2 - c / t),
            decide=decide_f_star,
            statement="The curve lies on the route-2 class-IV surface and is the image of the critical "
            "family M2 = M3 = γ3 = 0, M1 = t.",
            conventions=CONV,
            method="identity",
        ),
        Claim(
            id="diagram.g2p4f*.c0",
            label="g2p4f*",
            section="2.2",
            title="Class IV for c = 0",
            printed_latex=r"1. & k^2=x^2, & h < 0, & h^2=k^2+x^2 &\t {(branch IVa)};\\ 2. & k^2=x^2, & h > 0",
            printed=Formula(IVa=k2 - 1, IVa2=h**2 - k2 - 1, IVb=k2 - 1),
            corrected=Formula(IVa=k2 - 1, IVa2=h**2 - k2 + 1, IVb=k2 - 1),
            decide=decide_c0_forms,
            perturb=lambda fm: fm.replace(IVa=k2 - 2),
            statement="IV(h, 0, k²) = −4(k² − 1)(h² − k² + 1)²: the c → 0 limit is the line k² = 1 and the "
            "curve h² = k² − 1 (h ≥ 0), as the paper's own text says.",
            conventions=CONV,
            expected="misprint",
            correction_note=r"h^2=k^2+x^2 \to h^2=k^2-x^2",
        ),
        Claim(
            id="diagram.meet",
            label=None,
            section="2.2",
            title="c = 0: class IV branches meet at k² = 1, h = 0",
            printed_latex=r"{k^2=x^2=1}, h=0",
            printed=Formula(h=0, k2=1),
            decide=decide_meet,
            perturb=lambda fm: fm.replace(h=1),
            conventions=CONV,
            method="exact solve",
        ),
        Claim(
            id="diagram.delone",
            label=None,
            section="2.2",
            title="c = (3/4)^{3/4}: branch IV runs into the Delone line",
            printed_latex=r"c=\Bigl(\frac{3}{4}\Bigr)^{3/4}",
            printed=Formula(c4=sp.Rational(27, 64)),
            corrected=Formula(c4=sp.Rational(64, 27)),
            decide=decide_delone_contact,
            perturb=lambda fm: fm.replace(c4=fm["c4"] * 2),
            conventions=CONV,
            statement="The class-IV curve touches k² = 0 (at its cusp t = −c^{1/3}) iff 27c⁴ = 64.",
            expected="misprint",
            correction_note=r"(3/4)^{3/4} \to (4/3)^{3/4}",
        ),
        Claim(
            id="diagram.merge",
            label=None,
            section="2.2",
            title="c² = 2: all classes merge at h = 2, k² = 0",
            printed_latex=r"For $c^2=2$, the branches of all four Appelrot classes merge in point $h=2$, $k^2=0$",
            printed=Formula(c2=2, h=2, k2=0),
            decide=decide_merge,
            perturb=lambda fm: fm.replace(h=3),
            conventions=CONV,
            method="identity; IV(c², c, 0) = −(c² − 2)(c² + 2)",
        ),
        Claim(
            id="diagram.sqrt2",
            label=None,
            section="2.2",
            title="c > √2: classes II and IV intersect",
            printed_latex=r"Starting from $c>\sqrt 2$, the branches of classes~II and~IV begin to intersect",
            printed=Formula(c2=2),
            decide=decide_II_IV,
            perturb=lambda fm: fm.replace(c2=3),
            conventions=CONV,
            method="factorisation of IV on the parabola",
        ),
        Claim(
            id="diagram.family",
            label=None,
            section="2.3",
            title="upper end (4/3)^{3/4} of the most complicated family",
            printed_latex=r"1<c<\Bigl(\frac 43\Bigr)^{3/4}",
            printed=Formula(c4=sp.Rational(64, 27)),
            decide=decide_delone_contact,
            perturb=lambda fm: fm.replace(c4=fm["c4"] * 2),
            conventions=CONV,
            statement="At 27c⁴ = 64 the class-IV cusp reaches k² = 0 (the diagram changes type).",
        ),
        Claim(
            id="diagram.c0",
            label=None,
            section="2.3",
            title="c = 0: three energy intervals",
            printed_latex=r"three intervals for the constant of energy $h$: $(-1,0)$, $(0,1)$, $(1,\infty)$",
            printed=Formula(c=0, n=3),
            decide=decide_intervals,
            perturb=lambda fm: fm.replace(n=4),
            conventions=CONV,
            hypotheses=("special energies: endpoints, crossings, cusps, tangencies",),
        ),
        Claim(
            id="diagram.c115",
            label=None,
            section="2.3",
            title="c = 1.15: five energy intervals",
            printed_latex=r"there are five energy intervals with corresponding types of phase portrait",
            printed=Formula(c=sp.Rational(23, 20), n=5),
            decide=decide_intervals,
            perturb=lambda fm: fm.replace(n=4),
            conventions=CONV,
            hypotheses=(
                "special energies: endpoints, crossings, cusp, tangency, contacts with k² = 0",
            ),
        ),
        Claim(
            id="diagram.stab23",
            label=None,
            section="2.2",
            title="Class II stable, class III unstable",
            printed_latex=r"\text{For $c=0$, the stable periodic trajectories belong to this class} ; "
            r"\text{class~III corresponds to the unstable periodic solutions}",
            printed=Formula(II=-1, III=1),
            decide=decide_stability,
            perturb=lambda fm: fm.replace(III=-1),
            conventions=CONV + ("β² = tr(J²)/2, J = DX_K, K = H + F3/(2k1)",),
            statement="β²·k1 = −2(c²γ1 + 1)² (S), β²·(h − c²) = 2(γ1 + c²)² (S''): elliptic below the "
            "vertex, hyperbolic above.",
            method="linearisation, exact",
        ),
        Claim(
            id="diagram.stab4",
            label=None,
            section="2.2",
            title="Class IV: one stable and one unstable branch",
            printed_latex=r"This class consists of two branches, one of which corresponds to stable periodic "
            r"motions, and another --- to unstable motions and to separatrices",
            printed=Formula(arc_ends=sp.S.EmptySet),
            corrected=Formula(arc_ends=sp.FiniteSet(-1 / c, -(c ** sp.Rational(1, 3)))),
            decide=decide_stability_iv,
            perturb=lambda fm: fm.replace(arc_ends=sp.FiniteSet(-2 / c, -(c ** sp.Rational(1, 3)))),
            conventions=CONV + ("c > 0 (c < 0 is the mirror t → −t)",),
            statement="β² = −4(1 + ct)(c + t³)/t⁵ on g2p4f*: the branch t > c is elliptic (stable); the "
            "branch t < 0 is hyperbolic except on the arc between the cusp t = −c^{1/3} and the "
            "tangency with class III at t = −1/c, where it is elliptic.",
            expected="misprint",
            correction_note=r"the $t<0$ branch is unstable except the arc $t\in(-c^{1/3},-1/c)$ (or "
            r"$(-1/c,-c^{1/3})$), which is stable",
            method="linearisation, exact",
        ),
        Claim(
            id="diagram.stab1",
            label=None,
            section="2.2",
            title="Class I (Delone): elliptic",
            printed_latex=r"\text{Delone solution}: k^2=0",
            printed=Formula(coef=-8),
            decide=decide_stability_I,
            perturb=lambda fm: fm.replace(coef=8),
            conventions=CONV,
            statement="tr(J²) = −8{k1, k2}² ≤ 0 on k1 = k2 = 0 (K = F3): the Delone periodic solutions are "
            "elliptic (F3 ≥ 0 has its minimum there).",
            method="identity",
        ),
    ]


CLAIMS = _claims()


# --- class I range and the t-gap of g2p4f* (added) --------------------------------------------------


def decide_classI(fm: Formula) -> Check:
    """On k1 = k2 = 0 (solved: γ1 = −(M1² − M2²)/2, γ2 = −M1M2) and |γ| = 1:
    h − c² = (M1γ3 + M3(M1² + M2²)/2)² − H·(|γ|² − 1) (Lagrange's identity): h ≥ c²."""
    from ..tops import kovalevskaya

    top = kovalevskaya(1)
    M1, M2, M3, g1, g2, g3 = B.X6
    sub = {g1: -(M1**2 - M2**2) / 2, g2: -M1 * M2}
    H = top.H.as_expr().subs(sub)
    F1 = (M1 * g1 + M2 * g2 + M3 * g3).subs(sub)
    F2 = (g1**2 + g2**2 + g3**2).subs(sub)
    sq = (M1 * g3 + M3 * (M1**2 + M2**2) / 2) ** 2
    d = sp.expand(H - fm["lower"].subs(c, F1) - sq + H * (F2 - 1))
    return Check(
        d == 0,
        _poly_cert(
            d,
            "H − lower(F1) − (M1γ3 + M3(M1²+M2²)/2)² + H(|γ|² − 1) on the "
            "Delone set (k1 = k2 = 0 solved for γ1, γ2).",
        ),
    )


def _gap_ok(gap, sign: int) -> tuple[bool, str]:
    """Is ``gap`` (a sympy Interval in t, endpoints in c) exactly the non-physical parameter interval
    adjacent to t = 0 on the class-IV families, for c of the given sign?"""
    C = sp.Symbol("C", positive=True)
    w = sp.Symbol("w", positive=True)
    cv = sign * C
    true_gap = sp.Interval.open(0, cv) if sign > 0 else sp.Interval.open(cv, 0)
    given = gap.subs(c, cv) if gap != sp.S.EmptySet else sp.S.EmptySet
    same = given == true_gap
    # proof that true_gap is non-physical: t = c·s, s = 1/(1 + w) ∈ (0, 1): |t| < |c|, q(±1) < 0
    tv = cv / (1 + w)
    q = lambda x_: x_**2 + tv**2 * x_ - (1 + cv * tv)
    neg = all(sp.factor(q(e)).is_negative for e in (-1, 1))
    # and the endpoints' outside neighbours are physical: t = c(1 + w) (|t| > |c|), and t = −c·w
    # small: q(vertex) = −k² < 0 with q(−1), q(1) > 0 for w < 1
    t2 = -cv * w / (1 + w)  # opposite side of 0, |t2| < |c|
    q2 = lambda x_: x_**2 + t2**2 * x_ - (1 + cv * t2)
    pos_side = all(sp.factor(q2(e)).is_positive for e in (-1, 1))
    msg = (
        f"c {'>' if sign > 0 else '<'} 0: gap (0, c) or (c, 0) non-physical (q(±1) < 0: {neg}); "
        f"printed gap {gap} vs {true_gap}: {same}; q(±1) > 0 on the other side: {pos_side}"
    )
    return bool(same and neg), msg


def decide_t_ranges(fm: Formula) -> Check:
    ok1, m1 = _gap_ok(fm["gap_pos"], 1)
    ok2, m2 = _gap_ok(fm["gap_neg"], -1)
    return Check(
        ok1 and ok2,
        _poly_cert(
            0 if ok1 and ok2 else 1,
            m1 + "; " + m2 + ". Physical = a real state of the route-2 class-IV "
            "families (S'': |t| ≥ |c|; S: a root of a² + t²a − (1 + ct) in [−1, 1]).",
        ),
    )


CLAIMS += [
    Claim(
        id="diagram.classI",
        label="g2p4f3",
        section="2.2",
        title="Class I (Delone): k² = 0, h ≥ c²",
        printed_latex=r"k^2=0, $h>c^2$",
        printed=Formula(lower=c**2),
        decide=decide_classI,
        perturb=lambda fm: fm.replace(lower=2 * c**2),
        conventions=CONV,
        statement="On the Delone set h − c² is a square (modulo |γ|² = 1): h ≥ c², equality where "
        "M1γ3 + M3(M1² + M2²)/2 = 0 (the vertex); the printed strict '>' excludes only that.",
        method="identity after solving k1 = k2 = 0 for γ1, γ2",
    ),
    Claim(
        id="diagram.g2p4f*.t",
        label="g2p4f*",
        section="2.2",
        title="Class IV: the t-ranges",
        printed_latex=r"t\in (-\infty,\,0) \cup (c,\,+\infty), \t{for} c>0,\quad "
        r"t\in (-\infty,\,+\infty) \setminus \{0 \}, \t{for} c < 0",
        printed=Formula(gap_pos=sp.Interval.open(0, c), gap_neg=sp.S.EmptySet),
        corrected=Formula(gap_pos=sp.Interval.open(0, c), gap_neg=sp.Interval.open(c, 0)),
        decide=decide_t_ranges,
        perturb=lambda fm: fm.replace(gap_pos=sp.Interval.open(0, 2 * c)),
        conventions=CONV,
        hypotheses=(
            "physical: realised on the route-2 class-IV families",
            "only the gap next to t = 0 is decided here",
        ),
        statement="For c > 0 the parameter interval (0, c) is not realised; for c < 0 (the mirror image "
        "t → −t, c → −c) the interval (c, 0) is not realised, so 'R \\ {0}' is wrong.",
        expected="misprint",
        correction_note=r"t\in(-\infty,+\infty)\setminus\{0\} \to t\in(-\infty,c)\cup(0,+\infty) for c<0",
    ),
]


def witness_routes(fm: Formula):
    """mpmath witness of completeness: random critical points of the *full* Lagrange system
    d(H + λF3 + μF1 + νF2) = 0, |γ| = 1 (two random affine cuts make them isolated; Newton at
    40 digits), off the slices S, S''; each must lie on one factor of the route-1 locus of fm["P"]."""
    import random

    import mpmath as mp

    from ..claims import Witness
    from ..tops import kovalevskaya

    mp.mp.dps = 40
    top = kovalevskaya(1)
    X = B.X6
    H, F3 = top.H.as_expr(), top.integrals["F3"].as_expr()
    lam_, mu_, nu_ = sp.symbols("lam mu nu")
    F1 = X[0] * X[3] + X[1] * X[4] + X[2] * X[5]
    F2 = X[3] ** 2 + X[4] ** 2 + X[5] ** 2
    K = H + lam_ * F3 + mu_ * F1 + nu_ * F2
    vars_ = list(X) + [lam_, mu_, nu_]
    eqs = [sp.diff(K, x_) for x_ in X] + [F2 - 1]
    polys = [
        sp.lambdify((h, c, k2), q.as_expr(), "mpmath")
        for q in B.kovalevskaya_route1(fm["P"]).polys()
    ]
    HF = sp.lambdify(X, [H, F1, F3], "mpmath")
    rng = random.Random(5)
    worst, n, off = mp.mpf(0), 0, 0
    f0 = sp.lambdify(vars_, eqs, "mpmath")
    J0 = sp.lambdify(vars_, sp.Matrix(eqs).jacobian(vars_), "mpmath")
    for _ in range(12):
        w = [[mp.mpf(rng.uniform(-1, 1)) for _ in range(10)] for _ in range(2)]

        def fun(*q, w=w):
            return list(f0(*q)) + [sum(wi * qi for wi, qi in zip(ww[:9], q)) + ww[9] for ww in w]

        def jac(*q, w=w):
            return mp.matrix(J0(*q).tolist() + [ww[:9] for ww in w])

        x0 = [mp.mpf(rng.uniform(-1.5, 1.5)) for _ in range(9)]
        try:  # Newton at low precision, then refined at 40 digits (mpmath only witnesses)
            with mp.workdps(15):
                sol = mp.findroot(fun, x0, J=jac, tol=mp.mpf(10) ** -12, maxsteps=40)
            sol = mp.findroot(
                fun, [mp.mpf(sol[i]) for i in range(9)], J=jac, tol=mp.mpf(10) ** -30, maxsteps=10
            )
        except (ZeroDivisionError, ValueError):
            continue
        pt = [sol[i] for i in range(6)]
        if any(abs(mp.im(v_)) > mp.mpf(10) ** -25 for v_ in pt):
            continue
        pt = [mp.re(v_) for v_ in pt]
        hv, cv, kv = HF(*pt)
        scale = 1 + abs(hv) ** 4 + abs(cv) ** 4 + abs(kv) ** 3
        r = min(abs(p(hv, cv, kv)) for p in polys) / scale
        worst = max(worst, r)
        n += 1
        off += not (
            (abs(pt[1]) < 1e-12 and abs(pt[4]) < 1e-12)
            or (abs(pt[2]) < 1e-12 and abs(pt[5]) < 1e-12)
        )
    tol = mp.mpf(10) ** -20
    return Witness(
        "random critical points of the full Lagrange system (Newton, 40 digits)",
        40,
        mp.nstr(worst, 5),
        mp.nstr(tol, 3),
        bool(n >= 3 and worst < tol),
        f"{n} critical points found, {off} of them off the slices S, S''; the largest distance "
        "to the nearest route-1 factor (scaled) is max_residual",
    )


CLAIMS = [replace(cl, witness=witness_routes) if cl.id == "diagram.routes" else cl for cl in CLAIMS]
