"""Section 2.2 (Figure k1, Appelrot classes) and 2.3 (energy intervals): the Kovalevskaya diagram.

Certificates: every decision issues what it exactly shows — stacked identities (Tuples of rational
functions, stored unexpanded), ideal membership, ``sign`` certificates after a substitution stated in
the summary (c² = C ≥ 0, γ1 = (1 − w)/(1 + w), t = c(1 + w), …), with further certificates as its
``parts`` (``Certificate.with_parts``; ``recheck`` re-checks them all); a failure shows a nonzero residue,
a sign certificate of the opposite, or an exact counterexample.

Conventions: x = 1, |γ| = 1, c = (M, γ), k² = F3.  Route 1 = multiple roots of the proven P(s)
(imported from symtop.theory.kovalevskaya_variables); route 2 = rank drop of (H, F3, F1, F2) on the reversor slices
S = {M2 = γ2 = 0}, S'' = {M3 = γ3 = 0} (see symtop.theory.bifurcation).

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

from dataclasses import replace as dc_replace

import sympy as sp

from symtop.theory import bifurcation as B
from symtop.algebra import certificates as cert
from symtop.algebra.rings import ring_of
from symtop.claims import Check, Claim, Formula, replace

h, c, k2, t, s = B.h, B.c, B.k2, B.t, B.s
a = B.a_
CONV = ("x = 1", "|γ| = 1", "c = (M, γ)", "k² = F3", "h = H")
GENS = ("h", "c", "k2")


def _route2_polys():
    return B.route2_locus(B.kovalevskaya_route2()["components"])


# --- routes agree ---------------------------------------------------------------------------------


def decide_routes(fm: Formula) -> Check:
    """Route 1 on the given P(s) versus route 2 (rank drop): the same irreducible factors."""
    L1 = B.kovalevskaya_route1(fm["P"])
    r1 = L1.polys()
    r2 = _route2_polys()
    ag = B.agreement(r1, r2)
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
    cer = cert.equal_products(r1, r2, GENS, summary)
    ok = ag["agree"] and set(L1.branches) == {"I", "II+III", "IV"} and cer.kind == "identity"
    return Check(bool(ok and cer.recheck()), cer)


def _perturb_P(fm: Formula) -> Formula:
    """Change one coefficient of P(s): c²/16 → c²/8 in the cubic factor."""
    P = sp.expand(fm["P"])
    return fm.replace(P=sp.expand(P + sp.Poly(P, s).nth(0)))


def _P_proven():
    from symtop.paper.sec2_1_kovalevskaya_variables import KOVALEVSKAYA_P_PRINTED
    from symtop.theory.kovalevskaya_variables import kovalevskaya_P

    return KOVALEVSKAYA_P_PRINTED, kovalevskaya_P(h, c, k2)


# --- g2p4f8 and class II ranges -------------------------------------------------------------------


def _fam_h(name):
    comp = [cp for cp in B.kovalevskaya_route2()["components"] if cp.what.startswith(name)]
    return comp


def _h_on(comp):
    from symtop.bodies.tops import kovalevskaya

    H = kovalevskaya(1).H.as_expr()
    return B.mod_circle(H.subs(comp.parametrisation))


def decide_f8(fm: Formula) -> Check:
    """(h − c²)² = k² is the route-2 II+III factor; on both II+III families of route 2,
    upper − h = u·g²/d with g linear in γ1 = a and u·d ≥ 0 (as a function of C = c² ≥ 0), so
    h ≤ upper with equality at the root a0 of g; a0 ∈ [−1, 1] on one family for every c ≠ 0
    because (1 − a0²)(1 − a0'²) = −(square)·(one-signed)."""
    iip = next(q for q in _route2_polys() if B.name_kovalevskaya(q) == "II+III")
    bp = sp.Poly(sp.expand(fm["branch"]), h, c, k2)
    ids = [fm["branch"] - bp.LC() / iip.LC() * iip.as_expr()]
    comps = [cp for cp in B.kovalevskaya_route2()["components"] if cp.what.startswith("II+III")]
    C = sp.Symbol("C")
    signs, roots, lines, ok = [], [], [], True
    for cp in comps:
        hh = _h_on(cp)
        u_, g_, d_, _ = B.square_times(fm["upper"] - hh, (a, c))
        ids.append(fm["upper"] - hh - u_ * g_**2 / d_)
        ud = B.even_in(u_ * d_, c, C)
        gl = sp.Poly(g_, a)
        if ud is None or ud.free_symbols - {C} or gl.degree() != 1:
            num = sp.Poly(sp.expand(sp.numer(sp.together(fm["upper"] - hh))), a)
            disc = (
                sp.expand(sp.discriminant(num.as_expr(), a)) if num.degree() == 2 else num.as_expr()
            )
            return Check(
                False,
                cert.nonzero(
                    ring_of(tuple(sorted(x_.name for x_ in disc.free_symbols)) or ("c",)).from_expr(
                        disc
                    ),
                    f"{cp.slice}: upper − h = ({u_})·({g_})²/({d_}) is not a square in γ1 times a "
                    "one-signed factor: the discriminant in γ1 of its numerator (shown) is not 0, "
                    "so the printed upper bound is not attained on this family.",
                ),
            )
        signs.append(ud)
        roots.append(-gl.nth(0) / gl.nth(1))
        lines.append(f"{cp.slice}: upper − h = ({u_})·({g_})²/({d_}), double root γ1 = {roots[-1]}")
    if ok and len(roots) == 2:
        prod = (1 - roots[0] ** 2) * (1 - roots[1] ** 2)
        u_, g_, d_, _ = B.square_times(-prod, (c,))
        ids.append(prod + u_ * g_**2 / d_)
        ud = B.even_in(u_ * d_, c, C)
        if ud is None or ud.free_symbols - {C}:
            ok = False
        else:
            signs.append(ud)
        lines.append(f"(1 − a0²)(1 − a0'²) = −({u_})·({g_})²/({d_}) ≤ 0: one a0 ∈ [−1, 1]")
    else:
        ok = False
    idc = cert.vanishing(
        ids,
        "Identities: the printed branch is (a multiple of) the route-2 II+III factor; on each II+III "
        "family upper − h(γ1, c) = u·g²/d; (1 − a0²)(1 − a0'²) = −u·g²/d. "
        + "; ".join(lines)
        + ".",
    )
    sgc = cert.signed(signs, [C], "The factors u·d (C = c² ≥ 0), so u·g²/d ≥ 0 for c ≠ 0.")
    ok = ok and cert.proves(idc, sgc)
    return Check(bool(ok), idc.with_parts(sgc) if idc.kind == "identity" else idc)


def decide_class2(fm: Formula) -> Check:
    """On both II+III families h − lower ≥ 0 for γ1 = a = (1 − w)/(1 + w) ∈ (−1, 1] (w ≥ 0; a = −1
    by continuity) and c² = C ≥ 0, with equality at a = 1 (w = 0); upper = c² (vertex)."""
    comps = [cp for cp in B.kovalevskaya_route2()["components"] if cp.what.startswith("II+III")]
    C, w = sp.Symbol("C"), sp.Symbol("w")
    ids = [cert.minus(fm["upper"], c**2)]
    at1 = []
    signs, ok = [], True
    for cp in comps:
        hh = _h_on(cp)
        D = hh - fm["lower"]
        at1.append(D)
        e = B.even_in(sp.together(D.subs(a, (1 - w) / (1 + w))), c, C)
        if e is None:
            ok = False
        else:
            signs.append(e)
    sgc = cert.signed(
        signs,
        [C, w],
        "h − lower on the II+III families on S and S'' with γ1 = (1 − w)/(1 + w), c² = C.",
    )
    idc = cert.vanishing(ids, "Identity: upper − c² = 0 (the class-II upper end is the vertex).")
    pc = cert.vanishing_at(
        at1, {a: 1}, "h − lower vanishes at γ1 = 1 on S and S'' (the minimum is attained).", (a, c)
    )
    for x_ in (idc, pc):
        if x_.kind != "identity":
            return Check(False, x_)
    ok = ok and cert.proves(idc, pc, sgc)
    return Check(bool(ok), sgc.with_parts(pc, idc) if sgc.kind == "sign" else sgc)


# --- g2p4f* and its c = 0 forms ---------------------------------------------------------------------


def decide_f_star(fm: Formula) -> Check:
    """The curve lies on the route-2 class-IV factor and is the image of the S'' family M2 = 0
    with γ1 = c/t (identities)."""
    iv = [q for q in _route2_polys() if B.name_kovalevskaya(q) == "IV"]
    if not iv:
        return Check(False, cert.undecided("no class IV factor in route 2"))
    res = iv[0].as_expr().subs({h: fm["h"], k2: fm["k2"]}, simultaneous=True)
    comp = next(
        cp for cp in B.kovalevskaya_route2()["components"] if cp.what.startswith("IV: M2 = 0")
    )
    from symtop.bodies.tops import kovalevskaya

    top = kovalevskaya(1)
    vals = [
        B.mod_circle(V.subs(comp.parametrisation)).subs(a, c / t)
        for V in (top.H.as_expr(), top.integrals["F3"].as_expr())
    ]
    cer = cert.vanishing(
        [res, vals[0] - fm["h"], vals[1] - fm["k2"]],
        "Identities in Q(c, t): IV(h(t), c, k²(t)) = 0, and H, F3 on the family "
        "M2 = M3 = γ3 = 0, M1 = t, γ1 = c/t equal the printed h(t), k²(t).",
    )
    return Check(cer.kind == "identity", cer)


def decide_c0_forms(fm: Formula) -> Check:
    """Every printed c = 0 equation p divides the c = 0 class-IV polynomial IV(h, 0, k²):
    IV(h, 0, k²) − p·q = 0 (division with zero remainder; the printed p are irreducible)."""
    iv = next(q for q in _route2_polys() if B.name_kovalevskaya(q) == "IV")
    iv0 = sp.expand(iv.as_expr().subs(c, 0))
    parts, lines = [], []
    for kk in fm:
        qs, r = sp.div(iv0, sp.expand(fm[kk]), h, k2)
        parts.append(iv0 - qs * fm[kk] if r == 0 else r)
        lines.append(f"{kk}: {fm[kk]}" + ("" if r == 0 else f" leaves the remainder {r}"))
    cer = cert.vanishing(
        parts,
        f"IV(h, 0, k²) = {sp.factor(iv0)}; each printed equation p divides it: "
        f"IV(h, 0, k²) − p·q = 0 (a nonzero part is the remainder of the division). "
        + "; ".join(lines),
        names=("h", "k2"),
    )
    return Check(cer.kind == "identity", cer)


def decide_meet(fm: Formula) -> Check:
    """The two c = 0 components k² = 1 and h² = k² − 1 meet exactly at the printed point: both
    vanish there, and (h − h0)², k² − k0 lie in the ideal of the two (radical membership)."""
    iv = next(q for q in _route2_polys() if B.name_kovalevskaya(q) == "IV")
    comps = [q.as_expr() for q in B.irreducible_factors(iv.as_expr().subs(c, 0), (h, k2))]
    pt = {h: fm["h"], k2: fm["k2"]}
    R = ring_of(("h", "k2"))
    gens = [R.from_expr(q) for q in comps]
    certs = []
    for target, pw in ((h - fm["h"], 2), (k2 - fm["k2"], 1)):
        qs, r = sp.reduced(sp.expand(target**pw), comps, h, k2, order="lex")
        if r != 0:
            return Check(
                False,
                cert.nonzero(
                    R.from_expr(sp.expand(r)),
                    f"({target})^{pw} is not in the ideal of {comps}: the remainder of the division "
                    f"is {r}; the point {pt} is not the common point.",
                ),
            )
        certs.append(
            cert.membership(
                R.from_expr(sp.expand(target)),
                gens,
                [R.from_expr(sp.expand(q)) for q in qs],
                f"({target})^{pw} ∈ ({', '.join(map(str, comps))}).",
                power=pw,
            )
        )
    on = cert.vanishing_at(comps, pt, f"both components {comps} vanish at {pt}", ("h", "k2"))
    ok = cert.proves(on, *certs)
    return Check(bool(ok), certs[0].with_parts(certs[1], on) if on.kind == "identity" else on)


# --- special values of c ---------------------------------------------------------------------------


def decide_delone_contact(fm: Formula) -> Check:
    """c⁴ = the printed value is a zero of disc_h IV(h, c, 0) (tangency of the class-IV curve with
    the Delone line k² = 0): c⁴ − value divides the discriminant."""
    iv = B.iv_implicit().as_expr()
    disc = sp.expand(sp.discriminant(sp.expand(iv.subs(k2, 0)), h))
    dv = sp.expand(c**4 - fm["c4"])
    qs, r = sp.div(disc, dv, c)
    cer = cert.vanishing(
        [disc - qs * dv if r == 0 else r],
        f"disc_h IV(h, c, 0) = {sp.factor(disc)} (sympy's discriminant, degree 4 in h) is divisible "
        f"by c⁴ − ({fm['c4']}): disc − (c⁴ − value)·q = 0 (nonzero: the remainder).",
        names=("c",),
    )
    return Check(cer.kind == "identity", cer)


def decide_merge(fm: Formula) -> Check:
    """All branch polynomials (even in c; C = c²) vanish at (h, C, k²) = printed; at the vertex
    h = c², k² = 0 IV = (C − C0)·q(C) with ±q > 0 for C ≥ 0: no other c² > 0."""
    C = sp.Symbol("C")
    pt = {h: fm["h"], C: fm["c2"], k2: fm["k2"]}
    polys = [B.even_in(q.as_expr(), c, C) for q in _route2_polys()]
    R = ring_of(("C",))
    on = cert.vanishing_at(
        polys,
        pt,
        f"every branch polynomial (C = c²) vanishes at {pt}: {[str(q) for q in polys]}",
        ("h", "C", "k2"),
    )
    if on.kind != "identity":
        return Check(False, on)
    vert = sp.expand(B.even_in(B.iv_implicit().as_expr().subs({h: c**2, k2: 0}), c, C))
    qs, r = sp.div(vert, C - fm["c2"], C)
    if r != 0:
        return Check(False, cert.nonzero(R.from_expr(r), "IV at the vertex: remainder mod C − C0"))
    ident = cert.vanishing(
        [vert - (C - fm["c2"]) * qs],
        f"IV(c², c, 0) = {vert} = (C − {fm['c2']})·({qs})",
        names=("C",),
    )
    sgn = sp.sign(sp.Poly(qs, C).LC())
    sg = cert.signed(
        [sgn * qs], [C], f"{sgn}·({qs}) > 0 for C = c² ≥ 0: no other vertex root.", strict=True
    )
    ok = cert.proves(on, ident, sg)
    return Check(bool(ok), on.with_parts(ident, sg))


def decide_II_IV(fm: Formula) -> Check:
    """IV restricted to the parabola h = c² − k (k = k1, k² = k1²) has a unique linear factor
    k − r(C) (C = c²) with r(C) = λ(C − C0), λ > 0: the simple crossing lies on class II (k > 0)
    iff c² > C0 = printed value."""
    iv = B.iv_implicit().as_expr()
    kk = sp.Symbol("k")
    C = sp.Symbol("C")
    on = sp.expand(B.even_in(iv.subs({h: c**2 - kk, k2: kk**2}), c, C))
    facs = B.irreducible_factors(on, (kk, C))
    lin = [q for q in facs if sp.Poly(q.as_expr(), kk).degree() == 1]
    roots = [-sp.Poly(q.as_expr(), kk).nth(0) / sp.Poly(q.as_expr(), kk).nth(1) for q in lin]
    at = [sp.expand(r_.subs(C, fm["c2"])) for r_ in roots]
    hit = [i_ for i_, v_ in enumerate(at) if v_ == 0]
    if len(hit) != 1:
        return Check(
            False,
            cert.vanishing(
                [r_.subs(C, fm["c2"]) for r_ in roots] or [sp.Integer(1)],
                f"IV(c² − k, c, k²) = {sp.factor(on)} (C = c²): no linear root k = r(C) "
                f"{[str(r_) for r_ in roots]} vanishes at C = {fm['c2']} (values shown).",
                names=("C",),
            ),
        )
    lin0, r = lin[hit[0]], roots[hit[0]]
    lam_ = sp.Poly(sp.expand(r), C).coeff_monomial(C)
    qs, rem = sp.div(on, lin0.as_expr(), kk, C)
    ident = cert.vanishing(
        [
            on - qs * lin0.as_expr() if rem == 0 else rem,
            cert.minus(r, sp.Mul(lam_, C - fm["c2"], evaluate=False)),
        ],
        f"IV(c² − k, c, k²) = {sp.factor(on)} (C = c²); its linear factors give k = "
        f"{[str(r_) for r_ in roots]}; the crossing k = {r} = ({lam_})·(C − {fm['c2']}), "
        f"λ = {lam_} > 0, is on class II (k > 0) iff c² > {fm['c2']} (the other linear root is "
        "the common end point h = c²/2 − 1 of II and IV; the squared factor is the III–IV "
        "tangency).",
        names=("k", "C"),
    )
    ok = ident.kind == "identity" and lam_ > 0
    return Check(bool(ok), ident)


# --- energy intervals ------------------------------------------------------------------------------


def _energy_root_part(v, what, cv, X):
    """(minimal polynomial m of the special energy v, a certificate part): for a rational v the
    polynomial m (checked at X = v); for the cusp energy v = h(t) at t³ = −c the identity
    numer(m(h(t))) − (t³ + c)·q(t) = 0, i.e. m(h(t)) = 0 at every root of t³ = −c."""
    m = sp.minimal_polynomial(v, X)
    if v.is_Rational:
        return m, ("point", m)
    if what.startswith("cusp"):
        num = sp.expand(sp.numer(sp.together(m.subs(X, B.IV_H.subs(c, cv)))))
        qt, rt = sp.div(num, t**3 + cv, t)
        return m, ("id", cert.minus(num, sp.Mul(t**3 + cv, qt, evaluate=False)) if rt == 0 else rt)
    return m, None


def decide_intervals(fm: Formula) -> Check:
    """The number of energy intervals = the number of distinct special energies (each an exact
    algebraic number: its minimal polynomial and isolating interval are recorded; distinct
    numbers have disjoint isolating intervals or different minimal polynomials)."""
    from symtop.theory.bifurcation import special_energies

    cv = sp.nsimplify(fm["c"])
    X = sp.Symbol("X")
    n, _pts = B.count_intervals(cv)
    rows, parts, pts_ok, locs, exact = [], [], [], [], True
    for v, what in special_energies(cv):
        m, part = _energy_root_part(v, what, cv, X)
        ivs = [
            iv
            for iv, _mult in sp.Poly(m, X).intervals(eps=sp.Rational(1, 10**6))
            if iv[0] <= v <= iv[1]
        ]
        rows.append(f"{v} [{what}]: root of {m} in [{ivs[0][0]}, {ivs[0][1]}]" if ivs else f"{v}")
        if ivs and not v.is_Rational:  # an irrational energy: m changes sign on its interval
            Y = sp.Symbol("Y")
            locs.append(
                cert.positive_at(
                    [-m * m.subs(X, Y)],
                    {X: ivs[0][0], Y: ivs[0][1]},
                    f"{m} changes sign on [{ivs[0][0]}, {ivs[0][1]}] (−m(lo)·m(hi) > 0).",
                )
            )
        if part is None:
            exact = False
        elif part[0] == "point":
            pts_ok.append(cert.vanishing_at([part[1]], {X: v}, f"{v} is a root of {part[1]}", (X,)))
        else:
            parts.append(part[1])
    summary = (
        f"c = {cv}: special energies "
        + "; ".join(rows)
        + f". Distinct values: {n} → {n} intervals "
        f"above the minimum energy (printed: {fm['n']}). The certificate shows exactly that each "
        "special energy is a root of its stated polynomial (and an irrational one lies in its stated "
        "interval: a sign change); the count itself is sympy's exact "
        "comparison of these algebraic numbers (isolating intervals of width ≤ 10⁻⁶ shown)."
    )
    subs = (
        pts_ok
        + ([cert.vanishing(parts, "cusp energy: m(h(t)) ≡ 0 mod t³ + c", ("t",))] if parts else [])
        + locs
    )
    ok = n == fm["n"] and exact and bool(subs) and cert.proves(*subs)
    if n != fm["n"]:
        return Check(False, cert.undecided(summary + f" FAILS: {n} ≠ {fm['n']}."))
    return Check(
        bool(ok), dc_replace(subs[0], summary=summary + " " + subs[0].summary).with_parts(*subs[1:])
    )


# --- stability -------------------------------------------------------------------------------------


def decide_stability(fm: Formula) -> Check:
    """β² = tr(J²)/2 on the route-2 families: β²·k1 = II·2(c²a + 1)² on S and β²·(h − c²) =
    III·2(a + c²)² on S'' (identities), so with II = −1: β² < 0 where k1 > 0 (class II, h < c²),
    and with III = +1: β² > 0 where h > c² (class III)."""
    fam = B.kovalevskaya_families()
    b1 = fam["II+III (S)"]["beta2"]
    b2 = fam["II+III (S'')"]["beta2"]
    k1 = c**2 * a**2 / 2 + a
    hm = (1 - (a + c**2) ** 2) / (2 * c**2)  # h − c² on S''
    crit = fam["II+III (S)"]["critical"] and fam["II+III (S'')"]["critical"]  # X_K = 0 there
    S2 = [cp for cp in B.kovalevskaya_route2()["components"] if cp.what.startswith("II+III")]
    h_S = _h_on(next(cp for cp in S2 if cp.slice == "S"))
    h_S2 = _h_on(next(cp for cp in S2 if cp.slice == "S''"))
    cer = cert.vanishing(
        [
            b1 * k1 - fm["II"] * 2 * (c**2 * a + 1) ** 2,
            b2 * hm - fm["III"] * 2 * (a + c**2) ** 2,
            cert.minus(h_S, c**2 - k1),
            cert.minus(h_S2, c**2 + hm),
        ],
        f"β² on S: {b1}, on S'': {b2}; identities β²·k1 − II·2(c²γ1 + 1)², β²·(h − c²) − "
        "III·2(γ1 + c²)², and h = c² − k1 on S, h − c² = hm on S'' (X_K = 0 on both families: "
        f"{crit}). II: k1 > 0 → β² < 0 (elliptic); III: h − c² > 0 → β² > 0 (hyperbolic).",
    )
    ok = crit and cer.kind == "identity" and fm["II"] == -1 and fm["III"] == 1
    return Check(bool(ok), cer)


def iv_beta2() -> sp.Expr:
    """β² on class IV from route 2 (S'' family, γ1 = c/t), checked equal on the S family."""
    fam = B.kovalevskaya_families()
    return sp.factor(fam["IV (S'')"]["beta2"].subs(a, c / t))


def decide_stability_iv(fm: Formula) -> Check:
    """For c = u³ > 0: β² = −4(1 + ct)(c + t³)/t⁵ and (1 + ct)(c + t³) = (1 + u³t)(t + u)(t² − ut + u²)
    (identities).  t > c (t = c(1 + w)): −β² = N/D with N > 0, D ≥ 0 (sign).  t = −s < 0:
    s² + us + u² ≥ 0 (sign), so β² has the sign of (1 − u³s)(u − s): β² < 0 exactly for s between
    u = c^{1/3} and 1/u³ = 1/c.  The printed statement 'one branch stable, one unstable' = the
    arc is empty; it fails at the exact point c = 8, t = −1 (β² = −196 < 0 on the t < 0 branch)."""
    fam = B.kovalevskaya_families()
    b2 = iv_beta2()
    crit = fam["IV (S'')"]["critical"] and fam["IV (S)"]["critical"]
    b_s = fam["IV (S)"]["beta2"]  # on S: c = (a² + t²a − 1)/t; must give the same β²
    uu, w, s_, C = sp.symbols("u w s C")
    prodf = (1 + c * t) * (c + t**3)
    ids = [
        b_s - b2.subs(c, (a**2 + t**2 * a - 1) / t),
        fam["IV (S'')"]["beta2"].subs(a, c / t) + 4 * prodf / t**5,
        prodf.subs(c, uu**3) - (1 + uu**3 * t) * (t + uu) * (t**2 - uu * t + uu**2),
    ]
    ends = []
    arc = list(fm["arc_ends"]) if fm["arc_ends"] != sp.S.EmptySet else []
    for e in arc:
        ev = sp.powdenest(sp.sympify(e).subs(c, uu**3), force=True)
        ends.append(ev)
        ids.append(prodf.subs(c, uu**3).subs(t, ev))
    idc = cert.vanishing(
        ids,
        "Identities: β² on S equals β² on S'' (c = (γ1² + t²γ1 − 1)/t); β² + 4(1 + ct)(c + t³)/t⁵; "
        "(1 + ct)(c + t³) at c = u³ factors as (1 + u³t)(t + u)(t² − ut + u²); (1 + ct)(c + t³) "
        f"vanishes at each printed arc end {[str(e) for e in arc]} (c = u³).",
    )
    neg = -b2.subs(c, C).subs(t, C * (1 + w))
    n_, d_ = sp.fraction(sp.cancel(sp.together(neg)))
    sg = cert.signed(
        [n_, d_, s_**2 + uu * s_ + uu**2],
        [C, w, s_, uu],
        f"t > c (c = C, t = C(1 + w)): −β² = N/D with N = {sp.factor(n_)} > 0 and D = {sp.factor(d_)} "
        "≥ 0 (D ≠ 0 for C > 0); t = −s: s² + us + u² ≥ 0 (= 0 only at s = u = 0).",
    )
    sg_strict = cert.signed([n_], [C, w], "N > 0.", strict=True)
    n_ends = len(set(ends))
    ok = bool(
        crit
        and idc.kind == "identity"
        and cert.proves(sg, sg_strict)
        and n_ends == 2
        and not any(e.has(c) for e in ends)
    )
    if ok:
        return Check(True, idc.with_parts(sg, sg_strict))
    if idc.kind != "identity":
        return Check(False, idc)
    # the arc is empty (as printed) or wrong: an exact point of the t < 0 branch with β² < 0
    cex = {c: 8, t: -1}
    return Check(
        False,
        cert.signed(
            [-b2.subs(cex)],
            [],
            f"Counterexample: at c = 8, t = −1 (between −c^{{1/3}} = −2 and −1/c = −1/8) "
            f"β² = {b2.subs(cex)} < 0: the t < 0 branch is elliptic there.",
            strict=True,
        ).with_parts(idc),
    )


def decide_stability_I(fm: Formula) -> Check:
    """Class I (k1 = k2 = 0): K = F3, tr(J²) reduces on γ1 = −(M1² − M2²)/2, γ2 = −M1M2 to −8{k1,k2}²."""
    from symtop.bodies.tops import kovalevskaya

    top = kovalevskaya(1)
    F3 = top.integrals["F3"].as_expr()
    T = B.trace_J2(F3)
    sub = {B.g1: -(B.M1**2 - B.M2**2) / 2, B.g2: -B.M1 * B.M2}
    k1 = (B.M1**2 - B.M2**2) / 2 + B.g1
    kk = B.M1 * B.M2 + B.g2
    from symtop.algebra.rings import phase_ring, to_poly
    from symtop.bodies.brackets import LiePoisson

    R = phase_ring()
    br = LiePoisson(R, 0).bracket(to_poly(k1, R), to_poly(kk, R)).as_expr()
    from symtop.algebra.rings import PHASE

    cer = cert.vanishing(
        [(T - fm["coef"] * br**2).subs(sub)],
        "tr(J²) − coef·{k1,k2}² on the Delone set (k1 = k2 = 0 solved for γ1, γ2) is 0.",
        names=PHASE,
    )
    return Check(cer.kind == "identity", cer)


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
            method="sign certificate after γ1 = (1 − w)/(1 + w), c² = C; identities at γ1 = 1",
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
            method="radical ideal membership of h − 0, k² − 1; identity at the point",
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
    from symtop.algebra.rings import PHASE
    from symtop.bodies.tops import kovalevskaya

    top = kovalevskaya(1)
    M1, M2, M3, g1, g2, g3 = B.X6
    sub = {g1: -(M1**2 - M2**2) / 2, g2: -M1 * M2}
    H = top.H.as_expr().subs(sub)
    F1 = (M1 * g1 + M2 * g2 + M3 * g3).subs(sub)
    F2 = (g1**2 + g2**2 + g3**2).subs(sub)
    sq = (M1 * g3 + M3 * (M1**2 + M2**2) / 2) ** 2
    cer = cert.vanishing(
        [H - fm["lower"].subs(c, F1) - sq + H * (F2 - 1)],
        "H − lower(F1) − (M1γ3 + M3(M1²+M2²)/2)² + H(|γ|² − 1) = 0 on the Delone set (k1 = k2 = 0 "
        "solved for γ1, γ2): on |γ| = 1, h − lower(c) is a square.",
        names=PHASE,
    )
    return Check(cer.kind == "identity", cer)


def _gap_certs(sign: int):
    """Sign certificates that the interval between 0 and c (c of the given sign) is not realised
    (t = c/(1 + w): |t| < |c| so S'' is empty, and q(±1) < 0 so q(a) = a² + t²a − (1 + ct) has no
    root in [−1, 1] on S), and that beyond c (t = c(1 + w)) every t is realised on S''
    (γ1 = c/t ∈ [−1, 1]), so the gap ends exactly at c."""
    C, w = sp.Symbol("C"), sp.Symbol("w")
    cv = sign * C
    tv = cv / (1 + w)
    q = lambda t_, x_: x_**2 + t_**2 * x_ - (1 + cv * t_)
    side = "(0, c)" if sign > 0 else "(c, 0)"
    inside = cert.signed(
        [-q(tv, 1), -q(tv, -1), 1 - tv**2 / cv**2],
        [C, w],
        f"c = {sign}·C, t = c/(1 + w) ∈ {side}: −q(1), −q(−1) and 1 − t²/c² are ≥ 0 (q(±1) ≤ 0 is "
        "the strict-convexity test: q < 0 on (−1, 1), and |t| < |c|).",
    )
    split, strict = cert.positive_open(
        [-q(tv, 1), -q(tv, -1)], [C, w], f"q(±1) < 0 strictly for C, w > 0 (t ∈ {side} open)."
    )
    tout = cv * (1 + w)
    outside = cert.signed(
        [1 - cv / tout, 1 + cv / tout],
        [w],
        "t = c(1 + w) beyond c: 1 ∓ γ1 ≥ 0 for γ1 = c/t (the S'' family is real there).",
    )
    return inside, split, strict, outside


def decide_t_ranges(fm: Formula) -> Check:
    """The t-gap next to 0 (for c > 0 and for c < 0) is non-physical (sign certificates); the
    printed gaps are compared with these intervals exactly."""
    c_pos, i_pos, s_pos, o_pos = _gap_certs(1)
    c_neg, i_neg, s_neg, o_neg = _gap_certs(-1)
    C = sp.Symbol("C", positive=True)
    true = {"gap_pos": sp.Interval.open(0, C), "gap_neg": sp.Interval.open(-C, 0)}
    cv = {"gap_pos": C, "gap_neg": -C}
    same = {}
    for key, gap in true.items():
        g_ = fm[key]
        given = g_.subs(c, cv[key]) if g_ != sp.S.EmptySet else sp.S.EmptySet
        same[key] = given == gap
    proven_ = cert.proves(c_pos, i_pos, s_pos, o_pos, c_neg, i_neg, s_neg, o_neg)
    summary = (
        f" Physical = a real state of the route-2 class-IV families (S'': |t| ≥ |c|; S: a root of "
        f"a² + t²a − (1 + ct) in [−1, 1]). Printed gaps {fm['gap_pos']} (c > 0), {fm['gap_neg']} "
        f"(c < 0); non-physical: (0, c) resp. (c, 0); equal: {same}."
    )
    if proven_ and all(same.values()):
        return Check(
            True, c_pos.with_parts(i_pos, s_pos, o_pos, c_neg, i_neg, s_neg, o_neg, note=summary)
        )
    if proven_ and not same["gap_neg"] and fm["gap_neg"] == sp.S.EmptySet:
        return Check(
            False,
            c_neg.with_parts(
                i_neg,
                s_neg,
                o_neg,
                note=summary + " FAILS: the printed c < 0 range contains the non-physical (c, 0).",
            ),
        )
    if proven_:
        return Check(
            False,
            c_pos.with_parts(
                i_pos,
                s_pos,
                o_pos,
                c_neg,
                i_neg,
                s_neg,
                o_neg,
                note=summary
                + " FAILS: a printed gap is not the exact non-physical interval (0, c) resp. "
                "(c, 0) (non-physical inside, realised on S'' beyond c).",
            ),
        )
    return Check(False, cert.undecided("the gap certificates did not re-check." + summary))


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
        method="sign certificates after t = c/(1 + w) (inside the gap) and t = c(1 + w) (beyond c)",
    ),
]


def witness_routes(fm: Formula):
    """mpmath witness of completeness: random critical points of the *full* Lagrange system
    d(H + λF3 + μF1 + νF2) = 0, |γ| = 1 (two random affine cuts make them isolated; Newton at
    40 digits), off the slices S, S''; each must lie on one factor of the route-1 locus of fm["P"]."""
    import random

    import mpmath as mp

    from symtop.claims import Witness
    from symtop.bodies.tops import kovalevskaya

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
