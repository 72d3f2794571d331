"""Ansätze for Kovalevskaya's separation (g2p4f1, g2p4f2): which quintic P(s) (if any) makes a
given R(z1, z2) separate (:func:`solve_P_ansatz`, covering affine changes of s and rescalings of t),
and Kovalevskaya's level relation with undetermined coefficients (:func:`solve_R_ansatz`).
Exact linear algebra over Q on unique normal forms (python-flint).
"""

from __future__ import annotations

from dataclasses import dataclass

import flint
import sympy as sp

from symtop.algebra.flint import _ctx, _fq, _reduce
from symtop.theory.kovalevskaya_variables import (
    _ZNAMES,
    KOVALEVSKAYA,
    _level_objects,
    _z_pieces,
    c,
    decide_kovalevskaya,
    h,
    k2,
    kovalevskaya_vieta_z,
    s,
)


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
    form = KOVALEVSKAYA.replace(R=R_expr, P=s**5, tau=tau)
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
        rref, rank, pivots = _ansatz_rref(chosen, cols, nf0, n)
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


def _ansatz_rref(chosen: list, cols: list, nf0, n: int):
    """The reduced row echelon form, rank and pivot columns of the ansatz's linear system
    restricted to the monomials ``chosen`` (columns: the n unknowns, then the right-hand side)."""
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
    return rref, rank, pivots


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
