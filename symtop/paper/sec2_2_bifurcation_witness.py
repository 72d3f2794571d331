"""Section 2.2, Kovalevskaya diagram: the numeric witness of completeness of the routes (claim
diagram.routes in :mod:`symtop.paper.sec2_2_bifurcation`)."""

from __future__ import annotations

import sympy as sp

from symtop.claims import Formula
from symtop.theory import bifurcation as B

h, c, k2 = B.h, B.c, B.k2


def _newton_critical(f0, J0, rng, tries: int = 12):
    """Real critical points of the Lagrange system (phase part), from random starts with two random
    affine cuts (Newton at 15 digits, refined at 40; mpmath only witnesses)."""
    import mpmath as mp

    out = []
    for _ in range(tries):
        w = [[mp.mpf(rng.uniform(-1, 1)) for _ in range(10)] for _ in range(2)]

        def fun(*q, w=w):
            return list(f0(*q)) + [sum(wi * qi for wi, qi in zip(ww[:9], q)) + ww[9] for ww in w]

        def jac(*q, w=w):
            return mp.matrix(J0(*q).tolist() + [ww[:9] for ww in w])

        x0 = [mp.mpf(rng.uniform(-1.5, 1.5)) for _ in range(9)]
        try:
            with mp.workdps(15):
                sol = mp.findroot(fun, x0, J=jac, tol=mp.mpf(10) ** -12, maxsteps=40)
            sol = mp.findroot(
                fun, [mp.mpf(sol[i]) for i in range(9)], J=jac, tol=mp.mpf(10) ** -30, maxsteps=10
            )
        except (ZeroDivisionError, ValueError):
            continue
        pt = [sol[i] for i in range(6)]
        if all(abs(mp.im(v_)) <= mp.mpf(10) ** -25 for v_ in pt):
            out.append([mp.re(v_) for v_ in pt])
    return out


def witness_routes(fm: Formula):
    """mpmath witness of completeness: random critical points of the *full* Lagrange system
    d(H + λF3 + μF1 + νF2) = 0, |γ| = 1 (two random affine cuts make them isolated; Newton at
    40 digits), off the slices S, S''; each must lie on one factor of the route-1 locus of fm["P"]."""
    import random

    import mpmath as mp

    from symtop.bodies.tops import kovalevskaya
    from symtop.claims import Witness

    mp.mp.dps = 40
    top = kovalevskaya(1)
    X = B.X6
    H, F3 = top.H.as_expr(), top.integrals["F3"].as_expr()
    lam_, mu_, nu_ = sp.symbols("lam mu nu")
    F1 = X[0] * X[3] + X[1] * X[4] + X[2] * X[5]
    F2 = X[3] ** 2 + X[4] ** 2 + X[5] ** 2
    K = H + lam_ * F3 + mu_ * F1 + nu_ * F2
    vars_ = list(X) + [lam_, mu_, nu_]
    eqs = [sp.diff(K, x_) for x_ in X] + [F2 - 1]
    polys = [
        sp.lambdify((h, c, k2), q.as_expr(), "mpmath")
        for q in B.kovalevskaya_route1(fm["P"]).polys()
    ]
    HF = sp.lambdify(X, [H, F1, F3], "mpmath")
    f0 = sp.lambdify(vars_, eqs, "mpmath")
    J0 = sp.lambdify(vars_, sp.Matrix(eqs).jacobian(vars_), "mpmath")
    worst, n, off = mp.mpf(0), 0, 0
    for pt in _newton_critical(f0, J0, random.Random(5)):
        hv, cv, kv = HF(*pt)
        scale = 1 + abs(hv) ** 4 + abs(cv) ** 4 + abs(kv) ** 3
        worst = max(worst, min(abs(p(hv, cv, kv)) for p in polys) / scale)
        n += 1
        off += not (
            (abs(pt[1]) < 1e-12 and abs(pt[4]) < 1e-12)
            or (abs(pt[2]) < 1e-12 and abs(pt[5]) < 1e-12)
        )
    tol = mp.mpf(10) ** -20
    return Witness(
        "random critical points of the full Lagrange system (Newton, 40 digits)",
        40,
        mp.nstr(worst, 5),
        mp.nstr(tol, 3),
        bool(n >= 3 and worst < tol),
        f"{n} critical points found, {off} of them off the slices S, S''; the largest distance "
        "to the nearest route-1 factor (scaled) is max_residual",
    )
