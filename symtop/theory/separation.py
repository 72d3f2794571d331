"""Separating variables: Kovalevskaya (g2p4f1, g2p4f2) and Chaplygin (g2p5f1, g2p5f2).

Normalization (stated once, here).  Kovalevskaya: Def8 with x = 1, μ = 1,
|γ| = 1, h = H, c = F1 = (M, γ), k² = F3 (the Def8 integral, *not* 4F3), time t
of Def1.  z1 = M1 + iM2, z2 = M1 − iM2.  The corrected statement needs **no**
affine change of s and **no** rescaling of t: the printed s-formula of
g2p4f1 is kept, R is changed in two coefficients and P in two (see
:data:`KOVALEVSKAYA_CORRECTED`).  Goryachev–Chaplygin: Section 3's H (with −xγ1)
and F, on the level (M, γ) = 0, |γ| = 1, x symbolic.

How the radical and the complex variables are handled (no floating point decides anything):

* **Vieta** (:func:`kovalevskaya_vieta_z`): s1 + s2 = A/δ and s1 s2 = B/δ² computed exactly in
  Q(z1, z2, h, c, k²)[W]/(W² − R1R2) (the W-parts cancel); realness = invariance under z1 <-> z2.
* **(z, ξ) route** (:func:`decide_kovalevskaya`, the certificate): Kovalevskaya's ξ1,2 = z1,2²/2 +
  γ1 ± iγ2.  The lemma :data:`LEVEL_RELATIONS` (ż1², ż1ż2, ż2² as polynomials in z, ξ, h, c; the
  relation Φ = 0; F3 = ξ1ξ2) is proven in Q[iu, M, γ]/(iu² + 1, |γ|² − 1) by
  :func:`decide_level_relations`.  Since ṡ1(s1 − s2) = s1σ̇ − π̇ and ṡ2(s1 − s2) = π̇ − s2σ̇, the two
  Abel–Jacobi relations (ṡi(s1 − s2))² = τ²P(si) say that E(s) = (sσ̇ − π̇)² − τ²P(s) vanishes at
  both roots of s² − σs + π, i.e. (s1 ≠ s2) E ≡ 0 modulo it; with s = S/δ, σ̇ = σ_z1 ż1 + σ_z2 ż2
  everything is a polynomial in (S, z1, z2, ξ1, ξ2, h, c) and E = Q·(S² − AS + B) + q·Φ is checked
  in python-flint (a few ms).
* **state route** (:func:`decide_kovalevskaya_state`, independent cross-check): the same E in the
  state variables, h, c, k² → H, F1, F3, reduced by |γ|² = 1.
* **direct route** (:func:`decide_kovalevskaya_direct`, fallback when s1 + s2 is not W-free, and for
  Goryachev–Chaplygin :func:`decide_chaplygin`): every quantity an element a + bW of
  Q(state)[W]/(W² − D), differentiated with Ẇ = Ḋ W/(2D); both parts must lie in the level ideal.
* **ansätze**: :func:`solve_R_ansatz` (the quartic of ż1² = ρ(z1) − λξ1(z1 − z2)²),
  :func:`solve_P_ansatz` (the quintic P for a given R; covers affine changes of s and rescalings
  of t), :func:`chaplygin_factor_gcd` (the time factor of g2p5f2) — all exact linear algebra / gcd
  over Q on unique normal forms.

Public API for other modules (the bifurcation diagrams): :func:`kovalevskaya_P`,
:data:`KOVALEVSKAYA_P_PRINTED`, :func:`kovalevskaya_R`, :func:`kovalevskaya_s`,
:func:`chaplygin_P1`, :func:`chaplygin_P2`, :func:`chaplygin_uv`, :func:`chaplygin_time_factor` —
taken from the proven Formulas (:func:`proven_kovalevskaya`, :func:`proven_chaplygin`).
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

from symtop.algebra import certificates as cert
from symtop.algebra.rings import PHASE, ring_of
from symtop.claims import Check, Formula
from symtop.bodies.tops import goryachev_chaplygin, kovalevskaya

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
    4 * s**3 + 2 * h * s**2 + (h**2 / 4 - k2 / 16 + _Q(1, 4)) * s + c**2 / 16
)
"""The quintic printed after g2p4f2 (a sympy expression in s, h, c, k2)."""

_P_CORRECTED = ((2 * s + h / 2) ** 2 - k2 / 4) * (
    4 * s**3 + 2 * h * s**2 + (h**2 / 4 - k2 / 4 + _Q(1, 4)) * s + c**2 / 16
)

KOVALEVSKAYA_PRINTED = Formula(
    R=R_printed(z1, z2),
    s1=S1_PRINTED,
    s2=S2_PRINTED,
    radicand=R1_ * R2_,
    P=KOVALEVSKAYA_P_PRINTED,
    tau=1,
)
"""g2p4f1 + g2p4f2 as printed: ds_i/√P(s_i) = τ dt/(s_i − s_j), τ = 1, W² = R1R2."""

KOVALEVSKAYA_CORRECTED = KOVALEVSKAYA_PRINTED.replace(R=R_corrected(z1, z2), P=_P_CORRECTED)
"""The corrected statement: in R, +c(z1+z2) + k²/4 → −c(z1+z2) + k²; in P, k²/16 → k²/4 (twice)."""

KOVALEVSKAYA_CORRECTION = (
    r"g2p4f1: R = ... + c(z_1+z_2) + \frac{k^2}{4} - 1 \to "
    r"R = ... - c(z_1+z_2) + k^2 - 1;  P(s): \frac{k^2}{16} \to \frac{k^2}{4} "
    r"(both places).  Equivalently the printed text holds verbatim if its "
    r"k^2 means 4F_3 and its c means -(M, \gamma).  No affine change of s and no "
    r"rescaling of t is needed."
)

# --- Goryachev–Chaplygin ----------------------------------------------------------------

P1_PRINTED = -(u**3 - (h - x) * u / 2 - f / 4) * (u**3 - (h + x) * u / 2 - f / 4)
P2_PRINTED = -(v**3 - (h - x) * v / 2 + f / 4) * (v**3 - (h + x) * v / 2 + f / 4)

CHAPLYGIN_PRINTED = Formula(
    sumsq=4 * u * v,
    M3=u - v,
    P1=P1_PRINTED,
    P2=P2_PRINTED,
    a1=1,
    b1=-1,
    c1=0,
    a2=2 * u,
    b2=2 * v,
    c2=1,
)
"""g2p5f1 (M1² + M2² = sumsq, M3 = M3-entry) and g2p5f2:
a1 du/√P1 + b1 dv/√P2 = c1 dt,  a2 du/√P1 + b2 dv/√P2 = c2 dt."""

CHAPLYGIN_CORRECTED = CHAPLYGIN_PRINTED.replace(c2=4)
"""g2p5f2 with the right-hand side dt → 4 dt (equivalently P1, P2 → 16 P1, 16 P2, or t → 4t)."""

CHAPLYGIN_CORRECTION = (
    r"g2p5f2, second equation: \frac{2u\,du}{\sqrt{P_1(u)}}+\frac{2v\,dv}{\sqrt{P_2(v)}} = dt "
    r"\to \dots = 4\,dt (a time rescaling t \to 4t; equivalently P_1, P_2 \to 16P_1, 16P_2). "
    r"g2p5f1 and P_1, P_2 are right as printed."
)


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
    A = sig * Kd
    B = pi_ * Kd * Kd
    if A.denom != 1 or B.denom != 1:
        raise ArithmeticError("Vieta: denominators did not clear")
    return KovalevskayaVieta(
        A.numer.as_expr(), B.numer.as_expr(), dl, Rst, D, symmetric, tuple(parts), tuple(ims)
    )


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


# --- the (z, ξ) route: Kovalevskaya's own variables, certificate-sized ------------------------

xi1, xi2 = sp.symbols("xi1 xi2")  # ξ1 = z1²/2 + γ1 + iγ2, ξ2 = z2²/2 + γ1 − iγ2;  ξ1ξ2 = F3
_zeta1, _zeta2 = xi1 - z1**2 / 2, xi2 - z2**2 / 2  # γ1 ± iγ2
LEVEL_RELATIONS = Formula(
    dz1_sq=z1**4 / 4 - h * z1**2 - 2 * c * z1 + xi1 * xi2 - 1 - xi1 * (z1 - z2) ** 2 / 2,
    dz2_sq=z2**4 / 4 - h * z2**2 - 2 * c * z2 + xi1 * xi2 - 1 - xi2 * (z1 - z2) ** 2 / 2,
    dz1_dz2=(h + (_zeta1 + _zeta2) / 2 - z1 * z2 / 2) * z1 * z2
    + (c - (z1 * _zeta2 + z2 * _zeta1) / 2) * (z1 + z2)
    + 1
    - _zeta1 * _zeta2,
    Phi=(c - (z1 * _zeta2 + z2 * _zeta1) / 2) ** 2
    - (h + (_zeta1 + _zeta2) / 2 - z1 * z2 / 2) * (1 - _zeta1 * _zeta2),
    k2=xi1 * xi2,
)
"""On every level h = H, c = (M, γ) of |γ| = 1 (x = 1): ż1², ż2², ż1ż2 as polynomials in
z1, z2, ξ1, ξ2, h, c; Φ = 0 (the one relation among z1, z2, ξ1, ξ2, h, c: (M3γ3)² = M3²·γ3²);
and F3 = ξ1ξ2.  Proven by :func:`decide_level_relations`."""

_ZNAMES = ("S", "z1", "z2", "xi1", "xi2", "h", "c")
_LNAMES = ("iu", "g1", "M1", "M2", "M3", "g2", "g3", "t1", "t2", "t3", "t4", "t5")


def _fstr(p) -> str:
    """flint's own printing ('^' for powers), which symtop's parser reads; fast for long polynomials."""
    return str(p)


def _level_objects():
    """The Kovalevskaya top (x = 1) in flint over Q[i, t, M, γ] (``_LNAMES``): the context, its
    generators, (i, γ1, γ2, γ3), the field ż, H, F3, F1 = (M, γ) and z1,2 = M1 ± iM2 — shared by the level lemma
    and the R-ansatz."""
    ctx = _ctx(_LNAMES)
    G = {n: ctx.gen(i) for i, n in enumerate(_LNAMES)}
    I_, m1, m2, m3, q1, q2, q3 = (G[n] for n in ("iu", "M1", "M2", "M3", "g1", "g2", "g3"))
    top = kovalevskaya(1)
    X = [to_flint(p.as_expr(), ctx) for p in top.vector_field()]
    H = to_flint(top.H.as_expr(), ctx)
    F3 = to_flint(top.integrals["F3"].as_expr(), ctx)
    F1 = m1 * q1 + m2 * q2 + m3 * q3
    Z1, Z2 = m1 + I_ * m2, m1 - I_ * m2
    return ctx, G, (I_, q1, q2, q3), X, H, F3, F1, Z1, Z2


def decide_level_relations(form: Formula = LEVEL_RELATIONS) -> Check:
    """The lemma the (z, ξ) route rests on, in Q[I, M, γ]/(I² + 1, γ² − 1) after h → H, c → F1:
    ż1² − A11, ż2² − A22, ż1ż2 − A12, Φ and ξ1ξ2 − F3 all lie in (I² + 1, |γ|² − 1).
    One certificate: Σ t_j·target_j with independent indeterminates t_j."""
    ctx, G, (I_, q1, q2, q3), X, H, F3, F1, Z1, Z2 = _level_objects()
    dZ1, dZ2 = X[0] + I_ * X[1], X[0] - I_ * X[1]
    X1, X2 = Z1**2 / 2 + q1 + I_ * q2, Z2**2 / 2 + q1 - I_ * q2
    zc = _ctx(("z1", "z2", "xi1", "xi2", "h", "c"))
    sub = [Z1, Z2, X1, X2, H, F1]
    rel = {k: to_flint(form[k], zc).compose(*sub, ctx=ctx) for k in form}
    targets = [
        dZ1**2 - rel["dz1_sq"],
        dZ2**2 - rel["dz2_sq"],
        dZ1 * dZ2 - rel["dz1_dz2"],
        rel["Phi"],
        rel["k2"] - F3,
    ]
    T = sum((G[f"t{j + 1}"] * tg for j, tg in enumerate(targets)), 0 * H)
    basis = [I_**2 + 1, q1**2 + q2**2 + q3**2 - 1]
    qs, r = _reduce(T, basis)
    Rg = ring_of(_LNAMES)
    what = (
        "On every level h = H, c = (M, γ) of |γ| = 1, with z1,2 = M1 ± iM2, ξ1,2 = z1,2²/2 + γ1 ± iγ2, "
        "ż from Def1 (x = 1): t1(ż1² − A11) + t2(ż2² − A22) + t3(ż1ż2 − A12) + t4·Φ + t5(ξ1ξ2 − F3) "
    )
    if r.is_zero():
        return Check(
            True,
            _membership_flint(
                T,
                basis,
                qs,
                what + "lies in (iu² + 1, γ1² + γ2² + γ3² − 1) "
                "(iu: the imaginary unit as a variable): each relation holds on "
                "the level.",
                Rg,
            ),
        )
    return Check(
        False,
        cert.nonzero(
            flint_to_ring(r, Rg),
            what + "is NOT in (I² + 1, γ² − 1): "
            "normal form below (the t_j mark which relation fails).",
        ),
    )


def _membership_flint(
    target, basis, cofactors, summary: str, Rg=None, target_text: str | None = None
):
    """An 'ideal' certificate, checked here in flint before it is issued (strings via flint)."""
    rhs = 0 * target
    for q, b in zip(cofactors, basis):
        rhs += q * b
    if target != rhs:
        raise ArithmeticError(
            "cofactors do not certify membership; refusing to issue a certificate"
        )
    names = tuple(target.context().names())
    return cert.Certificate(
        "ideal",
        summary,
        names,
        target=target_text or _fstr(target),
        generators=tuple(_fstr(b) for b in basis),
        cofactors=tuple(_fstr(q) for q in cofactors),
        power=1,
    )


_VNAMES = ("z1", "z2", "h", "c", "k2")


def flint_to_expr(p) -> sp.Expr:
    """A flint polynomial as a sympy expression (for display and for sympy-side users)."""
    syms = [sp.Symbol(n) for n in p.context().names()]
    terms = []
    for m, cf in zip(p.monoms(), p.coeffs()):
        t = sp.Rational(int(cf.p), int(cf.q))
        for sy, e in zip(syms, m):
            if e:
                t *= sy ** int(e)
        terms.append(t)
    return sp.Add(*terms)


@dataclass(frozen=True)
class VietaZ:
    """s1 + s2 = A/δ, s1 s2 = B/δ² with A, B, δ polynomials in z1, z2, h, c, k2 (flint, ctx _VNAMES)."""

    fA: object
    fB: object
    fdelta: object
    symmetric: bool  # the W-parts of s1 + s2 and s1 s2 cancel
    real: bool  # R, the radicand and s_i are invariant under z1 <-> z2 (i.e. real for z2 = conj z1)

    @property
    def A(self) -> sp.Expr:
        return flint_to_expr(self.fA)

    @property
    def B(self) -> sp.Expr:
        return flint_to_expr(self.fB)

    @property
    def delta(self) -> sp.Expr:
        return flint_to_expr(self.fdelta)


def _frac(n, d):
    """n/d in lowest terms (flint polynomials), denominator with leading coefficient 1."""
    g = n.gcd(d)
    if not g.is_one():
        n, d = divmod(n, g)[0], divmod(d, g)[0]
    lc = d.leading_coefficient()
    return n / lc, d / lc


def kovalevskaya_vieta_z(form: Formula) -> VietaZ:
    """Vieta for the s1, s2 of the Formula, exactly, in Q(z1, z2, h, c, k²)[W]/(W² − radicand)
    (python-flint: numerators and denominators in lowest terms by gcd)."""
    vc = _ctx(_VNAMES)
    Z1, Z2 = vc.gen(0), vc.gen(1)
    Rz = to_flint(form["R"], vc)
    R1, R2 = Rz.compose(Z1, Z1, *vc.gens()[2:]), Rz.compose(Z2, Z2, *vc.gens()[2:])
    swap = [Z2, Z1] + list(vc.gens()[2:])
    rc = _ctx(("R1", "R2"))
    rad = to_flint(form["radicand"], rc)
    D = rad.compose(R1, R2, ctx=vc)
    real = Rz == Rz.compose(*swap) and rad == rad.compose(rc.gen(1), rc.gen(0))
    sc = _ctx(("R", "z1", "z2"))
    parts = []
    for key in ("s1", "s2"):
        num, den = sp.fraction(sp.together(sp.sympify(form[key])))
        pnum = sp.Poly(sp.expand(num), W_)
        if pnum.degree() > 1 or den.has(W_):
            raise ValueError(f"{key} must be (alpha + beta W)/delta with alpha, beta, delta W-free")
        trip = tuple(
            to_flint(e, sc).compose(Rz, Z1, Z2, ctx=vc)
            for e in (pnum.coeff_monomial(1), pnum.coeff_monomial(W_), den)
        )
        real = real and all(e == e.compose(*swap) for e in trip)
        parts.append(trip)
    (a1, b1, d1), (a2, b2, d2) = parts
    symmetric = (b1 * d2 + b2 * d1).is_zero() and (a1 * b2 + a2 * b1).is_zero()
    sn, sd = _frac(a1 * d2 + a2 * d1, d1 * d2)
    pn, pd = _frac(a1 * a2 + b1 * b2 * D, d1 * d2)
    g = sd.gcd(pd)
    dl = divmod(sd * pd, g)[0]
    dl = dl / dl.leading_coefficient()
    A, ra = divmod(sn * dl, sd)
    B, rb = divmod(pn * dl * dl, pd)
    if not (ra.is_zero() and rb.is_zero()):
        raise ArithmeticError("Vieta: denominators did not clear")
    return VietaZ(A, B, dl, symmetric, real)


@dataclass(frozen=True)
class ZProof:
    holds: bool
    E_text: str
    E: object
    quad: object
    Phi: object
    cofactors: tuple
    remainder: object
    seconds: float


@lru_cache(maxsize=1)
def _level_flint() -> dict:
    ctx = _ctx(_ZNAMES)
    return {k: to_flint(LEVEL_RELATIONS[k], ctx) for k in ("dz1_sq", "dz2_sq", "dz1_dz2", "Phi")}


def _z_pieces(form: Formula, vz: VietaZ, ctx) -> dict:
    """A, B, δ, a1, a2, L² = a1²ż1² + 2a1a2ż1ż2 + a2²ż2² (level relations), the quadratic, Φ."""
    Sg = ctx.gen(0)
    sub = [ctx.gen(1), ctx.gen(2), ctx.gen(5), ctx.gen(6), ctx.gen(3) * ctx.gen(4)]  # k2 = ξ1ξ2
    A, B, dl = (p.compose(*sub, ctx=ctx) for p in (vz.fA, vz.fB, vz.fdelta))
    rel = _level_flint()
    ak = []
    for i in (1, 2):
        Ai, Bi, di = A.derivative(i), B.derivative(i), dl.derivative(i)
        ak.append(Sg * (Ai * dl - A * di) - (Bi * dl - 2 * B * di))
    a1, a2 = ak
    L2 = a1 * a1 * rel["dz1_sq"] + 2 * a1 * a2 * rel["dz1_dz2"] + a2 * a2 * rel["dz2_sq"]
    return {
        "A": A,
        "B": B,
        "dl": dl,
        "a1": a1,
        "a2": a2,
        "L2": L2,
        "quad": Sg**2 - A * Sg + B,
        "Phi": rel["Phi"],
        "rel": rel,
    }


def kovalevskaya_zproof(form: Formula, vz: VietaZ | None = None) -> ZProof:
    """E(S) ∈ (S² − AS + B, Φ) in Q[S, z1, z2, ξ1, ξ2, h, c] with k² = ξ1ξ2 (python-flint)."""
    t0 = time.perf_counter()
    vz = vz or kovalevskaya_vieta_z(form)
    ctx = _ctx(_ZNAMES)
    Sg = ctx.gen(0)
    pc = _z_pieces(form, vz, ctx)
    a1, a2, dl, rel = pc["a1"], pc["a2"], pc["dl"], pc["rel"]
    Pp = sp.Poly(sp.expand(sp.sympify(form["P"]).subs({k2: xi1 * xi2})), s)
    N = max(6, Pp.degree())
    tau2 = sp.Rational(sp.sympify(form["tau"]) ** 2)
    E = pc["L2"] * dl ** (N - 6)
    ptxt = []
    for j in range(Pp.degree() + 1):
        cj = Pp.coeff_monomial(s**j)
        if cj != 0:
            E -= _fq(tau2) * to_flint(cj, ctx) * Sg**j * dl ** (N - j)
            ptxt.append(f"({_fstr(to_flint(cj, ctx))})*S^{j}*({_fstr(dl)})^{N - j}")
    quad = pc["quad"]
    qs, r = _reduce(E, [quad, pc["Phi"]])
    dz = {k: _fstr(v) for k, v in rel.items()}
    text = (
        f"(({_fstr(a1)})^2*({dz['dz1_sq']}) + 2*({_fstr(a1)})*({_fstr(a2)})*({dz['dz1_dz2']}) + "
        f"({_fstr(a2)})^2*({dz['dz2_sq']}))*({_fstr(dl)})^{N - 6} - ({tau2})*("
        + " + ".join(ptxt or ["0"])
        + ")"
    )
    return ZProof(r.is_zero(), text, E, quad, pc["Phi"], tuple(qs), r, time.perf_counter() - t0)


def _counterexample(r, pt: dict):
    """The remainder r1 S + r0 (flint, over (S, z, ξ, h, c)) at the real state pt: a polynomial in S
    with coefficients in Q(i), as (real part, imaginary part) in Q[S]."""
    lc = _ctx(("S", "I"))
    Sg, I_ = lc.gens()
    q = {k: _fq(v) for k, v in pt.items()}
    z1v, z2v = q["M1"] + I_ * q["M2"], q["M1"] - I_ * q["M2"]
    x1v, x2v = z1v**2 / 2 + q["g1"] + I_ * q["g2"], z2v**2 / 2 + q["g1"] - I_ * q["g2"]
    hv = (q["M1"] ** 2 + q["M2"] ** 2 + 2 * q["M3"] ** 2) / 2 - q["g1"]
    cv = q["M1"] * q["g1"] + q["M2"] * q["g2"] + q["M3"] * q["g3"]
    val = r.compose(Sg, z1v, z2v, x1v, x2v, lc.constant(hv), lc.constant(cv), ctx=lc)
    _, val = divmod(val, I_**2 + 1)
    re, im = {}, {}
    for m, cf in val.to_dict().items():
        (im if m[1] else re)[(m[0],)] = QQ(int(cf.p), int(cf.q))
    Rs = ring_of(("S",))
    return Rs.from_dict(re) if re else Rs.zero, Rs.from_dict(im) if im else Rs.zero


def decide_kovalevskaya(form: Formula) -> Check:
    """Decide g2p4f1–g2p4f2 exactly (squared form), on every level h = H, c = F1, k² = F3 of |γ| = 1.

    (z, ξ) route: with s = S/δ, σ = s1 + s2 = A/δ, π = s1 s2 = B/δ² and the chain rule
    σ̇ = σ_z1 ż1 + σ_z2 ż2, both relations (ṡ_i (s1 − s2))² = τ² P(s_i) (i = 1, 2) are equivalent
    (s1 ≠ s2, δ ≠ 0) to E(S) ≡ 0 modulo S² − AS + B, where
    E = (a1² ż1² + 2 a1 a2 ż1ż2 + a2² ż2²) δ^(N−6) − τ² Σ p_j S^j δ^(N−j),
    a_k = S(A_k δ − A δ_k) − (B_k δ − 2B δ_k).  ż1², ż1ż2, ż2² are replaced by the level
    relations (:data:`LEVEL_RELATIONS`, proven by :func:`decide_level_relations`), k² by ξ1ξ2, and
    E is reduced modulo the quadratic and Φ (leading monomials S², a monomial free of S: a
    Gröbner basis).
    """
    vz = kovalevskaya_vieta_z(form)
    if not vz.real:
        return Check(
            None,
            cert.undecided(
                "R(z1, z2), the radicand or the s-formula is not symmetric in "
                "z1 <-> z2, so s1, s2 are not real-variable functions; undecided."
            ),
        )
    if not vz.symmetric:
        return decide_kovalevskaya_direct(form)
    zp = kovalevskaya_zproof(form, vz)
    where = (
        f"Vieta in Q(z1, z2, h, c, k²)[W]/(W² − radicand): s1 + s2 = A/δ, s1 s2 = B/δ² with A = "
        f"{_fstr(vz.fA)}, B = {_fstr(vz.fB)}, δ = {_fstr(vz.fdelta)}.  Put s = S/δ; by the chain "
        "rule and ṡ1(s1 − s2) = s1σ̇ − π̇, ṡ2(s1 − s2) = π̇ − s2σ̇, the two relations "
        "(ṡ_i (s1 − s2))² = τ²P(s_i) hold iff E(S) vanishes at both roots of S² − AS + B; ż1², ż1ż2, "
        "ż2² replaced by the proven level relations, k² = ξ1ξ2.  Variables: S, z1, z2, ξ1 = xi1, "
        "ξ2 = xi2, h, c (ξ1,2 = z1,2²/2 + γ1 ± iγ2). "
    )
    if zp.holds:
        c_ = _membership_flint(
            zp.E,
            [zp.quad, zp.Phi],
            zp.cofactors,
            where + f"Shown: E = Q·(S² − AS + B) + q·Φ (E given unexpanded; {len(zp.E)} "
            f"terms expanded; {zp.seconds * 1e3:.1f} ms).",
            target_text=zp.E_text,
        )
        return Check(True, c_)
    pt = _phase_point()
    re, im = _counterexample(zp.remainder, pt)
    res = re if re != 0 else im
    if res == 0:  # the remainder vanishes at this state: fall back to the normal form itself
        return Check(
            False,
            cert.nonzero(
                flint_to_ring(zp.remainder, ring_of(_ZNAMES)),
                where + " The remainder modulo (quadratic, Φ) is NOT zero:",
            ),
        )
    return Check(
        False,
        cert.nonzero(
            res,
            where
            + f"The remainder of E modulo (S² − AS + B, Φ) has {len(zp.remainder)} terms; at the "
            f"rational state { {k: str(v) for k, v in pt.items()} } on |γ| = 1 (h, c, k² its integrals) "
            f"it is the nonzero r1 S + r0 with real part below (imaginary part {sp.sstr(im.as_expr())}); "
            "since s1 ≠ s2 and δ ≠ 0 there, a relation fails at that state.",
        ),
    )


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


# --- the ansatz: which quintic P (if any) makes a given R separate ----------------------


def weighted_monomials(weight: int):
    """h^a c^b k2^d with 2a + b + 4d ≤ weight, of the parity of weight (x = 1 absorbs the rest)."""
    return [
        (a, b, d)
        for a in range(weight // 2 + 1)
        for b in range(weight + 1)
        for d in range(weight // 4 + 1)
        if 2 * a + b + 4 * d <= weight and (2 * a + b + 4 * d - weight) % 2 == 0
    ]


@dataclass(frozen=True)
class AnsatzResult:
    P: sp.Expr | None
    rank: int
    unknowns: int
    equations_used: int
    equations: int
    verdict: str


def solve_P_ansatz(R_expr, tau=1, rows_first: int = 3000) -> AnsatzResult:
    """Undetermined coefficients: P(s) = Σ_j p_j(h, c, k²) s^j with p_j a combination, with unknown
    rational coefficients, of the monomials h^a c^b k^(2d) of weight ≤ 10 − 2j and of its parity
    (h ~ 2, c ~ 1, k² ~ 4, s ~ 2; x = 1 absorbs the rest), for the variables s1, s2 of g2p4f1 built
    on ``R_expr``.  An affine change of s and a rescaling of t keep this class (they only change the
    p_j), so this searches over them too.

    Exact: E(S) = L(S)² − τ² Σ p_j S^j δ^(6−j) must reduce to 0 modulo (S² − AS + B, Φ) (the (z, ξ)
    route of :func:`decide_kovalevskaya`).  Normal forms are unique (Gröbner basis), so the condition
    is the linear system "coefficient of every monomial = 0", solved by exact row reduction.
    Returns :class:`AnsatzResult`: verdict ``"inconsistent"`` (no P: the right-hand side is a pivot
    column, a proof), ``"unique"`` (P found, rank = number of unknowns, and proven by
    :func:`decide_kovalevskaya`), ``"underdetermined"`` or ``"refuted"`` (the only candidate fails).
    """
    form = KOVALEVSKAYA_PRINTED.replace(R=R_expr, P=s**5, tau=tau)
    vz = kovalevskaya_vieta_z(form)
    ctx = _ctx(_ZNAMES)
    Sg, Hh, Cc, X1, X2 = ctx.gen(0), ctx.gen(5), ctx.gen(6), ctx.gen(3), ctx.gen(4)
    pieces = _z_pieces(form, vz, ctx)
    L2, quad, Phi, dl = pieces["L2"], pieces["quad"], pieces["Phi"], pieces["dl"]
    basis = [quad, Phi]
    nf0 = _reduce(L2, basis)[1]
    unk = [(j, m) for j in range(6) for m in weighted_monomials(10 - 2 * j)]
    t2 = _fq(sp.Rational(sp.sympify(tau) ** 2))
    cols = []
    for j, (ea, eb, ed) in unk:
        cols.append(
            _reduce(t2 * Hh**ea * Cc**eb * (X1 * X2) ** ed * Sg**j * dl ** (6 - j), basis)[1]
        )
    monos = sorted(set(nf0.monoms()).union(*[set(cl.monoms()) for cl in cols]))
    n = len(unk)
    # A subset of the equations first: inconsistent there => inconsistent (a proof); of full rank
    # there => the only candidate, which is then proven (or refuted) by the full exact decision.
    step = max(1, len(monos) // rows_first)
    for chosen in (monos[::step], monos):
        index = {m: i for i, m in enumerate(chosen)}
        rows = [[flint.fmpq(0)] * (n + 1) for _ in chosen]
        for k, cl in enumerate(cols):
            for m, cf in zip(cl.monoms(), cl.coeffs()):
                i = index.get(tuple(m))
                if i is not None:
                    rows[i][k] = cf
        for m, cf in zip(nf0.monoms(), nf0.coeffs()):
            i = index.get(tuple(m))
            if i is not None:
                rows[i][n] = cf
        rref, rank = flint.fmpq_mat(rows).rref()
        pivots = []
        for i in range(rank):
            for k in range(n + 1):
                if rref[i, k] != 0:
                    pivots.append(k)
                    break
        if n in pivots or rank == n:
            break
    used = len(chosen)
    if n in pivots:
        return AnsatzResult(None, rank, n, used, len(monos), "inconsistent")
    if rank < n:
        return AnsatzResult(None, rank, n, used, len(monos), "underdetermined")
    P = sp.Integer(0)
    for i, k in enumerate(pivots):
        j, (ea, eb, ed) = unk[k]
        q = rref[i, n]
        P += sp.Rational(int(q.p), int(q.q)) * h**ea * c**eb * k2**ed * s**j
    P = sp.expand(P)
    if decide_kovalevskaya(form.replace(P=P)).holds is not True:
        return AnsatzResult(None, rank, n, used, len(monos), "refuted")
    return AnsatzResult(P, rank, n, used, len(monos), "unique")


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

_GCTX_NAMES = ("M1", "g3", "M2", "M3", "g1", "g2", "h", "f", "x", "t1", "t2", "t3", "t4")


def chaplygin_uv_exact(form: Formula):
    """u, v of g2p5f1 as elements of Q(state)[W]/(W² − D): (D, u, v) with u = (κM3 + W)/(2κa)."""
    kap = sp.sympify(form["sumsq"]) / (u * v)
    m3 = sp.Poly(sp.expand(form["M3"]), u, v)
    a_, b_ = m3.coeff_monomial(u), m3.coeff_monomial(v)
    if (
        not (kap.is_number and a_.is_number and b_.is_number)
        or m3.total_degree() != 1
        or a_ * b_ == 0
    ):
        raise ValueError("g2p5f1 must read κuv = M1² + M2², a u + b v = M3 with numbers κ, a, b")
    m = M1**2 + M2**2
    D = sp.expand(kap**2 * M3**2 - 4 * kap * a_ * b_ * m)
    u_ = (kap * M3 / (2 * kap * a_), 1 / (2 * kap * a_))  # (rational part, W part)
    v_ = ((M3 - a_ * u_[0]) / b_, -a_ * u_[1] / b_)
    return D, u_, v_


def _chaplygin_numerators(form: Formula, extra: tuple[str, ...] = ()):
    """The four numerators (rational and W parts of the u- and v-relations) after h → H, f → F,
    as flint polynomials over (M1, g3, M2, M3, g1, g2, h, f, x, t1..t4, *extra)."""
    K = _fieldK(PHASE + ("h", "f", "x") + extra)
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
    ctx = _ctx(_GCTX_NAMES + extra)
    G = {n: ctx.gen(ctx.variable_to_index(n)) for n in _GCTX_NAMES + extra}
    Hf = to_flint(top.H.as_expr(), ctx)
    Ff = to_flint(top.integrals["F"].as_expr(), ctx)
    area = G["M1"] * G["g1"] + G["M2"] * G["g2"] + G["M3"] * G["g3"]
    sph = _sphere(ctx)
    sub = (
        [G[n] for n in _GCTX_NAMES[:6]]
        + [Hf, Ff, G["x"]]
        + [G[f"t{j}"] for j in range(1, 5)]
        + [G[n] for n in extra]
    )
    nums = []
    for var, val, rate, Pk in (("u", U, Xu, "P1"), ("v", V, Yv, "P2")):
        Pp = sp.Poly(sp.expand(form[Pk]), sp.Symbol(var))
        coeffs = [
            K.from_expr(Pp.coeff_monomial(sp.Symbol(var) ** j)) for j in range(Pp.degree() + 1)
        ]
        dv_ = ext.deriv(val)
        Ei = ext.add(
            ext.mul(dv_, dv_), ext.scale(-1, ext.mul(ext.mul(rate, rate), ext.poly(coeffs, val)))
        )
        for part in Ei:
            nums.append(to_flint(part.numer.as_expr(), ctx).compose(*sub))
    return ctx, G, nums, area, sph, D, u_e


def chaplygin_factor_gcd(form: Formula, T: sp.Symbol) -> sp.Poly:
    """For a Formula containing the unknown T: the gcd in Q[T] of the coefficient polynomials (in T)
    of the four numerators reduced modulo ((M, γ), |γ|² − 1).  Its roots are exactly the T for
    which the relations hold on the level."""
    ctx, _, nums, area, sph, _, _ = _chaplygin_numerators(form, (T.name,))
    it = ctx.variable_to_index(T.name)
    g = sp.Poly(0, T)
    for n in nums:
        _, r = _reduce(n, [area, sph])
        groups: dict = {}
        for m, cf in zip(r.monoms(), r.coeffs()):
            key = tuple(e for i, e in enumerate(m) if i != it)
            groups.setdefault(key, {})[m[it]] = sp.Rational(int(cf.p), int(cf.q))
        for coeffs in groups.values():
            g = sp.gcd(g, sp.Poly(sum(cv * T**k for k, cv in coeffs.items()), T))
    return g


def decide_chaplygin(form: Formula) -> Check:
    """Decide g2p5f1–g2p5f2 (squared form) exactly on the level H = h, F = f, (M, γ) = 0, |γ| = 1."""
    t0 = time.perf_counter()
    _, G, nums, area, sph, D, u_e = _chaplygin_numerators(form)
    T = sum((G[f"t{j + 1}"] * n for j, n in enumerate(nums)), 0 * area)
    qs, res = _reduce(T, [area, sph])
    where = (
        f"u, v from g2p5f1 in Q(state)[W]/(W² − D), D = {sp.sstr(D)}, u = {sp.sstr(u_e[0])} + "
        f"({sp.sstr(u_e[1])})W; g2p5f2 solved for du/dt/√P1 and dv/dt/√P2; the relations "
        "(du/dt)² = (du/dt/√P1)²·P1(u), (dv/dt)² = (dv/dt/√P2)²·P2(v) written as a + bW; the four "
        "numerators n1..n4 (rational and W parts of the u- and v-relations), after h → H, f → F, "
        "combined as t1 n1 + … + t4 n4 (t_j independent) and reduced modulo ((M, γ), |γ|² − 1) "
        "(leading monomials M1·g1, g3²: a Gröbner basis).  Time derivatives from Def1 with "
        "a = (1, 1, 4), r = (x, 0, 0), x symbolic."
    )
    dt_ = time.perf_counter() - t0
    if not res.is_zero():
        pt = {
            "M1": _Q(1, 2),
            "M2": _Q(1, 3),
            "M3": _Q(-1, 3),
            "g1": _Q(2, 7),
            "g2": _Q(3, 7),
            "g3": _Q(6, 7),
            "x": _Q(3, 2),
        }
        Rg = ring_of(_GCTX_NAMES[:6] + ("x", "t1", "t2", "t3", "t4"))
        rr = flint_to_ring(res, Rg)
        at = rr.as_expr().subs({sp.Symbol(k): v_ for k, v_ in pt.items()})
        return Check(
            False,
            cert.nonzero(
                rr,
                where
                + " The combination is NOT in the ideal: its normal form is below (the t_j show "
                "which relation fails)"
                + (", nonzero at the rational point of the level given." if at != 0 else "."),
                point=pt if at != 0 else None,
            ),
        )
    return Check(
        True,
        _membership_flint(
            T,
            [area, sph],
            qs,
            where + f" Shown: t1 n1 + … + t4 n4 = q1·(M, γ) + q2·(|γ|² − 1); all four "
            f"relations hold on the level ({dt_:.2f} s).",
        ),
    )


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
    """(u, v) of the proven g2p5f1 for a state: u = (M3 + |M|)/2, v = (|M| − M3)/2 (both ≥ 0), mpmath."""
    D, ue, ve = _uv_numeric()
    m1, m2, m3 = (mp.mpmathify(q) for q in state[:3])
    w = mp.sqrt(D(m1, m2, m3))
    cu, cv = (mp.mpf(int(r.p)) / int(r.q) for r in (ue[1], ve[1]))  # at the caller's precision
    return ue[0](m1, m2, m3) + cu * w, ve[0](m1, m2, m3) + cv * w


@lru_cache(maxsize=1)
def _uv_numeric():
    D, ue, ve = chaplygin_uv_exact(proven_chaplygin())
    args = (M1, M2, M3)
    fn = sp.lambdify(args, D, modules="mpmath")
    return (
        fn,
        (sp.lambdify(args, ue[0], modules="mpmath"), sp.Rational(ue[1])),
        (sp.lambdify(args, ve[0], modules="mpmath"), sp.Rational(ve[1])),
    )


def chaplygin_integrals(state, x_val=1):
    """(h, f) = (H, F) of a state (Section 3, H with −xγ1)."""
    m1, m2, m3, q1, _, q3 = (mp.mpmathify(q) for q in state)
    xv = mp.mpmathify(x_val)
    return (m1**2 + m2**2 + 4 * m3**2) / 2 - xv * q1, m3 * (m1**2 + m2**2) + xv * m1 * q3


# --- the R-ansatz: Kovalevskaya's level relation with undetermined coefficients --------------


def solve_R_ansatz():
    """Undetermined coefficients for ż1² = ρ(z1) − λ ξ1 (z1 − z2)² on every level h = H, c = (M, γ),
    k² = F3 of |γ| = 1 (x = 1), with ρ(z) = Σ r_m z^j h^a c^b k^(2d) over weight j + 2a + b + 4d ≤ 4
    of even parity, λ and the r_m unknown rationals.

    Every term is reduced modulo (iu² + 1, |γ|² − 1) (normal forms are unique), coefficients of all
    monomials set to 0, exact row reduction.  Returns ``(rho, lam, rank, unknowns)`` with ``rho`` the
    quartic ρ(z) as a sympy expression in ``z`` (None if inconsistent or not unique).  The diagonal
    R(z, z) of g2p4f1 must be this ρ (Kovalevskaya's construction: R(z1, z2) is the biquadratic
    polarization of ρ, s1,2 the roots of the quadratic built from it).
    """
    _, _G, (I_, q1, q2, q3), X, H, F3, F1, Z1, Z2 = _level_objects()
    dZ1 = X[0] + I_ * X[1]
    X1 = Z1**2 / 2 + q1 + I_ * q2
    basis = [I_**2 + 1, q1**2 + q2**2 + q3**2 - 1]
    monos = [
        (j, a, b, d)
        for j in range(5)
        for a in range(3)
        for b in range(5)
        for d in range(2)
        if j + 2 * a + b + 4 * d <= 4 and (j + 2 * a + b + 4 * d) % 2 == 0
    ]
    cols = [_reduce(Z1**j * H**a * F1**b * F3**d, basis)[1] for j, a, b, d in monos]
    cols.append(_reduce(-X1 * (Z1 - Z2) ** 2, basis)[1])  # the λ column
    rhs = _reduce(dZ1**2, basis)[1]
    keys = sorted(set(rhs.monoms()).union(*[set(cl.monoms()) for cl in cols]))
    index = {tuple(k): i for i, k in enumerate(keys)}
    n = len(cols)
    rows = [[flint.fmpq(0)] * (n + 1) for _ in keys]
    for k, cl in enumerate(cols):
        for m, cf in zip(cl.monoms(), cl.coeffs()):
            rows[index[tuple(m)]][k] = cf
    for m, cf in zip(rhs.monoms(), rhs.coeffs()):
        rows[index[tuple(m)]][n] = cf
    rref, rank = flint.fmpq_mat(rows).rref()
    piv = []
    for i in range(rank):
        piv.append(next(k for k in range(n + 1) if rref[i, k] != 0))
    if n in piv or rank < n:
        return None, None, rank, n
    zz = sp.Symbol("z")
    sol = {k: sp.Rational(int(rref[i, n].p), int(rref[i, n].q)) for i, k in enumerate(piv)}
    rho = sum(
        (sol[k] * zz**j * h**a * c**b * k2**d for k, (j, a, b, d) in enumerate(monos)),
        sp.Integer(0),
    )
    return sp.expand(rho), sol[n - 1], rank, n
