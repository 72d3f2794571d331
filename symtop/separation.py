"""Separating variables: Kovalevskaya (g2p4f1, g2p4f2) and Chaplygin (g2p5f1, g2p5f2).

Normalization (stated once, here).  Kovalevskaya: Def8 with x = 1, μ = 1,
|γ| = 1, h = H, c = F1 = (M, γ), k² = F3 (the Def8 integral, *not* 4F3), time t
of Def1.  z1 = M1 + iM2, z2 = M1 − iM2.  The corrected statement needs **no**
affine change of s and **no** rescaling of t: the printed s-formula of
g2p4f1 is kept, R is changed in two coefficients and P in two (see
:data:`KOVALEVSKAYA_CORRECTED`).  Goryachev–Chaplygin: Section 3's H (with −xγ1)
and F, on the level (M, γ) = 0, |γ| = 1, x symbolic.

How the radical is handled (no floating point decides anything):

* **symmetric route** (Kovalevskaya, and Chaplygin with u, w = −v): the two
  variables are the roots of ``s² − σ s + π`` with σ, π rational in the state
  (computed exactly in Q(state)[W]/(W² − R1R2), the W-parts cancel).  Since
  ``ṡ1 (s1 − s2) = s1 σ̇ − π̇`` and ``ṡ2 (s1 − s2) = π̇ − s2 σ̇``, both
  Abel–Jacobi relations ``(ṡi (s1 − s2))² = τ² P(si)`` say exactly that
  ``E(s) = (s σ̇ − π̇)² − τ² P(s)`` vanishes at both roots, i.e. (s1 ≠ s2) that
  E ≡ 0 mod s² − σ s + π.  With s = S/δ everything is polynomial; E is reduced
  by the quadratic, then h, c, k² → H, F1, F3 and the remainder by the level
  ideal.  All in python-flint ``fmpq_mpoly`` (the sympy ring only for the
  certificate's own re-check).
* **direct route** (fallback, e.g. when s1 + s2 is not W-free, or P1(u), P2(v)
  are unrelated): every quantity is an element a + bW of
  Q(state)[W]/(W² − D), differentiated with Ẇ = Ḋ W/(2D); both parts must lie
  in the level ideal.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from functools import lru_cache

import flint
import mpmath as mp
import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.fields import FracField

from .algebra import certificates as cert
from .algebra.rings import PHASE, ring_of
from .claims import Check, Formula
from .tops import goryachev_chaplygin, kovalevskaya

M1, M2, M3, g1, g2, g3 = sp.symbols(PHASE)
s, z1, z2, h, c, k2, x, f = sp.symbols("s z1 z2 h c k2 x f")
u, v, t = sp.symbols("u v t")
R_, R1_, R2_, W_ = sp.symbols("R R1 R2 W")  # W stands for sqrt(R1 R2)
S_ = sp.Symbol("S")
_Q = sp.Rational


def R_printed(a, b):
    """g2p4f1's R(z1, z2) as printed."""
    return a**2 * b**2 / 4 - h / 2 * (a**2 + b**2) + c * (a + b) + k2 / 4 - 1


def R_corrected(a, b):
    """R(z1, z2) for c = (M, γ), k² = F3 (found by the ansatz in :func:`solve_P_ansatz`)."""
    return a**2 * b**2 / 4 - h / 2 * (a**2 + b**2) - c * (a + b) + k2 - 1


S1_PRINTED = (R_ - W_) / (2 * (z1 - z2) ** 2)
S2_PRINTED = (R_ + W_) / (2 * (z1 - z2) ** 2)

KOVALEVSKAYA_P_PRINTED = ((2 * s + h / 2) ** 2 - k2 / 16) * (
    4 * s**3 + 2 * h * s**2 + (h**2 / 4 - k2 / 16 + _Q(1, 4)) * s + c**2 / 16)
"""The quintic printed after g2p4f2 (a sympy expression in s, h, c, k2)."""

_P_CORRECTED = ((2 * s + h / 2) ** 2 - k2 / 4) * (
    4 * s**3 + 2 * h * s**2 + (h**2 / 4 - k2 / 4 + _Q(1, 4)) * s + c**2 / 16)

KOVALEVSKAYA_PRINTED = Formula(R=R_printed(z1, z2), s1=S1_PRINTED, s2=S2_PRINTED, radicand=R1_ * R2_,
                               P=KOVALEVSKAYA_P_PRINTED, tau=1)
"""g2p4f1 + g2p4f2 as printed: ds_i/√P(s_i) = τ dt/(s_i − s_j), τ = 1, W² = R1R2."""

KOVALEVSKAYA_CORRECTED = KOVALEVSKAYA_PRINTED.replace(R=R_corrected(z1, z2), P=_P_CORRECTED)
"""The corrected statement: in R, +c(z1+z2) + k²/4 → −c(z1+z2) + k²; in P, k²/16 → k²/4 (twice)."""

KOVALEVSKAYA_CORRECTION = (r"g2p4f1: R = ... + c(z_1+z_2) + \frac{k^2}{4} - 1 \to "
                           r"R = ... - c(z_1+z_2) + k^2 - 1;  P(s): \frac{k^2}{16} \to \frac{k^2}{4} "
                           r"(both places).  Equivalently the printed text holds verbatim if its "
                           r"k^2 means 4F_3 and its c means -(M, \gamma).  No affine change of s and no "
                           r"rescaling of t is needed.")

# --- Goryachev–Chaplygin ----------------------------------------------------------------

P1_PRINTED = -(u**3 - (h - x) * u / 2 - f / 4) * (u**3 - (h + x) * u / 2 - f / 4)
P2_PRINTED = -(v**3 - (h - x) * v / 2 + f / 4) * (v**3 - (h + x) * v / 2 + f / 4)

CHAPLYGIN_PRINTED = Formula(
    sumsq=4 * u * v, M3=u - v, P1=P1_PRINTED, P2=P2_PRINTED,
    a1=1, b1=-1, c1=0, a2=2 * u, b2=2 * v, c2=1)
"""g2p5f1 (M1² + M2² = sumsq, M3 = M3-entry) and g2p5f2:
a1 du/√P1 + b1 dv/√P2 = c1 dt,  a2 du/√P1 + b2 dv/√P2 = c2 dt."""

CHAPLYGIN_CORRECTED = CHAPLYGIN_PRINTED.replace(c2=4)
"""g2p5f2 with the right-hand side dt → 4 dt (equivalently P1, P2 → 16 P1, 16 P2, or t → 4t)."""

CHAPLYGIN_CORRECTION = (r"g2p5f2, second equation: \frac{2u\,du}{\sqrt{P_1(u)}}+\frac{2v\,dv}{\sqrt{P_2(v)}} = dt "
                        r"\to \dots = 4\,dt (a time rescaling t \to 4t; equivalently P_1, P_2 \to 16P_1, 16P_2). "
                        r"g2p5f1 and P_1, P_2 are right as printed.")


# --- python-flint helpers ---------------------------------------------------------------

def _fq(q) -> flint.fmpq:
    q = sp.Rational(q)
    return flint.fmpq(int(q.p), int(q.q))


def _ctx(names: tuple[str, ...]) -> flint.fmpq_mpoly_ctx:
    return flint.fmpq_mpoly_ctx.get(tuple(names), "lex")


def to_flint(expr, ctx, gens: tuple[str, ...] | None = None):
    """A polynomial sympy expression (over Q) as an element of ``ctx``."""
    names = tuple(ctx.names())
    expr = sp.sympify(expr)
    if expr.is_number:
        return ctx.constant(_fq(expr))
    syms = [sp.Symbol(n) for n in names]
    p = sp.Poly(sp.expand(expr), *syms, domain="QQ")
    return ctx.from_dict({m: _fq(cf) for m, cf in p.as_dict().items()})


def flint_to_ring(p, R):
    """A flint polynomial as an element of the sympy ring R (same variable names)."""
    names = list(p.context().names())
    idx = [names.index(str(g)) if str(g) in names else None for g in R.symbols]
    out = {}
    for m, cf in p.to_dict().items():
        key = tuple(m[i] if i is not None else 0 for i in idx)
        if any(m[j] for j in range(len(names)) if j not in idx):
            raise ValueError("variable missing in target ring")
        out[key] = QQ(int(cf.p), int(cf.q))
    return R.from_dict(out)


def _deriv(p, field_: dict):
    """dp/dt along the vector field {variable index: flint poly}."""
    out = 0 * p
    for i, X in field_.items():
        d = p.derivative(i)
        if not d.is_zero():
            out += d * X
    return out


def _sphere(ctx):
    G = {n: ctx.gen(ctx.variable_to_index(n)) for n in ("g1", "g2", "g3")}
    return G["g1"] ** 2 + G["g2"] ** 2 + G["g3"] ** 2 - 1


def _reduce(p, basis):
    """Normal form of p modulo a list whose leading monomials are pairwise coprime (a Gröbner
    basis by Buchberger's first criterion), with cofactors: p = Σ q_i b_i + r."""
    qs = [0 * p for _ in basis]
    r = p
    while True:
        changed = False
        for i, b in enumerate(basis):
            q, r2 = divmod(r, b)
            if not q.is_zero():
                qs[i] += q
                r = r2
                changed = True
        if not changed:
            return qs, r


# --- the exact real/imaginary split and Vieta (steps of g2p4f1) -------------------------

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
    A = (sig * Kd)
    B = (pi_ * Kd * Kd)
    if A.denom != 1 or B.denom != 1:
        raise ArithmeticError("Vieta: denominators did not clear")
    return KovalevskayaVieta(A.numer.as_expr(), B.numer.as_expr(), dl, Rst, D, symmetric,
                             tuple(parts), tuple(ims))


# --- the Kovalevskaya decider -----------------------------------------------------------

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


def flint_to_ring_inv(p, ctx):
    """A sympy PolyElement as an element of the flint context (names must exist there)."""
    names = list(ctx.names())
    idx = [names.index(str(g)) for g in p.ring.symbols]
    d = {}
    for m, cf in p.terms():
        key = [0] * len(names)
        for i, e in zip(idx, m):
            key[i] = e
        d[tuple(key)] = _fq(sp.Rational(int(cf.numerator), int(cf.denominator)))
    return ctx.from_dict(d)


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
    return {"M1": _Q(1, 2), "M2": _Q(1, 3), "M3": _Q(-2, 5), "g1": _Q(2, 7), "g2": _Q(3, 7),
            "g3": _Q(6, 7)}


def decide_kovalevskaya(form: Formula) -> Check:
    """Decide g2p4f1–g2p4f2 (squared form) exactly, on every level h = H, c = F1, k² = F3, |γ| = 1."""
    vt = kovalevskaya_vieta(form)
    if any(sp.expand(i) != 0 for i in vt.imaginary):
        return Check(None, cert.undecided("R(z1, z2), the radicand or s_i has a nonzero imaginary part: "
                                          "the real-variable statement is not defined."))
    if not vt.symmetric:
        return decide_kovalevskaya_direct(form, vt)
    pr = kovalevskaya_proof(form)
    names = ("M1", "M2", "M3", "g1", "g2", "g3", "S")
    Rg = ring_of(names)
    where = ("s1, s2 are the roots of s² − σ s + π with σ = A/δ, π = B/δ² (Vieta, computed exactly in "
             "Q(state)[W]/(W² − D): the W-parts cancel); with s = S/δ the two relations "
             "(ṡ_i (s1 − s2))² = τ² P(s_i) are equivalent (s1 ≠ s2, δ ≠ 0) to E(S) = "
             "(S(Ȧδ − Aδ̇) − (Ḃδ − 2Bδ̇))² δ^(N−6) − τ² Σ p_j S^j δ^(N−j) ≡ 0 modulo S² − A S + B. "
             f"A = {sp.sstr(vt.A)}; B = {sp.sstr(vt.B)}; δ = {sp.sstr(vt.delta)}. "
             "Time derivatives from the Def1 vector field (x = 1); then h, c, k² → H, F1 = (M, γ), F3.")
    if pr.holds:
        sub = [pr.E.context().gen(i) for i in range(7)] + list(_kov_setup()[2:])
        E1, quad1, Q1 = (p.compose(*sub) for p in (pr.E, pr.quad, pr.quotient))
        sph = _sphere(pr.E.context())
        c_ = cert.membership(flint_to_ring(E1, Rg), [flint_to_ring(quad1, Rg), flint_to_ring(sph, Rg)],
                             [flint_to_ring(Q1, Rg), flint_to_ring(pr.sphere_cofactor, Rg)],
                             where + " Shown: E(S) = Q·(S² − AS + B) + q·(γ1² + γ2² + γ3² − 1) in "
                             "Q[M, γ, S] after the substitution, i.e. E vanishes on every level of "
                             "(H, F1, F3) on |γ| = 1.")
        return Check(True, c_)
    pt = _phase_point()
    c_ = cert.nonzero(flint_to_ring(pr.residue, Rg),
                      where + " The remainder r1 S + r0 of E, reduced modulo γ² = 1, is NOT zero "
                      "(normal form below; nonzero at the rational state on |γ| = 1 given as `point`, "
                      "where δ ≠ 0 and s1 ≠ s2): at least one relation fails there.", point=pt)
    return Check(False, c_)


# --- the direct route: Q(state)[W]/(W² − D) ---------------------------------------------

class QuadExt:
    """Arithmetic in K[W]/(W² − D) for a sympy FracField K: pairs (a, b) = a + bW."""

    def __init__(self, K, D, dot):
        self.K, self.D, self.dot = K, D, dot
        self.Dd = dot(D)

    def mul(self, p, q):
        a, b = p
        c_, d = q
        return (a * c_ + b * d * self.D, a * d + b * c_)

    def add(self, p, q):
        return (p[0] + q[0], p[1] + q[1])

    def scale(self, k, p):
        return (k * p[0], k * p[1])

    def inv(self, p):
        a, b = p
        n = a * a - b * b * self.D
        return (a / n, -b / n)

    def deriv(self, p):
        a, b = p
        return (self.dot(a), self.dot(b) + b * self.Dd / (2 * self.D))

    def poly(self, coeffs, p):
        """Σ coeffs[j] p^j (Horner), coeffs in K."""
        acc = (self.K.zero, self.K.zero)
        for cf in reversed(coeffs):
            acc = self.add(self.mul(acc, p), (cf, self.K.zero))
        return acc


def _fieldK(names):
    return FracField(tuple(names), QQ)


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
    si = [(K.from_expr(al) / K.from_expr(dl), K.from_expr(be) / K.from_expr(dl)) for al, be, dl in vt.parts]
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
                return Check(False, cert.nonzero(
                    flint_to_ring(res, Rg),
                    f"Direct route in Q(state)[W]/(W² − D), D = {sp.sstr(vt.D)}: the relation for s{i + 1}, "
                    "E = (ṡ(s1 − s2))² − τ²P(s) = a + bW, has a part whose numerator (after h, c, k² → "
                    "H, F1, F3) is not in (γ² − 1): normal form below.", point=_phase_point()))
    return Check(True, cert.Certificate(
        "identity", "Direct route in Q(state)[W]/(W² − D): both parts of both relations reduce to 0 "
                    "modulo γ² = 1 after h, c, k² → H, F1, F3.", names, target="0"))


# --- the ansatz: which quintic P (if any) makes a given R separate ----------------------

def weighted_monomials(weight: int):
    """h^a c^b k2^d with 2a + b + 4d ≤ weight, of the parity of weight (x = 1 absorbs the rest)."""
    return [(a, b, d) for a in range(weight // 2 + 1) for b in range(weight + 1) for d in range(weight // 4 + 1)
            if 2 * a + b + 4 * d <= weight and (2 * a + b + 4 * d - weight) % 2 == 0]


def solve_P_ansatz(R_expr, npoints: int = 60, seed: int = 3):
    """Undetermined coefficients: P(s) = Σ_j p_j(h, c, k²) s^j, p_j weighted-homogeneous of weight
    10 − 2j (h ~ 2, c ~ 1, k² ~ 4, x ~ 2, s ~ 2), for the variables of g2p4f1 built on ``R_expr``.

    The linear conditions come from the exact remainder of E(S) at rational states on |γ| = 1
    (evaluated exactly, over Q).  Returns ``(P, rank, n_unknowns)`` with P a sympy expression, or
    ``(None, rank, n)`` when the system is inconsistent (no such P exists).
    """
    import random

    from sympy.polys.matrices import DomainMatrix

    form = KOVALEVSKAYA_PRINTED.replace(R=R_expr, P=sp.Integer(0), tau=1)
    ctx, E0, quad, (H, F1, F3) = kovalevskaya_E(form)
    # E0 = L² (P = 0).  Remainders of S^j δ^(6−j) modulo the quadratic, evaluated at points.
    vt = kovalevskaya_vieta(form)
    A, B, dl = (to_flint(e, ctx) for e in (vt.A, vt.B, vt.delta))
    Sg = ctx.gen(0)
    rem_L = divmod(E0, quad)[1]
    rems = []
    pw = ctx.constant(1)
    for j in range(6):
        rems.append(divmod(pw * dl ** (6 - j), quad)[1])
        pw *= Sg
    unk = [(j, m) for j in range(6) for m in weighted_monomials(10 - 2 * j)]
    rng = random.Random(seed)
    rows, rhs = [], []

    def rat():
        return sp.Rational(rng.choice([i for i in range(-9, 10) if i]), rng.randint(1, 5))

    for _ in range(npoints):
        a, b = rat(), rat()
        n = 1 + a * a + b * b
        gm = [(1 - a * a - b * b) / n, 2 * a / n, 2 * b / n]
        rng.shuffle(gm)
        st = [rat(), rat(), rat()] + gm
        vals = dict(zip(PHASE, st))
        hv = sp.Rational(vals["M1"] ** 2 + vals["M2"] ** 2 + 2 * vals["M3"] ** 2, 2) - vals["g1"]
        cv = vals["M1"] * vals["g1"] + vals["M2"] * vals["g2"] + vals["M3"] * vals["g3"]
        kv = ((vals["M1"] ** 2 - vals["M2"] ** 2) / 2 + vals["g1"]) ** 2 + (vals["M1"] * vals["M2"] + vals["g2"]) ** 2
        full = {**vals, "h": hv, "c": cv, "k2": kv}
        point = [ctx.constant(_fq(full[nm])) if nm != "S" else Sg for nm in ctx.names()]

        def ev(p, point=point):
            return _coeffs_S(p.compose(*point))

        l1, l0 = ev(rem_L)
        cols = [ev(r_) for r_ in rems]
        for comp, target in ((0, l1), (1, l0)):
            rows.append([cols[j][comp] * hv ** m[0] * cv ** m[1] * kv ** m[2] for j, m in unk])
            rhs.append(target)
    Mx = DomainMatrix([[QQ(e) for e in r_] + [QQ(b_)] for r_, b_ in zip(rows, rhs)],
                      (len(rows), len(unk) + 1), QQ)
    rref, piv = Mx.rref()
    if len(unk) in piv:
        return None, len(piv), len(unk)
    Mm = rref.to_Matrix()
    P = sum((Mm[i, -1] * h ** unk[p][1][0] * c ** unk[p][1][1] * k2 ** unk[p][1][2] * s ** unk[p][0]
             for i, p in enumerate(piv)), sp.Integer(0))
    return sp.expand(P), len(piv), len(unk)


def _coeffs_S(q):
    """(coefficient of S, constant) of a flint polynomial that is linear in S and otherwise constant."""
    c1, c0 = sp.Integer(0), sp.Integer(0)
    for m, cf in q.to_dict().items():
        val = sp.Rational(int(cf.p), int(cf.q))
        if m[0] == 1:
            c1 += val
        elif m[0] == 0:
            c0 += val
        else:
            raise ValueError("not linear in S")
    return c1, c0


# --- public API ---------------------------------------------------------------------------

@lru_cache(maxsize=1)
def proven_kovalevskaya() -> Formula:
    """The corrected g2p4f1–f2 Formula, after deciding it (raises if the proof fails)."""
    chk = decide_kovalevskaya(KOVALEVSKAYA_CORRECTED)
    if chk.holds is not True:
        raise ArithmeticError("the corrected Kovalevskaya statement did not verify")
    return KOVALEVSKAYA_CORRECTED


def kovalevskaya_P(h_val, c_val, k2_val) -> sp.Expr:
    """The **proven** quintic P(s) of g2p4f2 (corrected), in ``sympy.Symbol("s")``.

    Normalization: Def8 with x = 1, μ = 1, |γ| = 1, c = (M, γ), k² = F3, the time t of Def1,
    s1, s2 exactly as in g2p4f1 but with R(z1, z2) = ¼z1²z2² − (h/2)(z1² + z2²) − c(z1 + z2) + k² − 1
    (no affine change of s, no rescaling of t):
    P(s) = ((2s + h/2)² − k²/4)(4s³ + 2hs² + (h²/4 − k²/4 + 1/4)s + c²/16).
    The expression is taken from the proven Formula (:func:`proven_kovalevskaya`).
    """
    P = proven_kovalevskaya()["P"]
    return sp.expand(P.subs({h: h_val, c: c_val, k2: k2_val}, simultaneous=True))


def kovalevskaya_R(h_val, c_val, k2_val) -> sp.Expr:
    """The proven R(z1, z2) (corrected g2p4f1) with h, c, k² substituted."""
    return proven_kovalevskaya()["R"].subs({h: h_val, c: c_val, k2: k2_val}, simultaneous=True)


def kovalevskaya_integrals(state):
    """(h, c, k²) = (H, (M, γ), F3) of a state (Def8, x = 1), in mpmath."""
    m1, m2, m3, q1, q2, q3 = state
    H = (m1**2 + m2**2 + 2 * m3**2) / 2 - q1
    C = m1 * q1 + m2 * q2 + m3 * q3
    K = ((m1**2 - m2**2) / 2 + q1) ** 2 + (m1 * m2 + q2) ** 2
    return H, C, K


def kovalevskaya_s(state, h=None, c=None, k2=None, form: Formula | None = None):
    """(s1, s2) of g2p4f1 (proven R by default) for a state (M1, M2, M3, g1, g2, g3), in mpmath.

    h, c, k² default to H, (M, γ), F3 of the state.  Complex values are returned as mpc.
    """
    form = form or proven_kovalevskaya()
    st = [mp.mpmathify(q) for q in state]
    H0, C0, K0 = kovalevskaya_integrals(st)
    hv = H0 if h is None else mp.mpmathify(h)
    cv = C0 if c is None else mp.mpmathify(c)
    kv = K0 if k2 is None else mp.mpmathify(k2)
    Rfun = _mp_R(form["R"])
    Z1, Z2 = st[0] + 1j * st[1], st[0] - 1j * st[1]
    Rv = Rfun(Z1, Z2, hv, cv, kv)
    rad = _mp_radicand(form["radicand"])(Rfun(Z1, Z1, hv, cv, kv), Rfun(Z2, Z2, hv, cv, kv))
    Wv = mp.sqrt(rad)
    if abs(mp.im(Wv)) <= mp.mpf(10) ** (-mp.mp.dps + 5) * (1 + abs(Wv)):
        Wv = mp.re(Wv)
    sf = [sp.lambdify((R_, W_, z1, z2), form[k], modules="mpmath") for k in ("s1", "s2")]
    out = [fn(Rv, Wv, Z1, Z2) for fn in sf]
    return tuple(_realify(o) for o in out)


def _realify(q):
    q = mp.mpmathify(q)
    if isinstance(q, mp.mpc) and abs(q.imag) <= mp.mpf(10) ** (-mp.mp.dps + 8) * (1 + abs(q)):
        return q.real
    return q


@lru_cache(maxsize=8)
def _mp_R(expr):
    return sp.lambdify((z1, z2, h, c, k2), expr, modules="mpmath")


@lru_cache(maxsize=8)
def _mp_radicand(expr):
    return sp.lambdify((R1_, R2_), expr, modules="mpmath")


# --- Goryachev–Chaplygin (g2p5f1, g2p5f2): the direct route ------------------------------

_GCTX_NAMES = ("M1", "g3", "M2", "M3", "g1", "g2", "h", "f", "x")


def chaplygin_uv_exact(form: Formula):
    """u, v of g2p5f1 as elements of Q(state)[W]/(W² − D): (D, u, v) with u = (κM3 + W)/(2κa)."""
    kap = sp.sympify(form["sumsq"]) / (u * v)
    m3 = sp.Poly(sp.expand(form["M3"]), u, v)
    a_, b_ = m3.coeff_monomial(u), m3.coeff_monomial(v)
    if not (kap.is_number and a_.is_number and b_.is_number) or m3.total_degree() != 1 or a_ * b_ == 0:
        raise ValueError("g2p5f1 must read κuv = M1² + M2², a u + b v = M3 with numbers κ, a, b")
    m = M1**2 + M2**2
    D = sp.expand(kap**2 * M3**2 - 4 * kap * a_ * b_ * m)
    u_ = (kap * M3 / (2 * kap * a_), 1 / (2 * kap * a_))  # (rational part, W part)
    v_ = ((M3 - a_ * u_[0]) / b_, -a_ * u_[1] / b_)
    return D, u_, v_


def decide_chaplygin(form: Formula) -> Check:
    """Decide g2p5f1–g2p5f2 (squared form) exactly on the level H = h, F = f, (M, γ) = 0, |γ| = 1."""
    t0 = time.perf_counter()
    names = PHASE + ("h", "f", "x")
    K = _fieldK(names)
    top = goryachev_chaplygin("x")
    X = [K.from_expr(p.as_expr()) for p in top.vector_field()]
    gens = K.gens[:6]

    def dot(e):
        return sum((e.diff(g) * Xi for g, Xi in zip(gens, X)), K.zero)

    D, u_e, v_e = chaplygin_uv_exact(form)
    ext = QuadExt(K, K.from_expr(D), dot)
    U = tuple(K.from_expr(sp.sympify(e)) for e in u_e)
    V = tuple(K.from_expr(sp.sympify(e)) for e in v_e)

    def lift(e):  # a polynomial in u, v, h, f, x (a coefficient of g2p5f2) as an element
        p = sp.Poly(sp.expand(sp.sympify(e)), u, v)
        acc = (K.zero, K.zero)
        for (i, j), cf in p.terms():
            term = (K.from_expr(cf), K.zero)
            for _ in range(i):
                term = ext.mul(term, U)
            for _ in range(j):
                term = ext.mul(term, V)
            acc = ext.add(acc, term)
        return acc

    a1, b1, c1, a2, b2, c2 = (lift(form[k]) for k in ("a1", "b1", "c1", "a2", "b2", "c2"))
    det = ext.add(ext.mul(a1, b2), ext.scale(-1, ext.mul(a2, b1)))
    dinv = ext.inv(det)
    Xu = ext.mul(ext.add(ext.mul(c1, b2), ext.scale(-1, ext.mul(c2, b1))), dinv)  # du/dt / sqrt(P1)
    Yv = ext.mul(ext.add(ext.mul(a1, c2), ext.scale(-1, ext.mul(a2, c1))), dinv)  # dv/dt / sqrt(P2)
    ctx = _ctx(_GCTX_NAMES)
    G = {n: ctx.gen(ctx.variable_to_index(n)) for n in _GCTX_NAMES}
    Hf = to_flint(top.H.as_expr(), ctx)
    Ff = to_flint(top.integrals["F"].as_expr(), ctx)
    area = G["M1"] * G["g1"] + G["M2"] * G["g2"] + G["M3"] * G["g3"]
    sph = _sphere(ctx)
    sub = [G[n] for n in _GCTX_NAMES[:6]] + [Hf, Ff, G["x"]]
    Rg = ring_of(PHASE + ("x",))
    results = []
    for var, val, rate, Pk in (("u", U, Xu, "P1"), ("v", V, Yv, "P2")):
        Pp = sp.Poly(sp.expand(form[Pk]), sp.Symbol(var))
        coeffs = [K.from_expr(Pp.coeff_monomial(sp.Symbol(var) ** j)) for j in range(Pp.degree() + 1)]
        dv_ = ext.deriv(val)
        Ei = ext.add(ext.mul(dv_, dv_), ext.scale(-1, ext.mul(ext.mul(rate, rate), ext.poly(coeffs, val))))
        for label, part in (("rational", Ei[0]), ("W", Ei[1])):
            n = to_flint(part.numer.as_expr(), ctx).compose(*sub)
            qs, res = _reduce(n, [area, sph])
            results.append((var, label, n, qs, res))
    where = (f"u, v from g2p5f1 in Q(state)[W]/(W² − D), D = {sp.sstr(D)}, u = {sp.sstr(u_e[0])} + "
             f"({sp.sstr(u_e[1])})W; g2p5f2 solved for du/dt/√P1 and dv/dt/√P2; the relations "
             "(du/dt)² = (du/dt/√P1)²·P1(u), (dv/dt)² = (dv/dt/√P2)²·P2(v) written as a + bW; numerators "
             "after h → H, f → F reduced modulo ((M, γ), |γ|² − 1) (leading monomials M1·g1, g3²: a "
             "Gröbner basis).  Time derivatives from Def1 with a = (1, 1, 4), r = (x, 0, 0), x symbolic.")
    bad = [r for r in results if not r[4].is_zero()]
    dt_ = time.perf_counter() - t0
    if bad:
        var, label, _, _, res = bad[0]
        pt = {"M1": _Q(1, 2), "M2": _Q(1, 3), "M3": _Q(-15, 56), "g1": _Q(2, 7), "g2": _Q(3, 7),
              "g3": _Q(6, 7), "x": _Q(3, 2)}
        return Check(False, cert.nonzero(
            flint_to_ring(res.compose(*[G[n] for n in _GCTX_NAMES[:8]] + [G["x"]]), Rg)
            if False else _to_ring_gc(res, Rg),
            where + f" The {label} part of the relation for {var} is NOT in the ideal (normal form "
            "below).", point=pt))
    var, label, n, qs, _ = results[0]
    c_ = cert.membership(_to_ring_gc(n, Rg), [_to_ring_gc(area, Rg), _to_ring_gc(sph, Rg)],
                         [_to_ring_gc(q, Rg) for q in qs],
                         where + f" Shown: all four numerators lie in the ideal (the certificate lists the "
                         f"cofactors for the rational part of the u-relation; the other three: "
                         f"{', '.join(str(len(r[2])) + ' terms' for r in results[1:])}, remainders 0). "
                         f"{dt_:.2f} s.")
    return Check(True, c_)


def _to_ring_gc(p, Rg):
    return flint_to_ring(p, Rg)


@lru_cache(maxsize=1)
def proven_chaplygin() -> Formula:
    """The corrected g2p5f1–f2 Formula, after deciding it (raises if the proof fails)."""
    chk = decide_chaplygin(CHAPLYGIN_CORRECTED)
    if chk.holds is not True:
        raise ArithmeticError("the corrected Goryachev–Chaplygin statement did not verify")
    return CHAPLYGIN_CORRECTED


def chaplygin_P1(u_val, h_val, f_val, x_val=1) -> sp.Expr:
    """The proven P1(u) of g2p5f2 (x = 1 by default), as a sympy expression in ``u_val``.

    Normalization: Section 3, H = ½(M1² + M2² + 4M3²) − xγ1, F = M3(M1² + M2²) + xM1γ3, on
    (M, γ) = 0, |γ| = 1; u, v as in g2p5f1; the proven g2p5f2 has ``= 4 dt`` on the right of its
    second equation (the printed ``dt`` is the misprint), P1 and P2 exactly as printed.
    """
    P = proven_chaplygin()["P1"]
    return sp.expand(P.subs({u: u_val, h: h_val, f: f_val, x: x_val}, simultaneous=True))


def chaplygin_P2(v_val, h_val, f_val, x_val=1) -> sp.Expr:
    """The proven P2(v) of g2p5f2 (see :func:`chaplygin_P1`)."""
    P = proven_chaplygin()["P2"]
    return sp.expand(P.subs({v: v_val, h: h_val, f: f_val, x: x_val}, simultaneous=True))


def chaplygin_time_factor() -> sp.Expr:
    """The proven right-hand side factor of g2p5f2's second equation (4)."""
    return proven_chaplygin()["c2"]


def chaplygin_uv(state):
    """(u, v) of g2p5f1 for a state: u = (M3 + |M|)/2, v = (|M| − M3)/2 (both ≥ 0), mpmath."""
    m1, m2, m3 = (mp.mpmathify(q) for q in state[:3])
    n = mp.sqrt(m1**2 + m2**2 + m3**2)
    return (m3 + n) / 2, (n - m3) / 2


def chaplygin_integrals(state, x_val=1):
    """(h, f) = (H, F) of a state (Section 3, H with −xγ1)."""
    m1, m2, m3, q1, q2, q3 = (mp.mpmathify(q) for q in state)
    xv = mp.mpmathify(x_val)
    return (m1**2 + m2**2 + 4 * m3**2) / 2 - xv * q1, m3 * (m1**2 + m2**2) + xv * m1 * q3
