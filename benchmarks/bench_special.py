"""Benchmark: the proofs of Section 2.2 (explicit solutions, class III, Dokshevich) and 2.3 (remarks).

Part 1: every claim of s2d_special_solutions, s2e_dokshevich, s2f_remarks — time of the exact
decision (printed, and corrected when the printed one fails), of the witness, and the status.
The level ideals (tracked Gröbner bases) are cached per process; the first claim that needs one
pays for it, so a cold row is shown separately.

Part 2: baselines in the same run —
  * cofactor-tracking Buchberger (symtop, needed for certificates) vs sympy's groebner
    (no cofactors) on the class III ideal;
  * python-flint normal form vs sympy's Gröbner basis + reduction for the c ≠ 0 remark;
  * exact tower reduction of the cn-row residual vs sympy's expression-tree ``simplify`` on the
    same residual (the naive approach; it is never used to decide).

Run:  python benchmarks/bench_special.py
"""

from __future__ import annotations

import time

import sympy as sp

from symtop.claims import run
from symtop.paper import sec2_2_dokshevich as s2e
from symtop.paper import sec2_2_special_solutions as s2d
from symtop.paper import sec2_3_remarks as s2f


def _t(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def part1() -> float:
    print(f"{'claim':30s} {'status':10s} {'decide (s)':>11s} {'witness (s)':>12s}")
    total = 0.0
    for mod in (s2d, s2e, s2f):
        for c in mod.CLAIMS:
            td, r0 = _t(lambda c=c: run(c, with_witness=False))
            tw, _ = _t(lambda c=c: run(c, with_witness=True))
            total += tw
            print(f"{c.id:30s} {r0.status:10s} {td:11.3f} {max(tw - td, 0):12.3f}")
    print(f"{'total (decide + witness, warm caches)':41s} {total:12.3f}")
    return total


def part2() -> None:
    from sympy.polys.domains import QQ
    from sympy.polys.groebnertools import groebner as sympy_groebner
    from sympy.polys.orderings import grevlex
    from sympy.polys.rings import PolyRing

    R = PolyRing(s2d.PHASE + ("h", "x"), QQ, grevlex)
    m1, m2, m3, G1, G2, G3, H_, X = R.gens
    H = (m1**2 + m2**2 + 2 * m3**2) / 2 - X * G1
    F3 = ((m1**2 - m2**2) / 2 + X * G1) ** 2 + (m1 * m2 + X * G2) ** 2
    gens = [H - H_, F3 - H_**2, m1 * G1 + m2 * G2 + m3 * G3, G1**2 + G2**2 + G3**2 - 1]
    t1, _ = _t(lambda: s2d.tracked_groebner(gens))
    t2, _ = _t(lambda: sympy_groebner(gens, R))
    print("\nbaselines")
    print(f"{'task':58s} {'time (s)':>9s} {'ratio':>7s}")
    print(f"{'class III ideal: tracked Buchberger (cofactors)':58s} {t1:9.3f} {t1 / t2:7.1f}")
    print(f"{'class III ideal: sympy groebner (no cofactors)':58s} {t2:9.3f} {1.0:7.1f}")

    ta, _ = _t(lambda: s2d.decide_remark_c(s2d.REMARK))
    print(f"{'remark c≠0: whole decision with flint normal form':58s} {ta:9.3f}")

    # cn row: exact tower vs simplify on expression trees
    row = s2d.ROW1
    tb, chk = _t(lambda: s2d.decide_row(row))
    t, x, k = s2d.t, s2d.x, s2d.k
    z = row["zeta"]
    res = 2 * sp.diff(z, t) ** 2 - (1 - z**2) * (x - k + (x + k) * z**2)
    S, C, D = sp.symbols("S C D")
    arg, m = z.args
    naive = res.subs({s2d.sn(arg, m): S, s2d.cn(arg, m): C, s2d.dn(arg, m): D})
    naive = naive.subs({C**2: 1 - S**2, D**2: 1 - m * S**2})
    tc, out = _t(lambda: sp.simplify(naive))
    print(
        f"{'row 1 (cn): exact tower reduction, holds=' + str(chk.holds):58s} {tb:9.3f} {1.0:7.1f}"
    )
    print(
        f"{'row 1 (cn): sympy simplify on the tree, result=' + str(out == 0):58s} {tc:9.3f} {tc / tb:7.1f}"
    )


def main() -> int:
    tcold, _ = _t(lambda: [s2d.level(n) for n in ("class3", "g2p4f15", "staude")])
    print(f"cold start: three tracked Gröbner bases (class3, g2p4f15, staude): {tcold:.3f} s\n")
    part1()
    part2()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
