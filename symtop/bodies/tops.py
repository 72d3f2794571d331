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

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from fractions import Fraction

import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.rings import PolyElement, PolyRing

from symtop.algebra.rings import PHASE, to_poly
from symtop.bodies.brackets import LiePoisson
from symtop.bodies.spaces import PhaseSpace, space

__all__ = [
    "TOPS",
    "Top",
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


class _RingAccess:
    """``top.ring``: call it for a ring, or use it as the top's own ring (the original API).

    ``top.ring()`` is the top's ring (a sympy ``PolyRing``); ``top.ring(extra=("h",),
    order="grevlex")`` the ring with the variables, the parameters, then ``extra``.  Used
    without a call (``top.ring.gens``, ``parse_in_ring(s, top.ring)``) it stands for
    ``top.ring()``; with one positional argument it converts it into that ring.
    """

    __slots__ = ("_top",)

    def __init__(self, top: Top):
        self._top = top

    def __call__(self, *element, extra: Iterable[str] = (), order: str = "lex", domain=None):
        R = self._top.space.ring(extra, order, QQ if domain is None else domain)
        if element:
            return R(*element)
        return R

    def __getattr__(self, name):
        return getattr(self._top.space.ring(), name)

    def __eq__(self, other):
        return self._top.space.ring() == other

    def __hash__(self):
        return hash(self._top.space.ring())

    def __repr__(self):
        return repr(self._top.space.ring())


@dataclass(frozen=True, eq=False)
class Top:
    """A top: a phase space, H, additional integrals and named quantities.

    Attributes
    ----------
    name : str
    space : PhaseSpace
        Declares the variables, the parameters (and their LaTeX) and the bracket.
    H : PolyElement
        The Hamiltonian, in ``top.ring()``.
    integrals : dict of str to PolyElement
        Additional integrals.
    levels : dict of str to tuple of PolyElement
        For an integral that holds only on Casimir levels: the polynomials that vanish there.
    quantities : dict of str to PolyElement
        Named building blocks (Kovalevskaya's k1, k2 with F3 = k1² + k2²).
    conventions : tuple of str

    >>> top = kovalevskaya(1)
    >>> top.dot(top.integrals["F3"])
    0
    >>> R = top.ring(extra=("h",), order="grevlex")
    >>> str(R.order), R.symbols[-1]
    ('grevlex', h)
    >>> top.poly("H", R).ring == R
    True
    """

    name: str
    space: PhaseSpace
    H: PolyElement
    integrals: dict[str, PolyElement] = field(default_factory=dict)
    conventions: tuple[str, ...] = ()
    levels: dict[str, tuple[PolyElement, ...]] = field(default_factory=dict)
    quantities: dict[str, PolyElement] = field(default_factory=dict)

    # -- rings ----------------------------------------------------------------------------
    @property
    def ring(self) -> _RingAccess:
        """``top.ring(extra=(), order="lex", domain=QQ)``; see :class:`_RingAccess`."""
        return _RingAccess(self)

    def poly(self, name: str, R: PolyRing | None = None) -> PolyElement:
        """H (``"H"``), an integral or a quantity, in ring ``R`` (default: the top's ring).

        ``R`` must hold every declared name of the top (extra names and another order or
        domain are fine): the conversion is ``set_ring``, not a round trip through SymPy.
        """
        if name == "H":
            p = self.H
        elif name in self.integrals:
            p = self.integrals[name]
        elif name in self.quantities:
            p = self.quantities[name]
        else:
            known = ["H", *self.integrals, *self.quantities]
            raise KeyError(f"{self.name} has no {name!r}; it has {known}")
        return p if R is None else _set_ring(p, R)

    def over(self, extra: Iterable[str] = (), order: str = "lex", domain=None, values=None) -> Top:
        """The same top with everything in ``top.ring(extra, order, domain)``.

        ``values``: parameters set to numbers (``{"x": 1}``): they leave the space."""
        if values:
            return self.at(values).over(extra, order, domain)
        R = self.ring(extra=extra, order=order, domain=domain)
        return Top(
            self.name,
            self.space,
            _set_ring(self.H, R),
            {k: _set_ring(v, R) for k, v in self.integrals.items()},
            self.conventions,
            {k: tuple(_set_ring(v, R) for v in vs) for k, vs in self.levels.items()},
            {k: _set_ring(v, R) for k, v in self.quantities.items()},
        )

    def at(self, values: Mapping[str, object]) -> Top:
        """The top with some parameters given exact values (they are no longer declared)."""
        bad = [k for k in values if k not in self.space.parameters]
        if bad:
            raise ValueError(f"not parameters of {self.name}: {bad}")
        keep = tuple(p for p in self.space.parameters if p not in values)
        S = space(
            self.space.name if self.space.name != "kappa" or "kappa" not in values else "e3",
            self.space.variables,
            keep,
            {k: v for k, v in self.space.latex_pairs if k not in values},
            **(
                {"kappa": self.space.kappa}
                if self.space.name == "kappa" and "kappa" not in values
                else {}
            ),
        )
        R = S.ring()
        old = self.space.ring()
        idx = [old.symbols.index(sp.Symbol(k)) for k in values]
        subs = [
            (old.gens[i], sp.Rational(str(Fraction(str(values[k]))))) for i, k in zip(idx, values)
        ]

        def ev(p):
            return _set_ring(p.subs(subs), R) if subs else _set_ring(p, R)

        return Top(
            self.name,
            S,
            ev(self.H),
            {k: ev(v) for k, v in self.integrals.items()},
            self.conventions + tuple(f"{k} = {v}" for k, v in values.items()),
            {k: tuple(ev(v) for v in vs) for k, vs in self.levels.items()},
            {k: ev(v) for k, v in self.quantities.items()},
        )

    # -- the original API -----------------------------------------------------------------
    @property
    def parameters(self) -> tuple[str, ...]:
        return self.space.parameters

    @property
    def kappa(self):
        """κ of the bracket as an element of the ring (0 off the κ-bundle)."""
        k = self.space.kappa
        if isinstance(k, str):
            return self.param(k)
        return self.H.ring(sp.Rational(k.numerator, k.denominator)) if k else 0

    @property
    def poisson(self) -> LiePoisson:
        return LiePoisson(self.H.ring, space=self.space)

    @property
    def phase(self) -> tuple[PolyElement, ...]:
        return self.space.gens(self.H.ring)

    def param(self, name: str) -> PolyElement:
        R = self.H.ring
        return R.gens[[str(s) for s in R.symbols].index(name)]

    @property
    def casimirs(self) -> tuple[PolyElement, ...]:
        return self.poisson.casimirs()

    def vector_field(self) -> tuple[PolyElement, ...]:
        """ẋ = {x, H} for every phase variable (Def2), derived from the bracket."""
        return self.poisson.vector_field(self.H)

    def dot(self, F) -> PolyElement:
        """dF/dt along the flow of H."""
        return self.poisson.bracket(F, self.H)

    def expr(self, p) -> sp.Expr:
        return p.as_expr()


def _set_ring(p: PolyElement, R: PolyRing) -> PolyElement:
    if p.ring == R:
        return p
    return p.set_ring(R)  # reorders the generators and converts the coefficients' domain


def _value(v, R: PolyRing, name: str):
    """A parameter: its generator when ``v`` is a name, else the number ``v`` in ``R``."""
    if isinstance(v, str):
        return R.gens[[str(s) for s in R.symbols].index(v)]
    return R(sp.Rational(str(Fraction(str(v)))))


def _names(*vals) -> tuple[str, ...]:
    out: list[str] = []
    for v in vals:
        if isinstance(v, str) and v not in out:
            out.append(v)
    return tuple(out)


def _quadratic(A, M) -> PolyElement:
    return (A[0] * M[0] ** 2 + A[1] * M[1] ** 2 + A[2] * M[2] ** 2) / 2


def _dot(u, v):
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def _rigid(name, a, r, mu=1, lam=(0, 0, 0), kappa=False, params=None):
    """H = ½(A(M + λ), M + λ) − μ(r, γ) on e(3) (or the κ-bundle).

    ``params``: the order of the declared parameters (default: as they occur)."""
    params = (params or _names(*a, *r, mu, *lam)) + (("kappa",) if kappa else ())
    S = space("kappa" if kappa else "e3", parameters=params)
    R = S.ring()
    M, g = R.gens[:3], R.gens[3:6]
    A = [_value(v, R, name) for v in a]
    rr = [_value(v, R, name) for v in r]
    L = [_value(v, R, name) for v in lam]
    m = _value(mu, R, name)
    ML = [M[i] + L[i] for i in range(3)]
    H = _quadratic(A, ML) - m * _dot(rr, g)
    return S, R, H


def general_top(kappa: bool = False) -> Top:
    """H = ½(a1 M1² + a2 M2² + a3 M3²) − μ(r1 γ1 + r2 γ2 + r3 γ3), all symbolic (Def4)."""
    S, _R, H = _rigid("general", ("a1", "a2", "a3"), ("r1", "r2", "r3"), "mu", kappa=kappa)
    return Top("general", S, H, {}, ("A = diag(a1, a2, a3) = I^-1", "r = (r1, r2, r3)"))


def euler() -> Top:
    """Euler's case r = 0: the additional integral is M² (Section 2, first paragraph)."""
    S, R, H = _rigid("euler", ("a1", "a2", "a3"), (0, 0, 0))
    M = R.gens[:3]
    return Top("euler", S, H, {"M^2": _dot(M, M)}, ("r = 0",))


def lagrange() -> Top:
    """Lagrange's case a1 = a2, r = (0, 0, r3): the additional integral is M3."""
    S, R, H = _rigid(
        "lagrange", ("a1", "a1", "a3"), (0, 0, "r3"), "mu", params=("a1", "a3", "mu", "r3")
    )
    return Top("lagrange", S, H, {"M3": R.gens[2]}, ("a1 = a2", "r = (0, 0, r3)"))


def _kovalevskaya_parts(R, X):
    M1, M2, _M3, g1, g2, _g3 = R.gens[:6]
    k1 = (M1**2 - M2**2) / 2 + X * g1
    k2 = M1 * M2 + X * g2
    return k1, k2


def kovalevskaya(x: object = "x", kappa: bool = False) -> Top:
    """Def8: H = ½(M1² + M2² + 2M3²) − xγ1,  F3 = ((M1² − M2²)/2 + xγ1)² + (M1M2 + xγ2)².

    ``x``: the name of a symbolic parameter (default) or a number (``x=1`` is the
    normalization the paper uses from g2p4f1 on).  ``kappa``: the same H and F3 on the
    κ-bundle (F3 is not an integral there for κ ≠ 0; Def3.kappa's claims use it so).
    """
    S, R, H = _rigid("kovalevskaya", (1, 1, 2), (x, 0, 0), kappa=kappa)
    k1, k2 = _kovalevskaya_parts(R, _value(x, R, "x"))
    return Top(
        "kovalevskaya",
        S,
        H,
        {"F3": k1**2 + k2**2},
        ("a = (1, 1, 2)", f"r = ({x}, 0, 0)", "mu = 1"),
        quantities={"k1": k1, "k2": k2},
    )


def goryachev_chaplygin(x: object = "x") -> Top:
    """Section 3: H = ½(M1² + M2² + 4M3²) − xγ1,  F = M3(M1² + M2²) + xM1γ3.

    F is an integral only on the level (M, γ) = 0.
    """
    S, R, H = _rigid("goryachev-chaplygin", (1, 1, 4), (x, 0, 0))
    M1, M2, M3, _g1, _g2, g3 = R.gens[:6]
    X = _value(x, R, "x")
    F = M3 * (M1**2 + M2**2) + X * M1 * g3
    return Top(
        "goryachev-chaplygin",
        S,
        H,
        {"F": F},
        ("a = (1, 1, 4)", f"r = ({x}, 0, 0)", "mu = 1", "(M, γ) = 0"),
        levels={"F": (_dot(R.gens[:3], R.gens[3:6]),)},
    )


def bobylev_steklov(a: object = "a", x: object = 1) -> Top:
    """The Bobylev–Steklov body: A = I⁻¹ = diag(1, a, 2), r = (x, 0, 0), μ = 1.

    The paper prints "the tensor of inertia I = diag(1, a, 2)"; the Kovalevskaya body is
    a = 1 only when the diagonal is read as A = I⁻¹ (H = ½(M1² + aM2² + 2M3²) − xγ1), and
    the solution M2 = 0, M1 = m exists for that reading (claim sec2.2.BS.invariant).
    """
    S, _R, H = _rigid("bobylev-steklov", (1, a, 2), (x, 0, 0))
    return Top(
        "bobylev-steklov", S, H, {}, ("A = I^-1 = diag(1, a, 2)", f"r = ({x}, 0, 0)", "mu = 1")
    )


def gyrostat(
    a: tuple = ("a1", "a2", "a3"),
    r: tuple = ("r1", "r2", "r3"),
    lam: tuple = ("l1", "l2", "l3"),
    mu: object = 1,
) -> Top:
    """A gyrostat with constant gyrostatic moment λ: H = ½(A(M + λ), M + λ) − μ(r, γ).

    At r = 0 (Zhukovsky–Volterra) M² is an integral; it is recorded only then."""
    S, R, H = _rigid("gyrostat", a, r, mu, lam)
    M = R.gens[:3]
    integrals = {"M^2": _dot(M, M)} if all(v == 0 for v in r) else {}
    return Top(
        "gyrostat",
        S,
        H,
        integrals,
        ("H = ½(A(M+λ), M+λ) − μ(r, γ)", "ω = A(M + λ)", f"λ = {tuple(lam)}"),
    )


def kovalevskaya_gyrostat(x: object = "x", lam: object = "l") -> Top:
    """Kovalevskaya's body with λ = (0, 0, l) (Yehia's gyrostat), H = ½(M1² + M2² + 2(M3 + l)²)
    − xγ1, and the integral F = F3 − 2lM3(M1² + M2²) − 4lxM1γ3 − 4l²(M1² + M2²) (found by
    an exact ansatz modulo (M, γ); {F, H} vanishes identically; tests/test_tops.py checks
    it and that a perturbed F fails)."""
    S, R, H = _rigid("kovalevskaya-gyrostat", (1, 1, 2), (x, 0, 0), 1, (0, 0, lam))
    M1, M2, M3, _g1, _g2, g3 = R.gens[:6]
    X, L = _value(x, R, "x"), _value(lam, R, "l")
    k1, k2 = _kovalevskaya_parts(R, X)
    F = k1**2 + k2**2 - 2 * L * M3 * (M1**2 + M2**2) - 4 * L * X * M1 * g3
    F -= 4 * L**2 * (M1**2 + M2**2)
    return Top(
        "kovalevskaya-gyrostat",
        S,
        H,
        {"F": F},
        ("a = (1, 1, 2)", f"r = ({x}, 0, 0)", f"λ = (0, 0, {lam})"),
    )


def kirchhoff(
    a: tuple = ("a1", "a2", "a3"), b: tuple = ("b1", "b2", "b3"), c: tuple = (0, 0, 0)
) -> Top:
    """Kirchhoff's equations, H = ½(AM, M) + (CM, γ) + ½(Bγ, γ), A, B, C diagonal."""
    params = _names(*a, *b, *c)
    S = space("e3", parameters=params)
    R = S.ring()
    M, g = R.gens[:3], R.gens[3:6]
    A, B, C = ([_value(v, R, "") for v in t] for t in (a, b, c))
    H = _quadratic(A, M) + _quadratic(B, g) + sum((C[i] * M[i] * g[i] for i in range(3)), R.zero)
    return Top("kirchhoff", S, H, {}, ("H = ½(AM, M) + (CM, γ) + ½(Bγ, γ)",))


def clebsch(a: tuple = ("a1", "a2", "a3"), eps: object = "eps") -> Top:
    """Clebsch's case of Kirchhoff's equations: B = ε diag(a2a3, a3a1, a1a2), with the
    integral F = ½ M² − ½ ε (Aγ, γ)."""
    params = _names(*a, eps)
    S = space("e3", parameters=params)
    R = S.ring()
    M, g = R.gens[:3], R.gens[3:6]
    A = [_value(v, R, "") for v in a]
    e = _value(eps, R, "eps")
    B = [e * A[1] * A[2], e * A[2] * A[0], e * A[0] * A[1]]
    H = _quadratic(A, M) + _quadratic(B, g)
    F = _dot(M, M) / 2 - e * _quadratic(A, g)
    return Top("clebsch", S, H, {"F": F}, ("b_i = ε a_j a_k",))


def two_field_top(
    a: tuple = ("a1", "a2", "a3"), r: tuple = ("r1", "r2", "r3"), s: tuple = ("s1", "s2", "s3")
) -> Top:
    """A top in two fields on e(3) ⊕ R³: H = ½(AM, M) − (r, α) − (s, β)."""
    S = space("e3xr3", parameters=_names(*a, *r, *s))
    R = S.ring()
    M, al, be = R.gens[:3], R.gens[3:6], R.gens[6:9]
    A, rr, ss = ([_value(v, R, "") for v in t] for t in (a, r, s))
    H = _quadratic(A, M) - _dot(rr, al) - _dot(ss, be)
    return Top("two-field", S, H, {}, ("H = ½(AM, M) − (r, α) − (s, β)",))


def kovalevskaya_two_fields(x: object = "x", y: object = "y") -> Top:
    """Kovalevskaya's body in two fields (Bogoyavlensky; Reyman–Semenov-Tian-Shansky):
    H = ½(M1² + M2² + 2M3²) − xα1 − yβ2, K = ((M1² − M2²)/2 + xα1 − yβ2)² + (M1M2 + xα2 + yβ1)²."""
    top = two_field_top((1, 1, 2), (x, 0, 0), (0, y, 0))
    R = top.H.ring
    M1, M2, _M3, a1, a2, _a3, b1, b2, _b3 = R.gens[:9]
    X, Y = _value(x, R, "x"), _value(y, R, "y")
    K = ((M1**2 - M2**2) / 2 + X * a1 - Y * b2) ** 2 + (M1 * M2 + X * a2 + Y * b1) ** 2
    return Top(
        "kovalevskaya-two-fields",
        top.space,
        top.H,
        {"K": K},
        ("a = (1, 1, 2)", f"r = ({x}, 0, 0)", f"s = (0, {y}, 0)"),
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
