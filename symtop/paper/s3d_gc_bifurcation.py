"""Section 3.2 (Figure gb1): the Goryachev–Chaplygin bifurcation diagram on the plane (f, h).

Conventions: x = 1, |γ| = 1, (M, γ) = 0, h = H, f = F.  Route 1: multiple roots of the proven
P1(u), P2(v) (symtop.separation); route 2: rank drop of (H, F, F1, F2) on S = {M2 = γ2 = 0}.
"""

from __future__ import annotations

import sympy as sp

from .. import bifurcation as B
from ..algebra import certificates as cert
from ..algebra.rings import ring_of
from ..claims import Check, Claim, Formula

h, f, t, u, v = B.h, B.f, B.t, B.u, B.v
rho = sp.Symbol("rho")
CONV = ("x = 1", "|γ| = 1", "(M, γ) = 0", "h = H", "f = F")


def _cert(ok: bool, summary: str):
    R = ring_of(("h", "f"))
    return cert.identity(R.zero if ok else R.one, summary)


def _route2():
    return [cp.image for cp in B.chaplygin_route2()["components"] if cp.image is not None]


def decide_routes(fm: Formula) -> Check:
    L1 = B.chaplygin_route1(fm["P1"], fm["P2"])
    ag = B.agreement(L1.polys(), _route2())
    ok = ag["agree"] and set(L1.branches) == {"I", "II", "III"}
    return Check(
        ok,
        _cert(
            ok,
            f"route 1: {{{', '.join(f'{n}: {q.as_expr()}' for n, q in L1.branches.items())}}}"
            f" extra {[str(q.as_expr()) for q in L1.extra]}; route 2 (S, (M, γ) = 0): "
            f"{[str(q.as_expr()) for q in _route2()]}; only 1: "
            f"{[str(q.as_expr()) for q in ag['only_route1']]}, only 2: "
            f"{[str(q.as_expr()) for q in ag['only_route2']]}",
        ),
    )


def _perturb_P1(fm: Formula) -> Formula:
    return fm.replace(P1=sp.expand(fm["P1"] + u**2 * h / 4))


def decide_branches(fm: Formula) -> Check:
    """The printed parametrisations' implicit equations (Res_t) are the route-2 factors, and f = 0."""
    r2 = _route2()
    imp = []
    for kh, kf in (("II_h", "II_f"), ("III_h", "III_f")):
        r = sp.resultant(sp.expand(fm[kh] - h), sp.expand(fm[kf] - f), t)
        imp.append(B._prim(r, (h, f)))
    ok = B._prim(fm["I"], (h, f)) in r2 and all(q in r2 for q in imp)
    return Check(
        ok,
        _cert(
            ok,
            f"implicit: {[str(q.as_expr()) for q in imp]}; route 2: {[str(q.as_expr()) for q in r2]}",
        ),
    )


def decide_ranges(fm: Formula) -> Check:
    """Ranges realised by the route-2 families: I: h + 1 = 2ρ² (γ = (1, 0, 0)) ≥ 0 = printed
    bound; II: γ1 = (1 + ρ²)/(3ρ² − 1) ∈ [−1, 1] iff ρ² ≥ 1, t = 0 at ρ = 1, h → ∞;
    III: γ1 = (1 − ρ²)/(3ρ² + 1) ∈ [−1, 1] for all ρ, t = 0 at ρ = 0, h → ∞ (both signs of f by
    γ3 → −γ3, ρ → −ρ): every t ∈ R."""
    fam = B.chaplygin_families()
    a2, a3 = fam["II"]["a"], fam["III"]["a"]
    from ..tops import goryachev_chaplygin

    H = goryachev_chaplygin(1).H.as_expr()
    hI = sp.expand(H.subs({B.M1: 0, B.M2: 0, B.M3: rho, B.g1: 1, B.g2: 0, B.g3: 0}))
    ok_I = sp.expand(hI - fm["I_min"] - 2 * rho**2) == 0
    p = sp.Symbol("p", positive=True)  # p = ρ² − 1 ≥ 0 (II), p = ρ² ≥ 0 (III)
    II_in = all(sp.simplify(e.subs(rho**2, 1 + p)).is_nonnegative for e in (1 - a2, 1 + a2))
    III_in = all(sp.simplify(e.subs(rho**2, p)).is_nonnegative for e in (1 - a3, 1 + a3))
    Bm, Bb = B.a_, B.b_
    pt = fam["II"]["point"]
    vals = [B._mod_circle(V.subs(pt)) for V in (H,)]
    h_II_0 = sp.simplify(vals[0].subs(Bm, a2).subs(rho, 1))
    h_III_0 = sp.simplify(B._mod_circle(H.subs(fam["III"]["point"])).subs(Bm, a3).subs(rho, 0))
    del Bb
    ok = bool(ok_I and II_in and III_in and h_II_0 == fm["II_h0"] and h_III_0 == fm["III_h0"])
    return Check(
        ok,
        _cert(
            ok,
            f"I: h = {hI} (γ1 = 1); II: 1 ∓ γ1 = {sp.factor(1 - a2)}, {sp.factor(1 + a2)}; "
            f"III: {sp.factor(1 - a3)}, {sp.factor(1 + a3)}; h at t = 0: II {h_II_0}, III {h_III_0}",
        ),
    )


def decide_stability(fm: Formula) -> Check:
    fam = B.chaplygin_families()
    s2 = sp.sign(fam["II"]["beta2_rho"])
    s3 = sp.sign(fam["III"]["beta2_rho"])
    crit = fam["II"]["critical"] and fam["III"]["critical"]  # X_K = 0 at the family points
    ok = bool(crit and s2 == fm["II"] and s3 == fm["III"])
    return Check(
        ok,
        _cert(
            ok,
            f"β² = tr(J²)/2 on II: {fam['II']['beta2_rho']} (λ = {fam['II']['lam_rho']}); "
            f"on III: {fam['III']['beta2_rho']} (λ = {fam['III']['lam_rho']}); β² > 0 hyperbolic "
            "(unstable), β² < 0 elliptic (stable).",
        ),
    )


def _claims():
    from ..separation import chaplygin_P1, chaplygin_P2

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
            method="resultant in t; comparison with route 2",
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
            method="exact rational identities",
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
