"""Benchmark: one Kovalevskaya bracket {H, F3}, the Jacobi identity of e(3)/the κ-bundle, and
brackets on the nine-variable two-field space e(3) ⊕ R³ (issue 9: target ≤ 1 ms per bracket).

Engines, all in the same run:
  symtop (sympy ring)   the engine symtop uses (sparse PolyRing over Q)
  symtop (flint)        the same engine on python-flint fmpq_mpoly
  expression trees      sympy diff + expand on Expr (the naive approach)
  poissongeometry       PyPI package, PoissonGeometry.poisson_bracket / is_poisson_bivector

Prints a table with times and ratios against poissongeometry.  Run:
    python benchmarks/bench_brackets.py
"""

from __future__ import annotations

import itertools
import math
import statistics
import subprocess
import sys
import time

import sympy as sp

from symtop.algebra.rings import PHASE, phase_ring
from symtop.bodies import spaces
from symtop.bodies.brackets import LiePoisson, tensor_jacobiator
from symtop.bodies.tops import kovalevskaya, kovalevskaya_two_fields, two_field_top


def timeit(fn, min_time=0.3, max_reps=2000):
    fn()  # warm up
    times = []
    t_start = time.perf_counter()
    while len(times) < max_reps and (time.perf_counter() - t_start < min_time or len(times) < 3):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def cold(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def two_field_table() -> None:
    """Brackets on e(3) ⊕ R³ (M, α, β): warm (median) and cold (fresh engine), against an
    expression-tree bracket of the same polynomials measured in the same run."""
    top = kovalevskaya_two_fields()
    S = top.space
    H, K = top.H, top.integrals["K"]
    gen = two_field_top()
    Hg = gen.H
    Fg = sum(v**2 for v in gen.phase[:3]) * gen.phase[3] + gen.phase[7] * gen.phase[1]
    X = sp.symbols(S.variables)
    Pi = {(a, b): c.as_expr() for (a, b), c in S.poisson(S.ring()).tensor().items()}

    def tree_bracket(f, g):
        df = [sp.diff(f, v) for v in X]
        dg = [sp.diff(g, v) for v in X]
        return sp.expand(sum(c * (df[a] * dg[b] - df[b] * dg[a]) for (a, b), c in Pi.items()))

    cases = [
        ("{H, K} Kovalevskaya in two fields (x, y symbolic)", S, H, K),
        ("{H, F} general two-field top (12 parameters)", gen.space, Hg, Fg),
    ]
    print()
    print("Two-field space e(3) + R^3 (9 variables); target: a bracket <= 1 ms")
    hdr = f"{'bracket':52s} {'warm':>10s} {'cold':>10s} {'trees':>11s} {'ratio':>8s} {'<=1ms':>6s}"
    print(hdr)
    print("-" * len(hdr))
    for what, T, f, g in cases:
        spaces._engine.cache_clear()
        tc, _ = cold(lambda T=T, f=f, g=g: T.bracket(f, g))  # builds the engine
        tw, out = timeit(lambda T=T, f=f, g=g: T.bracket(f, g))
        fe, ge = f.as_expr(), g.as_expr()
        tt, oute = timeit(lambda fe=fe, ge=ge: tree_bracket(fe, ge), min_time=0.3, max_reps=20)
        assert sp.expand(oute - out.as_expr()) == 0
        print(
            f"{what:52s} {tw * 1e3:7.3f} ms {tc * 1e3:7.3f} ms {tt * 1e3:8.3f} ms "
            f"{tt / tw:7.0f}x {tw <= 1e-3!s:>6s}"
        )
    tw, vf = timeit(lambda: S.vector_field(H))
    print(f"{'vector field of H (9 components)':52s} {tw * 1e3:7.3f} ms")
    assert len(vf) == 9


def main() -> int:
    rows = []
    top = kovalevskaya()
    LP = top.poisson
    H, F3 = top.H, top.integrals["F3"]

    t, out = timeit(lambda: LP.bracket(H, F3))
    rows.append(("{H, F3}", "symtop (sympy ring)", t, out == 0))

    try:
        import flint

        ctx = flint.fmpq_mpoly_ctx.get(tuple(map(str, top.ring.symbols)), "lex")

        def conv(p):
            return ctx.from_dict(
                {m: flint.fmpq(int(c.numerator), int(c.denominator)) for m, c in p.terms()}
            )

        class _FR:
            def gens(self):
                return ctx.gens()

        LPf = LiePoisson(_FR())
        Hf, Ff = conv(H), conv(F3)
        t, out = timeit(lambda: LPf.bracket(Hf, Ff))
        rows.append(("{H, F3}", "symtop (python-flint)", t, out.is_zero()))
    except ImportError:
        rows.append(("{H, F3}", "symtop (python-flint)", float("nan"), None))

    X = sp.symbols(PHASE)
    He, Fe = H.as_expr(), F3.as_expr()
    eps = {
        (0, 1): (2, 1),
        (1, 2): (0, 1),
        (2, 0): (1, 1),
        (1, 0): (2, -1),
        (2, 1): (0, -1),
        (0, 2): (1, -1),
    }

    def tree_bracket(f, g, kap=0):
        r = 0
        for (i, j), (k, s) in eps.items():
            r += -s * X[k] * sp.diff(f, X[i]) * sp.diff(g, X[j])
            r += (
                -s
                * X[3 + k]
                * (
                    sp.diff(f, X[i]) * sp.diff(g, X[3 + j])
                    - sp.diff(f, X[3 + j]) * sp.diff(g, X[i])
                )
            )
            if kap:
                r += -s * kap * X[k] * sp.diff(f, X[3 + i]) * sp.diff(g, X[3 + j])
        return sp.expand(r)

    t, out = timeit(lambda: tree_bracket(He, Fe), min_time=0.5, max_reps=50)
    rows.append(("{H, F3}", "expression trees", t, out == 0))

    pg_ok = True
    try:
        from poisson.poisson import PoissonGeometry

        pg = PoissonGeometry(6, "x")
        ren = {s: sp.Symbol(f"x{i + 1}") for i, s in enumerate(X)}
        biv = {}
        for (i, j), (k, s) in eps.items():
            if i < j:
                biv[(i + 1, j + 1)] = str(-s * ren[X[k]])
            biv[(i + 1, 3 + j + 1)] = str(-s * ren[X[3 + k]])
        Hs, Fs = str(He.subs(ren)), str(Fe.subs(ren))
        t, out = timeit(lambda: pg.poisson_bracket(biv, Hs, Fs), min_time=0.5, max_reps=5)
        decided = out == 0 or (sp.sympify(out) == 0 if isinstance(out, (int, sp.Basic)) else False)
        rows.append(("{H, F3}", "poissongeometry", t, bool(decided)))
        t, out = timeit(lambda: pg.is_poisson_bivector(biv), min_time=0.5, max_reps=5)
        rows.append(("Jacobi e(3)", "poissongeometry", t, bool(out)))
    except ImportError:
        pg_ok = False
        rows.append(
            (
                "{H, F3}",
                "poissongeometry (not installed: pip install poissongeometry)",
                float("nan"),
                None,
            )
        )

    R0 = phase_ring()
    LP0 = LiePoisson(R0)
    Pi0 = {(a, b): c for a, b, c in LP0.structure if a < b}
    t, out = timeit(lambda: tensor_jacobiator(Pi0, R0.gens[:6]) == {})
    rows.append(("Jacobi e(3)", "symtop (sympy ring)", t, out))

    R = phase_ring("kappa")
    LPk = LiePoisson(R, R.gens[6])
    gens = R.gens[:6]

    def jac_ring():
        return all(LPk.jacobiator(*t) == 0 for t in itertools.combinations(gens, 3))

    t, out = timeit(jac_ring)
    rows.append(("Jacobi κ-bundle (20 triples)", "symtop (sympy ring)", t, out))
    Pi = {}
    for a, b, c in LPk.structure:
        if a < b:
            Pi[(a, b)] = c
    t, out = timeit(lambda: tensor_jacobiator(Pi, gens) == {})
    rows.append(("Jacobi κ-bundle (tensor)", "symtop (sympy ring)", t, out))
    kap = sp.Symbol("kappa")

    def jac_tree():
        return all(
            sp.expand(
                tree_bracket(a, tree_bracket(b, c, kap), kap)
                + tree_bracket(b, tree_bracket(c, a, kap), kap)
                + tree_bracket(c, tree_bracket(a, b, kap), kap)
            )
            == 0
            for a, b, c in itertools.combinations(X, 3)
        )

    t, out = timeit(jac_tree, min_time=0.5, max_reps=5)
    rows.append(("Jacobi κ-bundle (20 triples)", "expression trees", t, out))

    # whole `symtop verify` of issue 2's claims (Section 1 and the integrals)
    ids = [
        "Def1",
        "Def6",
        "Def3",
        "Def4",
        "Def5",
        "sec1.casimir-integrals",
        "sec2.euler",
        "sec2.lagrange",
        "Def8",
        "sec3.HF",
    ]
    t0 = time.perf_counter()
    rc = subprocess.run(
        [sys.executable, "-m", "symtop.cli", "verify", *ids], check=False, capture_output=True
    ).returncode
    rows.append(
        (
            "symtop verify (Section 1 + integrals, with witnesses)",
            "CLI, fresh process",
            time.perf_counter() - t0,
            rc == 0,
        )
    )

    ref = {task: t for task, eng, t, _ in rows if eng == "poissongeometry"}
    print(f"{'task':54s} {'engine':26s} {'time':>12s} {'decided':>8s} {'vs poissongeometry':>19s}")
    print("-" * 124)
    for task, eng, t, ok in rows:
        base = ref.get(task)
        ratio = (
            f"{base / t:,.0f}x faster"
            if base and not math.isnan(t) and eng != "poissongeometry"
            else ""
        )
        tt = f"{t * 1e3:10.3f} ms" if not math.isnan(t) else "         n/a"
        print(f"{task:54s} {eng:26s} {tt} {ok!s:>8s} {ratio:>19s}")
    if not pg_ok:
        print("(poissongeometry missing: install the bench extra, pip install -e .[bench])")
    two_field_table()
    return 0


if __name__ == "__main__":
    sys.exit(main())
