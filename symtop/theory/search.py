"""Polynomial first integrals of a parametric family of tops, found by exact linear algebra.

The problem (issue 14).  A family of Hamiltonians ``H = H0 + a·H1`` on a Lie–Poisson space
(e(3), the κ-bundle of Def3, or a top in two fields e(3)×R³), linear in one *pencil
parameter* ``a`` (e.g. A = diag(1, 1, a)).  An unknown polynomial

    F = Σ_j c_j m_j       (m_j the monomials of weighted degree ≤ d)

is an integral exactly when the linear system ``{F, H} = 0`` holds — on all of the space, or
modulo a Casimir level such as (M, γ) = 0, where the bracket is taken in normal form modulo
the level polynomial (a principal ideal: its Gröbner basis is the polynomial itself, so the
standard monomials — those not divisible by its lex leading monomial — are a basis of the
quotient ring, and F ranges over them).  The coefficient matrix is a *pencil*
``B(a) = B0 + a·B1``.

Grading.  M has weight 1, γ weight 2 (α, β weight 2), a central parameter its stated weight
(κ: 2, a gyrostatic moment λ: 1).  For H = ½(AM, M) − (r, γ) every term has weight 2 and the
bracket lowers the weight by one, so {·, H} maps the weight-w part to weight w + 1: the
system splits into one block per weight and F may be taken weighted homogeneous.  (A family
whose H is not homogeneous is solved as one block of all weights ≤ d.)  The centre of mass
is normalised to unit length by γ → xγ, a Poisson map of e(3) (on the κ-bundle it rescales
κ → κx²); every certificate is issued for symbolic x by undoing it.

Known integrals.  H, the Casimirs, the central parameters and — at a special value — the
new integrals of lower weight generate a subalgebra; its weight-w part (products, in normal
form on a level) spans a subspace K_w of the kernel.  An integral is *new* when it is not in
K_w; the number of new ones is ``dim ker B_w(a) − dim K_w(a)``.

The special values (exact).  Let r_w be the rank of B_w at a generic a (computed at one
rational point a*, and proven generic because n − r_w = dim K_w there, or, when there is a
new integral for every a, because the kernel over Q(a) is computed).  The rank drops below
r_w exactly where every r_w × r_w minor vanishes.  For random integer matrices U (r_w × m),
V (n × r_w), ``D(a) = det(U·B_w(a)·V)`` is (Cauchy–Binet) a combination of r_w-minors, so
every drop value is a root of gcd(D_1, D_2); the gcd is computed exactly
(``det(P + aQ)`` from the characteristic polynomial of (P + sQ)⁻¹Q, python-flint) and
factored over Q.  Each root is then decided exactly: the rank at a rational root over Q, at
an irrational one over the number field Q[a]/(p(a)).  So the set of special values is
exact, not sampled; the random projections only make it small.

"No further integral up to weight d" is certified by ranks: :class:`RankCertificate` stores a
reproducible description (family, level, weight, a) and the rank, and re-checks it by
rebuilding the matrix through an independent route (SymPy's ring and ``DomainMatrix`` over
GF(p), a rank lower bound, with the upper bound from the known integrals).
"""

from __future__ import annotations

import random
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from functools import cache, cached_property

import flint
import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.rings import PolyElement, PolyRing

from symtop.algebra.certificates import Certificate, membership
from symtop.algebra.rings import poly_str

__all__ = [
    "FAMILIES",
    "DropCertificate",
    "Family",
    "Level",
    "RankCertificate",
    "SearchResult",
    "Space",
    "SpecialValue",
    "family",
    "integral_certificate",
    "level_from_text",
    "search",
]

# ε_ijk for i ≠ j: (k, sign)
_EPS = {
    (0, 1): (2, 1),
    (1, 2): (0, 1),
    (2, 0): (1, 1),
    (1, 0): (2, -1),
    (2, 1): (0, -1),
    (0, 2): (1, -1),
}


# --------------------------------------------------------------------------------------------
# phase spaces


@dataclass(frozen=True)
class Space:
    """A Lie–Poisson space: variables (M first), their weights, and the linear Poisson tensor.

    ``fields``: the names of the vector fields' components (γ; or α, β for two fields);
    ``kappa``: the name of the central parameter deforming {γ_i, γ_j} = −κ ε_ijk M_k, or None.
    """

    name: str
    fields: tuple[tuple[str, str, str], ...]
    kappa: str | None = None

    @property
    def variables(self) -> tuple[str, ...]:
        out = ("M1", "M2", "M3")
        for f in self.fields:
            out += f
        return out

    def structure(self, R: PolyRing) -> tuple[tuple[int, int, PolyElement], ...]:
        """The nonzero entries (a, b, {x_a, x_b}) of the Poisson tensor (Def3), in ring R."""
        x = R.gens
        out = []
        k = R.gens[list(map(str, R.symbols)).index(self.kappa)] if self.kappa else None
        for (i, j), (kk, s) in _EPS.items():
            out.append((i, j, -s * x[kk]))
            for f in range(len(self.fields)):
                o = 3 + 3 * f
                out.append((i, o + j, -s * x[o + kk]))
                out.append((o + j, i, s * x[o + kk]))
            if k is not None:
                out.append((3 + i, 3 + j, -s * k * x[kk]))
        return tuple(out)

    def casimirs(self, R: PolyRing) -> tuple[tuple[str, PolyElement, int], ...]:
        """(name, polynomial, weight) of the Casimirs: (M, γ), γ² (+ κM²); α², β², (α, β)."""
        x = R.gens
        M = x[:3]
        if len(self.fields) == 1:
            g = x[3:6]
            C1 = sum((M[i] * g[i] for i in range(3)), R.zero)
            C2 = sum((g[i] ** 2 for i in range(3)), R.zero)
            if self.kappa:
                k = R.gens[list(map(str, R.symbols)).index(self.kappa)]
                C2 += k * sum((M[i] ** 2 for i in range(3)), R.zero)
            return (("(M,g)", C1, 3), ("g^2" + ("+kappa*M^2" if self.kappa else ""), C2, 4))
        al, be = x[3:6], x[6:9]
        return (
            ("al^2", sum((al[i] ** 2 for i in range(3)), R.zero), 4),
            ("be^2", sum((be[i] ** 2 for i in range(3)), R.zero), 4),
            ("(al,be)", sum((al[i] * be[i] for i in range(3)), R.zero), 4),
        )


E3 = Space("e3", (("g1", "g2", "g3"),))
KAPPA = Space("kappa", (("g1", "g2", "g3"),), kappa="kappa")
E3XR3 = Space("e3xr3", (("al1", "al2", "al3"), ("be1", "be2", "be3")))


def bracket(struct, f: PolyElement, g: PolyElement, nvars: int) -> PolyElement:
    """{f, g} = Σ_ab {x_a, x_b} ∂_a f ∂_b g."""
    R = f.ring
    df = [f.diff(R.gens[i]) for i in range(nvars)]
    dg = [g.diff(R.gens[i]) for i in range(nvars)]
    r = R.zero
    for a, b, c in struct:
        if df[a] and dg[b]:
            r += c * df[a] * dg[b]
    return r


def bracket_text(struct, f: PolyElement, g: PolyElement, nvars: int) -> str:
    """The unreduced bracket Σ_ab {x_a, x_b}·(∂_a f)·(∂_b g) as a string (certificates)."""
    R = f.ring
    df = [f.diff(R.gens[i]) for i in range(nvars)]
    dg = [g.diff(R.gens[i]) for i in range(nvars)]
    parts = [
        f"({poly_str(c)})*({poly_str(df[a])})*({poly_str(dg[b])})"
        for a, b, c in struct
        if df[a] and dg[b]
    ]
    return " + ".join(parts) or "0"


# --------------------------------------------------------------------------------------------
# families and levels


@dataclass(frozen=True)
class Family:
    """H = H0 + a·H1 on ``space``; ``central``: parameters of the flow as (name, weight).

    ``H`` is a SymPy expression in the space's variables, the central parameters and the
    pencil parameter ``param`` (linear in it).  ``x_scaled``: H's potential is −(r, γ) with
    |r| normalised to 1 by γ → xγ (certificates restore a symbolic x)."""

    name: str
    title: str
    space: Space
    H: sp.Expr
    param: str = "a"
    central: tuple[tuple[str, int], ...] = ()
    x_scaled: bool = True
    conventions: tuple[str, ...] = ()

    @property
    def names(self) -> tuple[str, ...]:
        return self.space.variables + tuple(n for n, _ in self.central)

    @property
    def weights(self) -> tuple[int, ...]:
        return (1, 1, 1) + (2,) * (3 * len(self.space.fields)) + tuple(w for _, w in self.central)

    @cached_property
    def ring(self) -> PolyRing:
        return _ring(self.names)

    @cached_property
    def pencil(self) -> tuple[PolyElement, PolyElement]:
        """(H0, H1) in ``ring``: H = H0 + a·H1."""
        a = sp.Symbol(self.param)
        e = sp.expand(self.H)
        H1 = e.coeff(a, 1)
        H0 = e.coeff(a, 0)
        if sp.expand(e - H0 - a * H1) != 0:
            raise ValueError(f"{self.name}: H must be linear in {self.param}")
        return self.ring.from_expr(H0) if H0 != 0 else self.ring.zero, (
            self.ring.from_expr(H1) if H1 != 0 else self.ring.zero
        )

    def H_at(self, a0) -> PolyElement:
        H0, H1 = self.pencil
        return H0 + QQ(Fraction(a0).numerator, Fraction(a0).denominator) * H1

    @cached_property
    def structure(self):
        return self.space.structure(self.ring)

    @property
    def nvars(self) -> int:
        return len(self.space.variables)

    def homogeneous(self) -> bool:
        ws = set()
        for p in self.pencil:
            for mon in p.monoms():
                ws.add(sum(e * w for e, w in zip(mon, self.weights)))
        return len(ws) <= 1


SPACES = {"e3": None, "kappa": None, "e3xr3": None}  # filled below


def describe(fam: Family) -> str:
    """A reproducible description: ``space|H|central`` (H as a string in declared names)."""
    from symtop.algebra.rings import expr_str

    cen = ",".join(f"{n}:{w}" for n, w in fam.central)
    return f"{fam.space.name}|{expr_str(sp.expand(fam.H))}|{cen}|{fam.param}|{int(fam.x_scaled)}"


def family_from(desc: str, name: str = "custom") -> Family:
    """Rebuild a family from :func:`describe` (H read by the restricted parser)."""
    from symtop.algebra.parse import parse_formula

    space_name, H, cen, param, xs = desc.split("|")
    space = SPACES[space_name]
    central = tuple((n, int(w)) for n, w in (c.split(":") for c in cen.split(",") if c))
    names = list(space.variables) + [n for n, _ in central] + [param]
    return Family(
        name,
        name,
        space,
        parse_formula(H, symbols=names),
        param=param,
        central=central,
        x_scaled=bool(int(xs)),
    )


@cache
def _ring(names: tuple[str, ...]) -> PolyRing:
    return PolyRing(names, QQ, "lex")


@dataclass(frozen=True)
class Level:
    """A level ``poly = 0`` of a Casimir (or any invariant polynomial); None means everywhere."""

    text: str
    expr: sp.Expr

    def poly(self, R: PolyRing) -> PolyElement:
        return R.from_expr(self.expr)


AREA = Level("(M,g)=0", sp.Add(*[sp.Symbol(f"M{i}") * sp.Symbol(f"g{i}") for i in (1, 2, 3)]))


def level_from_text(text: str, fam: Family) -> Level:
    """Read ``--on``: ``(M,g)=0`` (the area level) or ``p = 0`` / ``p`` for a polynomial p in
    the family's declared variables (parsed by the restricted parser, nothing evaluated)."""
    from symtop.algebra.parse import FormulaError, parse_formula

    t = text.replace(" ", "")
    if t in ("(M,g)=0", "(M,gamma)=0", "(M,γ)=0", "(M,g)", "area"):
        if fam.space.fields != E3.fields:
            raise ValueError(f"the level (M, γ) = 0 is not defined on {fam.space.name}")
        return AREA
    lhs, _, rhs = text.partition("=")
    try:
        e = parse_formula(lhs.strip(), symbols=list(fam.names))
        if rhs.strip():
            e = e - parse_formula(rhs.strip(), symbols=list(fam.names))
    except FormulaError as exc:
        raise ValueError(f"level {text!r}: {exc}") from None
    e = sp.expand(e)
    if e == 0 or not e.free_symbols:
        raise ValueError(f"level {text!r} is not a proper level set")
    try:
        sp.Poly(e, *[sp.Symbol(n) for n in fam.names])
    except sp.PolynomialError:
        raise ValueError(f"level {text!r} is not polynomial") from None
    return Level(text.strip(), e)


# --------------------------------------------------------------------------------------------
# monomials, normal forms


def monomials(weights: Sequence[int], w: int) -> list[tuple[int, ...]]:
    """Exponent vectors of weighted degree exactly w (lex-descending)."""
    out: list[tuple[int, ...]] = []

    def rec(i, rest, cur):
        if i == len(weights):
            if rest == 0:
                out.append(tuple(cur))
            return
        for e in range(rest // weights[i], -1, -1):
            cur.append(e)
            rec(i + 1, rest - e * weights[i], cur)
            cur.pop()

    rec(0, w, [])
    return out


class _Reducer:
    """Normal form modulo one polynomial (lex), or the identity when there is no level."""

    def __init__(self, level: PolyElement | None):
        self.level = level
        self.lead = level.LM if level is not None else None

    def standard(self, mon: tuple[int, ...]) -> bool:
        return self.lead is None or any(e < l for e, l in zip(mon, self.lead))

    def nf(self, p: PolyElement) -> PolyElement:
        if self.level is None or not p:
            return p
        return p.rem([self.level])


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


# --------------------------------------------------------------------------------------------
# known integrals


def _vector(p: PolyElement, index: dict) -> list[Fraction] | None:
    v = [Fraction(0)] * len(index)
    for mon, c in p.terms():
        j = index.get(mon)
        if j is None:
            return None
        v[j] = _frac(c)
    return v


def known_products(
    gens: Sequence[tuple[str, PolyElement, int]], ws: Sequence[int], red: _Reducer
) -> list[tuple[str, PolyElement]]:
    """All products of the generators whose weight is in ``ws`` (normal forms)."""
    out = []
    wset = set(ws)
    top = max(ws)

    def rec(i, w, name, p):
        if i == len(gens):
            if w in wset and name:
                out.append((name, p))
            return
        gname, g, gw = gens[i]
        e = 0
        q = p
        while w + e * gw <= top:
            nm = name + (f"*{gname}^{e}" if e > 1 else f"*{gname}" if e == 1 else "")
            rec(i + 1, w + e * gw, nm, q)
            e += 1
            q = red.nf(q * g)

    rec(0, 0, "", gens[0][1].ring.one)
    return [(n.lstrip("*"), p) for n, p in out]


def _span_rank(vecs: list[list[Fraction]], n: int) -> int:
    return rank(_rows_mat(vecs, n)) if vecs else 0


def _complement(kernel: list[list[Fraction]], known: list[list[Fraction]], n: int):
    """Kernel vectors not in span(known), reduced: a basis of ker / K in RREF modulo K."""
    if not kernel:
        return []
    base = _rows_mat(known, n) if known else flint.fmpq_mat(0, n)
    r0 = rank(base) if known else 0
    stack = _rows_mat(known + kernel, n)
    _E, r = stack.rref()
    if r == r0:
        return []
    # reduce the kernel modulo the known span: RREF of known first, then eliminate
    Ek, rk = base.rref() if known else (base, 0)
    kp = []
    krows = []
    for i in range(rk):
        row = [Fraction(int(Ek[i, j].p), int(Ek[i, j].q)) for j in range(n)]
        p = next(j for j in range(n) if row[j])
        kp.append(p)
        krows.append(row)
    reduced = []
    for v in kernel:
        v = list(v)
        for p, row in zip(kp, krows):
            if v[p]:
                f = v[p]
                v = [a_ - f * b_ for a_, b_ in zip(v, row)]
        reduced.append(v)
    R2, r2 = _rows_mat(reduced, n).rref()
    out = []
    for i in range(r2):
        row = [Fraction(int(R2[i, j].p), int(R2[i, j].q)) for j in range(n)]
        out.append(row)
    return out


def _poly_of(vec: list[Fraction], cols: list[tuple[int, ...]], R: PolyRing) -> PolyElement:
    p = R({m: QQ(c.numerator, c.denominator) for m, c in zip(cols, vec) if c})
    # integer coefficients, content 1, positive leading coefficient
    if p:
        den = 1
        for c in p.coeffs():
            den = den * int(c.denominator) // sp.igcd(den, int(c.denominator))
        p = p * den
        from math import gcd

        g = 0
        for c in p.coeffs():
            g = gcd(g, int(c.numerator))
        p = p * QQ(1, g)
        if p.LC < 0:
            p = -p
    return p


# --------------------------------------------------------------------------------------------
# certificates


@dataclass(frozen=True)
class RankCertificate:
    """ "The weight-``ws`` block of ``family`` (on ``level``) at a = ``a`` has rank ``rank``"
    — equivalently, every integral of these weights is one of ``known`` (the products of H,
    the Casimirs, the central parameters and ``extra`` integrals), whose span has dimension
    ``ncols − rank``.  ``recheck`` rebuilds everything from this description by an
    independent route: SymPy's ring bracket assembled entrywise, the rank of the integer
    matrix over GF(p) with SymPy's ``DomainMatrix`` (rank mod p ≤ rank over Q), and the
    known span's rank over Q (kernel ≥ known span gives rank ≤ ncols − dim K)."""

    family: str  # describe(family): space|H|central|param|x_scaled
    level: str | None
    weights: tuple[int, ...]
    a: str  # a rational number, as a string
    ncols: int
    rank: int
    known_dim: int
    extra: tuple[str, ...] = ()  # further known integrals (polynomial strings, x = 1)
    prime: int = 1_000_003

    def statement(self) -> str:
        where = f"on {self.level}" if self.level else "on all of the space"
        return (
            f"H = {self.family.split('|')[1]}, a = {self.a}, {where}, weight(s) {list(self.weights)}: the "
            f"coefficient matrix of {{F, H}} on {self.ncols} monomials has rank {self.rank}, "
            f"so the integrals form a space of dimension {self.ncols - self.rank} = the span "
            f"of the known ones (dimension {self.known_dim}): no further integral."
        )

    def to_dict(self) -> dict:
        return {
            "kind": "rank",
            "family": self.family,
            "level": self.level,
            "weights": list(self.weights),
            "a": self.a,
            "ncols": self.ncols,
            "rank": self.rank,
            "known_dim": self.known_dim,
            "extra": list(self.extra),
            "prime": self.prime,
            "statement": self.statement(),
        }

    def recheck(self) -> bool:
        from sympy.polys.domains import GF
        from sympy.polys.matrices import DomainMatrix

        from symtop.algebra.parse import parse_in_ring

        fam = family_from(self.family)
        R = fam.ring
        lev = level_from_text(self.level, fam).poly(R) if self.level else None
        red = _Reducer(lev)
        a0 = Fraction(self.a)
        H = fam.H_at(a0)
        cols = [m for w in self.weights for m in monomials(fam.weights, w) if red.standard(m)]
        if len(cols) != self.ncols:
            return False
        # rows: integer matrix (each column scaled by its denominators) over GF(p)
        entries: dict = {}
        rows: dict = {}
        for j, mon in enumerate(cols):
            b = red.nf(bracket(fam.structure, R({mon: 1}), H, fam.nvars))
            den = 1
            for c in b.coeffs():
                den = den * int(c.denominator) // sp.igcd(den, int(c.denominator))
            for mm, c in b.terms():
                entries[(rows.setdefault(mm, len(rows)), j)] = int(c * den)
        F = GF(self.prime)
        dm = DomainMatrix(
            [[F(entries.get((i, j), 0)) for j in range(len(cols))] for i in range(len(rows))],
            (len(rows), len(cols)),
            F,
        )
        lower = dm.rank() if rows else 0
        extra = [(f"F{i}", parse_in_ring(s, R)) for i, s in enumerate(self.extra)]
        gens = _known_generators(fam, lev, H, R) + [
            (n, p, _weight(p, fam.weights)) for n, p in extra
        ]
        index = {m: j for j, m in enumerate(cols)}
        vecs = []
        for _n, p in known_products(gens, self.weights, red):
            v = _vector(p, index)
            if v is None:
                return False
            vecs.append(v)
        for _n, p in known_products(gens, self.weights, red):  # each is an integral
            if red.nf(bracket(fam.structure, p, H, fam.nvars)) != 0:
                return False
        kd = _span_rank(vecs, len(cols))
        return lower == self.rank and kd == self.known_dim and self.rank == len(cols) - kd


def _weight(p: PolyElement, weights) -> int:
    ws = {sum(e * w for e, w in zip(m, weights)) for m in p.monoms()}
    return max(ws) if ws else 0


def _known_generators(fam: Family, lev, H, R) -> list[tuple[str, PolyElement, int]]:
    gens = [("H", H, _weight(H, fam.weights))]
    for name, C, w in fam.space.casimirs(R):
        if lev is not None and _Reducer(lev).nf(C) == 0:
            continue  # the level itself
        gens.append((name, C, w))
    for (n, w), g in zip(fam.central, R.gens[fam.nvars :]):
        gens.append((n, g, w))
    return gens


def _unscale(fam: Family, F: PolyElement, H: PolyElement):
    """F(M, xγ, κx²), H(M, xγ) in Q[names…, x]: undo the normalisation |r| = 1."""
    if not fam.x_scaled:
        return F, H
    S = _ring(fam.names + ("x",))
    x = S.gens[-1]
    sub = {}
    for i, nm in enumerate(fam.names):
        g = S.gens[i]
        if i >= 3 and i < fam.nvars:
            g = x * g
        if nm == fam.space.kappa:
            g = x**2 * g
        sub[i] = g

    def conv(p):
        out = S.zero
        for mon, c in p.terms():
            t = S(c)
            for i, e in enumerate(mon):
                if e:
                    t *= sub[i] ** e
            out += t
        return out

    return conv(F), conv(H)


def integral_certificate(fam: Family, F: PolyElement, a0, level: Level | None) -> Certificate:
    """{F, H} = 0 (identity, the unreduced bracket Σ {x_a, x_b}∂_aF ∂_bH as target) or, on a
    level p = 0, {F, H} = q·p (ideal, with the cofactor q), for symbolic x."""
    H = fam.H_at(a0)
    Fx, Hx = _unscale(fam, F, H)
    S = Fx.ring
    struct = fam.space.structure(S)
    names = tuple(str(s) for s in S.symbols)
    what = f"{fam.name} at {fam.param} = {a0}"
    if level is None or bracket(struct, Fx, Hx, fam.nvars) == 0:
        text = bracket_text(struct, Fx, Hx, fam.nvars)
        c = Certificate(
            "identity",
            f"{{F, H}} = Σ {{x_a, x_b}} ∂_aF ∂_bH expands to zero in Q[{', '.join(names)}] "
            f"({what}): F is an integral on all of the space"
            + (f" (so also on {level.text})." if level is not None else "."),
            names,
            target=text,
            extra=(("F", poly_str(Fx)), ("H", poly_str(Hx))),
        )
        if not c.recheck():
            raise ArithmeticError("not an integral; refusing to issue a certificate")
        return c
    lev = level.poly(S)
    b = bracket(struct, Fx, Hx, fam.nvars)
    q, r = b.div([lev])
    if r != 0:
        raise ArithmeticError("not an integral on the level; refusing to issue a certificate")
    return membership(
        b,
        [lev],
        [q[0]],
        f"{{F, H}} = q·({poly_str(lev)}) in Q[{', '.join(names)}] ({what}): F is an "
        f"integral on the level {level.text}.",
    )


# --------------------------------------------------------------------------------------------
# the search


@dataclass
class WeightReport:
    weights: tuple[int, ...]
    ncols: int
    nrows: int
    generic_rank: int
    known_dim: int
    generic_new: int
    drop: str  # the drop polynomial (monic, in a), as a string
    seconds: float


@dataclass
class SpecialValue:
    """A value of a (a root of the drop polynomials) and what happens there."""

    factor: str  # the irreducible factor of the drop polynomial
    value: str | None  # the rational value, or None for an irrational root
    ranks: dict[int, int] = field(default_factory=dict)  # weight → rank at the value
    new: dict[int, list[PolyElement]] = field(default_factory=dict)  # weight → new integrals
    known_dims: dict[int, int] = field(default_factory=dict)
    certificates: list[Certificate] = field(default_factory=list)
    rank_certificates: list[RankCertificate] = field(default_factory=list)

    drops_irrational: bool = False  # an irrational root where some block's rank drops

    @property
    def has_new(self) -> bool:
        return any(self.new.values()) or self.drops_irrational


@dataclass
class SearchResult:
    family: str
    degree: int
    level: str | None
    homogeneous: bool
    weights: list[WeightReport]
    generic_point: str
    generic_integrals: dict[int, list[PolyElement]]
    generic_certificates: list[Certificate]
    generic_rank_certificates: list[RankCertificate]
    special: list[SpecialValue]
    seconds: float
    drop_certificates: list = field(default_factory=list)

    @property
    def values(self) -> list[str]:
        """The values of a with a new integral (an irrational one as ``root of p(a)``)."""
        return [
            s.value if s.value is not None else f"root of {s.factor}"
            for s in self.special
            if s.has_new
        ]

    def to_dict(self) -> dict:
        return {
            "family": self.family,
            "degree": self.degree,
            "level": self.level,
            "grading": "weighted (M: 1, γ: 2)" if self.homogeneous else "one block, weight ≤ d",
            "generic_point": self.generic_point,
            "weights": [vars(w) | {"weights": list(w.weights)} for w in self.weights],
            "generic_integrals": {
                str(k): [poly_str(p) for p in v] for k, v in self.generic_integrals.items()
            },
            "generic_certificates": [c.to_dict() for c in self.generic_certificates],
            "generic_rank_certificates": [c.to_dict() for c in self.generic_rank_certificates],
            "drop_certificates": [c.to_dict() for c in self.drop_certificates],
            "special": [
                {
                    "factor": s.factor,
                    "value": s.value,
                    "ranks": {str(k): v for k, v in s.ranks.items()},
                    "known_dims": {str(k): v for k, v in s.known_dims.items()},
                    "new": {str(k): [poly_str(p) for p in v] for k, v in s.new.items()},
                    "has_new": s.has_new,
                    "drops_irrational": s.drops_irrational,
                    "certificates": [c.to_dict() for c in s.certificates],
                    "rank_certificates": [c.to_dict() for c in s.rank_certificates],
                }
                for s in self.special
            ],
            "values": self.values,
            "seconds": round(self.seconds, 3),
        }


def _generic_kernel(block: Block, fam: Family) -> list[list[sp.Expr]]:
    """A kernel basis of B0 + a·B1 over Q(a) (SymPy DomainMatrix), used only when an integral
    exists for every a."""
    from sympy.polys.matrices import DomainMatrix

    a = sp.Symbol(fam.param)
    K = QQ.frac_field(a)
    m, n = block.shape
    rows = [[K.zero] * n for _ in range(m)]
    for (i, j), v in block.B0.items():
        rows[i][j] += K.convert(sp.Rational(v.numerator, v.denominator))
    for (i, j), v in block.B1.items():
        rows[i][j] += K.convert(sp.Rational(v.numerator, v.denominator) * a)
    dm = DomainMatrix(rows, (m, n), K)
    ns = dm.nullspace().to_Matrix()
    return [
        [K.to_sympy(K.convert(e)) if not isinstance(e, sp.Expr) else e for e in ns.row(i)]
        for i in range(ns.rows)
    ]


def search(
    fam: Family,
    degree: int,
    level: Level | None = None,
    generic_point=Fraction(7919, 101),
    seed: int = 14,
) -> SearchResult:
    """All polynomial integrals of weight ≤ ``degree`` of ``fam`` (on ``level``), exactly.

    Returns the generic picture (ranks, new integrals for every a), the special values of a
    (roots of the drop polynomials, each decided exactly) with a basis of the new integrals
    there and their certificates, and rank certificates for "no further integral"."""
    t_all = time.perf_counter()
    R = fam.ring
    lev = level.poly(R) if level is not None else None
    red = _Reducer(lev)
    if lev is not None:
        for Hk in fam.pencil:
            if Hk and red.nf(bracket(fam.structure, lev, Hk, fam.nvars)) != 0:
                raise ValueError(f"the level {level.text} is not invariant under the flow")
    homog = fam.homogeneous()
    wsets = [(w,) for w in range(1, degree + 1)] if homog else [tuple(range(1, degree + 1))]
    a_star = Fraction(generic_point)
    H_star = fam.H_at(a_star)
    reports: list[WeightReport] = []
    blocks: list[Block] = []
    generic_new: dict[int, list[PolyElement]] = {}
    generic_certs: list[Certificate] = []
    generic_rank_certs: list[RankCertificate] = []
    drops: list[flint.fmpq_poly] = []
    drop_certs: list[DropCertificate] = []
    extra_generic: list[tuple[str, PolyElement, int]] = []
    for ws in wsets:
        t0 = time.perf_counter()
        blk = build_block(fam, red, ws)
        blocks.append(blk)
        m, n = blk.shape
        A = blk.at(a_star)
        r = rank(A)
        index = {mm: j for j, mm in enumerate(blk.cols)}
        gens = _known_generators(fam, lev, H_star, R) + extra_generic
        kvecs = [_vector(p, index) for _n, p in known_products(gens, ws, red)]
        kd = _span_rank([v for v in kvecs if v is not None], n)
        new_here: list[PolyElement] = []
        if n - r > kd:
            # an integral for every a: the kernel over Q(a), cleared of denominators
            a = sp.Symbol(fam.param)
            Ra = _ring(fam.names + (fam.param,))
            for vec in _generic_kernel(blk, fam):
                e = sp.Add(
                    *[
                        c * sp.Mul(*[sp.Symbol(nm) ** k for nm, k in zip(fam.names, mon)])
                        for c, mon in zip(vec, blk.cols)
                    ]
                )
                num, _den = sp.fraction(sp.together(e))
                _content, prim = sp.Poly(
                    sp.expand(num), *[sp.Symbol(nm) for nm in fam.names], domain=QQ[a]
                ).primitive()
                Fa = Ra.from_expr(prim.as_expr())
                # drop it if, at a*, it is in the known span
                Fs = Fa.evaluate(Ra.gens[-1], QQ(a_star.numerator, a_star.denominator))
                Fs = R.from_expr(Fs.as_expr()) if Fs else R.zero
                v = _vector(red.nf(Fs), index)
                if v is not None and _span_rank(kvecs + [v], n) > _span_rank(kvecs, n):
                    kvecs.append(v)
                    new_here.append(Fa)
            for Fa in new_here:
                generic_certs.append(_generic_certificate(fam, Fa, level))
                Fs = Fa.evaluate(Ra.gens[-1], QQ(a_star.numerator, a_star.denominator))
                extra_generic.append(
                    (
                        f"I{len(extra_generic) + 1}",
                        R.from_expr(Fs.as_expr()),
                        _weight(Fs, fam.weights + (0,)),
                    )
                )
            kd = _span_rank(kvecs, n)
            if n - r != kd:
                raise ArithmeticError("generic kernel and rank disagree")
        generic_new[ws[0] if homog else 0] = new_here
        if r > 0:
            drop, Ds = drop_polynomials(blk, r, seed + ws[0])
        else:
            drop, Ds = flint.fmpq_poly([1]), []
        drops.append(drop)
        drop_certs.append(
            DropCertificate(
                describe(fam),
                level.text if level else None,
                ws,
                r,
                seed + ws[0],
                tuple(tuple(str(c) for c in D.coeffs()) for D in Ds),
                tuple(str(c) for c in drop.coeffs()),
            )
        )
        generic_rank_certs.append(
            RankCertificate(
                describe(fam),
                level.text if level else None,
                ws,
                str(a_star),
                n,
                r,
                kd,
                tuple(poly_str(p) for _n, p, _w in extra_generic),
            )
        )
        reports.append(
            WeightReport(
                ws, n, m, r, kd, len(new_here), _pstr(drop, fam.param), time.perf_counter() - t0
            )
        )
    # special values: the irreducible factors of the drop polynomials
    factors: dict[str, flint.fmpq_poly] = {}
    for d in drops:
        if d.degree() <= 0:
            continue
        _c, fl = d.factor()
        for f, _e in fl:
            f = f / f.leading_coefficient()
            factors[str(f)] = f
    special = []
    for key in sorted(factors, key=lambda k: (factors[k].degree(), str(factors[k]))):
        f = factors[key]
        special.append(_decide_special(fam, level, lev, red, blocks, f, homog, reports))
    return SearchResult(
        fam.name,
        degree,
        level.text if level else None,
        homog,
        reports,
        str(a_star),
        generic_new,
        generic_certs,
        generic_rank_certs,
        special,
        time.perf_counter() - t_all,
        drop_certs,
    )


def _generic_certificate(fam: Family, Fa: PolyElement, level: Level | None) -> Certificate:
    """Certificate for an integral with coefficients polynomial in the pencil parameter."""
    Ra = Fa.ring
    H0, H1 = fam.pencil
    a = Ra.gens[-1]
    H = H0.set_ring(Ra) + a * H1.set_ring(Ra)
    struct = fam.space.structure(Ra)
    names = tuple(str(s) for s in Ra.symbols)
    if level is None or bracket(struct, Fa, H, fam.nvars) == 0:
        c = Certificate(
            "identity",
            f"{{F, H}} expands to zero in Q[{', '.join(names)}] ({fam.name}, {fam.param} "
            "symbolic): an integral for every value.",
            names,
            target=bracket_text(struct, Fa, H, fam.nvars),
            extra=(("F", poly_str(Fa)), ("H", poly_str(H))),
        )
        if not c.recheck():
            raise ArithmeticError("not an integral")
        return c
    lev = level.poly(Ra)
    b = bracket(struct, Fa, H, fam.nvars)
    q, r = b.div([lev])
    if r != 0:
        raise ArithmeticError("not an integral on the level")
    return membership(b, [lev], [q[0]], f"{{F, H}} = q·({level.text}) ({fam.name}, a symbolic).")


def _decide_special(fam, level, lev, red, blocks, f, homog, reports) -> SpecialValue:
    R = fam.ring
    sv = SpecialValue(_pstr(f, fam.param), None)
    if f.degree() != 1:
        # an irrational root: the ranks over Q[a]/(f); a drop below the generic rank means
        # more integrals there than for generic a (reported, never silently dropped)
        for blk, rep in zip(blocks, reports):
            r = rank_over_number_field(blk, f)
            sv.ranks[blk.weights[0] if homog else 0] = r
            sv.drops_irrational = sv.drops_irrational or r < rep.generic_rank
        return sv
    a0 = -Fraction(int(f[0].p), int(f[0].q)) / Fraction(int(f[1].p), int(f[1].q))
    sv.value = str(a0)
    H = fam.H_at(a0)
    extra: list[tuple[str, PolyElement, int]] = []
    for blk in blocks:
        key = blk.weights[0] if homog else 0
        A = blk.at(a0)
        r = rank(A)
        n = blk.shape[1]
        index = {mm: j for j, mm in enumerate(blk.cols)}
        gens = _known_generators(fam, lev, H, R) + extra
        kvecs = [_vector(p, index) for _n, p in known_products(gens, blk.weights, red)]
        kvecs = [v for v in kvecs if v is not None]
        kd = _span_rank(kvecs, n)
        sv.ranks[key] = r
        sv.known_dims[key] = kd
        newv = _complement(nullspace(A), kvecs, n) if n - r > kd else []
        polys = [_poly_of(v, blk.cols, R) for v in newv]
        sv.new[key] = polys
        for F in polys:
            sv.certificates.append(integral_certificate(fam, F, a0, level))
        sv.rank_certificates.append(
            RankCertificate(
                describe(fam),
                level.text if level else None,
                blk.weights,
                str(a0),
                n,
                r,
                n - r,
                tuple(poly_str(p) for _n, p, _w in extra) + tuple(poly_str(p) for p in polys),
            )
        )
        for F in polys:
            extra.append((f"F{len(extra) + 1}", F, _weight(F, fam.weights)))
    return sv


# --------------------------------------------------------------------------------------------
# the families of issue 14


def _s(*names):
    return sp.symbols(names)


M1, M2, M3, g1, g2, g3 = _s("M1", "M2", "M3", "g1", "g2", "g3")
_a, _lam = sp.symbols("a lam")


def _families() -> dict[str, Family]:
    T = (M1**2 + M2**2 + _a * M3**2) / 2
    conv = ("A = diag(1, 1, a) = I^-1", "mu = 1", "M: weight 1, γ: weight 2")
    fams = [
        Family(
            "kovalevskaya-family",
            "A = diag(1, 1, a), r = (x, 0, 0): H = ½(M1² + M2² + aM3²) − xγ1",
            E3,
            T - g1,
            conventions=conv + ("r = (x, 0, 0), x ≠ 0, normalised to 1 by γ → xγ",),
        ),
        Family(
            "lagrange-family",
            "A = diag(1, 1, a), r = (0, 0, x) on the symmetry axis: H = ½(M1² + M2² + aM3²) − xγ3",
            E3,
            T - g3,
            conventions=conv + ("r = (0, 0, x), x ≠ 0, normalised to 1 by γ → xγ",),
        ),
        Family(
            "kovalevskaya-kappa",
            "the κ-bundle so(4)/so(3,1): {γi, γj} = −κ εijk Mk, H = ½(M1² + M2² + aM3²) − xγ1",
            KAPPA,
            T - g1,
            central=(("kappa", 2),),
            conventions=conv
            + ("r = (x, 0, 0), normalised to 1 by γ → xγ (κ → κx²)", "κ: weight 2, symbolic"),
        ),
        Family(
            "kovalevskaya-gyrostat",
            "gyrostat, λ along the symmetry axis: H = ½(AM, M) + (λ, AM) − xγ1, λ = (0, 0, λ)",
            E3,
            T + _a * _lam * M3 - g1,
            central=(("lam", 1),),
            conventions=conv
            + (
                (
                    "H = ½(AM, M) + (λ, AM) − xγ1 = ½(A(M + λ), M + λ) − ½(Aλ, λ) − xγ1 "
                    "(so M3 → M3 + λ up to a constant)"
                ),
                "λ: weight 1, symbolic",
                "r = (x, 0, 0), normalised to 1",
            ),
        ),
        Family(
            "lagrange-kappa",
            "the κ-bundle, r on the symmetry axis: H = ½(M1² + M2² + aM3²) − xγ3",
            KAPPA,
            T - g3,
            central=(("kappa", 2),),
            conventions=conv + ("r = (0, 0, x), normalised to 1", "κ: weight 2, symbolic"),
        ),
        Family(
            "kovalevskaya-two-fields",
            "a top in two fields e(3)×R³ (M, α, β): H = ½(M1² + M2² + aM3²) − α1 − β2",
            E3XR3,
            T - sp.Symbol("al1") - sp.Symbol("be2"),
            x_scaled=False,
            conventions=conv
            + (
                "{M_i, α_j} = −ε_ijk α_k, {M_i, β_j} = −ε_ijk β_k, {α, α} = {α, β} = {β, β} = 0",
                "two orthogonal fields of equal strength 1 (α along e1, β along e2 in H)",
                "α, β: weight 2",
            ),
        ),
    ]
    return {f.name: f for f in fams}


FAMILIES: dict[str, Family] = _families()
SPACES.update({"e3": E3, "kappa": KAPPA, "e3xr3": E3XR3})


def family(name: str) -> Family:
    try:
        return FAMILIES[name]
    except KeyError:
        import difflib

        close = difflib.get_close_matches(name, FAMILIES, n=3)
        raise ValueError(
            f"unknown family {name!r}; known: {', '.join(FAMILIES)}"
            + (f" (did you mean {', '.join(close)}?)" if close else "")
        ) from None


def families() -> Iterable[str]:
    return tuple(FAMILIES)
