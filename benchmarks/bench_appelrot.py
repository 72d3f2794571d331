"""Time of each proof of the Appelrot / Goryachev claims (symtop.paper.sec2_2_appelrot, s3c_…).

    python benchmarks/bench_appelrot.py [--baseline]

Columns: the exact decision of the printed formula, of the corrected one (misprints), the
mpmath witness, and the total as `symtop verify` runs it.  With --baseline, the class I,
Bobylev–Steklov and class II memberships are also timed without the substitution step
(Gröbner basis with cofactors of all generators), and against sympy's own groebner + reduce
(no cofactors), in the same run.
"""

from __future__ import annotations

import argparse
import time

from symtop.claims import run
from symtop.paper import sec2_2_appelrot as s2c_appelrot
from symtop.paper import sec3_2_goryachev_solution as s3c_goryachev_solution


def _t(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def table() -> float:
    claims = s2c_appelrot.CLAIMS + s3c_goryachev_solution.CLAIMS
    print(
        f"{'claim':24s} {'status':10s} {'printed':>9s} {'corrected':>10s} {'witness':>9s} {'run':>8s}"
    )
    total = 0.0
    for c in claims:
        chk, tp = _t(lambda c=c: c.decide(c.printed))
        tc = 0.0
        if chk.holds is False and c.corrected is not None:
            _, tc = _t(lambda c=c: c.decide(c.corrected))
        tw = 0.0
        if c.witness is not None:
            target = c.corrected if (chk.holds is False and c.corrected is not None) else c.printed
            _, tw = _t(lambda c=c, target=target: c.witness(target))
        r = run(c)
        total += r.seconds
        print(f"{c.id:24s} {r.status:10s} {tp:9.3f} {tc:10.3f} {tw:9.3f} {r.seconds:8.3f}")
    print(f"{'total (symtop verify)':24s} {'':10s} {'':9s} {'':10s} {'':9s} {total:8.3f}")
    return total


def baseline() -> None:
    import sympy as sp

    from symtop.algebra.ideals import Reducer, time_derivative
    from symtop.algebra.rings import to_poly
    from symtop.theory.appelrot import KOVALEVSKAYA, invert, level_polys, polynomialize, setting

    S2 = s2c_appelrot
    cor = S2.CLAIMS[[c.id for c in S2.CLAIMS].index("g2p4f7")].corrected
    rels = [polynomialize(r) for r in cor.values()]
    R, field, _H = setting(KOVALEVSKAYA, [*rels, *[invert(lv) for lv in S2.II_LEVELS]])
    gens = [to_poly(r, R) for r in rels] + level_polys(R, S2.II_LEVELS)
    ders = [time_derivative(to_poly(r, R), field) for r in rels]
    print("\nclass II (g2p4f7 corrected), d/dt of both relations, powers ≤ 2:")
    for label, kw in (
        ("substitution + GB with cofactors", {"prefer": ("h", "k", "k2")}),
        ("GB with cofactors, no substitution", {"substitute": False}),
    ):

        def go(kw=kw):
            red = Reducer(gens, **kw)
            return [red.decide(d, 2).power for d in ders]

        try:
            out, t = _t(go)
            print(f"  {label:40s} {t:8.3f}s  powers {out}")
        except (RuntimeError, ArithmeticError) as exc:  # a budget overrun is reported, not hidden
            print(f"  {label:40s} failed: {type(exc).__name__}: {exc}")
    syms = [sp.Symbol(str(s)) for s in R.symbols]

    def sympy_way():
        G = sp.groebner([g.as_expr() for g in gens], *syms, order="grevlex")
        return [G.reduce((d**p).as_expr())[1] == 0 for d in ders for p in (1, 2)]

    out, t = _t(sympy_way)
    print(f"  {'sympy groebner + reduce (no cofactors)':40s} {t:8.3f}s  members {out}")


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--baseline", action="store_true")
    args = ap.parse_args()
    table()
    if args.baseline:
        baseline()
