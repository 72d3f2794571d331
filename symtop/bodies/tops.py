"""The bodies: one place that builds every top the paper treats.

Each constructor returns a :class:`Top` whose Hamiltonian and integrals are
elements of one sparse polynomial ring (phase variables first, then the
parameters).  Everything else in symtop (claims, separation, Appelrot classes,
bifurcation diagrams, benchmarks) takes its tops from here.

Conventions (stated once, here):
* the phase variables are ``M1, M2, M3`` (angular momentum in body axes) and
  ``g1, g2, g3`` (the vertical unit vector γ);
* H = ½(A M, M) − μ(r, γ) (Def4), A = I⁻¹ = diag(a1, a2, a3);
* Kovalevskaya: a = (1, 1, 2), r = (x, 0, 0), μ = 1 (Def8);
* Goryachev–Chaplygin: a = (1, 1, 4), r = (x, 0, 0), μ = 1 (Section 3); the
  paper prints "−xγ" in H and means −xγ₁;
* Bobylev–Steklov: a = (1, a, 2) (the paper's "I = diag(1, a, 2)" read as A).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp
from sympy.polys.rings import PolyElement, PolyRing

from symtop.algebra.rings import PHASE, phase_ring, to_poly
from symtop.bodies.brackets import LiePoisson


@dataclass(frozen=True)
class Top:
    name: str
    ring: PolyRing
    H: PolyElement
    integrals: dict[str, PolyElement] = field(default_factory=dict)
    parameters: tuple[str, ...] = ()
    kappa: object = 0
    conventions: tuple[str, ...] = ()

    @property
    def poisson(self) -> LiePoisson:
        return LiePoisson(self.ring, self.kappa)

    @property
    def phase(self) -> tuple[PolyElement, ...]:
        return tuple(self.ring.gens[:6])

    def param(self, name: str) -> PolyElement:
        return self.ring.gens[list(map(str, self.ring.symbols)).index(name)]

    @property
    def casimirs(self) -> tuple[PolyElement, PolyElement]:
        return self.poisson.casimirs()

    def vector_field(self) -> tuple[PolyElement, ...]:
        return self.poisson.vector_field(self.H)

    def dot(self, F) -> PolyElement:
        """dF/dt along the flow of H."""
        return self.poisson.bracket(F, self.H)

    def expr(self, p) -> sp.Expr:
        return p.as_expr()


def _gens(R):
    return R.gens


def general_top(kappa: bool = False) -> Top:
    """H = ½(a1 M1² + a2 M2² + a3 M3²) − μ(r1 γ1 + r2 γ2 + r3 γ3), all symbolic (Def4)."""
    params = ("a1", "a2", "a3", "r1", "r2", "r3", "mu") + (("kappa",) if kappa else ())
    R = phase_ring(*params)
    M1, M2, M3, g1, g2, g3, a1, a2, a3, r1, r2, r3, mu = R.gens[:13]
    H = (a1 * M1**2 + a2 * M2**2 + a3 * M3**2) / 2 - mu * (r1 * g1 + r2 * g2 + r3 * g3)
    return Top(
        "general",
        R,
        H,
        {},
        params,
        R.gens[13] if kappa else 0,
        ("A = diag(a1, a2, a3) = I^-1", "r = (r1, r2, r3)"),
    )


def euler() -> Top:
    """Euler's case r = 0: the additional integral is M² (Section 2, first paragraph)."""
    R = phase_ring("a1", "a2", "a3")
    M1, M2, M3, g1, g2, g3, a1, a2, a3 = R.gens
    H = (a1 * M1**2 + a2 * M2**2 + a3 * M3**2) / 2
    return Top("euler", R, H, {"M^2": M1**2 + M2**2 + M3**2}, ("a1", "a2", "a3"), 0, ("r = 0",))


def lagrange() -> Top:
    """Lagrange's case a1 = a2, r = (0, 0, r3): the additional integral is M3."""
    R = phase_ring("a1", "a3", "mu", "r3")
    M1, M2, M3, g1, g2, g3, a1, a3, mu, r3 = R.gens
    H = (a1 * (M1**2 + M2**2) + a3 * M3**2) / 2 - mu * r3 * g3
    return Top(
        "lagrange", R, H, {"M3": M3}, ("a1", "a3", "mu", "r3"), 0, ("a1 = a2", "r = (0, 0, r3)")
    )


def kovalevskaya(x: object = "x", kappa: bool = False) -> Top:
    """Def8: H = ½(M1² + M2² + 2M3²) − xγ1,  F3 = ((M1² − M2²)/2 + xγ1)² + (M1M2 + xγ2)².

    ``x``: the name of a symbolic parameter (default) or a number (``x=1`` is the
    normalization the paper uses from g2p4f1 on).
    """
    params = ((x,) if isinstance(x, str) else ()) + (("kappa",) if kappa else ())
    R = phase_ring(*params)
    M1, M2, M3, g1, g2, g3 = R.gens[:6]
    X = R.gens[6] if isinstance(x, str) else R(sp.Rational(x))
    H = (M1**2 + M2**2 + 2 * M3**2) / 2 - X * g1
    F3 = ((M1**2 - M2**2) / 2 + X * g1) ** 2 + (M1 * M2 + X * g2) ** 2
    k = R.gens[len(params) - 1] if kappa else 0
    return Top(
        "kovalevskaya", R, H, {"F3": F3}, params, k, ("a = (1, 1, 2)", f"r = ({x}, 0, 0)", "mu = 1")
    )


def goryachev_chaplygin(x: object = "x") -> Top:
    """Section 3: H = ½(M1² + M2² + 4M3²) − xγ1,  F = M3(M1² + M2²) + xM1γ3.

    F is an integral only on the level (M, γ) = 0.
    """
    params = (x,) if isinstance(x, str) else ()
    R = phase_ring(*params)
    M1, M2, M3, g1, g2, g3 = R.gens[:6]
    X = R.gens[6] if isinstance(x, str) else R(sp.Rational(x))
    H = (M1**2 + M2**2 + 4 * M3**2) / 2 - X * g1
    F = M3 * (M1**2 + M2**2) + X * M1 * g3
    return Top(
        "goryachev-chaplygin",
        R,
        H,
        {"F": F},
        params,
        0,
        ("a = (1, 1, 4)", f"r = ({x}, 0, 0)", "mu = 1", "(M, γ) = 0"),
    )


def bobylev_steklov(a: object = "a", x: object = 1) -> Top:
    """The Bobylev–Steklov body: A = I⁻¹ = diag(1, a, 2), r = (x, 0, 0), μ = 1.

    The paper prints "the tensor of inertia I = diag(1, a, 2)"; the Kovalevskaya body is
    a = 1 only when the diagonal is read as A = I⁻¹ (H = ½(M1² + aM2² + 2M3²) − xγ1), and
    the solution M2 = 0, M1 = m exists for that reading (claim sec2.2.BS.invariant).
    """
    params = ((a,) if isinstance(a, str) else ()) + ((x,) if isinstance(x, str) else ())
    R = phase_ring(*params)
    M1, M2, M3, g1, g2, g3 = R.gens[:6]
    A = R.gens[6] if isinstance(a, str) else R(sp.Rational(a))
    X = R.gens[len(params) - 1 + 6] if isinstance(x, str) else R(sp.Rational(x))
    H = (M1**2 + A * M2**2 + 2 * M3**2) / 2 - X * g1
    return Top(
        "bobylev-steklov",
        R,
        H,
        {},
        params,
        0,
        ("A = I^-1 = diag(1, a, 2)", f"r = ({x}, 0, 0)", "mu = 1"),
    )


TOPS = {
    "general": general_top,
    "euler": euler,
    "lagrange": lagrange,
    "kovalevskaya": kovalevskaya,
    "goryachev-chaplygin": goryachev_chaplygin,
    "bobylev-steklov": bobylev_steklov,
}


def state_names() -> tuple[str, ...]:
    return PHASE


def as_poly(top: Top, expr) -> PolyElement:
    return to_poly(expr, top.ring)
