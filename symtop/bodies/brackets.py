"""Lie–Poisson brackets on e(3) and its so(4)/so(3,1) deformation (Def3).

    {M_i, M_j} = -ε_ijk M_k,   {M_i, γ_j} = -ε_ijk γ_k,   {γ_i, γ_j} = -κ ε_ijk M_k.

κ = 0 is the paper's e(3); κ > 0 gives so(4), κ < 0 gives so(3,1) (the bundle the
paper mentions).  The bracket of two functions is assembled from the twelve
nonzero structure entries and partial derivatives,

    {f, g} = Σ_ab {x_a, x_b} ∂_a f ∂_b g,

on elements of a sparse sympy ``PolyRing`` (or ``FracField`` for rational
functions) whose first six generators are ``M1, M2, M3, g1, g2, g3``.  The same
code runs on python-flint ``fmpq_mpoly`` elements (used by the benchmarks).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

from symtop.algebra.rings import PHASE

# ε_ijk for (i, j) with i != j: the k and the sign
_EPS = {
    (0, 1): (2, 1),
    (1, 2): (0, 1),
    (2, 0): (1, 1),
    (1, 0): (2, -1),
    (2, 1): (0, -1),
    (0, 2): (1, -1),
}


def _diff(p, i, gens):
    d = getattr(p, "diff", None)
    if d is not None:
        return d(gens[i])
    return p.derivative(i)  # python-flint


def _is_zero(p) -> bool:
    return p == 0


@dataclass(frozen=True)
class LiePoisson:
    """The bracket on ``ring`` (PolyRing, FracField or a flint context's generators).

    ``kappa``: an element of the ring (a number or the generator ``kappa``).
    """

    ring: object
    kappa: object = 0

    @cached_property
    def gens(self) -> tuple:
        g = getattr(self.ring, "gens", None)
        gens = tuple(g() if callable(g) else g)
        names = [str(s) for s in gens[:6]]
        if names != list(PHASE):
            raise ValueError(f"the first six generators must be {PHASE}, got {names}")
        return gens

    @cached_property
    def structure(self) -> tuple[tuple[int, int, object], ...]:
        """The nonzero entries (a, b, {x_a, x_b}) of the Poisson tensor."""
        x = self.gens
        out = []
        for (i, j), (k, s) in _EPS.items():
            out.append((i, j, -s * x[k]))  # {M_i, M_j}
            out.append((i, 3 + j, -s * x[3 + k]))  # {M_i, γ_j}
            out.append((3 + j, i, s * x[3 + k]))  # {γ_j, M_i} = -{M_i, γ_j}
            if not _is_zero(self.kappa):
                out.append((3 + i, 3 + j, -s * self.kappa * x[k]))  # {γ_i, γ_j}
        return tuple(out)

    def gradient(self, f) -> list:
        return [_diff(f, a, self.gens) for a in range(6)]

    def bracket(self, f, g):
        df, dg = self.gradient(f), self.gradient(g)
        r = 0 * f
        for a, b, c in self.structure:
            if not _is_zero(df[a]) and not _is_zero(dg[b]):
                r += c * df[a] * dg[b]
        return r

    def vector_field(self, H) -> tuple:
        """The Hamiltonian vector field: ẋ_a = {x_a, H} (Def2)."""
        dH = self.gradient(H)
        out = [0 * H for _ in range(6)]
        for a, b, c in self.structure:
            if not _is_zero(dH[b]):
                out[a] += c * dH[b]
        return tuple(out)

    def derivative(self, F, H):
        """dF/dt along the flow of H: {F, H}."""
        return self.bracket(F, H)

    def derivative_along(self, F, field: tuple):
        """dF/dt = Σ ∂_a F · field_a for a given vector field (not necessarily Hamiltonian)."""
        dF = self.gradient(F)
        r = 0 * F
        for a in range(6):
            if not _is_zero(dF[a]) and not _is_zero(field[a]):
                r += dF[a] * field[a]
        return r

    def casimirs(self) -> tuple:
        """The two Casimirs: (M, γ) and γ² + κ M² (Def5 at κ = 0)."""
        M1, M2, M3, g1, g2, g3 = self.gens[:6]
        return (
            M1 * g1 + M2 * g2 + M3 * g3,
            g1**2 + g2**2 + g3**2 + self.kappa * (M1**2 + M2**2 + M3**2),
        )

    def jacobiator(self, f, g, h):
        b = self.bracket
        return b(f, b(g, h)) + b(g, b(h, f)) + b(h, b(f, g))


def tensor_jacobiator(Pi: dict, gens: tuple) -> dict:
    """For a bivector given by its entries ``Pi[(a, b)] = {x_a, x_b}`` (a < b, the rest by
    antisymmetry) return the nonzero components of the Jacobiator

        J_abc = Σ_d (Π_ad ∂_d Π_bc + Π_bd ∂_d Π_ca + Π_cd ∂_d Π_ab),   a < b < c.

    The bracket is Poisson exactly when the result is empty.
    """
    n = len(gens)
    zero = 0 * gens[0]

    def P(a, b):
        if a == b:
            return zero
        return Pi.get((a, b), zero) if a < b else -Pi.get((b, a), zero)

    out = {}
    for a in range(n):
        for b in range(a + 1, n):
            for c in range(b + 1, n):
                J = zero
                for d in range(n):
                    J += (
                        P(a, d) * _diff(P(b, c), d, gens)
                        + P(b, d) * _diff(P(c, a), d, gens)
                        + P(c, d) * _diff(P(a, b), d, gens)
                    )
                if J != 0:
                    out[(a, b, c)] = J
    return out
