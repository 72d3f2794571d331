"""Fast double-precision Euler–Poisson flows for the paper's computer experiments (issue 12).

The right-hand side is never retyped: it is the bracket's own vector field
``LiePoisson(ring).vector_field(H)`` (Def2, ẋ = {x, H}) of a :class:`symtop.bodies.top.Top`,
with the parameters given exact rational values, turned into a table of monomials
``{exponents: coefficient}`` over (M1, M2, M3, γ1, γ2, γ3).  From that table two back ends
are compiled:

* **heyoka** (optional, ``pip install -e '.[experiments]'``): Taylor's method compiled through
  LLVM, with event detection; the expression system is built term by term from the table;
* **scipy DOP853** (the fallback, always available): a Python function generated from the
  same table (straight-line arithmetic on floats; the generated source contains only
  variable names, integer exponents and float literals produced here, never user text),
  stepped with ``scipy.integrate.DOP853`` and dense output; sections are located by Brent's
  method on the dense output.

Poincaré sections (the planes g = g0 of the Andoyer–Deprit angle g, Section 2.3) are
located by events defined in :mod:`symtop.bodies.sections`; the attitude and tangent flows are
in :mod:`symtop.bodies.extended`.

Every run reports the drift max|I(t) − I(0)| of every integral it was given: the energy H,
the Casimirs (M, γ) and γ², and the top's additional integral.  Floating point here only ever
*witnesses*; nothing in this module decides a claim.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

from symtop.bodies.canonical import bracket_root
from symtop.bodies.sections import (
    FirstReturn,
    Section,
    _angle_diff,
    cylinder,
    section_event,
    section_side,
)
from symtop.bodies.top import Top

PHASE_NAMES = ("M1", "M2", "M3", "g1", "g2", "g3")

Monomials = tuple[tuple[tuple[int, ...], Fraction], ...]


def _frac(v) -> Fraction:
    """An exact rational from an int, a Fraction, a 'p/q' or decimal string, or a sympy Rational."""
    if isinstance(v, Fraction):
        return v
    if isinstance(v, int):
        return Fraction(v)
    if isinstance(v, float):
        return Fraction(v)
    if isinstance(v, str):
        return Fraction(v.strip())
    p, q = getattr(v, "p", None), getattr(v, "q", None)
    if p is not None and q is not None:
        return Fraction(int(p), int(q))
    raise TypeError(f"not a rational number: {v!r}")


def monomials(p, values: Mapping[str, Fraction]) -> Monomials:
    """The polynomial ``p`` (a ring element whose first six generators are the phase
    variables) with every further generator replaced by its exact value: a tuple of
    (exponents over the phase variables, coefficient)."""
    names = [str(s) for s in p.ring.symbols]
    if tuple(names[:6]) != PHASE_NAMES:
        raise ValueError(f"the first six generators must be {PHASE_NAMES}")
    missing = [n for n in names[6:] if n not in values]
    out: dict[tuple[int, ...], Fraction] = {}
    for mon, coeff in p.terms():
        used = [names[6 + i] for i, e in enumerate(mon[6:]) if e]
        if any(n in missing for n in used):
            raise ValueError(
                f"no value given for the parameter(s) {sorted(set(used) & set(missing))}"
            )
        c = Fraction(int(coeff.numerator), int(coeff.denominator))
        for i, e in enumerate(mon[6:]):
            if e:
                c *= values[names[6 + i]] ** e
        key = tuple(mon[:6])
        out[key] = out.get(key, Fraction(0)) + c
    return tuple(sorted((k, v) for k, v in out.items() if v != 0))


def _term_src(exps: tuple[int, ...]) -> str:
    parts = []
    for name, e in zip(PHASE_NAMES, exps):
        parts.extend([name] * e)
    return "*".join(parts)


def _poly_src(mons: Monomials) -> str:
    if not mons:
        return "0.0"
    out = []
    for exps, c in mons:
        t = _term_src(exps)
        cf = repr(float(c))
        out.append(f"({cf})*{t}" if t else f"({cf})")
    return " + ".join(out)


def _compile_numpy(polys: Sequence[Monomials], fname: str) -> Callable:
    """A Python function ``f(y) -> list[float]`` evaluating the given monomial tables.

    The source is generated from the tables alone (phase-variable names, integer exponents and
    ``repr`` of Python floats); nothing typed by a user reaches ``compile``."""
    lines = [f"def {fname}(y):", "    M1, M2, M3, g1, g2, g3 = y[0], y[1], y[2], y[3], y[4], y[5]"]
    lines.append("    return [" + ", ".join(_poly_src(p) for p in polys) + "]")
    src = "\n".join(lines) + "\n"
    scope: dict = {}
    exec(compile(src, f"<symtop.flows:{fname}>", "exec"), {"__builtins__": {}}, scope)  # noqa: S102
    return scope[fname]


@dataclass(frozen=True)
class System:
    """An Euler–Poisson flow with numeric parameters: the vector field and the integrals,
    each as a monomial table (exact rational coefficients)."""

    name: str
    values: tuple[tuple[str, Fraction], ...]
    vector_field: tuple[Monomials, ...]
    integrals: tuple[tuple[str, Monomials], ...]
    _rhs: Callable = field(repr=False, compare=False, default=None)
    _ints: Callable = field(repr=False, compare=False, default=None)

    def rhs(self, t: float, y) -> list:
        """ẋ = {x, H} at the state ``y`` (floats)."""
        return self._rhs(y)

    def integral_values(self, y) -> list[float]:
        return self._ints(y)

    @property
    def integral_names(self) -> tuple[str, ...]:
        return tuple(n for n, _ in self.integrals)


def system(
    top: Top, values: Mapping[str, object] | None = None, extra: Mapping | None = None
) -> System:
    """The flow of ``top.H`` (from the bracket) with the top's parameters set to ``values``
    (exact rationals: ints, 'p/q' strings, Fractions).  The integrals reported are H, the
    Casimirs (M, γ) and |γ|², the top's own integrals, and ``extra`` (name → ring element)."""
    vals = {k: _frac(v) for k, v in (values or {}).items()}
    fieldp = top.poisson.vector_field(top.H)
    c1, c2 = top.casimirs
    ints = [("H", top.H), ("(M,g)", c1), ("g^2", c2)] + list(top.integrals.items())
    ints += list((extra or {}).items())
    f = tuple(monomials(p, vals) for p in fieldp)
    it = tuple((n, monomials(p, vals)) for n, p in ints)
    return System(
        top.name,
        tuple(sorted(vals.items())),
        f,
        it,
        _compile_numpy(f, "rhs"),
        _compile_numpy([m for _, m in it], "integrals"),
    )


def _drift(system: System, y0, ys) -> dict[str, float]:
    i0 = np.array(system.integral_values(y0))
    out = {n: 0.0 for n in system.integral_names}
    for y in ys:
        d = np.abs(np.array(system.integral_values(y)) - i0)
        for n, v in zip(system.integral_names, d):
            if v > out[n]:
                out[n] = float(v)
    return out


def heyoka_available() -> bool:
    try:
        import heyoka  # noqa: F401
    except ImportError:
        return False
    return True


def default_method() -> str:
    """'heyoka' when installed (the measured choice, benchmarks/bench_experiments.py), else 'dop853'."""
    return "heyoka" if heyoka_available() else "dop853"


# --- heyoka -----------------------------------------------------------------------------------


def _hy_poly(mons: Monomials, xs):
    import heyoka as hy

    terms = []
    for exps, c in mons:
        t = hy.expression(float(c))
        for v, e in zip(xs, exps):
            for _ in range(e):
                t = t * v
        terms.append(t)
    if not terms:
        return hy.expression(0.0)
    return hy.sum(terms) if len(terms) > 1 else terms[0]


def _hy_event_expr(xs, g0: float):
    import heyoka as hy

    M1, M2, M3, g1, g2, g3 = xs
    S = g1 * M2 - g2 * M1
    C = M3 * (g1 * M1 + g2 * M2) - (M1 * M1 + M2 * M2) * g3
    cg, sg = math.cos(g0), math.sin(g0)
    if abs(cg) < 1e-15:
        return -C * sg
    if abs(sg) < 1e-15:
        return S * cg
    G = hy.sqrt(M1 * M1 + M2 * M2 + M3 * M3)
    return G * S * cg - C * sg


class HeyokaIntegrator:
    """A heyoka ``taylor_adaptive`` for a :class:`System`, reused across initial conditions;
    :meth:`sections` integrates ``batch`` orbits at once (``taylor_adaptive_batch``, SIMD)."""

    def __init__(self, sys: System, tol: float = 1e-15, g0: float | None = None, batch: int = 1):
        import heyoka as hy

        # the event root finder logs benign domain warnings to stderr; keep errors only
        hy.set_logger_level_error()
        self.system, self.g0, self.tol, self.batch = sys, g0, tol, batch
        xs = hy.make_vars(*PHASE_NAMES)
        eqs = [(x, _hy_poly(m, xs)) for x, m in zip(xs, sys.vector_field)]
        self._hits: list = []
        hits = self._hits
        nt = []
        if batch == 1:
            if g0 is not None:

                def cb(ta, t, d_sgn):
                    ta.update_d_output(t)
                    hits.append((0, t, ta.d_output.copy()))

                ev = hy.nt_event(_hy_event_expr(xs, g0), cb, direction=hy.event_direction.positive)
                nt = [ev]
            self.ta = hy.taylor_adaptive(eqs, [0.0] * 6, tol=tol, nt_events=nt)
        else:
            if g0 is not None:

                def cbb(ta, t, d_sgn, i):
                    tt = np.array(ta.time, dtype=float)
                    tt[i] = t
                    ta.update_d_output(tt)
                    hits.append((i, t, ta.d_output[:, i].copy()))

                ev = hy.nt_event_batch(
                    _hy_event_expr(xs, g0), cbb, direction=hy.event_direction.positive
                )
                nt = [ev]
            self.ta = hy.taylor_adaptive_batch(eqs, np.zeros((6, batch)), tol=tol, nt_events=nt)

    def _reset(self, y0s):
        ys = np.asarray(y0s, dtype=float).reshape(-1, 6)
        if self.batch == 1:
            self.ta.time = 0.0
            self.ta.state[:] = ys[0]
        else:
            self.ta.set_time(0.0)
            self.ta.state[:] = ys.T
        self._hits.clear()

    def trajectory(self, y0, times) -> np.ndarray:
        """States at the given times (single orbit, scalar integrator)."""
        if self.batch != 1:
            raise ValueError("trajectory() needs batch = 1")
        self._reset([y0])
        res = self.ta.propagate_grid(np.asarray(times, dtype=float))
        return np.array(res[-1]) if isinstance(res, tuple) else np.array(res)

    def sections(self, y0s, n_crossings: int, t_max: float) -> list[Section]:
        """For each start, its first ``n_crossings`` crossings of g = g0 (g increasing),
        integrating ``batch`` orbits at a time until each has enough or t reaches ``t_max``."""
        import heyoka as hy

        y0s = [np.asarray(y[:6], dtype=float) for y in y0s]
        out: list[Section] = []
        B = self.batch
        for k in range(0, len(y0s), B):
            group = y0s[k : k + B]
            pad = group + [group[-1]] * (B - len(group))
            t0 = time.perf_counter()
            self._reset(pad)
            got: list[list] = [[] for _ in range(B)]
            steps, t_now, chunk = 0, 0.0, 64.0
            while min(len(g) for g in got[: len(group)]) < n_crossings and t_now < t_max:
                t_now = min(t_now + chunk, t_max)
                res = self.ta.propagate_until(t_now)
                if B == 1:
                    oc = res[0]
                    steps += int(res[3])
                    if oc not in (hy.taylor_outcome.time_limit, hy.taylor_outcome.success):
                        raise RuntimeError(f"heyoka stopped: {oc}")
                else:
                    steps += max(int(r[3]) for r in self.ta.propagate_res)
                    for r in self.ta.propagate_res:
                        if r[0] not in (hy.taylor_outcome.time_limit, hy.taylor_outcome.success):
                            raise RuntimeError(f"heyoka stopped: {r[0]}")
                for i, th, y in self._hits:
                    if th > 1e-9 and section_side(y, self.g0) > 0:
                        got[i].append((th, y))
                self._hits.clear()
                chunk = min(chunk * 2, 4096.0)
            final = np.array(self.ta.state).reshape(6, -1).T if B > 1 else [np.array(self.ta.state)]
            dt = (time.perf_counter() - t0) / len(group)
            for i, y0 in enumerate(group):
                g = sorted(got[i], key=lambda p: p[0])[:n_crossings]
                ys = np.array([y for _, y in g]).reshape(-1, 6)
                pts = np.array([cylinder(y) for y in ys]).reshape(-1, 2)
                drift = _drift(self.system, y0, list(ys) + [final[i]])
                out.append(
                    Section(np.array([t for t, _ in g]), ys, pts, drift, t_now, "heyoka", dt, steps)
                )
        return out

    def section(self, y0, n_crossings: int, t_max: float) -> Section:
        """Integrate until ``n_crossings`` crossings of g = g0 (g increasing) or ``t_max``."""
        return self.sections([y0], n_crossings, t_max)[0]


# --- scipy DOP853 ------------------------------------------------------------------------------


class Dop853Integrator:
    """scipy's DOP853 on the generated right-hand side; sections by Brent on the dense output."""

    def __init__(self, sys: System, tol: float = 1e-13, g0: float | None = None):
        self.system, self.g0 = sys, g0
        # DOP853 refuses rtol below 100 ε; atol is taken as given
        self.rtol, self.atol = max(tol, 2.3e-14), tol
        rhs = sys._rhs
        self._f = lambda t, y: rhs(y)

    def _solver(self, y0, t_max):
        from scipy.integrate import DOP853

        return DOP853(
            self._f, 0.0, np.asarray(y0[:6], dtype=float), t_max, rtol=self.rtol, atol=self.atol
        )

    def trajectory(self, y0, times) -> np.ndarray:
        grid = np.asarray(times, dtype=float)
        s = self._solver(y0, float(grid[-1]) if len(grid) else 0.0)
        out, k = [], 0
        while k < len(grid) and grid[k] <= s.t:
            out.append(np.asarray(y0[:6], dtype=float))
            k += 1
        while k < len(grid):
            s.step()
            if s.status == "failed":
                raise RuntimeError("DOP853 failed")
            d = s.dense_output()
            while k < len(grid) and grid[k] <= s.t:
                out.append(d(grid[k]))
                k += 1
        return np.array(out)

    def sections(self, y0s, n_crossings: int, t_max: float) -> list[Section]:
        return [self.section(y, n_crossings, t_max) for y in y0s]

    def section(self, y0, n_crossings: int, t_max: float) -> Section:
        t0 = time.perf_counter()
        g0 = self.g0
        s = self._solver(y0, t_max)
        y0 = np.asarray(y0[:6], dtype=float)
        e_prev = section_event(y0, g0)
        times, states, samples = [], [], [y0]
        steps = 0
        while len(times) < n_crossings and s.status == "running":
            t_prev = s.t
            s.step()
            steps += 1
            if s.status == "failed":
                raise RuntimeError("DOP853 failed")
            e_new = section_event(s.y, g0)
            if e_prev < 0 <= e_new:
                d = s.dense_output()
                th = bracket_root(lambda t, d=d: section_event(d(t), g0), t_prev, s.t)
                y = d(th)
                if th > 1e-9 and section_side(y, g0) > 0:
                    times.append(th)
                    states.append(y)
            e_prev = e_new
            if steps % 64 == 0:
                samples.append(s.y.copy())
        samples.append(s.y.copy())
        ys = np.array(states).reshape(-1, 6)
        pts = np.array([cylinder(y) for y in ys]).reshape(-1, 2)
        drift = _drift(self.system, y0, list(ys) + samples)
        return Section(
            np.array(times), ys, pts, drift, float(s.t), "dop853", time.perf_counter() - t0, steps
        )


def integrator(
    sys: System, method: str | None = None, tol: float | None = None, g0=None, batch: int = 1
):
    """An integrator for ``sys``: 'heyoka' (default when installed) or 'dop853'.  ``batch``
    (heyoka only): orbits integrated together by :meth:`HeyokaIntegrator.sections`."""
    method = method or default_method()
    if method == "heyoka":
        return HeyokaIntegrator(sys, tol if tol is not None else 1e-15, g0, batch)
    if method == "dop853":
        return Dop853Integrator(sys, tol if tol is not None else 1e-13, g0)
    raise ValueError(f"unknown integrator {method!r} (heyoka, dop853)")


def section(
    sys: System,
    y0,
    g0: float,
    n_crossings: int,
    t_max: float = 1e7,
    method: str | None = None,
    tol: float | None = None,
) -> Section:
    """The crossings of g = g0 (g increasing) of the orbit through ``y0``."""
    return integrator(sys, method, tol, g0).section(y0, n_crossings, t_max)


def simd_batch() -> int:
    """heyoka's recommended SIMD batch size (1 without heyoka)."""
    if not heyoka_available():
        return 1
    import heyoka as hy

    return int(hy.recommended_simd_size())


def sections(
    sys: System,
    y0s,
    g0: float,
    n_crossings: int,
    t_max: float = 1e7,
    method: str | None = None,
    tol: float | None = None,
) -> list[Section]:
    """Sections of several orbits (heyoka integrates a SIMD batch of them at once)."""
    method = method or default_method()
    batch = simd_batch() if method == "heyoka" and len(y0s) > 1 else 1
    return integrator(sys, method, tol, g0, batch).sections(y0s, n_crossings, t_max)


def first_return(
    sys: System,
    y0,
    g0: float,
    lift: Callable[[float, float], np.ndarray | None] | None = None,
    jacobian: bool = False,
    eps: float = 1e-6,
    method: str | None = None,
    tol: float | None = None,
    t_max: float = 1e3,
    integ=None,
) -> FirstReturn:
    """The first return of ``y0`` (a point on g = g0) to the section.  For the Jacobian,
    ``lift(l, L/G)`` must return the state on the same level (h, c) and section near y0."""
    integ = integ or integrator(sys, method, tol, g0)
    p0 = cylinder(y0)

    def ret(y):
        s = integ.section(y, 1, t_max)
        if len(s.points) == 0:
            raise RuntimeError("no return to the section before t_max")
        return s.points[0], s.times[0]

    p1, t1 = ret(y0)
    dist = math.hypot(_angle_diff(p1[0], p0[0]), p1[1] - p0[1])
    J = None
    if jacobian:
        if lift is None:
            raise ValueError("the Jacobian needs a lift (l, L/G) -> state")
        cols = []
        for k in range(2):
            img = []
            for sgn in (1, -1):
                q = [p0[0], p0[1]]
                q[k] += sgn * eps
                y = lift(q[0], q[1])
                if y is None:
                    raise RuntimeError("the perturbed point leaves the level")
                img.append(ret(y)[0])
            cols.append(
                (_angle_diff(img[0][0], img[1][0]) / (2 * eps), (img[0][1] - img[1][1]) / (2 * eps))
            )
        J = ((cols[0][0], cols[1][0]), (cols[0][1], cols[1][1]))
    return FirstReturn(
        (float(p0[0]), float(p0[1])), (float(p1[0]), float(p1[1])), float(t1), dist, J
    )
