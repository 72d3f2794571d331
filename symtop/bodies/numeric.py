"""Independent numeric witnesses (mpmath, ≥ 30 digits).  They never decide a claim.

The equations of motion are coded here directly from Def1 (I ω̇ + ω × Iω = μ r × γ,
γ̇ = γ × ω), not from the bracket engine, so that a trajectory witness is
independent of the algebra it witnesses.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence

import mpmath as mp
import sympy as sp

from symtop.claims import Witness

DIGITS = 36


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def mpf(v, dps: int = DIGITS):
    """An mpf at ``dps`` digits from an int, a 'p/q' or decimal string, a SymPy number or an mpf."""
    with mp.workdps(dps):
        if isinstance(v, str) and "/" in v:
            p, q = v.split("/")
            return mp.mpf(int(p)) / int(q)
        if isinstance(v, sp.Basic):
            v = sp.Rational(v)
            return mp.mpf(int(v.p)) / int(v.q)
        return mp.mpf(v)


def euler_poisson_rhs(a: Sequence, r: Sequence, mu=1) -> Callable:
    """Def1 with A = diag(a) = I⁻¹:  Ṁ = M × ω + μ r × γ,  γ̇ = γ × ω,  ω = A M.

    Give exact values as ints, 'p/q' strings or SymPy rationals (an mpf made at
    low precision would spoil the witness)."""
    a = [mpf(v) for v in a]
    r = [mpf(v) for v in r]
    mu = mpf(mu)

    def f(t, y):
        M, g = y[:3], y[3:]
        w = [a[i] * M[i] for i in range(3)]
        dM = [u + mu * v for u, v in zip(cross(M, w), cross(r, g))]
        return dM + list(cross(g, w))

    return f


class _Series:
    """A lazily computed Taylor series: coefficients on demand, memoized (for polynomial ODEs)."""

    __slots__ = ("fn", "c")

    def __init__(self, fn):
        self.fn, self.c = fn, []

    def __getitem__(self, n):
        while len(self.c) <= n:
            self.c.append(self.fn(len(self.c)))
        return self.c[n]

    @staticmethod
    def lift(v):
        return v if isinstance(v, _Series) else _Series(lambda n, v=v: v if n == 0 else 0)

    def __add__(self, o):
        o = _Series.lift(o)
        return _Series(lambda n: self[n] + o[n])

    __radd__ = __add__

    def __neg__(self):
        return _Series(lambda n: -self[n])

    def __sub__(self, o):
        return self + (-_Series.lift(o))

    def __rsub__(self, o):
        return _Series.lift(o) + (-self)

    def __mul__(self, o):
        if not isinstance(o, _Series):
            return _Series(lambda n: self[n] * o)
        return _Series(lambda n: mp.fsum(self[k] * o[n - k] for k in range(n + 1)))

    __rmul__ = __mul__


def _taylor_step(rhs, y, h, order):
    """One Taylor step of the given order for an ODE whose rhs uses only + − ×."""
    cells = [None] * len(y)
    ys = [_Series(lambda n, i=i: y[i] if n == 0 else cells[i][n - 1] / n) for i in range(len(y))]
    f = rhs(0, ys)
    for i, fi in enumerate(f):
        cells[i] = _Series.lift(fi)
    coeffs = [[ys[i][n] for n in range(order + 1)] for i in range(len(y))]
    return [mp.polyval(c[::-1], h) for c in coeffs], max(abs(c[-1]) + abs(c[-2]) for c in coeffs)


def _taylor(rhs, y0, t_end, dps, order=None):
    order = order or max(20, dps)
    eps = mp.mpf(10) ** (-dps - 2)
    y, t = list(y0), mp.mpf(0)
    t_end = mp.mpf(t_end)
    h = t_end / 8 if t_end else mp.mpf(0)
    while t < t_end:
        h = min(h, t_end - t)
        y_new, tail = _taylor_step(rhs, y, h, order)
        # the last two coefficients bound the truncation error at this step size
        if tail * h**order > eps and h > t_end * mp.mpf(10) ** -6:
            h /= 2
            continue
        y, t = y_new, t + h
        h *= 1.5
    return y


def trajectory(rhs: Callable, y0: Sequence, times: Sequence, dps: int = DIGITS) -> list[list]:
    """States at the given (increasing) times.

    Taylor-series integration: for a polynomial right-hand side (only + − × of the
    state) the Taylor coefficients are computed exactly by series arithmetic; other
    right-hand sides fall back to ``mpmath.odefun`` (also a Taylor method).
    """
    with mp.workdps(dps + 5):
        y = [mpf(v, dps + 5) for v in y0]
        try:
            out, t_prev = [], mp.mpf(0)
            for t in times:
                y = _taylor(rhs, y, mpf(t, dps + 5) - t_prev, dps + 3)
                t_prev = mpf(t, dps + 5)
                out.append(list(y))
            return out
        except TypeError:
            sol = mp.odefun(rhs, 0, y)
            return [list(sol(mpf(t, dps + 5))) for t in times]


def random_state(rng: random.Random, unit_gamma: bool = True, dps: int = DIGITS) -> list:
    """A random state (M, γ) with rational-looking entries; |γ| = 1 when asked."""
    with mp.workdps(dps):
        M = [mp.mpf(rng.randint(-900, 900)) / 1000 for _ in range(3)]
        g = [mp.mpf(rng.randint(-900, 900)) / 1000 for _ in range(3)]
        if unit_gamma:
            n = mp.sqrt(sum(v * v for v in g))
            g = [v / n for v in g]
        return M + g


def mp_function(expr, names: Sequence[str]) -> Callable:
    """An mpmath evaluator of a SymPy expression in the given variables (our own expressions only)."""
    syms = [sp.Symbol(n) for n in names]
    return sp.lambdify(syms, sp.sympify(expr), modules="mpmath")


def conserved_witness(
    F: Callable,
    rhs: Callable,
    y0: Sequence,
    t_end=1,
    steps: int = 4,
    dps: int = DIGITS,
    what: str = "F",
) -> Witness:
    """|F(y(t)) − F(y(0))| along a Def1 trajectory, at ``steps`` times up to ``t_end``."""
    with mp.workdps(dps):
        times = [mp.mpf(t_end) * (i + 1) / steps for i in range(steps)]
        ys = trajectory(rhs, y0, times, dps)
        f0 = F(*y0)
        res = max(abs(F(*y) - f0) for y in ys)
        scale = max(1, abs(f0))
        tol = mp.mpf(10) ** (-(dps - 8)) * scale
        return Witness(
            "trajectory",
            dps,
            mp.nstr(res, 5),
            mp.nstr(tol, 3),
            bool(res <= tol),
            f"{what} along a Def1 trajectory, t in [0, {t_end}], {steps} samples",
        )


def points_witness(
    residual: Callable,
    n: int = 5,
    dps: int = DIGITS,
    seed: int = 1,
    unit_gamma: bool = False,
    what: str = "",
    relative_to: Callable | None = None,
) -> Witness:
    """max |residual(state)| at ``n`` random states (residual evaluated in mpmath)."""
    rng = random.Random(seed)
    with mp.workdps(dps):
        worst = mp.mpf(0)
        for _ in range(n):
            y = random_state(rng, unit_gamma, dps)
            worst = max(worst, abs(residual(*y)))
        tol = mp.mpf(10) ** (-(dps - 8))
        return Witness(
            "random points",
            dps,
            mp.nstr(worst, 5),
            mp.nstr(tol, 3),
            bool(worst <= tol),
            what or f"{n} random states",
        )
