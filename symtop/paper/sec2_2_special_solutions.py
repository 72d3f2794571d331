"""Section 2.2 (Appelrot classes), explicit solutions: the Staude-rotation asymptote g2p4f6
and class III at c = 0 (g2p4f9–g2p4f13 with the table of solutions in cn, dn, sech).

Conventions used throughout (stated again in each claim):

* Kovalevskaya top of :func:`symtop.bodies.tops.kovalevskaya` with x symbolic;
* class III at c = 0 is the real set ``I_III = {H = h, F3 = h², (M, γ) = 0, |γ| = 1}``
  (upper branch k = h of the parabola, h > 0);
* φ (g2p4f9): M1 = ρ sin φ, M3 = ρ cos φ with ρ = √(M1² + M3²) > 0 — a new field
  generator ``rho`` with the tower relation ρ² = M1² + M3².

Invariant-set statements are ideal memberships in ``I_III`` (or its analogue),
certified with cofactors by a Buchberger run that tracks cofactors
(:class:`symtop.algebra.ideals.Reducer`, through :func:`tracked_groebner`).
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from functools import cache

import mpmath as mp
import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.fields import FracField
from sympy.polys.orderings import grevlex
from sympy.polys.rings import PolyElement, PolyRing

from symtop.algebra import certificates as cert
from symtop.algebra.elliptic import (
    Derivation,
    Tower,
    cn,
    decide_stacked,
    dn,
    evaluate,
    hyperbolic_derivation,
    hyperbolic_tower,
    jacobi_derivation,
    jacobi_tower,
    sn,
)
from symtop.algebra.ideals import Reducer
from symtop.algebra.rings import PHASE, expr_str
from symtop.bodies import numeric
from symtop.bodies.tops import kovalevskaya
from symtop.claims import Check, Claim, Formula, Witness

M1, M2, M3, g1, g2, g3 = sp.symbols(PHASE)
x, h, k, c, t, u = sp.symbols("x h k c t u")
phid, phidd, cosphi, sinphi = sp.symbols("phid phidd cosphi sinphi")
zeta, zetad, ch, sh, y = sp.symbols("zeta zetad ch sh y")
k1s, k2s, thetad, cos2th, sin2th, costh = sp.symbols("k1 k2 thetad cos2theta sin2theta costheta")

# --------------------------------------------------------------------------- ideals with cofactors


def tracked_groebner(gens: Sequence[PolyElement]):
    """The ideal of ``gens`` prepared by :class:`symtop.algebra.ideals.Reducer` (substitution of
    linear generators, then a Gröbner basis with cofactor tracking).  Returns ``(basis,
    reduce)`` with ``reduce(p) -> (nf, q)`` and ``p = nf + Σ q_i gens_i``."""
    red = Reducer(list(gens))

    def reduce(p):
        cof, rem = red.reduce(p)
        return rem, cof

    return red.G, reduce


@dataclass(frozen=True)
class Level:
    """A level set: its ring (grevlex), generators (with names), and a cofactor-tracking reducer."""

    name: str
    ring: PolyRing
    names: tuple[str, ...]
    gens: tuple[PolyElement, ...]
    reduce: Callable


@cache
def level(name: str) -> Level:
    """The invariant sets used in this module and in s2e (``class3``, ``g2p4f15``, ``staude``)."""
    if name in ("class3", "g2p4f15"):
        R = PolyRing(PHASE + ("h", "x"), QQ, grevlex)
        m1, m2, m3, G1, G2, G3, H_, X = R.gens
        body = kovalevskaya("x").evaluate([m1, m2, m3, G1, G2, G3, X])  # Def8, bodies.tops
        H, F3 = body["H"], body["F3"]
        k2 = H_**2 if name == "class3" else X**2
        gens = (H - H_, F3 - k2, m1 * G1 + m2 * G2 + m3 * G3, G1**2 + G2**2 + G3**2 - 1)
        names = ("H - h", "F3 - h^2" if name == "class3" else "F3 - x^2", "(M, g)", "|g|^2 - 1")
    elif name == "staude":
        R = PolyRing(PHASE + ("c", "x"), QQ, grevlex)
        m1, m2, m3, G1, G2, G3, C, X = R.gens
        body = kovalevskaya("x").evaluate([m1, m2, m3, G1, G2, G3, X])
        H = body["H"]
        gens = (
            body["k1"],
            body["k2"],
            H - 2 * X,
            m1 * G1 + m2 * G2 + m3 * G3 - C,
            C**2 - 2 * X,
            G1**2 + G2**2 + G3**2 - 1,
        )
        names = ("k1", "k2", "H - 2x", "(M, g) - c", "c^2 - 2x", "|g|^2 - 1")
    else:
        raise KeyError(name)
    _, red = tracked_groebner(list(gens))
    return Level(name, R, names, gens, red)


def level_check(
    parts: Sequence[tuple[str, PolyElement]],
    lv: Level,
    summary: str,
    power: int = 1,
    statement: tuple | None = None,
) -> Check:
    """Each part (a polynomial of ``lv.ring``, raised to ``power``) lies in the level's ideal.

    ``statement``: (inputs, one construction per part, structure), to bind the certificate."""
    red = lv.reduce
    ps = [(n, p**power) for n, p in parts]
    if statement is not None and power > 1:
        ins, cons, *rest = statement
        statement = (ins, [f"({k})**{power}" for k in cons], *rest)
    ok, ce = decide_stacked(
        ps,
        (list(lv.gens), red),
        summary + f" Ideal of {lv.name}: ({', '.join(lv.names)}).",
        statement=statement,
    )
    if ok and power > 1:
        ce = replace(
            ce, summary=ce.summary + f" (each part raised to the power {power}: radical membership)"
        )
    return Check(ok, ce)


# --------------------------------------------------------------------------- class III: the field with ρ


@cache
def _rho_field() -> tuple[FracField, PolyRing, Derivation]:
    """Q(M, γ, h, x, ρ) with d/dt of the Kovalevskaya flow (ρ̇ = (M1Ṁ1 + M3Ṁ3)/ρ, ḣ = 0)."""
    names = PHASE + ("h", "x", "rho")
    K = FracField(names, QQ)
    Rr = PolyRing(names, QQ, grevlex)
    top = kovalevskaya("x")
    images = {n: K(v.as_expr()) for n, v in zip(PHASE, top.vector_field())}
    m1, m3, rho = K.gens[0], K.gens[2], K.gens[8]
    images["rho"] = (m1 * images["M1"] + m3 * images["M3"]) / rho
    return K, Rr, Derivation.of(K, images)


def _phi_atoms() -> dict:
    """φ̇, φ̈, cos φ, sin φ as elements of Q(M, γ, h, x, ρ) (φ from g2p4f9: tan φ = M1/M3)."""
    K, _, d = _rho_field()
    m1, m3, rho = K.gens[0], K.gens[2], K.gens[8]
    pd = (d(m1) * m3 - m1 * d(m3)) / (m1**2 + m3**2)
    return {
        phid: pd,
        phidd: d(pd),
        cosphi: m3 / rho,
        sinphi: m1 / rho,
        h: K.gens[6],
        k: K.gens[6],
        x: K.gens[7],
    }


def _split_rho(p: PolyElement, lv: Level) -> tuple[PolyElement, PolyElement]:
    """p = A + ρ B (ρ-degree ≤ 1 after the tower reduction) → (A, B) in the level's ring."""
    A, B = lv.ring.zero, lv.ring.zero
    for mon, co in p.terms():
        if mon[-1] == 0:
            A += lv.ring({mon[:-1]: co})
        elif mon[-1] == 1:
            B += lv.ring({mon[:-1]: co})
        else:
            raise ValueError("ρ-degree > 1 after reduction")
    return A, B


def _rho_tower(Rr: PolyRing) -> Tower:
    m1, m3 = Rr.gens[0], Rr.gens[2]
    return Tower.of(Rr, {"rho": m1**2 + m3**2})


def _numerator_rho(expr) -> PolyElement:
    K, Rr, _ = _rho_field()
    e = evaluate(expr, _phi_atoms(), K)
    return Rr(e.numer.as_expr())


_NF_RHO = "rem(N, rho, rho**2 - M1**2 - M3**2)"  # the numerator N reduced to A + ρB


def _class3_inputs(stated) -> list:
    """The statement on the class III set: H, the flow through ρ, φ̇, φ̈, cos φ, sin φ (g2p4f9),
    the stated inputs and N = numer(construction) (``stated`` = (inputs, construction))."""
    dots = [(f"dot_{n}", f"bracket({n}, H)") for n in PHASE]
    inputs = [("H", kovalevskaya("x").H), *dots, ("dot_rho", "(M1*dot_M1 + M3*dot_M3)/rho")]
    inputs += [("phid", "(dot_M1*M3 - M1*dot_M3)/(M1**2 + M3**2)"), ("phidd", "dt(phid)")]
    inputs += [("cosphi", "M3/rho"), ("sinphi", "M1/rho"), ("k", "h"), *stated[0]]
    return inputs + [("N", f"numer({stated[1]})")]


def _decide_in_class3(expr, summary: str, stated=None) -> Check:
    """expr (in φ̇, φ̈, cos φ, sin φ, h, x) vanishes on I_III: numerator → A + ρB, A, B ∈ I_III.

    ``stated``: (inputs, construction of expr from them) to bind the certificate to."""
    _, Rr, _ = _rho_field()
    N = _numerator_rho(expr)
    nf, _ = _rho_tower(Rr).reduce(N)
    A, B = _split_rho(nf, level("class3"))
    statement = None
    if stated is not None:
        cons = [f"coeff({_NF_RHO}, rho, 0)", f"coeff({_NF_RHO}, rho, 1)"]
        statement = (_class3_inputs(stated), cons, "e3", ("rho",))
    return level_check(
        [("A (rho^0 part)", A), ("B (rho^1 part)", B)],
        level("class3"),
        summary + " The numerator was reduced modulo ρ² = M1² + M3² to A + ρB;",
        statement=statement,
    )


def decide_f9(f: Formula) -> Check:
    """g2p4f9's remark: k1² + k2² = F3 (at x = 1, as the paper states; also for symbolic x with
    k1 = xγ1 + …), and the φ parametrisation is consistent: (ρ sin φ)² + (ρ cos φ)² = ρ²."""
    R = PolyRing(PHASE + ("x",), QQ, "lex")
    sym = {sp.Symbol(n): R.gens[i] for i, n in enumerate(PHASE + ("x",))}
    K1 = evaluate(f["k1"], sym, R)
    K2 = evaluate(f["k2"], sym, R)
    X = R(f["x"]) if f["x"] != x else R.gens[6]
    F3 = kovalevskaya("x").evaluate([*R.gens[:6], X])["F3"]
    p = K1**2 + K2**2 - F3
    c = cert.identity(p, f"k1² + k2² − F3 at x = {f['x']} in Q[M, γ, x].")
    statement = [("x_", f["x"]), ("k1", f["k1"]), ("k2", f["k2"])]
    F3_text = expr_str(kovalevskaya().expr_of("F3", x=sp.Symbol("x_")))
    return Check(p == 0, cert.bound(c, statement, f"k1**2 + k2**2 - ({F3_text})"))


def decide_f10(f: Formula) -> Check:
    """g2p4f10: φ̇ from tan φ = M1/M3 along the flow equals the printed expression (identity)."""
    K, Rr, _ = _rho_field()
    atoms = dict(_phi_atoms())
    atoms.update({sp.Symbol(n): K.gens[i] for i, n in enumerate(PHASE)})
    atoms[k2s] = evaluate(f["k2"], atoms, K)
    diff = atoms[phid] - evaluate(f["phid"], atoms, K)
    p = Rr(diff.numer.as_expr())
    c = cert.identity(
        p,
        "Numerator of φ̇(flow) − (printed φ̇) in Q[M, γ, h, x, ρ], "
        "φ̇(flow) = (Ṁ1 M3 − M1 Ṁ3)/(M1² + M3²), x symbolic.",
    )
    statement = [("H", kovalevskaya("x").H), ("k2", f["k2"]), ("phid", f["phid"])]
    flow = "(bracket(M1, H)*M3 - M1*bracket(M3, H))/(M1**2 + M3**2)"
    return Check(p == 0, cert.bound(c, statement, f"{flow} - phid", "e3", PHASE + ("x",)))


def decide_f11(f: Formula) -> Check:
    return _decide_in_class3(
        f["lhs"] - f["rhs"],
        "g2p4f11 on the class III set (c = 0, h = k).",
        stated=([("lhs", f["lhs"]), ("rhs", f["rhs"])], "lhs - rhs"),
    )


def decide_first_integral(f: Formula) -> Check:
    """d/dt(φ̇²/cos φ + 2h cos φ) = (φ̇/cos²φ)·(g2p4f11 lhs − rhs) as rational functions of
    (φ̇, φ̈, cos φ, sin φ) with d cos φ = −sin φ φ̇ (formal identity)."""
    Kf = FracField(("phid", "phidd", "cosphi", "sinphi", "h"), QQ)
    P, Q, C_, S_, H_ = Kf.gens
    d = Derivation.of(Kf, {"phid": Q, "cosphi": -S_ * P, "sinphi": C_ * P})
    atoms = {phid: P, phidd: Q, cosphi: C_, sinphi: S_, h: H_}
    I_ = evaluate(f["integral"], atoms, Kf)
    ode = evaluate(f["ode_lhs"] - f["ode_rhs"], atoms, Kf)
    diff = d(I_) - evaluate(f["multiplier"], atoms, Kf) * ode
    Rf = PolyRing(Kf.symbols, QQ, "lex")
    p = Rf(diff.numer.as_expr())
    c = cert.identity(
        p, "Numerator of d/dt(integral) − multiplier·(g2p4f11) in Q[φ̇, φ̈, cos φ, sin φ, h]."
    )
    statement = [
        ("dot_phid", "phidd"),
        ("dot_cosphi", "-sinphi*phid"),
        ("dot_sinphi", "cosphi*phid"),
    ] + [(n, f[n]) for n in ("integral", "multiplier", "ode_lhs", "ode_rhs")]
    construction = "dt(integral) - multiplier*(ode_lhs - ode_rhs)"
    return Check(p == 0, cert.bound(c, statement, construction))


def _positive_form(p: PolyElement, square: PolyElement, nonneg: set[int]) -> bool:
    """p − square has only positive coefficients on monomials whose exponents are even
    except in the variables ``nonneg`` (assumed ≥ 0): then p ≥ 0 there."""
    rest = p - square
    for mon, co in rest.terms():
        if co < 0:
            return False
        if any(e % 2 for i, e in enumerate(mon) if i not in nonneg):
            return False
    return True


def _cancel_r2(A: PolyElement, B: PolyElement, r2: PolyElement):
    """Divide A and B by the largest common power of r2 = M1² + M3² (nonzero where ρ > 0)."""
    j = 0
    while A or B:
        qa, ra = A.div([r2])
        qb, rb = B.div([r2])
        if ra or rb:
            break
        A, B, j = qa[0], qb[0], j + 1
    return A, B, j


def decide_f12(f: Formula) -> Check:
    """g2p4f12 on I_III, component cos φ > 0 (M3 > 0): the norm (A − ρB)(A + ρB) of the numerator
    N = A + ρB lies in I_III (this is the paper's "c1² = 4x²"), and the conjugate A − ρB is
    ≥ 0 by its form (P² plus nonnegative terms for M3, ρ, x, h ≥ 0), vanishing only where N does."""
    _, Rr, _ = _rho_field()
    N = _numerator_rho(f["phid2"] - f["rhs"])
    tw = _rho_tower(Rr)
    nf, _ = tw.reduce(N)
    lv = level("class3")
    A, B = _split_rho(nf, lv)
    r2 = lv.ring.gens[0] ** 2 + lv.ring.gens[2] ** 2
    A, B, j = _cancel_r2(A, B, r2)
    norm = A**2 - r2 * B**2
    ins = _class3_inputs(([("phid2", f["phid2"]), ("rhs", f["rhs"])], "phid2 - rhs"))
    ins += [("r2", "M1**2 + M3**2"), ("A", f"coeff({_NF_RHO}, rho, 0)/r2**{j}")]
    ins += [("B", f"coeff({_NF_RHO}, rho, 1)/r2**{j}")]
    chk = level_check(
        [("norm A^2 - rho^2 B^2", norm)],
        lv,
        f"φ̇² − rhs has numerator (M1² + M3²)^{j}·(A + ρB) (ρ² = M1² + M3² > 0);",
        statement=(ins, ["A**2 - r2*B**2"], "e3", ("rho",)),
    )
    if not chk.holds:
        return chk
    # the conjugate A − ρB, written in Q[M, γ, h, x, ρ]; P = ρ²φ̇ is the numerator of φ̇
    K, _, _ = _rho_field()
    P = Rr((_phi_atoms()[phid] * (K.gens[0] ** 2 + K.gens[2] ** 2)).numer.as_expr())
    conj = Rr(A.as_expr()) - Rr(sp.Symbol("rho")) * Rr(B.as_expr())
    nonneg = {2, 6, 7, 8}  # M3, h, x, ρ
    r2r = Rr.gens[0] ** 2 + Rr.gens[2] ** 2
    if not any(_positive_form(conj, P**2 * r2r**i, nonneg) for i in range(4)):
        return Check(
            False,
            cert.nonzero(
                conj,
                "The norm lies in I_III, but the conjugate factor "
                "A − ρB is not ≥ 0 by its form on M3 ≥ 0, so the sign "
                "(the branch c1 = +2x) is not established. A − ρB =",
            ),
        )
    note = (
        " Sign: A − ρB = P²·(M1² + M3²)^i + (terms with positive coefficients in M3, ρ, x, h ≥ 0), P = ρ²φ̇, "
        "so on M3 ≥ 0 it vanishes only if P = 0 and M3 = 0, where N = P² = 0 too; hence "
        "(A − ρB)(A + ρB) = 0 forces N = 0: φ̇² = 2(x − k cos φ) cos φ holds on cos φ ≥ 0 "
        "(on cos φ ≤ 0 it holds with c1 = −2x, i.e. for φ + π)."
    )
    return Check(True, replace(chk.certificate, summary=chk.certificate.summary + note))


REMARK_C_SHIFTS = (QQ(-1), QQ(-1, 2), QQ(0), QQ(1, 2), QQ(1))
"""Coefficients α, β of the family of angular variables searched for the remark after g2p4f12."""


def _remark_c_norm(f: Formula, angle: Callable) -> tuple[PolyElement, list[PolyElement]]:
    """The norm of the numerator of φ̇² − rhs for the angle with sin φ ∝ S, cos φ ∝ C,
    ``(S, C) = angle(M1, M2, M3, γ1, γ2, γ3, c)``, on the class III set with c ≠ 0 at the exact
    specialization x = 1, c = 1/2, h = 2 (ρ² = S² + C²), and the set's generators."""
    xv, cv, hv = QQ(1), QQ(1, 2), QQ(2)
    Kc = FracField(PHASE + ("rho",), QQ)
    m1, m2, m3, G1, G2, G3, rho = Kc.gens
    H_ = Kc(hv)
    d = Derivation.of(
        Kc,
        {
            "M1": m2 * m3,
            "M2": -m1 * m3 - xv * G3,
            "M3": xv * G2,
            "g1": 2 * G2 * m3 - G3 * m2,
            "g2": G3 * m1 - 2 * G1 * m3,
            "g3": G1 * m2 - G2 * m1,
        },
    )
    S, C = angle(m1, m2, m3, G1, G2, G3, Kc(cv))
    pd = (d(S) * C - S * d(C)) / (S**2 + C**2)
    atoms = {
        phid: pd,
        cosphi: C / rho,
        sinphi: S / rho,
        h: H_,
        x: Kc(xv),
        c: Kc(cv),
        k: H_ - Kc(cv) ** 2,
    }
    e = evaluate(f["phid2"] - f["rhs"], atoms, Kc)
    Rc = PolyRing(Kc.symbols, QQ, grevlex)
    N = Rc(e.numer.as_expr())
    gR = Rc.gens
    Sr, Cr = angle(*gR[:6], Rc(cv))
    nf, _ = Tower.of(Rc, {"rho": Sr**2 + Cr**2}).reduce(N)
    R9 = PolyRing(PHASE, QQ, grevlex)
    A = R9({mm[:-1]: co for mm, co in nf.terms() if mm[-1] == 0})
    B = R9({mm[:-1]: co for mm, co in nf.terms() if mm[-1] == 1})
    S9, C9 = angle(*R9.gens, R9(cv))
    r2 = S9**2 + C9**2
    A, B, _ = _cancel_r2(A, B, r2)
    norm = A**2 - r2 * B**2
    n1, n2, n3, q1, q2, q3 = R9.gens
    hh = R9(hv)
    body = kovalevskaya("x").evaluate([n1, n2, n3, q1, q2, q3, xv])
    Hh, F3 = body["H"], body["F3"]
    gens = [
        Hh - hh,
        F3 - (hh - cv**2) ** 2,
        n1 * q1 + n2 * q2 + n3 * q3 - cv,
        q1**2 + q2**2 + q3**2 - 1,
    ]
    return norm, gens


def remark_c_family() -> list[tuple[str, Callable]]:
    """The angular variables searched: sin φ ∝ M1 + α c γi, cos φ ∝ M3 + β c γj — the φ of
    g2p4f9 (M1 = ρ sin φ, M3 = ρ cos φ) shifted by the c-multiples of γ that (M, γ) = c brings
    in: same axes (i, j) = (1, 3) with α, β ∈ REMARK_C_SHIFTS, crossed (3, 1) with α, β = ±1.
    (α = β = 0 is g2p4f9's φ itself, decided first.)"""
    out = []
    plan = [((1, 3), REMARK_C_SHIFTS), ((3, 1), (QQ(-1), QQ(1)))]
    for (i, j), vals in plan:
        for al in vals:
            for be in vals:
                if al == 0 and be == 0:
                    continue
                name = f"tan φ = (M1 + ({al})c γ{i})/(M3 + ({be})c γ{j})"

                def angle(n1, n2, n3, q1, q2, q3, cc, al=al, be=be, i=i, j=j):
                    g = {1: q1, 3: q3}
                    return n1 + al * cc * g[i], n3 + be * cc * g[j]

                out.append((name, angle))
    return out


def decide_remark_c(f: Formula) -> Check:
    """The remark's equation "for a similar (but a little different) angular variable" that the
    paper does not define.  First the φ of g2p4f9, then the family :func:`remark_c_family`; each
    on the class III set with c ≠ 0, {H = h, (M, γ) = c, F3 = (h − c²)², |γ| = 1}, by the norm
    test of g2p4f12 at the exact specialization x = 1, c = 1/2, h = 2 (inside the class III range
    c² ≤ h ≤ c² + 1/(2c²)).  A membership identity would survive the specialization, so a nonzero
    normal form there certifies the failure for that angle."""
    fam = remark_c_family()
    norm, gens = _remark_c_norm(f, lambda n1, n2, n3, q1, q2, q3, cc: (n1, n3))
    rp = _flint_normal_form(norm, gens)
    summary = (
        "With φ of g2p4f9 (tan φ = M1/M3), x = 1, c = 1/2, h = 2: the norm of the numerator of "
        "φ̇² − 2(x − (k + c²) cos φ) cos φ (k = h − c²) modulo a Gröbner basis (python-flint) of "
        "(H − h, F3 − (h − c²)², (M, γ) − c, |γ|² − 1) in Q[M, γ]"
    )
    if rp == 0:
        return Check(
            None, cert.undecided(summary + " is 0: the equation may hold (no cofactors computed).")
        )
    hits = [name for name, ang in fam if _flint_normal_form(*_remark_c_norm(f, ang)) == 0]
    searched = (
        f" Searched as well, since the paper defines the angle only in words: {len(fam)} angular "
        "variables tan φ = (M1 + α c γ1)/(M3 + β c γ3), α, β ∈ {−1, −1/2, 0, 1/2, 1}, and "
        "tan φ = (M1 + α c γ3)/(M3 + β c γ1), α, β = ±1 (g2p4f9's φ shifted by c-multiples of "
        "γ), each by the same norm test"
    )
    if hits:
        return Check(
            None,
            cert.undecided(
                summary + " is nonzero;" + searched + f": the norm vanishes for {hits[0]} "
                f"({len(hits)} in all), so the equation may hold for it (no cofactors computed)."
            ),
        )
    return Check(
        False,
        cert.nonzero(
            rp,
            summary + " is nonzero;" + searched + ": for none of them is the norm in the ideal. "
            "The equation fails on that set for every angle searched.",
        ),
    )


def _flint_normal_form(p: PolyElement, gens: list[PolyElement]) -> PolyElement:
    """Normal form (up to a positive rational factor) of ``p`` modulo the ideal of ``gens`` over Q:
    python-flint's Buchberger (fmpz_mpoly_vec.buchberger_naive, degrevlex, primitive integer
    polynomials) and reduction_primitive_part.  No cofactors: used to certify non-membership."""
    import flint

    R = p.ring
    ctx = flint.fmpz_mpoly_ctx.get(tuple(str(v) for v in R.symbols), "degrevlex")

    def to_flint(q: PolyElement):
        den = 1
        for co in q.values():
            den = sp.ilcm(den, int(co.denominator))
        return ctx.from_dict({m: int(co * den) for m, co in q.terms()})

    G = flint.fmpz_mpoly_vec([to_flint(g) for g in gens], ctx).buchberger_naive()
    r = to_flint(p).reduction_primitive_part(G)
    return R({tuple(int(e) for e in m): QQ(int(co)) for m, co in r.to_dict().items()})


def decide_theta(f: Formula) -> Check:
    """The θ equations after g2p4f12: with k1 = k cos 2θ, k2 = k sin 2θ (k² = k1² + k2²),
    2θ̇ k² = k1 k̇2 − k2 k̇1, claimed θ̇ = −M3 (identity along the flow); the energy
    M1² + M3² − k1 = h (identity); and on h = k, M1² + M3² = 2k cos²θ (= k + k1)."""
    top = kovalevskaya("x")
    R = top.ring
    m1, m2, _m3, G1, G2, _G3, X = R.gens
    K1 = X * G1 + (m1**2 - m2**2) / 2
    K2 = X * G2 + m1 * m2
    names = PHASE + ("x",)
    sym = {sp.Symbol(n): R.gens[i] for i, n in enumerate(names)}
    # (a) θ̇: 2θ̇(k1² + k2²) = k1 k̇2 − k2 k̇1
    thd = evaluate(f["thetad"], sym, R)
    a = 2 * thd * (K1**2 + K2**2) - (K1 * top.dot(K2) - K2 * top.dot(K1))
    # (b) energy
    sym_k = dict(sym)
    sym_k[k1s] = K1
    b = evaluate(f["energy_lhs"], sym_k, R) - top.H
    # (c) ρ² = 2k cos²θ on h = k: with cos²θ = (1 + k1/k)/2 the claim reads ρ² − (k + k1) = 0 mod H − k
    Rk = PolyRing(tuple(str(s) for s in R.symbols) + ("k",), QQ, "lex")
    kk = Rk.gens[-1]
    symk = {sp.Symbol(n): Rk.gens[i] for i, n in enumerate(names)}
    symk[k] = kk
    K1k = Rk(K1.as_expr())
    Kf = FracField(Rk.symbols, QQ)
    symf = {s_: Kf(v) for s_, v in symk.items()}
    symf[costh**2] = (Kf(K1k) / Kf(kk) + 1) / 2  # cos²θ = (1 + cos 2θ)/2, k cos 2θ = k1
    diff = evaluate(f["rho2"], symf, Kf) - evaluate(f["rho2_rhs"], symf, Kf)
    cpart = Rk(diff.numer.as_expr())
    Hk = Rk(top.H.as_expr()) - kk

    def red(p):
        q, r = p.div([Hk])
        return r, [q[0] if q else Rk.zero]

    parts = [
        ("(a) 2 theta' k^2 - (k1 k2' - k2 k1')", Rk(a.as_expr())),
        ("(b) energy", Rk(b.as_expr())),
        ("(c) rho^2 - 2k cos^2 theta (numerator)", cpart),
    ]
    c2 = sp.Symbol("costheta2")
    inputs = [
        ("H", top.H),
        ("k1", K1),
        ("k2", K2),
        ("thetad", f["thetad"]),
        ("energy_lhs", f["energy_lhs"]),
        ("costheta2", "(k1/k + 1)/2"),
        ("rho2", sp.sympify(f["rho2"]).subs(costh**2, c2)),
        ("rho2_rhs", sp.sympify(f["rho2_rhs"]).subs(costh**2, c2)),
    ]
    cons = [
        "2*thetad*(k1**2 + k2**2) - (k1*bracket(k2, H) - k2*bracket(k1, H))",
        "energy_lhs - H",
        "numer(rho2 - rho2_rhs)",
    ]
    ok, ce = decide_stacked(
        parts,
        ([Hk], red),
        "(a), (b) in Q[M, γ, x] and (c) on H = k, modulo H − k (exact division by one generator);",
        statement=(inputs, cons, "e3"),
    )
    return Check(ok, ce)


def decide_u(f: Formula) -> Check:
    """θ̇ = √(2k) cos φ cos θ with cos θ = 1/ch u, sin θ = th u (u ≥ 0) becomes u̇ = √(2k) cos φ:
    −sin θ θ̇ = d(1/ch u)/dt, identity in Q(sh, ch, w, cosφ) (w = √(2k)), ch² = 1 + sh²."""
    K = FracField(("w", "cosphi", "sh", "ch"), QQ)
    w, C_, S_, Ch = K.gens
    udot = evaluate(f["udot"], {sp.Symbol("w"): w, cosphi: C_}, K)
    d = Derivation.of(K, {"sh": Ch * udot, "ch": S_ * udot})
    costh_ = 1 / Ch
    sinth_ = S_ / Ch
    thd = w * C_ * costh_  # θ̇ from the preceding display
    diff = -sinth_ * thd - d(costh_)
    R = PolyRing(K.symbols, QQ, "lex")
    ok, ce = hyperbolic_tower(R).certificate(
        diff,
        "−sin θ·θ̇ − d(1/ch u)/dt with θ̇ = √(2k) cos φ cos θ, "
        "cos θ = 1/ch u, sin θ = th u, u̇ as printed;",
    )
    statement = [("udot", f["udot"]), ("dot_sh", "ch*udot"), ("dot_ch", "sh*udot")]
    construction = "numer(-(sh/ch)*(w*cosphi/ch) - dt(1/ch))"
    return Check(ok, cert.bound(ce, statement, construction) if ok else ce)


def decide_f13(f: Formula) -> Check:
    """g2p4f13's ζ-equation from g2p4f12 by ζ = tan(φ/2): cos φ = (1 − ζ²)/(1 + ζ²),
    φ̇ = 2ζ̇/(1 + ζ²).  Holds iff lhs − rhs equals (1 + ζ²)²/2 ·(φ̇² − 2(x − k cos φ) cos φ)."""
    K = FracField(("zeta", "zetad", "x", "k"), QQ)
    Z, Zd, X, Kk = K.gens
    cph = (1 - Z**2) / (1 + Z**2)
    pd = 2 * Zd / (1 + Z**2)
    e12 = pd**2 - 2 * (X - Kk * cph) * cph
    atoms = {zeta: Z, zetad: Zd, x: X, k: Kk}
    diff = evaluate(f["lhs"] - f["rhs"], atoms, K) - (1 + Z**2) ** 2 / 2 * e12
    R = PolyRing(K.symbols, QQ, "lex")
    p = R(diff.numer.as_expr())
    c = cert.identity(
        p, "Numerator of (lhs − rhs) − (1 + ζ²)²/2·(g2p4f12 residual) in Q[ζ, ζ̇, x, k]."
    )
    cph = "((1 - zeta**2)/(1 + zeta**2))"
    e12 = f"(2*zetad/(1 + zeta**2))**2 - 2*(x - k*{cph})*{cph}"
    construction = f"(lhs - rhs) - (1 + zeta**2)**2/2*({e12})"
    return Check(p == 0, cert.bound(c, [("lhs", f["lhs"]), ("rhs", f["rhs"])], construction))


# --------------------------------------------------------------------------- the table (cn, dn, sech)


def _zeta_ode(zv, zdv, X, Kk, ode_power: int):
    return 2 * zdv**ode_power - (1 - zv**2) * (X - Kk + (X + Kk) * zv**2)


def _scale_and_modulus(zexpr) -> tuple[str, sp.Expr, sp.Expr | None]:
    """The function (cn, dn or sech), the time scale a (argument = a·t) and the parameter m."""
    for fn in (cn, dn, sn):
        atoms = list(zexpr.atoms(fn))
        if atoms:
            arg, m = atoms[0].args
            return fn.__name__, sp.expand(arg / t), m
    atoms = list(zexpr.atoms(sp.cosh))
    if atoms:
        return "cosh", sp.expand(atoms[0].args[0] / t), None
    raise ValueError("no cn/dn/sn/cosh in the solution")


def decide_row(f: Formula) -> Check:
    """Substitute a table row into g2p4f13's ζ equation (2ζ̇² = (1 − ζ²)(x − k + (x+k)ζ²), the
    corrected form).  The scale a and parameter m are made polynomial by solving
    a² = a(x, k)², m = m(x, k) (and the row's condition) for x, k; then the residual is reduced
    modulo C² = 1 − S², D² = 1 − m S² (or ch² = 1 + sh²)."""
    z = f["zeta"]
    kind, a_expr, m_expr = _scale_and_modulus(z)
    A, Mm = sp.symbols("A_scale m_par")
    eqs = [A**2 - a_expr**2]
    if m_expr is not None:
        eqs.append(sp.numer(sp.together(Mm - m_expr)))
    cond = f["condition"]
    if cond != 0:
        eqs.append(cond)
    sols = sp.solve(eqs, [x, k], dict=True)
    sols = [s for s in sols if all(v.is_polynomial(A, Mm) for v in s.values()) and len(s) == 2]
    if not sols:
        return Check(
            None, cert.undecided("could not express x, k polynomially in the scale and modulus")
        )
    sol = sols[0]
    if kind == "cosh":
        K = FracField(("A_scale", "sh", "ch"), QQ)
        Aa, S_, Ch = K.gens
        d = hyperbolic_derivation(K, Aa)
        zv = evaluate(z, {sp.cosh(a_expr * t): Ch}, K)
        R = PolyRing(K.symbols, QQ, "lex")
        tower = hyperbolic_tower(R)
    else:
        K = FracField(("A_scale", "m_par", "S", "C", "D"), QQ)
        Aa, Mp, S_, C_, D_ = K.gens
        d = jacobi_derivation(K, Aa, Mp)
        zv = evaluate(
            z,
            {sn(a_expr * t, m_expr): S_, cn(a_expr * t, m_expr): C_, dn(a_expr * t, m_expr): D_},
            K,
        )
        R = PolyRing(K.symbols, QQ, "lex")
        tower = jacobi_tower(R, R.gens[1])
    params = {A: K.gens[0]} if kind == "cosh" else {A: K.gens[0], Mm: K.gens[1]}
    X, Kk = evaluate(sol[x], params, K), evaluate(sol[k], params, K)
    res = _zeta_ode(zv, d(zv), X, Kk, int(f["ode_power"]))
    # the statement: the row's ζ written in the tower's variables, x and k solved from its scale
    # and modulus, the derivation of sh, ch (or sn, cn, dn); the residual as construction
    if kind == "cosh":
        zt = z.xreplace({sp.cosh(a_expr * t): sp.Symbol("ch")})
        inputs = [("dot_sh", "A_scale*ch"), ("dot_ch", "A_scale*sh")]
    else:
        at_t = {
            sn(a_expr * t, m_expr): "S",
            cn(a_expr * t, m_expr): "C",
            dn(a_expr * t, m_expr): "D",
        }
        zt = z.xreplace({k_: sp.Symbol(v_) for k_, v_ in at_t.items()})
        inputs = [
            ("dot_S", "A_scale*C*D"),
            ("dot_C", "-A_scale*S*D"),
            ("dot_D", "-A_scale*m_par*S*C"),
        ]
    ren = {A: sp.Symbol("A_scale"), Mm: sp.Symbol("m_par")}
    inputs += [("zeta", zt), ("x_", sol[x].xreplace(ren)), ("k_", sol[k].xreplace(ren))]
    p_ = int(f["ode_power"])
    construction = f"numer(2*dt(zeta)**{p_} - (1 - zeta**2)*(x_ - k_ + (x_ + k_)*zeta**2))"
    ok, ce = tower.certificate(
        res,
        f"2ζ̇^{f['ode_power']} − (1 − ζ²)(x − k + (x + k)ζ²) for ζ = {sp.sstr(z)}, "
        f"with x = {sp.sstr(sol[x])}, k = {sp.sstr(sol[k])} in terms of "
        f"A_scale (the time scale) and m_par (the parameter k0²);",
    )
    return Check(ok, cert.bound(ce, inputs, construction))


def row_ansatz(kind: str) -> dict:
    """Derive the scale² and parameter of row ``kind`` ('cn' or 'dn') by an ansatz solved exactly:
    ζ = kind(a t | m), match coefficients of 2ζ̇² = (1 − ζ²)(x − k + (x + k)ζ²) in ζ²."""
    a2, m, Z = sp.symbols("a2 m Z")
    # ζ̇² as a polynomial in ζ: cn' = −sn dn, dn' = −m sn cn
    if kind == "cn":
        zd2 = a2 * (1 - Z**2) * (1 - m + m * Z**2)
    elif kind == "dn":
        zd2 = a2 * (1 - Z**2) * (Z**2 - 1 + m)
    else:
        raise ValueError(kind)
    res = sp.Poly(sp.expand(2 * zd2 - (1 - Z**2) * (x - k + (x + k) * Z**2)), Z)
    return sp.solve(res.coeffs(), [a2, m], dict=True)[0]


# --------------------------------------------------------------------------- Staude rotation


def decide_staude_quadrature(f: Formula) -> Check:
    """Ṁ1² = (h − M1²)(2z − M1²) at h = 2x, c² = 2x on the Delone set, with z re-derived:
    (Ṁ1² − rhs)² lies in the ideal (k1, k2, H − 2x, (M, γ) − c, c² − 2x, |γ|² − 1)."""
    lv = level("staude")
    R = lv.ring
    sym = {sp.Symbol(n): R.gens[i] for i, n in enumerate(PHASE + ("c", "x"))}
    top = kovalevskaya("x")
    m1dot = R(top.vector_field()[0].as_expr())
    rhs = evaluate(f["rhs"], sym, R)
    statement = ([("H", top.H), ("rhs", f["rhs"])], ["bracket(M1, H)**2 - rhs"], "e3")
    return level_check(
        [("M1'^2 - rhs", m1dot**2 - rhs)],
        lv,
        "Ṁ1 from the flow (x symbolic);",
        power=int(f["power"]),
        statement=statement,
    )


def decide_f6(f: Formula) -> Check:
    """g2p4f6: y = M1/√(2x) as printed, u = σ√x t; the quadrature at c = +√(2x) becomes
    σ² y_u² = 2y(1 − y²)(−1 − y) (see the staude quadrature claim).  Both signs ±."""
    K = FracField(("sh", "ch"), QQ)
    _S, Ch = K.gens
    sig = sp.expand(f["scale"] / sp.sqrt(x))
    if sig.free_symbols:
        return Check(None, cert.undecided("the time scale is not a rational multiple of √x"))
    sig2 = sp.Rational(sig**2)
    d = hyperbolic_derivation(K, 1)  # d/du
    R = PolyRing(K.symbols, QQ, "lex")
    tw = hyperbolic_tower(R)
    parts = []
    for key in ("y_plus", "y_minus"):
        yv = evaluate(f[key], {ch: Ch}, K)
        eps = -1  # c = +√(2x)
        res = K(QQ(sig2.p, sig2.q)) * d(yv) ** 2 - 2 * yv * (1 - yv**2) * (eps - yv)
        parts.append((key, R(res.numer.as_expr())))
    inputs = [("sig2", sig2), ("dot_sh", "ch"), ("dot_ch", "sh")]
    inputs += [(key, f[key]) for key in ("y_plus", "y_minus")]
    cons = [
        f"numer(sig2*dt({y})**2 - 2*{y}*(1 - {y}**2)*(-1 - {y}))" for y in ("y_plus", "y_minus")
    ]
    ok, ce = decide_stacked(
        parts,
        tw,
        "σ² y_u² − 2y(1 − y²)(−1 − y) for both signs, modulo ch² = 1 + sh²; d/du sh = ch, ch = sh;",
        statement=(inputs, cons, ""),
    )
    return Check(ok, ce)


def decide_f6_full(f: Formula) -> Check:
    """The lower sign of g2p4f6 completed to a full Euler–Poisson solution: with v = u/2,
    ch u = 1 + 2 sh²v, √x = s, √2 = r (r² = 2), y = y₋(ch u), M1 = √(2x) y and

        M2 = −2s sh v/(ch²v + 1),  M3 = 2√2 s ch v/(ch²v + 1)   (M2² = −2xy(1+y), M3² = 2x(1 − y²)),
        γ1 = −y − 2y²,  γ2 = −M1M2/x,  γ3 = √(2x)(1 − y²)/M3     (the Delone relations, c = √(2x)),

    all six equations of the flow (x = s²) hold, and (M, γ) = √(2x), |γ| = 1, H = 2x, F3 = 0.
    d/dt = (σ s/2)·d/dv for u = σ√x t (σ from the formula's scale)."""
    sig = sp.expand(f["scale"] / sp.sqrt(x))
    if sig.free_symbols or not sig.is_Rational:
        return Check(None, cert.undecided("the time scale is not a rational multiple of √x"))
    K = FracField(("s", "r", "sh", "ch"), QQ)
    s_, r, S_, C_ = K.gens
    X = s_**2
    sg = K(QQ(int(sig.p), int(sig.q)))
    d = Derivation.of(K, {"sh": sg * s_ * C_ / 2, "ch": sg * s_ * S_ / 2})
    chu = 1 + 2 * S_**2
    yv = evaluate(f["y_minus"], {ch: chu}, K)
    m1 = r * s_ * yv
    m2 = -2 * s_ * S_ / (C_**2 + 1)
    m3 = 2 * r * s_ * C_ / (C_**2 + 1)
    G1 = -yv - 2 * yv**2
    G2 = -m1 * m2 / X
    G3 = r * s_ * (1 - yv**2) / m3
    state = [m1, m2, m3, G1, G2, G3]
    top = kovalevskaya("x")
    at = {sp.Symbol(n): v for n, v in zip((*PHASE, "x"), [*state, X])}
    R = PolyRing(K.symbols, QQ, "lex")
    tw = Tower.of(R, {"r": R(2), "ch": 1 + R.gens[2] ** 2})
    parts = [
        (f"d{n}/dt - flow", R((d(v) - evaluate(w.as_expr(), at, K)).numer.as_expr()))
        for n, v, w in zip(PHASE, state, top.vector_field())
    ]
    extra = [
        ("(M, g) - sqrt(2x)", m1 * G1 + m2 * G2 + m3 * G3 - r * s_),
        ("|g|^2 - 1", G1**2 + G2**2 + G3**2 - 1),
        ("H - 2x", evaluate(top.H.as_expr(), at, K) - 2 * X),
        ("F3", evaluate(top.integrals["F3"].as_expr(), at, K)),
    ]
    parts += [(n, R(e.numer.as_expr())) for n, e in extra]
    # the statement: the printed y₋ (ch u = 1 + 2sh²v), the completed state, H and F3 of the body
    st = {
        "M1": "r*s*y",
        "M2": "-2*s*sh/(ch**2 + 1)",
        "M3": "2*r*s*ch/(ch**2 + 1)",
        "g1": "-y - 2*y**2",
        "g2": "-st_M1*st_M2/s**2",
        "g3": "r*s*(1 - y**2)/st_M3",
    }
    at = ", ".join(f"{n}, st_{n}" for n in PHASE) + ", x, s**2"
    inputs = [("y", sp.sympify(f["y_minus"]).subs(ch, 1 + 2 * sh**2))]
    inputs += [("dot_sh", f"{sg}*s*ch/2"), ("dot_ch", f"{sg}*s*sh/2")]
    inputs += [(f"st_{n}", v) for n, v in st.items()]
    inputs += [("H", top.H), ("F3", top.integrals["F3"])]
    cons = [f"numer(dt(st_{n}) - subs(bracket({n}, H), {at}))" for n in PHASE]
    cons += [
        "numer(st_M1*st_g1 + st_M2*st_g2 + st_M3*st_g3 - r*s)",
        "numer(st_g1**2 + st_g2**2 + st_g3**2 - 1)",
        f"numer(subs(H, {at}) - 2*s**2)",
        f"numer(subs(F3, {at}))",
    ]
    ok, ce = decide_stacked(
        parts,
        tw,
        "The completed state substituted into the six equations of motion and the "
        "levels, numerators modulo √2² = 2, ch² = 1 + sh² (half-angle v = u/2);",
        statement=(inputs, cons, "e3", (*PHASE, "x")),
    )
    return Check(ok, ce)


# --------------------------------------------------------------------------- witnesses


def _class3_point(seed: int, dps: int = 40, cval=0):
    """A point of the class III level (x = 1): pick M, solve F3 = (h − c²)² for h by findroot."""
    rng = random.Random(seed)
    with mp.workdps(dps):
        Mv = [
            mp.mpf(rng.randint(100, 400)) / 1000,
            mp.mpf(rng.randint(900, 1300)) / 1000,
            mp.mpf(rng.randint(100, 300)) / 1000,
        ]
        cc = mp.mpf(cval)

        def state(hv):
            T = (Mv[0] ** 2 + Mv[1] ** 2 + 2 * Mv[2] ** 2) / 2
            G1 = T - hv
            n = mp.sqrt(Mv[1] ** 2 + Mv[2] ** 2)
            dd = (cc - Mv[0] * G1) / n
            s = mp.sqrt(1 - G1**2 - dd**2)
            u2, u3 = Mv[1] / n, Mv[2] / n
            return Mv + [G1, dd * u2 - s * u3, dd * u3 + s * u2]

        def F(hv):
            return kovalevskaya(1).evaluate(state(hv))["F3"] - (hv - cc**2) ** 2

        hv = mp.findroot(F, mp.mpf("0.5"))
        return state(hv), hv


def _class3_trajectory_witness(residual: Callable, what: str, cval=0) -> Witness:
    y0, hv = _class3_point(3, cval=cval)
    rhs = numeric.euler_poisson_rhs(*kovalevskaya(1).def1())
    with mp.workdps(numeric.DIGITS):
        ys = numeric.trajectory(rhs, y0, [mp.mpf(1) / 4, mp.mpf(1) / 2])
        worst = max(abs(residual(yv, hv, rhs(0, yv))) for yv in [y0] + ys)
        tol = mp.mpf(10) ** (-(numeric.DIGITS - 10))
        return Witness(
            "trajectory",
            numeric.DIGITS,
            mp.nstr(worst, 5),
            mp.nstr(tol, 3),
            bool(worst <= tol),
            f"{what}; Def1 trajectory from a point of the level (x = 1, h = {mp.nstr(hv, 12)}), "
            "t ∈ {0, 1/4, 1/2}",
        )


def _phi_parts(yv, dy):
    m1, _m2, m3 = yv[:3]
    rho = mp.sqrt(m1**2 + m3**2)
    pd = (dy[0] * m3 - m1 * dy[2]) / rho**2
    return pd, m3 / rho, m1 / rho


def _witness_f12(f: Formula) -> Witness:
    fn = numeric.mp_function(f["phid2"] - f["rhs"], ["phid", "cosphi", "k", "x"])

    def res(yv, hv, dy):
        pd, cph, _ = _phi_parts(yv, dy)
        return fn(pd, cph, hv, 1)

    return _class3_trajectory_witness(res, "φ̇² − 2(x − k cos φ) cos φ")


def _witness_f10(f: Formula) -> Witness:
    fn = numeric.mp_function(f["phid"].subs(k2s, f["k2"]), list(PHASE) + ["x"])

    def res(yv, hv, dy):
        return _phi_parts(yv, dy)[0] - fn(*yv, 1)

    return _class3_trajectory_witness(res, "φ̇(numeric) − printed φ̇")


def _witness_f11(f: Formula) -> Witness:
    """lhs − rhs of g2p4f11 along a trajectory; φ̈ by mpmath.diff of φ̇(state) along the field."""
    fn = numeric.mp_function(f["lhs"] - f["rhs"], ["phidd", "phid", "cosphi", "sinphi", "h"])
    rhs = numeric.euler_poisson_rhs(*kovalevskaya(1).def1())

    def phid_at(yv):
        return _phi_parts(yv, rhs(0, yv))[0]

    def res(yv, hv, dy):
        pd, cph, sph = _phi_parts(yv, dy)
        pdd = mp.diff(lambda tau: phid_at([p + tau * q for p, q in zip(yv, dy)]), 0)
        return fn(pdd, pd, cph, sph, hv)

    return _class3_trajectory_witness(res, "2φ̈ cos φ + φ̇^p sin φ − 2h cos²φ sin φ")


def _witness_theta(f: Formula) -> Witness:
    """θ = ½ atan2(k2, k1): θ̇ (by mpmath.diff along the field) against the printed θ̇ = −M3,
    along a trajectory on the class III level (x = 1)."""
    thd = numeric.mp_function(f["thetad"], list(PHASE))

    def theta(yv):
        m1, m2, _m3, G1, G2, _G3 = yv
        return mp.atan2(G2 + m1 * m2, G1 + (m1**2 - m2**2) / 2) / 2

    def res(yv, hv, dy):
        return mp.diff(lambda tau: theta([p + tau * q for p, q in zip(yv, dy)]), 0) - thd(*yv)

    return _class3_trajectory_witness(res, "θ̇ − (−M3), θ = atan2(k2, k1)/2")


def _witness_row(f: Formula) -> Witness:
    """ODE residual of the row at random times, x = 1 and k as in the row (40 digits)."""
    z = f["zeta"]
    kv = {"cn": sp.Rational(1, 3), "dn": sp.Rational(5, 2), "cosh": 1}[_scale_and_modulus(z)[0]]
    zz = z.subs({x: 1, k: kv})
    ode = 2 * sp.diff(zz, t) ** 2 - (1 - zz**2) * (1 - kv + (1 + kv) * zz**2)
    rng = random.Random(5)
    with mp.workdps(numeric.DIGITS):
        worst = mp.mpf(0)
        for _ in range(numeric.MIN_POINTS):
            tv = sp.Rational(rng.randint(1, 2000), 1000)
            worst = max(worst, abs(mp.mpf(sp.N(ode.subs(t, tv), numeric.DIGITS))))
        tol = mp.mpf(10) ** (-(numeric.DIGITS - 8))
    return Witness(
        "random times",
        numeric.DIGITS,
        mp.nstr(worst, 5),
        mp.nstr(tol, 3),
        bool(worst <= tol),
        f"2ζ̇² − (1 − ζ²)(x − k + (x + k)ζ²) at {numeric.MIN_POINTS} random t, x = 1, k = {kv}, sn/cn/dn by mpmath",
    )


def _witness_f6(f: Formula) -> Witness:
    """M1(t) of g2p4f6 (x = 1, c = √2) against Ṁ1² = (2 − M1²)(−√2 M1 − M1²) at random t."""
    rng = random.Random(7)
    with mp.workdps(numeric.DIGITS):
        worst = mp.mpf(0)
        for key in ("y_plus", "y_minus"):
            yf = numeric.mp_function(f[key], ["ch"])
            sc = mp.mpf(sp.N(f["scale"].subs(x, 1), numeric.DIGITS))

            def M1(tv, yf=yf, sc=sc):
                return mp.sqrt(2) * yf(mp.cosh(sc * tv))

            for _ in range(numeric.MIN_POINTS):
                tv = mp.mpf(rng.randint(50, 900)) / 1000
                m = M1(tv)
                md = mp.diff(M1, tv)
                worst = max(worst, abs(md**2 - (2 - m**2) * (-mp.sqrt(2) * m - m**2)))
        tol = mp.mpf(10) ** (-(numeric.DIGITS - 10))
    return Witness(
        "random times",
        numeric.DIGITS,
        mp.nstr(worst, 5),
        mp.nstr(tol, 3),
        bool(worst <= tol),
        f"Ṁ1² − (h − M1²)(−c M1 − M1²) at x = 1, h = 2, c = √2, both signs, {numeric.MIN_POINTS} random t each",
    )


def _witness_staude_q(f: Formula) -> Witness:
    """Along a Def1 trajectory from a point of the Staude-level Delone set (x = 1, c = √2)."""
    with mp.workdps(numeric.DIGITS):
        m1 = mp.mpf(-1) / 2
        s2 = mp.sqrt(2)
        z = -s2 * m1 / 2
        m2 = mp.sqrt(2 * z - m1**2)
        m3 = mp.sqrt(2 - m1**2)
        G1 = z - m1**2
        G2 = -m1 * m2
        G3 = (s2 + m1 * z) / m3  # from x c = −M1 z + x M3 γ3
        y0 = [m1, m2, m3, G1, G2, G3]
        rhs = numeric.euler_poisson_rhs(*kovalevskaya(1).def1())
        ys = numeric.trajectory(rhs, y0, [mp.mpf(1) / 4])
        worst = mp.mpf(0)
        for yv in [y0] + ys:
            dy = rhs(0, yv)
            worst = max(worst, abs(dy[0] ** 2 - (2 - yv[0] ** 2) * (-s2 * yv[0] - yv[0] ** 2)))
        tol = mp.mpf(10) ** (-(numeric.DIGITS - 10))
    return Witness(
        "trajectory",
        numeric.DIGITS,
        mp.nstr(worst, 5),
        mp.nstr(tol, 3),
        bool(worst <= tol),
        "Ṁ1² − (2 − M1²)(−√2 M1 − M1²) at t = 0, 1/4 from a point with k1 = k2 = 0, h = 2, c = √2",
    )


# --------------------------------------------------------------------------- the claims

CONV3 = (
    "Kovalevskaya top, x symbolic",
    "c = 0",
    "h = k > 0 (class III, upper branch)",
    "|γ| = 1",
    "φ: M1 = ρ sin φ, M3 = ρ cos φ, ρ = √(M1² + M3²)",
)

F9 = Formula(k1=g1 + (M1**2 - M2**2) / 2, k2=g2 + M1 * M2, x=1)
F10 = Formula(phid=M2 - M1 * k2s / (M1**2 + M3**2), k2=x * g2 + M1 * M2)
F11_PRINTED = Formula(lhs=2 * phidd * cosphi + phid * sinphi, rhs=2 * h * cosphi**2 * sinphi)
F11_CORRECTED = F11_PRINTED.replace(lhs=2 * phidd * cosphi + phid**2 * sinphi)
FIRST_INTEGRAL = Formula(
    integral=phid**2 / cosphi + 2 * h * cosphi,
    multiplier=phid / cosphi**2,
    ode_lhs=F11_CORRECTED["lhs"],
    ode_rhs=F11_CORRECTED["rhs"],
)
F12 = Formula(phid2=phid**2, rhs=2 * (x - k * cosphi) * cosphi)
REMARK = Formula(phid2=phid**2, rhs=2 * (x - (k + c**2) * cosphi) * cosphi)
THETA = Formula(
    thetad=-M3, energy_lhs=M1**2 + M3**2 - k1s, rho2=M1**2 + M3**2, rho2_rhs=2 * k * costh**2
)
UDOT = Formula(udot=sp.Symbol("w") * cosphi)
F13_PRINTED = Formula(lhs=2 * zetad, rhs=(1 - zeta**2) * (x - k + (x + k) * zeta**2))
F13_CORRECTED = F13_PRINTED.replace(lhs=2 * zetad**2)
ROW1 = Formula(zeta=cn(sp.sqrt(x) * t, (x + k) / (2 * x)), condition=0, ode_power=2)
ROW2 = Formula(zeta=dn(sp.sqrt((x + k) / 2) * t, 2 * x / (x + k)), condition=0, ode_power=2)
ROW3 = Formula(zeta=1 / sp.cosh(sp.sqrt(x) * t), condition=k - x, ode_power=2)
STAUDE_Q = Formula(rhs=(2 * x - M1**2) * (-c * M1 - M1**2), power=2)
F6 = Formula(
    y_plus=(3 + ch**2 + 4 * ch) / (9 - ch**2),
    y_minus=(3 + ch**2 - 4 * ch) / (9 - ch**2),
    scale=2 * sp.sqrt(x),
)
F6_LOWER = Formula(y_minus=F6["y_minus"], scale=F6["scale"])
"""g2p4f6 with the lower sign only: the part g2p4f6.full states (the upper sign is no motion)."""


def _perturb_row(f: Formula) -> Formula:
    z = f["zeta"]
    kind, a, m = _scale_and_modulus(z)
    if kind == "cosh":
        return f.replace(zeta=1 / sp.cosh(2 * sp.sqrt(x) * t))
    fn = {"cn": cn, "dn": dn}[kind]
    return f.replace(zeta=fn(a * t, m / 2))


CLAIMS = [
    Claim(
        id="g2p4f6.quadrature",
        label="g2p4f5",
        section="2.2",
        title="Delone quadrature g2p4f5 at the Staude point c² = 2x, h = 2x, k = 0",
        printed_latex=r"\dot M_1=M_2M_3=\left((h-M_1^2)(2z-M_1^2)\right)^{1/2},",
        printed=STAUDE_Q,
        decide=decide_staude_quadrature,
        perturb=lambda f: f.replace(rhs=(2 * x - M1**2) * (-2 * c * M1 - M1**2)),
        witness=_witness_staude_q,
        statement="On the Delone set k1 = k2 = 0 with h = 2x, (M, γ) = c, c² = 2x (z re-derived: "
        "h z² + 2xcM1 z + x²(c² − h + M1²) = 0 has the double root z = −cM1/2), "
        "Ṁ1² = (2x − M1²)(−cM1 − M1²); the square of the difference lies in the ideal.",
        conventions=(
            "x symbolic",
            "k² = 0 via the Delone relations g2p4f3",
            ("h = 2x, c² = 2x (the paper's c² = 2, h = 2 at x = 1, made homogeneous)"),
            "|γ| = 1",
        ),
        hypotheses=("k1 = k2 = 0", "H = 2x", "(M, γ) = c", "c² = 2x"),
        method="radical membership (power 2) with cofactors (tracked Buchberger)",
    ),
    Claim(
        id="g2p4f6",
        label="g2p4f6",
        section="2.2",
        title="Staude rotation: the asymptotic solution",
        printed_latex=r"M_1=\sqrt {2x} \frac {3 +\ch^2u\pm 4\ch u} {9-\ch^2 u}, \q u=2\sqrt {x} t.",
        printed=F6,
        decide=decide_f6,
        witness=_witness_f6,
        perturb=lambda f: f.replace(scale=sp.sqrt(2 * x)),
        statement="M1(t) solves the quadrature of g2p4f6.quadrature for c = +√(2x) (both signs ±); "
        "M1 → −√(2x) (the Staude rotation γ = (−1, 0, 0)) as t → ±∞.  Only the lower sign is a "
        "real motion: M2² = −2x y(1 + y) ≥ 0 and M3² = 2x(1 − y²) ≥ 0 need y = M1/√(2x) ∈ [−1, 0], "
        "and y₋ = −(ch u − 1)/(ch u + 3) stays there, while y₊ = (ch u + 1)/(3 − ch u) has a pole "
        "at ch u = 3 (it solves the ODE but not the motion).",
        conventions=("y = M1/√(2x)", "c = +√(2x) (for c = −√(2x) replace M1 by −M1)", "x > 0"),
        method="substitution; exact reduction modulo ch² = 1 + sh²",
    ),
    Claim(
        id="g2p4f6.full",
        label="g2p4f6",
        section="2.2",
        title="Staude asymptote: the lower sign is a solution of the full Euler–Poisson equations",
        printed_latex=r"M_1=\sqrt {2x} \frac {3 +\ch^2u\pm 4\ch u} {9-\ch^2 u}, \q u=2\sqrt {x} t.",
        printed=F6_LOWER,
        decide=decide_f6_full,
        perturb=lambda f: f.replace(scale=sp.sqrt(x)),
        statement="M1 of g2p4f6 with the lower sign, completed by the Delone relations (M2, M3 and γ in the "
        "half-angle v = u/2, see the decider), satisfies all six Euler–Poisson equations of the "
        "Kovalevskaya top exactly, on the level c = √(2x), h = 2x, k² = 0, |γ| = 1.",
        conventions=("x symbolic (√x = s)", "c = +√(2x)", "lower sign (the real motion)"),
        method="substitution; reduction modulo √2² = 2, ch² = 1 + sh²",
    ),
    Claim(
        id="g2p4f9",
        label="g2p4f9",
        section="2.2",
        title="Class III: the parametrisation by φ, θ",
        printed_latex=r"M_1 =\sqrt {M_1^2+M_3^2} \sin\vfi, \q M_3 =\sqrt {M_1^2+M_3^2} \cos\vfi \\ "
        r"k_1=k\cos 2\ta, \qq k_2=k\sin 2\ta,",
        printed=F9,
        decide=decide_f9,
        perturb=lambda f: f.replace(k2=g2 + 2 * M1 * M2),
        statement="With k1 = γ1 + (M1² − M2²)/2, k2 = γ2 + M1M2 (x = 1, as printed), F3 = k1² + k2², so "
        "k1 = k cos 2θ, k2 = k sin 2θ parametrise the level F3 = k² (and M1, M3 by ρ, φ trivially).",
        conventions=("x = 1 (as the paper states here)",),
        method="identity",
    ),
    Claim(
        id="g2p4f10",
        label="g2p4f10",
        section="2.2",
        title="Class III: φ̇",
        printed_latex=r"\dot\vfi=M_2-\frac {M_1k_2} {M_1^2+M_3^2}.",
        printed=F10,
        decide=decide_f10,
        witness=_witness_f10,
        statement="With tan φ = M1/M3 and k2 = xγ2 + M1M2, φ̇ = M2 − M1k2/(M1² + M3²) along the "
        "Kovalevskaya flow (identity in Q(M, γ, x); no level needed).",
        conventions=("x symbolic", "k2 = xγ2 + M1M2 (the paper writes it at x = 1)"),
        method="identity in a fraction field",
    ),
    Claim(
        id="g2p4f11",
        label="g2p4f11",
        section="2.2",
        title="Class III: second-order equation for φ",
        printed_latex=r"2\ddot\vfi\cos\vfi+\dot\vfi\sin\vfi=2h\cos^2\vfi\sin\vfi.",
        printed=F11_PRINTED,
        corrected=F11_CORRECTED,
        decide=decide_f11,
        witness=_witness_f11,
        correction_note=r"\dot\vfi\sin\vfi \to \dot\vfi^2\sin\vfi (a dropped square)",
        perturb=lambda f: f.replace(rhs=3 * h * cosphi**2 * sinphi),
        statement="On the class III set, 2φ̈ cos φ + φ̇² sin φ = 2h cos²φ sin φ; the printed φ̇ sin φ "
        "fails (nonzero normal form).",
        conventions=CONV3,
        hypotheses=("H = h", "F3 = h²", "(M, γ) = 0", "|γ| = 1"),
        method="ρ-tower reduction, then ideal membership with cofactors",
        expected="misprint",
    ),
    Claim(
        id="g2p4f11.integral",
        label=None,
        section="2.2",
        title="Class III: the first integral of g2p4f11",
        printed_latex=r"\frac{\dot\vfi^2}{\cos\vfi}+2h\cos\vfi=c_1=\const.",
        printed=FIRST_INTEGRAL,
        decide=decide_first_integral,
        perturb=lambda f: f.replace(integral=phid**2 / cosphi + h * cosphi),
        statement="d/dt(φ̇²/cos φ + 2h cos φ) = (φ̇/cos²φ)(2φ̈ cos φ + φ̇² sin φ − 2h cos²φ sin φ): the "
        "display is a first integral of g2p4f11 as corrected (it is not one of the printed form).",
        conventions=("g2p4f11 read with φ̇² sin φ (see g2p4f11)",),
        method="formal identity",
    ),
    Claim(
        id="g2p4f12",
        label="g2p4f12",
        section="2.2",
        title="Class III: φ̇² = 2(x − k cos φ) cos φ",
        printed_latex=r"\dot\vfi^2=2 (x-k\cos\vfi) \cos\vfi, \q k > 0.",
        printed=F12,
        decide=decide_f12,
        witness=_witness_f12,
        perturb=lambda f: f.replace(rhs=2 * (x - 2 * k * cosphi) * cosphi),
        statement="On the class III set (c = 0, h = k) the norm of φ̇² − 2(x − k cos φ) cos φ lies in the "
        "ideal (this is c1² = 4x²), and on the component cos φ ≥ 0 the sign gives c1 = 2x.",
        conventions=CONV3 + ("component cos φ ≥ 0 (M3 ≥ 0); on cos φ ≤ 0, c1 = −2x",),
        hypotheses=("H = h = k", "F3 = h²", "(M, γ) = 0", "|γ| = 1", "M3 ≥ 0", "x > 0"),
        method="norm membership with cofactors + sign of the conjugate factor by its form",
    ),
    Claim(
        id="sec2.2.III.remark_c",
        label=None,
        section="2.2",
        title="Remark: φ̇² = 2(x − (k + c²) cos φ) cos φ for c ≠ 0",
        printed_latex=r"\dot\vfi^2=2 (x- (k+c^2) \cos\vfi) \cos\vfi.",
        printed=REMARK,
        decide=decide_remark_c,
        perturb=lambda f: f.replace(rhs=2 * (x - (2 * k + c**2) * cosphi) * cosphi),
        statement="The paper says this holds for 'a similar (but a little different) angular variable' "
        "that it does not define.  With the φ of g2p4f9 it fails on the c ≠ 0 class III set "
        "(k = h − c²): the norm has a nonzero normal form.  No definition of the other variable "
        "is given; a family of natural ones (g2p4f9's φ shifted by c-multiples of γ, "
        "remark_c_family) is searched by the same exact test and none satisfies the equation, "
        "so no correction is claimed.",
        conventions=("φ of g2p4f9 (the only one defined)", "class III, c ≠ 0: k = h − c²"),
        method="norm test modulo a Gröbner basis (sympy)",
        expected="fails",
    ),
    Claim(
        id="sec2.2.III.theta",
        label=None,
        section="2.2",
        title="Class III: the θ equations",
        printed_latex=r"\dot\ta=-M_3=-\sqrt{M_1^2+M_3^2}\cos\vfi,\ M_1^2+M_3^2-k_1=h,\ "
        r"\sqrt{M_1^2+M_3^2}=\pm\sqrt{2k}\cos\ta",
        printed=THETA,
        decide=decide_theta,
        witness=_witness_theta,
        perturb=lambda f: f.replace(thetad=-2 * M3),
        statement="With k1 = k cos 2θ, k2 = k sin 2θ: θ̇ = −M3 identically; M1² + M3² − k1 = H "
        "identically; and M1² + M3² = 2k cos²θ on H = k (exact division by H − k).",
        conventions=("x symbolic", "k1 = xγ1 + (M1² − M2²)/2, k2 = xγ2 + M1M2", "k² = F3"),
        method="identities + exact division",
    ),
    Claim(
        id="sec2.2.III.u",
        label=None,
        section="2.2",
        title="Class III: u̇ = √(2k) cos φ, ch u = 1/cos θ",
        printed_latex=r"\dot\ta =\sqrt {2k} \cos\vfi\cos\ta\ \Rightarrow\ \dot u =\sqrt {2k} \cos\vfi,\ "
        r"\cos\ta=(\ch u)^{-1}",
        printed=UDOT,
        decide=decide_u,
        perturb=lambda f: f.replace(udot=2 * sp.Symbol("w") * cosphi),
        statement="θ̇ = √(2k) cos φ cos θ (the lower sign ρ = −√(2k) cos θ) with cos θ = 1/ch u, "
        "sin θ = th u gives u̇ = √(2k) cos φ.",
        conventions=("w = √(2k)", "sin θ = th u (u ≥ 0 branch)"),
        method="identity modulo ch² = 1 + sh²",
    ),
    Claim(
        id="g2p4f13",
        label="g2p4f13",
        section="2.2",
        title="Class III: the ζ = tan(φ/2) equation",
        printed_latex=r"2\dot\zeta=(1-\zeta^2)(x-k+(x+k)\zeta^2),\q \zeta =\tg\frac \vfi 2",
        printed=F13_PRINTED,
        corrected=F13_CORRECTED,
        decide=decide_f13,
        correction_note=r"2\dot\zeta \to 2\dot\zeta^2 (a dropped square)",
        statement="g2p4f12 under ζ = tan(φ/2) is 2ζ̇² = (1 − ζ²)(x − k + (x + k)ζ²).",
        conventions=("ζ = tan(φ/2)",),
        method="identity in Q(ζ, ζ̇, x, k)",
        expected="misprint",
    ),
    Claim(
        id="g2p4f13.row1",
        label=None,
        section="2.2",
        title="Class III table, row 1: ζ = cn(√x t, k0), k < x",
        printed_latex=r"1. & k < x, & \zeta =\t {cn} (\sqrt x t, \, k_0), & k_0^2 =\frac {x+k} {2x}",
        printed=ROW1,
        decide=decide_row,
        witness=_witness_row,
        perturb=_perturb_row,
        statement="ζ = cn(√x t | m), m = k0² = (x + k)/(2x) solves 2ζ̇² = (1 − ζ²)(x − k + (x + k)ζ²).",
        conventions=(
            "k0² is the parameter m of cn(u | m)",
            "g2p4f13 read with ζ̇² (see g2p4f13)",
            "x > 0",
        ),
        method="substitution; reduction modulo C² = 1 − S², D² = 1 − m S²",
    ),
    Claim(
        id="g2p4f13.row2",
        label=None,
        section="2.2",
        title="Class III table, row 2: ζ = dn(√((x+k)/2) t, k0), k > x",
        printed_latex=r"2. & k > x, & \zeta=\t{dn}\Bigl(\sqrt{\frac{x+k}{2}}t,\,k_0\Bigr), & "
        r"k_0^2 =\frac {2x} {x+k}",
        printed=ROW2,
        decide=decide_row,
        witness=_witness_row,
        perturb=_perturb_row,
        statement="ζ = dn(√((x + k)/2) t | m), m = 2x/(x + k) solves the ζ equation.",
        conventions=("k0² is the parameter m of dn(u | m)", "g2p4f13 read with ζ̇²", "x > 0"),
        method="substitution; reduction modulo C² = 1 − S², D² = 1 − m S²",
    ),
    Claim(
        id="g2p4f13.row3",
        label=None,
        section="2.2",
        title="Class III table, row 3: ζ = 1/ch(√x t), k = x",
        printed_latex=r"3. & k=x, & \zeta = (\ch\sqrt x t) ^ {-1}",
        printed=ROW3,
        decide=decide_row,
        witness=_witness_row,
        perturb=_perturb_row,
        statement="ζ = sech(√x t) solves the ζ equation at k = x.",
        conventions=("g2p4f13 read with ζ̇²", "x > 0"),
        method="substitution; reduction modulo ch² = 1 + sh²",
    ),
]
