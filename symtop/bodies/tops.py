"""The bodies: every top symtop treats, written once as data on a declared phase space.

A :class:`Top` is a phase space (:mod:`symtop.bodies.spaces`), a Hamiltonian H, its
additional integrals (with the Casimir levels on which each holds) and named quantities,
all elements of one sparse polynomial ring ``top.ring()`` (variables first, then the
parameters).  Every other module asks the top for its ring, ``top.ring(extra=…, order=…)``,
and for H and the integrals in it, ``top.over(extra=…, order=…)`` or
``top.poly("F3", R)``, instead of retyping them.

Conventions (stated once, here):

* phase variables ``M1, M2, M3`` (angular momentum in body axes) and ``g1, g2, g3`` (the
  vertical unit vector γ); for two fields ``al1…al3`` (α) and ``be1…be3`` (β);
* H = ½(A M, M) − μ(r, γ) (Def4), A = I⁻¹ = diag(a1, a2, a3);
* Kovalevskaya: a = (1, 1, 2), r = (x, 0, 0), μ = 1 (Def8); F3 = k1² + k2² with
  k1 = (M1² − M2²)/2 + xγ1, k2 = M1M2 + xγ2 (the quantities ``k1``, ``k2``);
* Goryachev–Chaplygin: a = (1, 1, 4), r = (x, 0, 0), μ = 1 (Section 3); the paper prints
  "−xγ" in H and means −xγ1; F is an integral on (M, γ) = 0;
* Bobylev–Steklov: a = (1, a, 2) (the paper's "I = diag(1, a, 2)" read as A);
* gyrostat with constant gyrostatic moment λ: H = ½(A(M + λ), M + λ) − (r, γ) on e(3) with
  the ordinary bracket, i.e. ½(AM, M) + (Aλ, M) − (r, γ) + const (ω = A(M + λ));
* Kirchhoff: H = ½(AM, M) + (CM, γ) + ½(Bγ, γ) with diagonal A, B, C; Clebsch's case
  b_i = ε a_j a_k ((i, j, k) cyclic) with F = ½ M² − ½ ε (Aγ, γ);
* a top in two fields (e(3) ⊕ R³): H = ½(AM, M) − (r, α) − (s, β).
"""

from __future__ import annotations

from collections.abc import Mapping

from sympy.polys.rings import PolyElement

from symtop.algebra.rings import PHASE, to_poly
from symtop.bodies.spaces import space
from symtop.bodies.top import Top, _num

__all__ = [
    "TOPS",
    "bobylev_steklov",
    "clebsch",
    "euler",
    "general_top",
    "goryachev_chaplygin",
    "gyrostat",
    "kirchhoff",
    "kovalevskaya",
    "kovalevskaya_gyrostat",
    "kovalevskaya_two_fields",
    "lagrange",
    "two_field_top",
]


# -- builders: each top's formulas written once, as arithmetic on any kind of element --------
#
# A builder takes ``v`` (declared name → element: ring generators, field elements, SymPy
# symbols, mpmath numbers) and returns {"H": …, integral or quantity name: …}.  Parameters
# given as numbers are folded into the builder with :func:`symtop.bodies.top._num`.


def _get(v: Mapping, spec, like):
    return v[spec] if isinstance(spec, str) else _num(spec, like)


def _names(*vals) -> tuple[str, ...]:
    out: list[str] = []
    for v in vals:
        if isinstance(v, str) and v not in out:
            out.append(v)
    return tuple(out)


def _quadratic(A, M):
    return (A[0] * M[0] ** 2 + A[1] * M[1] ** 2 + A[2] * M[2] ** 2) / 2


def _dot(u, v):
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def _vec(v: Mapping, names) -> list:
    return [v[n] for n in names]


def _rigid_H(v: Mapping, a, r, mu, lam):
    """H = ½(A(M + λ), M + λ) − μ(r, γ)."""
    M, g = _vec(v, ("M1", "M2", "M3")), _vec(v, ("g1", "g2", "g3"))
    A = [_get(v, s, M[0]) for s in a]
    rr = [_get(v, s, M[0]) for s in r]
    L = [_get(v, s, M[0]) for s in lam]
    ML = [M[i] + L[i] if lam[i] != 0 else M[i] for i in range(3)]
    return _quadratic(A, ML) - _get(v, mu, M[0]) * _dot(rr, g)


def _kovalevskaya_k(v: Mapping, x):
    """Kovalevskaya's k1 = (M1² − M2²)/2 + xγ1, k2 = M1M2 + xγ2 (F3 = k1² + k2²)."""
    M1, M2, g1, g2 = v["M1"], v["M2"], v["g1"], v["g2"]
    X = _get(v, x, M1)
    return (M1**2 - M2**2) / 2 + X * g1, M1 * M2 + X * g2


def _make(
    name, S, builder, conventions=(), integrals=(), quantities=(), levels=None, body=None
) -> Top:
    R = S.ring()
    out = builder(dict(zip(S.names, R.gens)))
    lev = {}
    if levels:
        lev = {k: tuple(vs(dict(zip(S.names, R.gens)))) for k, vs in levels.items()}
    return Top(
        name,
        S,
        out["H"],
        {k: out[k] for k in integrals},
        tuple(conventions),
        lev,
        {k: out[k] for k in quantities},
        builder,
        body,
    )


def _area(v: Mapping):
    return _dot(_vec(v, ("M1", "M2", "M3")), _vec(v, ("g1", "g2", "g3")))


def _rigid_top(name, a, r, mu=1, lam=(0, 0, 0), kappa=False, params=None, extra=None, **kw):
    """A rigid body (or gyrostat) H plus ``extra(v)`` → more named formulas."""
    params = (params or _names(*a, *r, mu, *lam)) + (("kappa",) if kappa else ())
    S = space("kappa" if kappa else "e3", parameters=params)

    def builder(v):
        out = {"H": _rigid_H(v, a, r, mu, lam)}
        if extra is not None:
            out.update(extra(v))
        return out

    return _make(name, S, builder, body=(tuple(a), tuple(r), mu, tuple(lam)), **kw)


def general_top(kappa: bool = False) -> Top:
    """H = ½(a1 M1² + a2 M2² + a3 M3²) − μ(r1 γ1 + r2 γ2 + r3 γ3), all symbolic (Def4)."""
    return _rigid_top(
        "general",
        ("a1", "a2", "a3"),
        ("r1", "r2", "r3"),
        "mu",
        kappa=kappa,
        conventions=("A = diag(a1, a2, a3) = I^-1", "r = (r1, r2, r3)"),
    )


def euler() -> Top:
    """Euler's case r = 0: the additional integral is M² (Section 2, first paragraph)."""
    return _rigid_top(
        "euler",
        ("a1", "a2", "a3"),
        (0, 0, 0),
        extra=lambda v: {"M^2": _dot(*[_vec(v, ("M1", "M2", "M3"))] * 2)},
        integrals=("M^2",),
        conventions=("r = 0",),
    )


def lagrange() -> Top:
    """Lagrange's case a1 = a2, r = (0, 0, r3): the additional integral is M3."""
    return _rigid_top(
        "lagrange",
        ("a1", "a1", "a3"),
        (0, 0, "r3"),
        "mu",
        params=("a1", "a3", "mu", "r3"),
        extra=lambda v: {"M3": v["M3"]},
        integrals=("M3",),
        conventions=("a1 = a2", "r = (0, 0, r3)"),
    )


def kovalevskaya(x: object = "x", kappa: bool = False) -> Top:
    """Def8: H = ½(M1² + M2² + 2M3²) − xγ1,  F3 = ((M1² − M2²)/2 + xγ1)² + (M1M2 + xγ2)².

    ``x``: the name of a symbolic parameter (default) or a number (``x=1`` is the
    normalization the paper uses from g2p4f1 on).  ``kappa``: the same H and F3 on the
    κ-bundle (F3 is not an integral there for κ ≠ 0; Def3.kappa's claims use it so).
    """

    def extra(v):
        k1, k2 = _kovalevskaya_k(v, x)
        return {"F3": k1**2 + k2**2, "k1": k1, "k2": k2}

    return _rigid_top(
        "kovalevskaya",
        (1, 1, 2),
        (x, 0, 0),
        kappa=kappa,
        extra=extra,
        integrals=("F3",),
        quantities=("k1", "k2"),
        conventions=("a = (1, 1, 2)", f"r = ({x}, 0, 0)", "mu = 1"),
    )


def goryachev_chaplygin(x: object = "x") -> Top:
    """Section 3: H = ½(M1² + M2² + 4M3²) − xγ1,  F = M3(M1² + M2²) + xM1γ3.

    F is an integral only on the level (M, γ) = 0.
    """

    def extra(v):
        M1, M2, M3, g3 = v["M1"], v["M2"], v["M3"], v["g3"]
        return {"F": M3 * (M1**2 + M2**2) + _get(v, x, M1) * M1 * g3}

    return _rigid_top(
        "goryachev-chaplygin",
        (1, 1, 4),
        (x, 0, 0),
        extra=extra,
        integrals=("F",),
        levels={"F": lambda v: (_area(v),)},
        conventions=("a = (1, 1, 4)", f"r = ({x}, 0, 0)", "mu = 1", "(M, γ) = 0"),
    )


def bobylev_steklov(a: object = "a", x: object = 1) -> Top:
    """The Bobylev–Steklov body: A = I⁻¹ = diag(1, a, 2), r = (x, 0, 0), μ = 1.

    The paper prints "the tensor of inertia I = diag(1, a, 2)"; the Kovalevskaya body is
    a = 1 only when the diagonal is read as A = I⁻¹ (H = ½(M1² + aM2² + 2M3²) − xγ1), and
    the solution M2 = 0, M1 = m exists for that reading (claim sec2.2.BS.invariant).
    """
    return _rigid_top(
        "bobylev-steklov",
        (1, a, 2),
        (x, 0, 0),
        conventions=("A = I^-1 = diag(1, a, 2)", f"r = ({x}, 0, 0)", "mu = 1"),
    )


def gyrostat(
    a: tuple = ("a1", "a2", "a3"),
    r: tuple = ("r1", "r2", "r3"),
    lam: tuple = ("l1", "l2", "l3"),
    mu: object = 1,
) -> Top:
    """A gyrostat with constant gyrostatic moment λ: H = ½(A(M + λ), M + λ) − μ(r, γ).

    At r = 0 (Zhukovsky–Volterra) M² is an integral; it is recorded only then."""
    free = all(v == 0 for v in r)
    return _rigid_top(
        "gyrostat",
        a,
        r,
        mu,
        lam,
        extra=(lambda v: {"M^2": _dot(*[_vec(v, ("M1", "M2", "M3"))] * 2)}) if free else None,
        integrals=("M^2",) if free else (),
        conventions=("H = ½(A(M+λ), M+λ) − μ(r, γ)", "ω = A(M + λ)", f"λ = {tuple(lam)}"),
    )


def kovalevskaya_gyrostat(x: object = "x", lam: object = "l") -> Top:
    """Kovalevskaya's body with λ = (0, 0, l) (Yehia's gyrostat), H = ½(M1² + M2² + 2(M3 + l)²)
    − xγ1, and the integral F = F3 − 2lM3(M1² + M2²) − 4lxM1γ3 − 4l²(M1² + M2²) (found by
    an exact ansatz modulo (M, γ); {F, H} vanishes identically; tests/test_tops.py checks
    it and that a perturbed F fails)."""

    def extra(v):
        M1, M2, M3, g3 = v["M1"], v["M2"], v["M3"], v["g3"]
        X, L = _get(v, x, M1), _get(v, lam, M1)
        k1, k2 = _kovalevskaya_k(v, x)
        m2 = M1**2 + M2**2
        return {"F": k1**2 + k2**2 - 2 * L * M3 * m2 - 4 * L * X * M1 * g3 - 4 * L**2 * m2}

    return _rigid_top(
        "kovalevskaya-gyrostat",
        (1, 1, 2),
        (x, 0, 0),
        1,
        (0, 0, lam),
        extra=extra,
        integrals=("F",),
        conventions=("a = (1, 1, 2)", f"r = ({x}, 0, 0)", f"λ = (0, 0, {lam})"),
    )


def kirchhoff(
    a: tuple = ("a1", "a2", "a3"), b: tuple = ("b1", "b2", "b3"), c: tuple = (0, 0, 0)
) -> Top:
    """Kirchhoff's equations, H = ½(AM, M) + (CM, γ) + ½(Bγ, γ), A, B, C diagonal."""

    def builder(v):
        M, g = _vec(v, ("M1", "M2", "M3")), _vec(v, ("g1", "g2", "g3"))
        A, B, C = ([_get(v, s, M[0]) for s in t] for t in (a, b, c))
        mixed = C[0] * M[0] * g[0] + C[1] * M[1] * g[1] + C[2] * M[2] * g[2]
        return {"H": _quadratic(A, M) + mixed + _quadratic(B, g)}

    S = space("e3", parameters=_names(*a, *b, *c))
    return _make("kirchhoff", S, builder, ("H = ½(AM, M) + (CM, γ) + ½(Bγ, γ)",))


def clebsch(a: tuple = ("a1", "a2", "a3"), eps: object = "eps") -> Top:
    """Clebsch's case of Kirchhoff's equations: B = ε diag(a2a3, a3a1, a1a2), with the
    integral F = ½ M² − ½ ε (Aγ, γ)."""

    def builder(v):
        M, g = _vec(v, ("M1", "M2", "M3")), _vec(v, ("g1", "g2", "g3"))
        A = [_get(v, s, M[0]) for s in a]
        e = _get(v, eps, M[0])
        B = [e * A[1] * A[2], e * A[2] * A[0], e * A[0] * A[1]]
        return {
            "H": _quadratic(A, M) + _quadratic(B, g),
            "F": _dot(M, M) / 2 - e * _quadratic(A, g),
        }

    S = space("e3", parameters=_names(*a, eps))
    return _make("clebsch", S, builder, ("b_i = ε a_j a_k",), integrals=("F",))


def _two_field_H(v, a, r, s):
    M = _vec(v, ("M1", "M2", "M3"))
    al, be = _vec(v, ("al1", "al2", "al3")), _vec(v, ("be1", "be2", "be3"))
    A, rr, ss = ([_get(v, q, M[0]) for q in t] for t in (a, r, s))
    return _quadratic(A, M) - _dot(rr, al) - _dot(ss, be)


def two_field_top(
    a: tuple = ("a1", "a2", "a3"), r: tuple = ("r1", "r2", "r3"), s: tuple = ("s1", "s2", "s3")
) -> Top:
    """A top in two fields on e(3) ⊕ R³: H = ½(AM, M) − (r, α) − (s, β)."""
    S = space("e3xr3", parameters=_names(*a, *r, *s))
    return _make(
        "two-field",
        S,
        lambda v: {"H": _two_field_H(v, a, r, s)},
        ("H = ½(AM, M) − (r, α) − (s, β)",),
    )


def kovalevskaya_two_fields(x: object = "x", y: object = "y") -> Top:
    """Kovalevskaya's body in two fields (Bogoyavlensky; Reyman–Semenov-Tian-Shansky):
    H = ½(M1² + M2² + 2M3²) − xα1 − yβ2, K = ((M1² − M2²)/2 + xα1 − yβ2)² + (M1M2 + xα2 + yβ1)²."""
    a, r, s = (1, 1, 2), (x, 0, 0), (0, y, 0)

    def builder(v):
        M1, M2 = v["M1"], v["M2"]
        X, Y = _get(v, x, M1), _get(v, y, M1)
        k1 = (M1**2 - M2**2) / 2 + X * v["al1"] - Y * v["be2"]
        k2 = M1 * M2 + X * v["al2"] + Y * v["be1"]
        return {"H": _two_field_H(v, a, r, s), "K": k1**2 + k2**2}

    S = space("e3xr3", parameters=_names(*a, *r, *s))
    return _make(
        "kovalevskaya-two-fields",
        S,
        builder,
        ("a = (1, 1, 2)", f"r = ({x}, 0, 0)", f"s = (0, {y}, 0)"),
        integrals=("K",),
    )


TOPS = {
    "general": general_top,
    "euler": euler,
    "lagrange": lagrange,
    "kovalevskaya": kovalevskaya,
    "goryachev-chaplygin": goryachev_chaplygin,
    "bobylev-steklov": bobylev_steklov,
    "gyrostat": gyrostat,
    "kovalevskaya-gyrostat": kovalevskaya_gyrostat,
    "kirchhoff": kirchhoff,
    "clebsch": clebsch,
    "two-field": two_field_top,
    "kovalevskaya-two-fields": kovalevskaya_two_fields,
}


def state_names() -> tuple[str, ...]:
    return PHASE


def as_poly(top: Top, expr) -> PolyElement:
    return to_poly(expr, top.ring())
