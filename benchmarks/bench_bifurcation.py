"""Time of each route of the bifurcation diagrams, per value of c (target: one c in ≤ 5 s).

    python benchmarks/bench_bifurcation.py

Route 1: multiple-root locus of the proven P(s) at the given c (exact, c substituted).
Route 2: rank drop on the reversor slices (symbolic in c: computed once, valid for every c).
Also: the special energies / interval count and the PNG for that c.
"""

from __future__ import annotations

import time

import sympy as sp

from symtop.render import diagrams as D
from symtop.theory import bifurcation as B
from symtop.theory.kovalevskaya_variables import kovalevskaya_P


def timed(fn, *a):
    t0 = time.perf_counter()
    out = fn(*a)
    return out, time.perf_counter() - t0


def main() -> None:
    h, _c, k2 = B.h, B.c, B.k2
    B.kovalevskaya_route2.cache_clear()
    r2, t_r2 = timed(B.kovalevskaya_route2)
    r1s, t_r1s = timed(B.kovalevskaya_route1)
    print(
        f"symbolic in c: route 1 {t_r1s:.3f} s, route 2 {t_r2:.3f} s "
        f"(agree: {B.agreement(r1s.polys(), B.route2_locus(r2['components']))['agree']})"
    )
    print(
        f"{'c':>8} {'route1 [s]':>11} {'route2 [s]':>11} {'intervals':>10} {'n':>3} "
        f"{'png [s]':>8} {'+tori [s]':>9} {'total':>7}"
    )
    for cv in ("0", "1/2", "23/20", "13/10", "3/2", "2"):
        cq = sp.Rational(cv)
        P = kovalevskaya_P(h, cq, k2)
        _, t1 = timed(B.multiple_root_factors, P, B.s, (h, k2))
        B.kovalevskaya_route2.cache_clear()
        _, t2 = timed(B.kovalevskaya_route2)
        (n, _pts), ti = timed(B.count_intervals, cq)
        _, tp = timed(lambda q: D.render(D.kovalevskaya_figure([q], tori=False), "png"), cq)
        _, tt = timed(lambda q: D.render(D.kovalevskaya_figure([q]), "png"), cq)
        total = t1 + t2 + ti + tp
        print(f"{cv:>8} {t1:11.3f} {t2:11.3f} {ti:10.3f} {n:3d} {tp:8.3f} {tt:9.3f} {total:7.2f}")
    B.chaplygin_route2.cache_clear()
    _, g1 = timed(B.chaplygin_route1)
    _, g2 = timed(B.chaplygin_route2)
    _, gp = timed(lambda: D.render(D.chaplygin_figure(tori=False), "png"))
    _, gt = timed(lambda: D.render(D.chaplygin_figure(), "png"))
    print(
        f"Goryachev–Chaplygin: route 1 {g1:.3f} s, route 2 {g2:.3f} s, png {gp:.3f} s, "
        f"with tori {gt:.3f} s"
    )
    cad_table()


def cad_table() -> None:
    """The real-point decisions: cylindrical decompositions of the (c, t)-plane (cold, then warm
    from the cache, and the ratio)."""
    from symtop.paper import sec2_2_bifurcation_ranges as R

    t = B.t
    print(f"{'decomposition':>34} {'cold [s]':>9} {'warm [s]':>9} {'cold/warm':>10}")
    for name, fn in (
        ("t-range, c > 0", lambda: R._compare_range(sp.Or(t < 0, t > B.c), False)),
        ("t-range, c < 0", lambda: R._compare_range(sp.Or(t < 0, t > 0), True)),
        ("Delone contact (27c⁴ = 64)", lambda: R._delone_cells(sp.Rational(64, 27))),
        ("special energies, c = 23/20", lambda: B.projection_energies(sp.Rational(23, 20))),
    ):
        _, cold = timed(fn)
        _, warm = timed(fn)
        print(f"{name:>34} {cold:9.3f} {warm:9.3f} {cold / max(warm, 1e-9):10.1f}")


if __name__ == "__main__":
    main()
