"""The pencil blocks B_w(a) = B0 + a·B1 of the integral search and their special values.

The rank of a block at a rational point, its kernel, the drop polynomials gcd(D_1, D_2) with
D = det(U·B_w(a)·V) (Cauchy–Binet), their :class:`DropCertificate`, and the rank over a number
field Q[a]/(p(a)) at an irrational root (see :mod:`symtop.theory.search`).
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction

import flint
import sympy as sp
from sympy.polys.domains import QQ

from symtop.theory.search_families import (
    Family,
    _Reducer,
    bracket,
    family_from,
    level_from_text,
    monomials,
)

__all__ = [
    "Block",
    "DropCertificate",
    "build_block",
    "drop_polynomials",
    "nullspace",
    "pencil_det",
    "projections",
    "rank",
    "rank_over_number_field",
]

# --------------------------------------------------------------------------------------------
# the pencil blocks


@dataclass
class Block:
    """The pencil B0 + a·B1 restricted to the columns ``cols`` (monomials of the weights)."""

    weights: tuple[int, ...]
    cols: list[tuple[int, ...]]
    rows: list[tuple[int, ...]]
    B0: dict[tuple[int, int], Fraction]
    B1: dict[tuple[int, int], Fraction]

    @property
    def shape(self) -> tuple[int, int]:
        return len(self.rows), len(self.cols)

    def at(self, a0) -> flint.fmpq_mat:
        m, n = self.shape
        A = flint.fmpq_mat(m, n)
        a0 = Fraction(a0)
        for (i, j), v in self.B0.items():
            A[i, j] = A[i, j] + flint.fmpq(v.numerator, v.denominator)
        q = flint.fmpq(a0.numerator, a0.denominator)
        for (i, j), v in self.B1.items():
            A[i, j] = A[i, j] + q * flint.fmpq(v.numerator, v.denominator)
        return A

    def pencil_mats(self) -> tuple[flint.fmpq_mat, flint.fmpq_mat]:
        m, n = self.shape
        P, Q = flint.fmpq_mat(m, n), flint.fmpq_mat(m, n)
        for (i, j), v in self.B0.items():
            P[i, j] = flint.fmpq(v.numerator, v.denominator)
        for (i, j), v in self.B1.items():
            Q[i, j] = flint.fmpq(v.numerator, v.denominator)
        return P, Q


def _frac(c) -> Fraction:
    return Fraction(int(c.numerator), int(c.denominator))


def build_block(fam: Family, red: _Reducer, ws: Sequence[int]) -> Block:
    """Columns: standard monomials of the weights ``ws``; entries: NF({m, H0}), NF({m, H1})."""
    R = fam.ring
    H0, H1 = fam.pencil
    cols = [m for w in ws for m in monomials(fam.weights, w) if red.standard(m)]
    rows: dict[tuple[int, ...], int] = {}
    B0: dict = {}
    B1: dict = {}
    for j, mon in enumerate(cols):
        m = R({mon: 1})
        for B, Hk in ((B0, H0), (B1, H1)):
            if not Hk:
                continue
            b = red.nf(bracket(fam.structure, m, Hk, fam.nvars))
            for mm, c in b.terms():
                i = rows.setdefault(mm, len(rows))
                B[(i, j)] = _frac(c)
    return Block(tuple(ws), cols, list(rows), B0, B1)


# --------------------------------------------------------------------------------------------
# exact linear algebra (python-flint)


def _pstr(p: flint.fmpq_poly, var: str) -> str:
    """A polynomial in ``var``, factored over Q (e.g. ``(a - 1)**3*(a - 2)``)."""
    if p.degree() <= 0:
        return str(p) if p.degree() == 0 else "0"
    t = sp.Symbol(var)
    e = sp.Add(*[sp.Rational(int(c.p), int(c.q)) * t**k for k, c in enumerate(p.coeffs())])
    return str(sp.factor(e))


def _fq(v) -> flint.fmpq:
    v = Fraction(v)
    return flint.fmpq(v.numerator, v.denominator)


def rank(A: flint.fmpq_mat) -> int:
    if A.nrows() == 0 or A.ncols() == 0:
        return 0
    return A.rank()


def nullspace(A: flint.fmpq_mat) -> list[list[Fraction]]:
    """A basis of {v : A v = 0} over Q, from the reduced row echelon form."""
    n = A.ncols()
    if A.nrows() == 0:
        return [[Fraction(int(i == j)) for i in range(n)] for j in range(n)]
    E, r = A.rref()
    pivots = []
    for i in range(r):
        for j in range(n):
            if E[i, j] != 0:
                pivots.append(j)
                break
    free = [j for j in range(n) if j not in set(pivots)]
    out = []
    for f in free:
        v = [Fraction(0)] * n
        v[f] = Fraction(1)
        for i, p in enumerate(pivots):
            e = E[i, f]
            v[p] = -Fraction(int(e.p), int(e.q))
        out.append(v)
    return out


def _rows_mat(rows: list[list[Fraction]], n: int) -> flint.fmpq_mat:
    A = flint.fmpq_mat(len(rows), n)
    for i, r in enumerate(rows):
        for j, v in enumerate(r):
            if v:
                A[i, j] = _fq(v)
    return A


def _interpolate(values: list) -> flint.fmpq_poly:
    """The polynomial of degree < len(values) taking ``values[k]`` at k = 0, 1, … (Newton)."""
    n = len(values)
    coef = [flint.fmpq(v) for v in values]
    for j in range(1, n):
        for i in range(n - 1, j - 1, -1):
            coef[i] = (coef[i] - coef[i - 1]) / j
    p = flint.fmpq_poly([coef[n - 1]])
    for i in range(n - 2, -1, -1):
        p = p * flint.fmpq_poly([-i, 1]) + coef[i]
    return p


def pencil_det(P: flint.fmpz_mat, Q: flint.fmpz_mat) -> flint.fmpq_poly:
    """det(P + a·Q) as a polynomial in a, for square integer P, Q (exact): the determinant is
    of degree ≤ rank Q in a, so its values at a = 0, …, rank Q (``fmpz_mat.det``,
    fraction-free and multi-modular in FLINT) fix it; Newton interpolation over Q.
    (Measured 10× faster than the characteristic polynomial of (P + sQ)⁻¹Q at r = 116.)"""
    r = P.nrows()
    if r == 0:
        return flint.fmpq_poly([1])
    # the degree in a is at most rank Q (each term of degree k carries a k × k minor of Q),
    # so rank Q + 1 values suffice
    deg = Q.rank()
    return _interpolate([(P + Q * k).det() for k in range(deg + 1)])


def _int_pencil(block: Block) -> tuple[flint.fmpz_mat, flint.fmpz_mat, int]:
    """(L·B0, L·B1, L) with L the common denominator of the entries."""
    from math import lcm

    L = 1
    for v in list(block.B0.values()) + list(block.B1.values()):
        L = lcm(L, v.denominator)
    m, n = block.shape
    P, Q = flint.fmpz_mat(m, n), flint.fmpz_mat(m, n)
    for (i, j), v in block.B0.items():
        P[i, j] = int(v * L)
    for (i, j), v in block.B1.items():
        Q[i, j] = int(v * L)
    return P, Q, L


def projections(seed: int, r: int, m: int, n: int, tries: int = 2):
    """The seeded random integer matrices (U_t, V_t), t < tries (entries in [−9, 9])."""
    rng = random.Random(seed)
    vals = range(-9, 10)
    out = []
    for _ in range(tries):
        U = [rng.choices(vals, k=m) for _i in range(r)]
        V = [rng.choices(vals, k=r) for _i in range(n)]
        out.append((U, V))
    return out


def drop_polynomials(block: Block, r: int, seed: int, tries: int = 2):
    """D_t(a) = det(U_t·B(a)·V_t) for ``tries`` seeded random integer projections and their
    monic gcd: every a where rank B(a) < r is a root of each D_t (Cauchy–Binet)."""
    P, Q, L = _int_pencil(block)
    m, n = block.shape
    g = None
    Ds = []
    for U, V in projections(seed, r, m, n, tries):
        Uf, Vf = flint.fmpz_mat(U), flint.fmpz_mat(V)
        D = pencil_det(Uf * P * Vf, Uf * Q * Vf) / flint.fmpq(L) ** r
        Ds.append(D)
        g = D if g is None else g.gcd(D)
    if g is None or g == 0:
        return flint.fmpq_poly([]), Ds
    return g / g.leading_coefficient(), Ds


@dataclass(frozen=True)
class DropCertificate:
    """Every a at which the weight-``weights`` block has rank < ``rank`` is a root of
    ``gcd``: D_t(a) = det(U_t·B(a)·V_t) (U_t, V_t from ``projections(seed, …)``) are stored as
    coefficient lists (constant term first); ``recheck`` rebuilds B(a) through SymPy's ring,
    recomputes each D_t at deg + 1 integer points with ``DomainMatrix.det`` (a polynomial of
    degree ≤ rank is fixed by rank + 1 values) and the gcd with SymPy."""

    family: str  # describe(family)
    level: str | None
    weights: tuple[int, ...]
    rank: int
    seed: int
    dets: tuple[tuple[str, ...], ...]
    gcd: tuple[str, ...]

    def to_dict(self) -> dict:
        return {
            "kind": "drop",
            "family": self.family,
            "level": self.level,
            "weights": list(self.weights),
            "rank": self.rank,
            "seed": self.seed,
            "dets": [list(d) for d in self.dets],
            "gcd": list(self.gcd),
        }

    def recheck(self) -> bool:
        from sympy.polys.matrices import DomainMatrix

        fam = family_from(self.family)
        R = fam.ring
        lev = level_from_text(self.level, fam).poly(R) if self.level else None
        red = _Reducer(lev)
        H0, H1 = fam.pencil
        cols = [m for w in self.weights for m in monomials(fam.weights, w) if red.standard(m)]
        rows: dict = {}
        e0: dict = {}
        e1: dict = {}
        for j, mon in enumerate(cols):
            for E, Hk in ((e0, H0), (e1, H1)):
                if Hk:
                    b = red.nf(bracket(fam.structure, R({mon: 1}), Hk, fam.nvars))
                    for mm, c in b.terms():
                        E[(rows.setdefault(mm, len(rows)), j)] = c
        m, n = len(rows), len(cols)
        a = sp.Symbol("a")
        ok = True
        polys = []
        for (U, V), D in zip(projections(self.seed, self.rank, m, n, len(self.dets)), self.dets):
            Dp = sp.Poly([sp.Rational(c) for c in reversed(D)], a) if D else sp.Poly(0, a)
            polys.append(Dp)
            Ud = DomainMatrix([[QQ(v) for v in row] for row in U], (self.rank, m), QQ)
            Vd = DomainMatrix([[QQ(v) for v in row] for row in V], (n, self.rank), QQ)
            for k in range(self.rank + 1):
                B = [[QQ(0)] * n for _ in range(m)]
                for (i, j), c in e0.items():
                    B[i][j] += c
                for (i, j), c in e1.items():
                    B[i][j] += c * k
                val = (Ud * DomainMatrix(B, (m, n), QQ) * Vd).det()
                ok = ok and QQ.to_sympy(val) == Dp.eval(k)
        g = polys[0]
        for p in polys[1:]:
            g = sp.gcd(g, p)
        g = sp.Poly(g, a).monic() if not g.is_zero else g
        stored = sp.Poly([sp.Rational(c) for c in reversed(self.gcd)], a)
        return bool(ok and sp.expand(g.as_expr() - stored.as_expr()) == 0)


def rank_over_number_field(block: Block, p: flint.fmpq_poly) -> int:
    """rank of B0 + θ·B1 over K = Q[θ]/(p(θ)) (p irreducible), by Gaussian elimination with
    elements reduced modulo p and inverted by the extended Euclidean algorithm."""
    m, n = block.shape
    rows = [[flint.fmpq_poly([]) for _ in range(n)] for _ in range(m)]
    for (i, j), v in block.B0.items():
        rows[i][j] += _fq(v)
    th = flint.fmpq_poly([0, 1])
    for (i, j), v in block.B1.items():
        rows[i][j] += _fq(v) * th
    rows = [[e % p for e in row] for row in rows]
    rk = 0
    col = 0
    while rk < m and col < n:
        piv = next((i for i in range(rk, m) if rows[i][col] != 0), None)
        if piv is None:
            col += 1
            continue
        rows[rk], rows[piv] = rows[piv], rows[rk]
        g, inv, _ = rows[rk][col].xgcd(p)
        inv = inv / g  # g is a nonzero constant as p is irreducible
        prow = [(e * inv) % p for e in rows[rk]]
        rows[rk] = prow
        for i in range(m):
            if i != rk and rows[i][col] != 0:
                f = rows[i][col]
                rows[i] = [(a_ - f * b_) % p for a_, b_ in zip(rows[i], prow)]
        rk += 1
        col += 1
    return rk
