"""The periodic solutions of the Appelrot classes on a Poincaré section, and their 30-digit
witness (Section 2.3, 3.2; the portraits k2, k3, gb2, gb3).

The exact critical families of :mod:`symtop.theory.bifurcation.stability` (points on the
reversor slices S = {M2 = γ2 = 0}, S'' = {M3 = γ3 = 0} and β², β² < 0 elliptic) are solved for
the portrait's (h, c) numerically (explicit equations below, roots to double precision); the
orbit through each point is followed to the section g = g0 and checked to close up there after
k ≤ 6 crossings (a fixed point of the k-th return map); the trace of the return map's Jacobian
gives elliptic (|tr| < 2) or hyperbolic (|tr| > 2), compared with the sign of β².  Each
distinct periodic solution is then polished to 34 digits, its period found by Newton on the
hyperplane orthogonal to the flow, and the trace of its monodromy computed (heyoka real128, or
the mpmath Taylor series of :mod:`symtop.bodies.numeric`).  Floating point here only ever
*witnesses*; the claims are in :mod:`symtop.paper.sec2_3_andoyer`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cache

import mpmath as mp
import numpy as np
import sympy as sp

from symtop.bodies import canonical as cn
from symtop.bodies import numeric

__all__ = [
    "WDPS",
    "OrbitWitness",
    "PeriodicPoint",
    "family_points",
    "gc_family_points",
    "kovalevskaya_family_points",
    "orbit_checks",
    "orbit_witness",
    "periodic_points",
    "q_flow",
]


@dataclass
class PeriodicPoint:
    """A periodic solution of an Appelrot class met on the section."""

    family: str  # the family of theory.bifurcation.stability ("IV (S)", "II", …)
    start: list  # the family point (M, γ) solving H = h, (M, γ) = c
    beta2: float | None  # β² at the family point (None: no exact stability, class I)
    exact_kind: str | None  # "elliptic" (β² < 0) / "hyperbolic" (β² > 0)
    section_states: list = field(default_factory=list)  # its k crossings of g = g0
    points: list = field(default_factory=list)  # (l, L/G) of each crossing
    k: int | None = None  # crossings per period (None: does not close within 6)
    closing: float | None = None  # |y_k − y_0| in the state space
    trace: float | None = None
    det: float | None = None
    section_kind: str | None = None
    polish: object = None  # dps -> (state, values): the family point at high precision

    @property
    def agrees(self) -> bool | None:
        if self.exact_kind is None or self.section_kind in (None, "parabolic"):
            return None
        return self.exact_kind == self.section_kind


def _scan_roots(f, lo: float, hi: float, n: int = 800) -> list[float]:
    xs = [lo + (hi - lo) * i / n for i in range(n + 1)]
    vs = [f(x) for x in xs]
    out = []
    for a, b, fa, fb in zip(xs, xs[1:], vs, vs[1:]):
        if fa == 0:
            out.append(a)  # a root on the grid itself
        elif math.isfinite(fa) and math.isfinite(fb) and fa * fb < 0:
            out.append(cn.bracket_root(f, a, b, fa, fb))
    if vs and vs[-1] == 0:
        out.append(xs[-1])
    return out


def _families(top_name: str, h, c, lib) -> list[tuple[str, object, tuple[float, float]]]:
    """The critical families as (name, point(p) -> (state, β²-values) or None, p-range), with
    numbers of ``lib`` (math for scanning, mpmath for polishing); (M, γ) = c is built in."""
    sq = lib.sqrt

    def circ(a, sb):
        v = 1 - a * a
        return None if v < 0 else sb * sq(v)

    if top_name == "goryachev-chaplygin":
        return _gc_families(circ)
    fams = []
    for sb in (1, -1):
        fams += _kovalevskaya_families(c, sq, circ, sb)
    return fams


def _gc_families(circ) -> list[tuple[str, object, tuple[float, float]]]:
    """Goryachev–Chaplygin II, III: M = ρ(−b, 0, a), γ = (a, 0, b), a = A(ρ)."""
    fams = []
    for name, A in (
        ("II", lambda r: (1 + r * r) / (3 * r * r - 1)),
        ("III", lambda r: (1 - r * r) / (1 + 3 * r * r)),
    ):
        for sb in (1, -1):

            def pt(r, A=A, sb=sb):
                a = A(r)
                b = circ(a, sb)
                return (
                    None
                    if b is None
                    else ([-r * b, 0 * r, r * a, a, 0 * r, b], {"rho": r, "a": a, "b": b})
                )

            fams += [(name, pt, (-6.0, -1e-3)), (name, pt, (1e-3, 6.0))]
    return fams


def _kovalevskaya_families(c, sq, circ, sb: int) -> list[tuple[str, object, tuple[float, float]]]:
    """The Kovalevskaya families II+III, IV, I (Delone) on the sheet of sign ``sb`` of γ."""
    fams = []

    # II+III (S): M = cγ, γ = (a, 0, b)
    def p1(a, sb=sb):
        b = circ(a, sb)
        return None if b is None else ([c * a, 0 * a, c * b, a, 0 * a, b], {"c": c, "a": a, "b": b})

    fams.append(("II+III (S)", p1, (-1.0, 1.0)))
    if abs(c) > 1e-14:
        # II+III (S''): M1 = ca − b²/c, M2 = cb + ab/c, M3 = 0, γ = (a, b, 0)
        def p2(a, sb=sb):
            b = circ(a, sb)
            if b is None:
                return None
            st = [c * a - b * b / c, c * b + a * b / c, 0 * a, a, b, 0 * a]
            return st, {"c": c, "a": a, "b": b}

        fams.append(("II+III (S'')", p2, (-1.0, 1.0)))

    # IV (S''): M = (t, 0, 0), γ = (a, b, 0), a = c/t
    def p3(t, sb=sb):
        a = c / t
        b = circ(a, sb)
        return None if b is None else ([t, 0 * t, 0 * t, a, b, 0 * t], {"t": t, "a": a, "b": b})

    fams += [("IV (S'')", p3, (-6.0, -1e-3)), ("IV (S'')", p3, (1e-3, 6.0))]
    for sa_ in (1, -1):
        # IV (S): M = (t, 0, −b/t), γ = (a, 0, b), a² + t²a − (1 + ct) = 0
        def p4(t, sb=sb, sa_=sa_):
            d = t**4 + 4 * (1 + c * t)
            if d < 0:
                return None
            a = (-(t * t) + sa_ * sq(d)) / 2
            b = circ(a, sb)
            return (
                None if b is None else ([t, 0 * t, -b / t, a, 0 * t, b], {"t": t, "a": a, "b": b})
            )

        fams += [("IV (S)", p4, (-6.0, -1e-3)), ("IV (S)", p4, (1e-3, 6.0))]

    # I (Delone, k² = 0): M1 = m, M2 = 0, γ1 = −m²/2, γ3 = ±√(1 − m⁴/4), M3 = (c + m³/2)/γ3
    def p5(m, sb=sb):
        v = 1 - m**4 / 4
        if v <= 1e-18:
            return None
        g3v = sb * sq(v)
        return [m, 0 * m, (c + m**3 / 2) / g3v, -(m**2) / 2, 0 * m, g3v], {"m": m}

    fams.append(("I (Delone)", p5, (-(2**0.5) + 1e-9, 2**0.5 - 1e-9)))
    return fams


def _energy_of(top_name: str):
    k = 2 if top_name == "kovalevskaya" else 4
    return lambda y: (y[0] ** 2 + y[1] ** 2 + k * y[2] ** 2) / 2 - y[3]


def family_points(top_name: str, h: float, c: float, n: int = 1200) -> list[tuple[str, list, dict]]:
    """Points of the critical families with H = h, (M, γ) = c (double precision): (family,
    state, values); ``values["_polish"](dps)`` recomputes the point at ``dps`` digits."""
    H = _energy_of(top_name)
    out = []
    for idx, (name, pt, (lo, hi)) in enumerate(_families(top_name, h, c, math)):

        def eq(p, pt=pt):
            r = pt(p)
            return float("nan") if r is None else H(r[0]) - h

        for p0 in _scan_roots(eq, lo, hi, n):
            st, vals = pt(p0)
            vals = dict(vals)
            vals["_polish"] = _polisher(top_name, h, c, idx, p0)
            out.append((name, [float(v) for v in st], vals))
    return out


def _polisher(top_name, h, c, idx, p0):
    def polish(dps: int = 34):
        with mp.workdps(dps + 6):
            hq, cq = _mp_exact(h), _mp_exact(c)
            _name, pt, _ = _families(top_name, hq, cq, mp)[idx]
            H = _energy_of(top_name)
            p = _mp_bisect(lambda q: _value(pt, H, q) - hq, mp.mpf(repr(float(p0))))
            st, vals = pt(p)
            return [+v for v in st], {k: +v for k, v in vals.items()}

    return polish


def _value(pt, H, q):
    r = pt(q)
    return None if r is None else H(r[0])


def _mp_bisect(f, p0, width="1e-10", steps: int = 120):
    """The root of f near the double-precision root p0, by bisection of a bracket
    p0 ± width·max(1, |p0|) (narrowed until f is defined at both ends and changes sign)."""
    d = mp.mpf(width) * max(1, abs(p0))
    for _ in range(40):
        a, b = p0 - d, p0 + d
        fa, fb = f(a) if f(a) is not None else None, f(b) if f(b) is not None else None
        if fa is not None and fb is not None and fa * fb <= 0:
            break
        d /= 4
    else:
        f0 = f(p0)
        if f0 is not None and abs(f0) < mp.mpf(10) ** (-mp.mp.dps + 4):
            return p0
        raise ArithmeticError("no sign change around the double-precision root")
    if fa == 0:
        return a
    for _ in range(steps):
        m = (a + b) / 2
        fm = f(m)
        if fm is None:
            raise ArithmeticError("the family leaves its domain inside the bracket")
        if fm == 0:
            return m
        if fa * fm < 0:
            b = m
        else:
            a, fa = m, fm
    return (a + b) / 2


def _mp_exact(v) -> mp.mpf:
    """A float portrait parameter read as the short decimal it was typed as (0.3 → 3/10)."""
    q = sp.Rational(repr(float(v)))
    return mp.mpf(int(q.p)) / int(q.q)


def kovalevskaya_family_points(h: float, c: float) -> list[tuple[str, list, dict]]:
    """Points of the Kovalevskaya critical families (x = 1) with H = h, (M, γ) = c."""
    return family_points("kovalevskaya", h, c)


def gc_family_points(h: float) -> list[tuple[str, list, dict]]:
    """Points of the Goryachev–Chaplygin critical families II, III (x = 1, c = 0) with H = h:
    M = ρ(−b, 0, a), γ = (a, 0, b), a = (1 + ρ²)/(3ρ² − 1) (II) or (1 − ρ²)/(1 + 3ρ²) (III)."""
    return family_points("goryachev-chaplygin", h, 0.0)


def _beta2(top_name: str, family: str, vals: dict) -> float | None:
    from symtop.theory.bifurcation import stability as st

    fams = st.kovalevskaya_families() if top_name == "kovalevskaya" else st.chaplygin_families()
    d = fams.get(family)
    if d is None or d.get("beta2") is None:
        return None
    e = d["beta2"]
    subs = {s: float(vals[s.name]) for s in e.free_symbols if s.name in vals}
    try:
        return float(e.subs(subs))
    except (TypeError, ZeroDivisionError):
        return None


def periodic_points(
    top_name: str,
    h: float,
    c: float,
    g0: float,
    method: str | None = None,
    tol: float = 1e-7,
    max_k: int = 6,
) -> list[PeriodicPoint]:
    """The Appelrot periodic solutions at (h, c) that cross g = g0, each checked as a fixed
    point of the k-th return map (k ≤ max_k) with its section stability."""
    from symtop.bodies import flows, sections

    top, fam_pts = _top_and_family_points(top_name, h, c)
    S = flows.system(top)
    integ = flows.integrator(S, method, g0=g0)
    energy = lambda y: S.integral_values(y)[0]
    found: list[PeriodicPoint] = []
    for family, y, vals in fam_pts:
        b2 = _beta2(top_name, family, vals)
        pp = PeriodicPoint(
            family, y, b2, None if b2 is None else ("elliptic" if b2 < 0 else "hyperbolic")
        )
        pp.polish = vals.get("_polish")
        try:
            first = integ.section(y, 1, 200.0)
        except RuntimeError:
            first = None
        if first is None or len(first.states) == 0:
            continue  # never meets the plane g = g0
        y0 = first.states[0]
        if any(_same_orbit(y0, p) for p in found):
            continue
        ret = integ.section(y0, max_k, 2000.0)
        for k in range(len(ret.states)):
            d = float(np.max(np.abs(ret.states[k] - y0)))
            if d < tol:
                pp.k, pp.closing = k + 1, d
                break
        states = [y0] + [ret.states[i] for i in range((pp.k or 1) - 1)]
        pp.section_states = [list(map(float, s)) for s in states]
        pp.points = [sections.cylinder(s) for s in states]
        # the section's Jacobian is formed for k = 1 only: for k ≥ 2 the central differences
        # through the lift were found unreliable (the perturbed points change sheets)
        if pp.k == 1:
            _section_stability(pp, integ, y0, energy, h, c, g0)
        found.append(pp)
    return found


def _top_and_family_points(top_name: str, h: float, c: float):
    """The top (x = 1) and the points of its critical families at (h, c)."""
    from symtop.bodies import tops

    if top_name == "kovalevskaya":
        return tops.kovalevskaya(x=1), kovalevskaya_family_points(h, c)
    if top_name == "goryachev-chaplygin":
        top = tops.goryachev_chaplygin(x=1)
        return top, (gc_family_points(h) if abs(c) < 1e-14 else [])
    raise ValueError(f"no periodic families for {top_name!r}")


def _section_stability(pp: PeriodicPoint, integ, y0, energy, h: float, c: float, g0: float):
    """The trace and determinant of the first-return map's Jacobian at y0 (lifted back to the
    level (h, c) on the sheet of y0's |M|), and the section kind; unset if the lift fails."""
    G_star = math.sqrt(sum(v * v for v in y0[:3]))

    def lift(lv, u, G_star=G_star):
        cands = cn.lift_to_level(energy, h, c, lv, u, g0)
        if not cands:
            return None
        return min(cands, key=lambda st: abs(math.sqrt(sum(v * v for v in st[:3])) - G_star))

    try:
        J = _return_jacobian(integ, y0, lift, pp.k)
        pp.trace = J[0][0] + J[1][1]
        pp.det = J[0][0] * J[1][1] - J[0][1] * J[1][0]
        tr = pp.trace
        pp.section_kind = (
            "parabolic"
            if abs(abs(tr) - 2) < 1e-4
            else ("elliptic" if abs(tr) < 2 else "hyperbolic")
        )
    except RuntimeError:
        pass


def _same_orbit(y, p: PeriodicPoint) -> bool:
    """y is one of p's section crossings (the same periodic orbit, met again)."""
    return any(
        float(np.max(np.abs(np.asarray(s) - np.asarray(y)))) < 1e-6 for s in p.section_states
    )


def _return_jacobian(integ, y0, lift, k: int, eps: float = 1e-6):
    from symtop.bodies import sections

    def T(y):
        s = integ.section(y, k, 4000.0)
        if len(s.points) < k:
            raise RuntimeError("no k-th return")
        return s.points[k - 1]

    p0 = sections.cylinder(y0)
    cols = []
    for j in range(2):
        img = []
        for sgn in (1, -1):
            q = list(p0)
            q[j] += sgn * eps
            y = lift(q[0], q[1])
            if y is None:
                raise RuntimeError("the perturbed point leaves the level")
            img.append(T(y))
        dl = math.remainder(img[0][0] - img[1][0], 2 * math.pi) / (2 * eps)
        cols.append((dl, (img[0][1] - img[1][1]) / (2 * eps)))
    return ((cols[0][0], cols[1][0]), (cols[0][1], cols[1][1]))


# --- the 30-digit witness: periodicity and the monodromy of each periodic solution -------------

WDPS = 30


@cache
def _q_integrator(top_name: str):
    """heyoka's Taylor integrator in quadruple precision (real128, tol ≈ 1.9e-34), or None."""
    from symtop.bodies import flows, tops

    if not flows.heyoka_available():
        return None
    import heyoka as hy

    hy.set_logger_level_error()
    top = tops.kovalevskaya(x=1) if top_name == "kovalevskaya" else tops.goryachev_chaplygin(x=1)
    S = flows.system(top)
    xs = hy.make_vars(*flows.PHASE_NAMES)
    eqs = [(x, flows._hy_poly(m, xs)) for x, m in zip(xs, S.vector_field)]
    return hy.taylor_adaptive(eqs, [hy.real128(0)] * 6, fp_type=hy.real128, compact_mode=True)


def _A(top_name: str) -> tuple:
    return (1, 1, 2) if top_name == "kovalevskaya" else (1, 1, 4)


def q_flow(top_name: str, y0, T) -> list:
    """The state at time T from y0 (mpf), 34 digits: heyoka real128 when installed, else the
    mpmath Taylor series of symtop.bodies.numeric (Def1 coded independently)."""
    ta = _q_integrator(top_name)
    if ta is None:
        base = numeric.euler_poisson_rhs(_A(top_name), (1, 0, 0))

        # the flow on all of R⁶: the monodromy's difference quotients leave |γ| = 1 by 1e-15
        def rhs(t, y):
            return base(t, y)

        return numeric.trajectory(rhs, y0, [T], dps=WDPS + 2)[0]
    import heyoka as hy

    ta.time = hy.real128(0)
    ta.state[:] = [hy.real128(mp.nstr(v, 40)) for v in y0]
    ta.propagate_until(hy.real128(mp.nstr(T, 40)))
    return [mp.mpf(str(v)) for v in ta.state]


@dataclass
class OrbitWitness:
    family: str
    period: mp.mpf
    residual: mp.mpf  # |y(T) − y(0)|
    trace: mp.mpf  # tr(monodromy) − 4 = λ + 1/λ
    kind: str  # from the monodromy
    exact_kind: str | None
    section_kind: str | None


def orbit_witness(top_name: str, pp: PeriodicPoint, period_guess: float) -> OrbitWitness:
    """Polish the family point to 34 digits, the period by Newton on the hyperplane through it
    orthogonal to the flow, and the trace of the monodromy by forward differences."""
    with mp.workdps(WDPS + 6):
        y0, _vals = pp.polish(WDPS + 4)
        rhs = numeric.euler_poisson_rhs(_A(top_name), (1, 0, 0))
        f0 = rhs(0, y0)
        T = mp.mpf(repr(period_guess))
        for _ in range(20):
            yT = q_flow(top_name, y0, T)
            fT = rhs(0, yT)
            e = mp.fsum((u - v) * w for u, v, w in zip(yT, y0, f0))
            dT = e / mp.fsum(u * w for u, w in zip(fT, f0))
            T -= dT
            if abs(dT) < mp.mpf(10) ** (-WDPS):
                break
        yT = q_flow(top_name, y0, T)
        res = mp.sqrt(mp.fsum((u - v) ** 2 for u, v in zip(yT, y0)))
        # forward differences at δ = 1e-15: truncation O(δ), rounding O(1e-34/δ), both far
        # below what separates |λ + 1/λ| from 2 here
        d = mp.mpf(10) ** -15
        tr = mp.mpf(0)
        for j in range(6):
            yp = list(y0)
            yp[j] += d
            tr += (q_flow(top_name, yp, T)[j] - yT[j]) / d
        lam = tr - 4
        kind = "elliptic" if abs(lam) < 2 else "hyperbolic"
        return OrbitWitness(pp.family, +T, +res, +lam, kind, pp.exact_kind, pp.section_kind)


def _period_guess(top_name: str, y0: list) -> float | None:
    """The first return time of y0 to itself (double precision, dense grid, hyperplane)."""
    from symtop.bodies import flows, tops

    top = tops.kovalevskaya(x=1) if top_name == "kovalevskaya" else tops.goryachev_chaplygin(x=1)
    S = flows.system(top)
    ts = np.arange(0.0, 80.0, 0.01)
    Y = flows.integrator(S).trajectory(y0, ts)
    f0 = np.array(S.rhs(0, y0))
    e = (Y - np.asarray(y0)) @ f0
    dist = np.linalg.norm(Y - np.asarray(y0), axis=1)
    for i in range(30, len(ts) - 1):
        if e[i] < 0 <= e[i + 1] and dist[i + 1] < 0.3:
            return float(ts[i] + 0.01 * (-e[i]) / (e[i + 1] - e[i]))
    return None


@cache
def orbit_checks(top_name: str, h: float, c: float, g0: float) -> tuple:
    """(periodic point, 30-digit OrbitWitness or None) for each distinct periodic solution with
    exact stability at (h, c) on g = g0 — computed once per process (the statement's
    convention is applied afterwards, so a perturbed statement costs nothing more)."""
    out = []
    seen = set()
    for p in periodic_points(top_name, h, c, g0):
        if p.k is None or p.exact_kind is None or p.polish is None:
            continue
        key = (p.family, round(p.trace or 0.0, 3), round(p.beta2, 6))
        if key in seen:  # a symmetric copy of an orbit already witnessed
            continue
        seen.add(key)
        T = _period_guess(top_name, p.start)
        out.append((p, None if T is None else orbit_witness(top_name, p, T)))
    return tuple(out)
