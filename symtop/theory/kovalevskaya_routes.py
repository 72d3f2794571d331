"""The state route and the direct route of Kovalevskaya's separating variables (g2p4f1, g2p4f2),
split out of :mod:`symtop.theory.kovalevskaya_variables` (its docstring states the normalization
and the routes; its :func:`~symtop.theory.kovalevskaya_variables.decide_kovalevskaya`, the (z, ξ)
route, falls back on :func:`decide_kovalevskaya_direct`).

* **Vieta over W** (:func:`kovalevskaya_vieta`): s1 + s2 and s1 s2 in
  Q(M1, M2, h, c, k²)[W]/(W² − R1R2).
* **state route** (:func:`decide_kovalevskaya_state`, independent cross-check): E in the state
  variables, h, c, k² → H, F1, F3, reduced by |γ|² = 1.
* **direct route** (:func:`decide_kovalevskaya_direct`): every quantity an element a + bW of
  Q(state)[W]/(W² − D), differentiated with Ẇ = Ḋ W/(2D); both parts must lie in the level ideal.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from functools import lru_cache

import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.fields import FracField

from symtop.algebra import certificates as cert
from symtop.algebra.flint import (
    QuadExt,
    _ctx,
    _deriv,
    _fieldK,
    _fq,
    _reduce,
    _sphere,
    flint_to_ring,
    flint_to_ring_inv,
    to_flint,
)
from symtop.algebra.rings import PHASE, ring_of
from symtop.bodies.tops import kovalevskaya
from symtop.claims import Check, Formula
from symtop.theory.kovalevskaya_symbols import _Q, M1, M2, R1_, R2_, R_, W_, s, z1, z2


@dataclass(frozen=True)
class KovalevskayaVieta:
    """s1 + s2 = σ = A/δ, s1 s2 = π = B/δ² (A, B, δ polynomials in M1, M2, h, c, k2)."""

    A: sp.Expr
    B: sp.Expr
    delta: sp.Expr
    R: sp.Expr  # R(z1, z2) in the state (real)
    D: sp.Expr  # the radicand in the state (real)
    symmetric: bool
    parts: tuple  # (alpha_i, beta_i, delta_i) with s_i = (alpha_i + beta_i W)/delta_i
    imaginary: tuple  # imaginary parts found (should be zeros)


_I = sp.Symbol("I_")  # the imaginary unit as a ring generator, reduced by I_² + 1


def _real_split(expr):
    """expr (polynomial in I_) reduced mod I_² + 1: (real part, imaginary part)."""
    p = sp.Poly(sp.expand(expr), _I)
    re, im = sp.Integer(0), sp.Integer(0)
    for (k,), cf in p.terms():
        sign = 1 if k % 4 in (0, 1) else -1
        if k % 2 == 0:
            re += sign * cf
        else:
            im += sign * cf
    return sp.expand(re), sp.expand(im)


def kovalevskaya_vieta(form: Formula) -> KovalevskayaVieta:
    """σ = s1 + s2 and π = s1 s2 of the Formula's s1, s2, exactly, in Q(state)[W]/(W² − D)."""
    Rf = sp.Lambda((z1, z2), form["R"])
    Z1, Z2 = M1 + _I * M2, M1 - _I * M2
    Rst, Rim = _real_split(Rf(Z1, Z2))
    R1, R2 = sp.expand(Rf(Z1, Z1)), sp.expand(Rf(Z2, Z2))
    D, Dim = _real_split(sp.sympify(form["radicand"]).subs({R1_: R1, R2_: R2}, simultaneous=True))
    parts, ims = [], [Rim, Dim]
    for key in ("s1", "s2"):
        num, den = sp.fraction(sp.together(sp.sympify(form[key])))
        pnum = sp.Poly(sp.expand(num), W_)
        if pnum.degree() > 1 or den.has(W_):
            raise ValueError(f"{key} must be (alpha + beta W)/delta with alpha, beta, delta W-free")
        al, be = pnum.coeff_monomial(1), pnum.coeff_monomial(W_)
        sub = {R_: Rst, z1: Z1, z2: Z2}
        vals = []
        for e in (al, be, den):
            re, im = _real_split(sp.sympify(e).subs(sub, simultaneous=True))
            ims.append(im)
            vals.append(re)
        parts.append(tuple(vals))
    (a1, b1, d1), (a2, b2, d2) = parts
    K = FracField(("M1", "M2", "h", "c", "k2"), QQ)
    A1, B1, D1, A2, B2, D2, DD = (K.from_expr(e) for e in (a1, b1, d1, a2, b2, d2, D))
    sig_w = B1 / D1 + B2 / D2
    pi_w = (A1 * B2 + A2 * B1) / (D1 * D2)
    sig = A1 / D1 + A2 / D2
    pi_ = (A1 * A2 + B1 * B2 * DD) / (D1 * D2)
    symmetric = sig_w == 0 and pi_w == 0
    dl = sp.lcm(sig.denom.as_expr(), pi_.denom.as_expr())
    Kd = K.from_expr(dl)
    A = sig * Kd
    B = pi_ * Kd * Kd
    if A.denom != 1 or B.denom != 1:
        raise ArithmeticError("Vieta: denominators did not clear")
    return KovalevskayaVieta(
        A.numer.as_expr(), B.numer.as_expr(), dl, Rst, D, symmetric, tuple(parts), tuple(ims)
    )


_KCTX_NAMES = ("S", "g1", "M1", "M2", "M3", "g2", "g3", "h", "c", "k2")


@lru_cache(maxsize=1)
def _kov_setup():
    ctx = _ctx(_KCTX_NAMES)
    top = kovalevskaya(1)
    Rr = top.ring
    ph = [flint_to_ring_inv(p, ctx) for p in top.vector_field()]
    field_ = {ctx.variable_to_index(n): X for n, X in zip(PHASE, ph)}
    H = flint_to_ring_inv(top.H, ctx)
    F3 = flint_to_ring_inv(top.integrals["F3"], ctx)
    G = [ctx.gen(ctx.variable_to_index(n)) for n in PHASE]
    F1 = G[0] * G[3] + G[1] * G[4] + G[2] * G[5]
    del Rr
    return ctx, field_, H, F1, F3


@dataclass(frozen=True)
class AbelJacobiProof:
    holds: bool
    E: object  # the polynomial E(S) (flint), before substitution
    quad: object
    quotient: object
    remainder: object  # r1 S + r0 after h, c, k2 -> H, F1, F3, before the sphere
    sphere_cofactor: object
    residue: object  # normal form modulo the sphere
    seconds: float


def kovalevskaya_E(form: Formula, vieta: KovalevskayaVieta | None = None, substitute_first=False):
    """E(S) = L(S)² − τ² Σ p_j S^j δ^{N−j}·δ^{…} and the quadratic S² − A S + B (flint)."""
    vt = vieta or kovalevskaya_vieta(form)
    ctx, field_, H, F1, F3 = _kov_setup()
    A, B, dl = (to_flint(e, ctx) for e in (vt.A, vt.B, vt.delta))
    Sg = ctx.gen(0)
    Pp = sp.Poly(sp.expand(form["P"]), s)
    N = max(6, Pp.degree())
    if substitute_first:
        sub = [ctx.gen(i) for i in range(7)] + [H, F1, F3]
        A, B, dl = (p.compose(*sub) for p in (A, B, dl))
    Ad, Bd, dd = (_deriv(p, field_) for p in (A, B, dl))
    L = Sg * (Ad * dl - A * dd) - (Bd * dl - 2 * B * dd)
    tau2 = _fq(sp.Rational(sp.sympify(form["tau"]) ** 2))
    E = L * L * dl ** (N - 6)
    dpow = [ctx.constant(1)]
    for _ in range(N):
        dpow.append(dpow[-1] * dl)
    Spow = ctx.constant(1)
    for j in range(Pp.degree() + 1):
        cj = Pp.coeff_monomial(s**j)
        if cj != 0:
            E -= tau2 * to_flint(cj, ctx) * Spow * dpow[N - j]
        Spow = Spow * Sg
    quad = Sg**2 - A * Sg + B
    return ctx, E, quad, (H, F1, F3)


def kovalevskaya_proof(form: Formula, substitute_first: bool = False) -> AbelJacobiProof:
    """Reduce E(S) modulo the quadratic, substitute h, c, k² → H, F1, F3, reduce by |γ|² = 1."""
    t0 = time.perf_counter()
    ctx, E, quad, (H, F1, F3) = kovalevskaya_E(form, substitute_first=substitute_first)
    Q, r = divmod(E, quad)
    sub = [ctx.gen(i) for i in range(7)] + [H, F1, F3]
    if not substitute_first:
        r = r.compose(*sub)
    (qs,), res = _reduce(r, [_sphere(ctx)])
    return AbelJacobiProof(res.is_zero(), E, quad, Q, r, qs, res, time.perf_counter() - t0)


def _phase_point():
    """A rational state on |γ| = 1 where δ, the discriminant and the residues are tested."""
    return {
        "M1": _Q(1, 2),
        "M2": _Q(1, 3),
        "M3": _Q(-2, 5),
        "g1": _Q(2, 7),
        "g2": _Q(3, 7),
        "g3": _Q(6, 7),
    }


def decide_kovalevskaya_state(form: Formula) -> Check:
    """Second, independent route (state variables): the remainder of E(S) modulo the quadratic,
    after h, c, k² → H, F1, F3, reduced by γ² = 1.  Certificates: the counterexample value at a
    rational state when it fails; the term counts when it holds (the polynomials are too long for
    the certificate parser, the (z, ξ) route of :func:`decide_kovalevskaya` gives the certificate)."""
    pr = kovalevskaya_proof(form)
    ctx = pr.E.context()
    if pr.holds:
        return Check(
            True,
            cert.Certificate(
                "none",
                f"State route: E(S) ≡ 0 modulo (S² − AS + B, γ² − 1) after h, c, k² → H, F1, F3 "
                f"({len(pr.E)} terms in E, {len(pr.remainder)} in the remainder).",
            ),
        )
    pt = _phase_point()
    vals = (
        [ctx.gen(0)] + [ctx.constant(_fq(pt[n])) for n in _KCTX_NAMES[1:7]] + [ctx.constant(0)] * 3
    )
    at = pr.residue.compose(*vals)
    Rs = ring_of(("S",))
    return Check(
        False,
        cert.nonzero(
            _S_ring(at, Rs),
            "State route: the remainder r1 S + r0, at the rational state "
            f"{pt} on |γ| = 1, is this nonzero polynomial in S.",
        ),
    )


def _S_ring(p, Rs):
    """A flint polynomial in which only S (index 0) occurs, as an element of Q[S]."""
    out = {}
    for m, cf in p.to_dict().items():
        if any(m[1:]):
            raise ValueError("not a polynomial in S alone")
        out[(m[0],)] = QQ(int(cf.p), int(cf.q))
    return Rs.from_dict(out)


def decide_kovalevskaya_direct(form: Formula, vt: KovalevskayaVieta | None = None) -> Check:
    """Direct route: (ṡ_i (s1 − s2))² − τ² P(s_i) computed in Q(state)[W]/(W² − D)."""
    vt = vt or kovalevskaya_vieta(form)
    K = _fieldK(PHASE + ("h", "c", "k2"))
    top = kovalevskaya(1)
    X = [K.from_expr(p.as_expr()) for p in top.vector_field()]
    gens = K.gens[:6]

    def dot(e):
        return sum((e.diff(g) * Xi for g, Xi in zip(gens, X)), K.zero)

    ext = QuadExt(K, K.from_expr(vt.D), dot)
    si = [
        (K.from_expr(al) / K.from_expr(dl), K.from_expr(be) / K.from_expr(dl))
        for al, be, dl in vt.parts
    ]
    diff = ext.add(si[0], ext.scale(-1, si[1]))
    Pp = sp.Poly(sp.expand(form["P"]), s)
    coeffs = [K.from_expr(Pp.coeff_monomial(s**j)) for j in range(Pp.degree() + 1)]
    tau2 = K.from_expr(sp.sympify(form["tau"]) ** 2)
    ctx, _, H, F1, F3 = _kov_setup()
    sub = [ctx.gen(i) for i in range(7)] + [H, F1, F3]
    sph = _sphere(ctx)
    names = ("M1", "M2", "M3", "g1", "g2", "g3")
    Rg = ring_of(names)
    for i in (0, 1):
        lhs = ext.mul(ext.deriv(si[i]), diff)
        Ei = ext.add(ext.mul(lhs, lhs), ext.scale(-tau2, ext.poly(coeffs, si[i])))
        for part in Ei:
            n = to_flint(part.numer.as_expr(), ctx).compose(*sub)
            (_,), res = _reduce(n, [sph])
            if not res.is_zero():
                return Check(
                    False,
                    cert.nonzero(
                        flint_to_ring(res, Rg),
                        f"Direct route in Q(state)[W]/(W² − D), D = {sp.sstr(vt.D)}: the relation for s{i + 1}, "
                        "E = (ṡ(s1 − s2))² − τ²P(s) = a + bW, has a part whose numerator (after h, c, k² → "
                        "H, F1, F3) is not in (γ² − 1): normal form below.",
                        point=_phase_point(),
                    ),
                )
    return Check(
        True,
        cert.Certificate(
            "identity",
            "Direct route in Q(state)[W]/(W² − D): both parts of both relations reduce to 0 "
            "modulo γ² = 1 after h, c, k² → H, F1, F3.",
            names,
            target="0",
        ),
    )
