"""Benchmark: the exact proof of the corrected Abel–Jacobi identity (g2p4f2, Kovalevskaya).

Each method runs in a fresh subprocess (time inside it, peak resident memory of that process),
the naive one under a timeout:

* symtop (z, ξ) route, python-flint: E(S) reduced modulo (S² − AS + B, Φ); "proof core" is the
  flint part, "full decide" includes the Vieta step (sympy) and the certificate;
* symtop state route, python-flint: h, c, k² → H, F1, F3, reduction by |γ|² = 1;
* the (z, ξ) route again in sympy's sparse ``ring`` (same formulation, other backend);
* naive SymPy: expression trees in the state, s1 + s2 and s1 s2 from the printed formulas,
  derivatives along Def1 by ``diff``, ``rem``/``cancel``/``expand`` — under a timeout.

Run:  python benchmarks/bench_separation.py [--timeout 120]
"""

from __future__ import annotations

import argparse
import multiprocessing as mpc
import queue
import resource
import time


def _peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def m_flint_core(q):
    """The flint part of the (z, ξ) route, warm (best of 5 after one call)."""
    from symtop.theory import kovalevskaya_variables as kv

    vz = kv.kovalevskaya_vieta_z(kv.KOVALEVSKAYA)
    kv.kovalevskaya_zproof(kv.KOVALEVSKAYA, vz)
    best, ok = float("inf"), True
    for _ in range(5):
        t0 = time.perf_counter()
        zp = kv.kovalevskaya_zproof(kv.KOVALEVSKAYA, vz)
        best = min(best, time.perf_counter() - t0)
        ok = ok and zp.holds
    q.put(("symtop (z, ξ) route, flint: proof core (warm, best of 5)", best, _peak_mb(), ok))


def m_flint_cold(q):
    """The same, first call in a fresh process (flint contexts, conversions from sympy)."""
    from symtop.theory import kovalevskaya_variables as kv

    t0 = time.perf_counter()
    vz = kv.kovalevskaya_vieta_z(kv.KOVALEVSKAYA)
    zp = kv.kovalevskaya_zproof(kv.KOVALEVSKAYA, vz)
    q.put(
        (
            "symtop (z, ξ) route incl. Vieta, cold (first call)",
            time.perf_counter() - t0,
            _peak_mb(),
            zp.holds,
        )
    )


def m_flint_full(q):
    """decide_kovalevskaya on the corrected Formula, warm."""
    from symtop.paper import sec2_1_kovalevskaya_variables as p21
    from symtop.theory import kovalevskaya_variables as kv

    kv.decide_kovalevskaya(p21.KOVALEVSKAYA_PRINTED)  # warm the caches (imports, contexts)
    t0 = time.perf_counter()
    chk = kv.decide_kovalevskaya(kv.KOVALEVSKAYA)
    q.put(
        (
            "symtop (z, ξ) route: full decide + certificate",
            time.perf_counter() - t0,
            _peak_mb(),
            chk.holds,
        )
    )


def m_flint_state(q):
    """The state route, warm Vieta."""
    from symtop.theory import kovalevskaya_routes as kr
    from symtop.theory import kovalevskaya_variables as kv

    kr.kovalevskaya_vieta(kv.KOVALEVSKAYA)
    t0 = time.perf_counter()
    pr = kr.kovalevskaya_proof(kv.KOVALEVSKAYA)
    q.put(
        (
            "symtop state route, flint (reduction by |γ|² = 1)",
            time.perf_counter() - t0,
            _peak_mb(),
            pr.holds,
        )
    )


def m_sympy_ring(q):
    """The (z, ξ) formulation in sympy's PolyRing."""
    import sympy as sp
    from sympy.polys.domains import QQ
    from sympy.polys.rings import ring

    from symtop.theory import kovalevskaya_variables as kv

    vz = kv.kovalevskaya_vieta_z(kv.KOVALEVSKAYA)
    t0 = time.perf_counter()
    Rg, S, z1, z2, *_ = ring("S,z1,z2,xi1,xi2,h,c", QQ, "lex")
    kx = {kv.k2: kv.xi1 * kv.xi2}

    def P(e):
        return Rg.from_expr(sp.expand(sp.sympify(e).subs(kx)))

    A, B, dl = P(vz.A), P(vz.B), P(vz.delta)
    rel = {k: P(kv.LEVEL_RELATIONS[k]) for k in ("dz1_sq", "dz2_sq", "dz1_dz2", "Phi")}
    ak = [
        S * (A.diff(z) * dl - A * dl.diff(z)) - (B.diff(z) * dl - 2 * B * dl.diff(z))
        for z in (z1, z2)
    ]
    L2 = (
        ak[0] ** 2 * rel["dz1_sq"] + 2 * ak[0] * ak[1] * rel["dz1_dz2"] + ak[1] ** 2 * rel["dz2_sq"]
    )
    Pp = sp.Poly(sp.expand(kv.KOVALEVSKAYA["P"].subs(kx)), kv.s)
    E = L2
    for j in range(Pp.degree() + 1):
        E -= P(Pp.coeff_monomial(kv.s**j)) * S**j * dl ** (6 - j)
    quad = S**2 - A * S + B
    r = E.rem([quad, rel["Phi"]])
    q.put(("(z, ξ) route, sympy PolyRing", time.perf_counter() - t0, _peak_mb(), r == 0))


def m_naive(q):
    """Expression trees: the printed s-formulas (corrected R, P) in state variables."""
    import sympy as sp

    t0 = time.perf_counter()
    M1, M2, M3, g1, g2, g3, s = sp.symbols("M1 M2 M3 g1 g2 g3 s")
    H = (M1**2 + M2**2 + 2 * M3**2) / 2 - g1
    C = M1 * g1 + M2 * g2 + M3 * g3
    K = ((M1**2 - M2**2) / 2 + g1) ** 2 + (M1 * M2 + g2) ** 2
    X = {
        M1: M2 * M3,
        M2: -M1 * M3 - g3,
        M3: g2,
        g1: 2 * M3 * g2 - M2 * g3,
        g2: M1 * g3 - 2 * M3 * g1,
        g3: M2 * g1 - M1 * g2,
    }

    def R(a, b):
        return a**2 * b**2 / 4 - H / 2 * (a**2 + b**2) - C * (a + b) + K - 1

    Z1, Z2 = M1 + sp.I * M2, M1 - sp.I * M2
    Rv = sp.expand(R(Z1, Z2))
    D = sp.expand(R(Z1, Z1) * R(Z2, Z2))
    sig = sp.cancel(Rv / sp.expand((Z1 - Z2) ** 2))
    pi_ = sp.cancel((Rv**2 - D) / sp.expand(4 * (Z1 - Z2) ** 4))
    sd = sp.cancel(sum(sp.diff(sig, v) * f for v, f in X.items()))
    pd = sp.cancel(sum(sp.diff(pi_, v) * f for v, f in X.items()))
    P = ((2 * s + H / 2) ** 2 - K / 4) * (
        4 * s**3 + 2 * H * s**2 + (H**2 / 4 - K / 4 + sp.Rational(1, 4)) * s + C**2 / 16
    )
    E = sp.expand((s * sd - pd) ** 2 - P)
    r = sp.rem(E, s**2 - sig * s + pi_, s)
    num = sp.numer(sp.together(r))
    num = sp.expand(num)
    red = sp.rem(num, g1**2 + g2**2 + g3**2 - 1, g1)
    q.put(
        (
            "naive SymPy expression trees (expand/cancel/rem)",
            time.perf_counter() - t0,
            _peak_mb(),
            sp.expand(red) == 0,
        )
    )


def _run(fn, timeout):
    ctx = mpc.get_context("spawn")
    q = ctx.Queue()
    p = ctx.Process(target=fn, args=(q,))
    t0 = time.perf_counter()
    p.start()
    p.join(timeout)
    if p.is_alive():
        p.terminate()
        p.join()
        return (
            (fn.__doc__ or fn.__name__).strip().splitlines()[0],
            None,
            None,
            f"timeout {timeout:.0f} s",
        )
    try:
        name, secs, mem, ok = q.get(timeout=5)
    except queue.Empty:
        return (
            fn.__name__,
            None,
            None,
            f"failed (exit {p.exitcode}, {time.perf_counter() - t0:.1f} s)",
        )
    return name, secs, mem, "proven" if ok else "NOT zero"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--timeout", type=float, default=120.0, help="timeout of the naive baseline (s)"
    )
    args = ap.parse_args(argv)
    rows = [
        _run(fn, 60)
        for fn in (m_flint_core, m_flint_cold, m_flint_full, m_flint_state, m_sympy_ring)
    ]
    rows.append(_run(m_naive, args.timeout))
    print("Kovalevskaya, corrected g2p4f2: exact proof of the Abel–Jacobi identity")
    print(f"{'method':58s} {'compute':>12s} {'peak RSS':>10s}  result")
    for name, secs, mem, res in rows:
        t = f"{secs * 1e3:10.1f} ms" if secs is not None else f"{'—':>13s}"
        m = f"{mem:7.0f} MB" if mem is not None else f"{'—':>10s}"
        print(f"{name:58s} {t} {m}  {res}")
    core = rows[0][1]
    naive = rows[-1][1]
    if core is not None:
        print(
            f"\ntarget ≤ 100 ms compute: {'met' if core <= 0.1 else 'NOT met'} ({core * 1e3:.1f} ms)"
        )
        if naive is not None:
            print(
                f"speed-up over the expression-tree baseline: {naive / core:.0f}× (target ≥ 100×)"
            )
        else:
            print(
                f"expression-tree baseline did not finish within {args.timeout:.0f} s: speed-up "
                f"> {args.timeout / core:.0f}×"
            )
        mem = rows[0][2]
        print(f"peak memory of the proof process: {mem:.0f} MB (target ≤ 200 MB)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
