"""Section 3.2 (Figure gb1): the Goryachev–Chaplygin bifurcation diagram on the plane (f, h).

Conventions: x = 1, |γ| = 1, (M, γ) = 0, h = H, f = F.  Route 1: multiple roots of the proven
P1(u), P2(v) (symtop.theory.chaplygin_variables); route 2: rank drop of (H, F, F1, F2) on S = {M2 = γ2 = 0}.
"""

from __future__ import annotations

import sympy as sp

from symtop.algebra import certificates as cert
from symtop.algebra.rings import ring_of
from symtop.theory import bifurcation as B
from symtop.claims import Check, Claim, Formula

h, f, t, u, v = B.h, B.f, B.t, B.u, B.v
rho = sp.Symbol("rho")
CONV = ("x = 1", "|γ| = 1", "(M, γ) = 0", "h = H", "f = F")


def _route2():
    return [cp.image for cp in B.chaplygin_route2()["components"] if cp.image is not None]


def decide_routes(fm: Formula) -> Check:
    """Route 1 (multiple roots of P1, P2) versus route 2 (rank drop on S): the same irreducible
    factors; certificate: the products of the normalised factors are equal (identity)."""
    L1 = B.chaplygin_route1(fm["P1"], fm["P2"])
    r1, r2 = L1.polys(), _route2()
    ag = B.agreement(r1, r2)
    R = ring_of(("h", "f"))
    prod1, prod2 = R.one, R.one
    for q in r1:
        prod1 *= R.from_expr(q.as_expr())
    for q in r2:
        prod2 *= R.from_expr(q.as_expr())
    ok = ag["agree"] and set(L1.branches) == {"I", "II", "III"}
    summary = (
        f"route 1: {{{', '.join(f'{n}: {q.as_expr()}' for n, q in L1.branches.items())}}}"
        f" extra {[str(q.as_expr()) for q in L1.extra]}; route 2 (S, (M, γ) = 0): "
        f"{[str(q.as_expr()) for q in r2]}; only 1: "
        f"{[str(q.as_expr()) for q in ag['only_route1']]}, only 2: "
        f"{[str(q.as_expr()) for q in ag['only_route2']]}. The products of the normalised factors "
        "differ by the polynomial shown (0: identical loci)."
    )
    cer = cert.equal_products(r1, r2, ("h", "f"), summary)
    return Check(bool(ok and cer.kind == "identity" and cer.recheck()), cer)


def _perturb_P1(fm: Formula) -> Formula:
    return fm.replace(P1=sp.expand(fm["P1"] + u**2 * h / 4))


def decide_branches(fm: Formula) -> Check:
    """I: the printed f = 0 is the route-2 factor f; II, III: the route-2 factor of that name
    vanishes identically on the printed parametrisation (h(t), f(t)) (identities in Q[t])."""
    r2 = _route2()
    named = {B.name_chaplygin(q): q for q in r2}
    lcI = sp.Poly(fm["I"], h, f).LC() / named["I"].LC()
    parts = [cert.minus(fm["I"], sp.Mul(lcI, named["I"].as_expr(), evaluate=False))]
    for name, kh, kf in (("II", "II_h", "II_f"), ("III", "III_h", "III_f")):
        q = named[name].as_expr()
        parts.append(q.subs({h: sp.UnevaluatedExpr(fm[kh]), f: sp.UnevaluatedExpr(fm[kf])}))
    cer = cert.vanishing(
        parts,
        "Identities: printed I = f (the route-2 factor); the route-2 factors "
        f"II: {named['II'].as_expr()}, III: {named['III'].as_expr()} vanish at the printed "
        "(h(t), f(t)).",
        names=("t", "h", "f"),
    )
    return Check(cer.kind == "identity", cer)


def decide_ranges(fm: Formula) -> Check:
    """Ranges realised by the route-2 families: I: h − I_min = 2ρ² (γ = (1, 0, 0), identity);
    II: γ1 = (1 + ρ²)/(3ρ² − 1) ∈ [−1, 1] for ρ² = 1 + p, p ≥ 0 (sign); III: γ1 = (1 − ρ²)/(3ρ² + 1)
    ∈ [−1, 1] for ρ² = p ≥ 0 (sign); h = II_h0 at ρ = 1 (t = 0), h = III_h0 at ρ = 0 (identities);
    h → ∞ as ρ → ∞ and f → −f under γ3 → −γ3, ρ → −ρ: every t ∈ R."""
    fam = B.chaplygin_families()
    a2, a3 = fam["II"]["a"], fam["III"]["a"]
    from symtop.bodies.tops import goryachev_chaplygin

    H = goryachev_chaplygin(1).H.as_expr()
    hI = sp.expand(H.subs({B.M1: 0, B.M2: 0, B.M3: rho, B.g1: 1, B.g2: 0, B.g3: 0}))
    P, p = sp.Symbol("P"), sp.Symbol("p")
    signs = [B.even_in(e, rho, P).subs(P, 1 + p) for e in (1 - a2, 1 + a2)]
    signs += [B.even_in(e, rho, P).subs(P, p) for e in (1 - a3, 1 + a3)]
    sg = cert.signed(
        signs,
        [p],
        "1 ∓ γ1 on II with ρ² = 1 + p and on III with ρ² = p (p ≥ 0): γ1 ∈ [−1, 1], the family is "
        "real for all such ρ.",
    )
    h_II = B.mod_circle(H.subs(fam["II"]["point"])).subs(B.a_, a2)
    h_III = B.mod_circle(H.subs(fam["III"]["point"])).subs(B.a_, a3)
    idI = cert.vanishing_at(
        [H - fm["I_min"] - 2 * rho**2],
        {B.M1: 0, B.M2: 0, B.M3: rho, B.g1: 1, B.g2: 0, B.g3: 0},
        f"I: H − I_min = 2ρ² at M = (0, 0, ρ), γ = (1, 0, 0) (h = {hI}).",
        (rho,),
    )
    pII = cert.vanishing_at(
        [h_II - fm["II_h0"]], {rho: 1}, "II: h − II_h0 = 0 at ρ = 1 (t = 0)", (rho,)
    )
    pIII = cert.vanishing_at(
        [h_III - fm["III_h0"]], {rho: 0}, "III: h − III_h0 = 0 at ρ = 0 (t = 0)", (rho,)
    )
    for x_ in (idI, pII, pIII):
        if x_.kind != "identity":
            return Check(False, x_)
    ok = cert.proves(sg, idI, pII, pIII)
    return Check(bool(ok), sg.with_parts(idI, pII, pIII) if sg.kind == "sign" else sg)


def decide_stability(fm: Formula) -> Check:
    """β² = tr(J²)/2 on the critical families II, III (X_K = 0 there): printed sign·β² > 0
    (sign certificate; +1 = hyperbolic/unstable, −1 = elliptic/stable)."""
    fam = B.chaplygin_families()
    crit = fam["II"]["critical"] and fam["III"]["critical"]  # X_K = 0 at the family points
    b2, b3 = fam["II"]["beta2_rho"], fam["III"]["beta2_rho"]
    summary = (
        f"β² = tr(J²)/2 on II: {b2} (λ = {fam['II']['lam_rho']}); on III: {b3} (λ = "
        f"{fam['III']['lam_rho']}); X_K = 0 on both: {crit}. Printed signs II = {fm['II']}, "
        f"III = {fm['III']} (β² > 0 hyperbolic/unstable, β² < 0 elliptic/stable)."
    )
    parts = [fm["II"] * b2, fm["III"] * b3]
    sg = cert.signed(
        parts,
        sorted({x_.name for e in parts for x_ in sp.sympify(e).free_symbols}),
        summary + " Printed sign · β² > 0.",
        strict=True,
    )
    if sg.kind == "sign":
        return Check(bool(crit and cert.proves(sg)), sg)
    bad = [
        -e
        for e in parts
        if cert.signed([-e], [x_.name for x_ in sp.sympify(e).free_symbols], "", strict=True).kind
        == "sign"
    ]
    return Check(
        False,
        cert.signed(
            bad,
            sorted({x_.name for e in bad for x_ in sp.sympify(e).free_symbols}),
            summary + " FAILS: −(printed sign)·β² > 0 for the part(s) shown.",
            strict=True,
        )
        if bad
        else sg,
    )


def _claims():
    from symtop.theory.chaplygin_variables import chaplygin_P1, chaplygin_P2

    P1, P2 = chaplygin_P1(u, h, f, 1), chaplygin_P2(v, h, f, 1)
    return [
        Claim(
            id="diagram.gc.routes",
            label="gb1",
            section="3.2",
            title="GC: multiple roots of P1, P2 = rank drop of (H, F)",
            printed_latex=r"\text{Using functions $P_1(u),\,P_2(v)$ and the condition of multiplicity of these "
            r"polynomials' roots it is easy to construct the bifurcation diagram}",
            printed=Formula(P1=P1, P2=P2),
            decide=decide_routes,
            perturb=_perturb_P1,
            conventions=CONV,
            hypotheses=("route 2: critical points on S = {M2 = γ2 = 0}",),
            statement="The multiple-root locus of the proven P1, P2 (x = 1) and the rank-drop locus on S "
            "have the same irreducible factors f, 8(h ∓ 1)³ − 27f².",
            method="discriminants/resultants, factorisation over Q",
        ),
        Claim(
            id="diagram.gc.branches",
            label="gb1",
            section="3.2",
            title="GC branches I, II, III",
            printed_latex=r"\t {I}. & f=0, \q h > -1, \\ \t {II}. & h =\frac 32 t^2+1, & f=t^3, \\ "
            r"\t {III}. & h =\frac 32 t^2-1, & f=t^3",
            printed=Formula(
                I=f,
                II_h=sp.Rational(3, 2) * t**2 + 1,
                II_f=t**3,
                III_h=sp.Rational(3, 2) * t**2 - 1,
                III_f=t**3,
            ),
            decide=decide_branches,
            perturb=lambda fm: fm.replace(II_h=sp.Rational(3, 2) * t**2 + 2),
            conventions=CONV,
            method="identities: the route-2 factors vanish on the printed parametrisations",
        ),
        Claim(
            id="diagram.gc.ranges",
            label="gb1",
            section="3.2",
            title="GC ranges: h > −1 (I), t ∈ R (II, III)",
            printed_latex=r"f=0, \q h > -1, \quad t\in (-\infty, \, + \infty)",
            printed=Formula(I_min=-1, II_h0=1, III_h0=-1),
            decide=decide_ranges,
            perturb=lambda fm: fm.replace(I_min=0),
            conventions=CONV,
            hypotheses=("the realising states are the route-2 families on S",),
            method="sign certificates (ρ² = 1 + p, ρ² = p) and identities at ρ = 0, 1",
        ),
        Claim(
            id="diagram.gc.stability",
            label="gb1",
            section="3.2",
            title="GC: III stable, II unstable",
            printed_latex=r"\text{the unstable solutions (and the separatrices to them) $D_2$ and $F_2$}",
            printed=Formula(II=1, III=-1),
            decide=decide_stability,
            perturb=lambda fm: fm.replace(II=-1),
            conventions=CONV + ("β² = tr(J²)/2, K = H + λF",),
            statement="β² = 12 on branch II (hyperbolic), −12 on branch III (elliptic).",
            method="linearisation, exact",
        ),
    ]


CLAIMS = _claims()
