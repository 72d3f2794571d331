"""Canonical variables on the symplectic leaf (Section 1 after Def5; the remark of Section 2.3
"For the construction of the phase portraits we use Poincaré sections and Andoyer–Deprit
variables").

The paper states that on the leaf (M, γ) = c, γ² = 1 the bracket Def3 is nondegenerate and can
be written canonically "in Andoyer–Deprit variables (L, G, H, l, g, h)" or in "canonical Euler
variables (θ, φ, ψ, p_θ, p_φ, p_ψ)", but prints no formula for either.  The claims hold the
standard formulas (:mod:`symtop.bodies.canonical`, Borisov–Mamaev's conventions: H = c the
Andoyer variable conjugate to h, p_ψ = c) and decide exactly that they are Darboux coordinates
of e(3) in symtop's sign convention ({M_i, M_j} = −ε_ijk M_k, ẋ = {x, H}): the canonical
brackets {l, L} = {g, G} = 1 (resp. {θ, p_θ} = {φ, p_φ} = 1) of the images of the coordinates
equal the e(3) brackets, and the images lie on the leaf — seventeen ideal memberships modulo
s² + c² = 1 and the defining relations of the square roots and inverses, each with cofactors.
The witness recomputes the pushed-forward Poisson tensor by numerical differentiation (mpmath,
40 digits) at random points of the chart.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, field
from functools import cache

import mpmath as mp
import numpy as np
import sympy as sp

from symtop.algebra import certificates as cert
from symtop.bodies import canonical as cn
from symtop.bodies import numeric
from symtop.claims import Check, Claim, Formula, Witness

DPS = 40


def _decide(chart: cn.Chart):
    def decide(fm: Formula) -> Check:
        d = cn.darboux({k: fm[k] for k in fm}, chart)
        return Check(d.holds, d.certificate)

    return decide


def _witness(chart_key: str):
    """Numerical pushforward J Ω Jᵀ of the canonical tensor (J = ∂(M, γ)/∂(q, p) by mp.diff)
    against the e(3) tensor at the image, and the Casimirs, at five random chart points."""
    chart, _ = cn.CHARTS[chart_key]
    qs = [q for q, _ in chart.pairs]
    ps = [p for _, p in chart.pairs]
    syms = {s.name: s for s in (cn.L, cn.G, cn.l, cn.g, cn.theta, cn.phi, cn.ptheta, cn.pphi)}

    def witness(fm: Formula) -> Witness:
        names = qs + ps + ["c"]
        args = [syms[n] for n in qs + ps] + [cn.c]
        fs = [sp.lambdify(args, fm[k], modules="mpmath") for k in cn.PHASE6]
        rng = random.Random(12)
        worst = mp.mpf(0)
        with mp.workdps(DPS):
            for _ in range(5):
                if chart_key == "andoyer":
                    Gv = mp.mpf(rng.randint(1500, 2500)) / 1000
                    pt = {
                        "l": mp.mpf(rng.randint(1, 6000)) / 1000,
                        "g": mp.mpf(rng.randint(1, 6000)) / 1000,
                        "L": Gv * rng.randint(-900, 900) / 1000,
                        "G": Gv,
                        "c": Gv * rng.randint(-900, 900) / 1000,
                    }
                else:
                    pt = {
                        "theta": mp.mpf(rng.randint(300, 2800)) / 1000,
                        "phi": mp.mpf(rng.randint(1, 6000)) / 1000,
                        "p_theta": mp.mpf(rng.randint(-900, 900)) / 1000,
                        "p_phi": mp.mpf(rng.randint(-900, 900)) / 1000,
                        "c": mp.mpf(rng.randint(-900, 900)) / 1000,
                    }
                vals = [pt[n] for n in names]
                x = [f(*vals) for f in fs]
                J = []
                for f in fs:
                    row = []
                    for j in range(4):

                        def fj(t, f=f, j=j, vals=vals):
                            v = list(vals)
                            v[j] = t
                            return f(*v)

                        row.append(mp.diff(fj, vals[j]))
                    J.append(row)
                # canonical tensor in (q1, q2, p1, p2): {q_i, p_i} = 1
                M = x[:3]
                gm = x[3:]
                eps = {(0, 1, 2): 1, (1, 2, 0): 1, (2, 0, 1): 1, (1, 0, 2): -1, (2, 1, 0): -1}
                eps[(0, 2, 1)] = -1
                for a in range(6):
                    for b in range(6):
                        push = sum(J[a][i] * J[b][i + 2] - J[a][i + 2] * J[b][i] for i in range(2))
                        ex = mp.mpf(0)
                        for (i, j, k), s in eps.items():
                            if a < 3 and b < 3 and (a, b) == (i, j):
                                ex = -s * M[k]
                            if a < 3 <= b and (a, b - 3) == (i, j):
                                ex = -s * gm[k]
                            if b < 3 <= a and (b, a - 3) == (i, j):
                                ex = s * gm[k]
                        worst = max(worst, abs(push - ex))
                worst = max(
                    worst,
                    abs(sum(m * q for m, q in zip(M, gm)) - pt["c"]),
                    abs(sum(q * q for q in gm) - 1),
                )
            tol = mp.mpf(10) ** (10 - DPS)
            return Witness(
                "pushforward of the canonical tensor (mp.diff) at 5 random chart points",
                DPS,
                mp.nstr(worst, 5),
                mp.nstr(tol, 3),
                bool(worst <= tol),
                f"{chart.name}: max |J Ω Jᵀ − Π_e(3)| and Casimir residuals",
            )

    return witness


_LEAF = r"""When bracket (\ref{Def3}) is restricted on the common level of integrals
$F_1$ and $F_2$, it becomes nondegenerate, and Darboux theorem
(\cite{BorMam2}) implies that the bracket can be represented in the usual
canonical form in certain symplectic coordinates. For the various purposes
it is possible to use both canonical Euler variables
$(\theta,\vfi,\psi,p_\theta,p_\vfi,p_\psi)$ and Andoyer\f Deprit variables
$(L, G, H, l, g, h)$. In both cases on the symplectic leaf defined by
$p_\psi=\const$ (respectively, $H =\const$) we obtain the canonical system
with two degrees of freedom."""

CLAIMS = [
    Claim(
        id="sec2.3.andoyer.darboux",
        label=None,
        section="2.3",
        title="Andoyer–Deprit variables are Darboux coordinates on the leaf (M, γ) = c, γ² = 1",
        printed_latex=_LEAF,
        printed=Formula(cn.andoyer_formulas()),
        decide=_decide(cn.ANDOYER),
        statement="With M = (R sin l, R cos l, L), γ = (c/G) M/G + (Q/G)(cos g e₁ + sin g e₂) "
        "(R = √(G² − L²), Q = √(G² − c²)), the canonical bracket {l, L} = {g, G} = 1 maps onto the "
        "e(3) bracket restricted to (M, γ) = c, γ² = 1; the portraits' coordinates are (l, L/G).",
        conventions=(
            "the paper prints no formulas: standard Andoyer–Deprit (Borisov–Mamaev), H = c",
            "e(3): {M_i, M_j} = −ε_ijk M_k, {M_i, γ_j} = −ε_ijk γ_k (brackets.LiePoisson)",
            "sections: g = const, coordinates (l, L/G) (Section 2.3 remark)",
        ),
        hypotheses=("G > |L|, G > |c|",),
        method="ideal membership of the 15 bracket identities and the 2 Casimirs, modulo "
        "s² + c² − 1, R² − (G² − L²), Q² − (G² − c²), R R⁻¹ − 1, Q Q⁻¹ − 1, G G⁻¹ − 1",
        expected="verified",
        witness=_witness("andoyer"),
        tags=("canonical", "experiments"),
    ),
    Claim(
        id="sec1.euler.darboux",
        label=None,
        section="1.1",
        title="Canonical Euler variables are Darboux coordinates on the leaf p_ψ = c, γ² = 1",
        printed_latex=_LEAF,
        printed=Formula(cn.euler_formulas()),
        decide=_decide(cn.EULER),
        statement="With γ = (sin θ sin φ, sin θ cos φ, cos θ), M1 = ((c − p_φ cos θ)/sin θ) sin φ "
        "+ p_θ cos φ, M2 = ((c − p_φ cos θ)/sin θ) cos φ − p_θ sin φ, M3 = p_φ, the canonical "
        "bracket {θ, p_θ} = {φ, p_φ} = 1 maps onto the e(3) bracket on (M, γ) = c, γ² = 1.",
        conventions=(
            "the paper prints no formulas: standard Euler angles (φ proper rotation, θ nutation)",
            "e(3): {M_i, M_j} = −ε_ijk M_k, {M_i, γ_j} = −ε_ijk γ_k (brackets.LiePoisson)",
        ),
        hypotheses=("sin θ ≠ 0",),
        method="ideal membership of the 15 bracket identities and the 2 Casimirs, modulo "
        "s² + c² − 1 (θ, φ) and sin θ · (sin θ)⁻¹ − 1",
        expected="verified",
        witness=_witness("euler"),
        tags=("canonical",),
    ),
]


# --- the periodic solutions of the Appelrot classes on a portrait (Section 2.3, 3.2) -----------
#
# The exact critical families of symtop.theory.bifurcation.stability (points on the reversor
# slices S = {M2 = γ2 = 0}, S'' = {M3 = γ3 = 0} and β², β² < 0 elliptic) are solved for the
# portrait's (h, c) numerically (explicit equations below, roots to double precision); the orbit
# through each point is followed to the section g = g0 and checked to close up there after
# k ≤ 6 crossings (a fixed point of the k-th return map); the trace of the return map's Jacobian
# gives elliptic (|tr| < 2) or hyperbolic (|tr| > 2), compared with the sign of β².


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

    fams = []
    if top_name == "goryachev-chaplygin":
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
    for sb in (1, -1):
        # II+III (S): M = cγ, γ = (a, 0, b)
        def p1(a, sb=sb):
            b = circ(a, sb)
            return (
                None
                if b is None
                else ([c * a, 0 * a, c * b, a, 0 * a, b], {"c": c, "a": a, "b": b})
            )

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
                    None
                    if b is None
                    else ([t, 0 * t, -b / t, a, 0 * t, b], {"t": t, "a": a, "b": b})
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
    from symtop.bodies import flows, sections, tops

    if top_name == "kovalevskaya":
        top, fam_pts = tops.kovalevskaya(x=1), kovalevskaya_family_points(h, c)
    elif top_name == "goryachev-chaplygin":
        top = tops.goryachev_chaplygin(x=1)
        fam_pts = gc_family_points(h) if abs(c) < 1e-14 else []
    else:
        raise ValueError(f"no periodic families for {top_name!r}")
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
            G_star = math.sqrt(sum(v * v for v in y0[:3]))

            def lift(lv, u, G_star=G_star):
                cands = cn.lift_to_level(energy, h, c, lv, u, g0)
                if not cands:
                    return None
                return min(
                    cands, key=lambda st: abs(math.sqrt(sum(v * v for v in st[:3])) - G_star)
                )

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
        found.append(pp)
    return found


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
def _orbit_checks(top_name: str, h: float, c: float, g0: float) -> tuple:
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


def witness_portraits(top_name: str, g0: float):
    """Each Appelrot periodic solution met on the section at every energy of the formula: a
    fixed point of the k-th return map (double precision, closing ≤ 1e-7), periodic at 30
    digits (|y(T) − y(0)| ≤ 1e-25), and elliptic/hyperbolic alike from the monodromy (30
    digits), from the section's return map and from the exact β² read with the formula's
    convention ``elliptic_sign`` (−1: elliptic iff β² < 0, as proven)."""

    def witness(fm: Formula) -> Witness:
        c = float(fm["c"])
        sign = int(fm["elliptic_sign"])
        hs = [float(fm[k]) for k in fm if k.startswith("h")]
        ok, worst, parts = True, mp.mpf(0), []
        for h in hs:
            for p, w in _orbit_checks(top_name, h, c, g0):
                if w is None:
                    ok = False
                    parts.append(f"h = {h:g} {p.family}: no return found")
                    continue
                claimed = p.exact_kind if sign == -1 else _flip(p.exact_kind)
                good = (
                    w.residual <= mp.mpf(10) ** -25
                    and p.closing is not None
                    and p.closing < 1e-7
                    and w.kind == claimed
                    # for k ≥ 2, and on the rim of the physical region (the lift leaves the
                    # level), the section's Jacobian is not formed; the monodromy decides there
                    and p.section_kind in (claimed, None)
                )
                ok = ok and good
                worst = max(worst, w.residual)
                sk = p.section_kind or "Jacobian not formed: k ≥ 2 or the rim"
                parts.append(
                    f"h = {h:g} {p.family}: k = {p.k}, T = {mp.nstr(w.period, 12)}, "
                    f"|y(T) − y(0)| = {mp.nstr(w.residual, 3)}, λ + 1/λ = {mp.nstr(w.trace, 8)} "
                    f"({w.kind}; section {sk}"
                    + (f", tr = {p.trace:.5g}" if p.trace is not None else "")
                    + f"; β² = {p.beta2:.5g})"
                )
        if not parts:
            ok = False
        return Witness(
            "periodic solutions on the section: return map (double), period and monodromy "
            "(heyoka real128 / mpmath Taylor)",
            WDPS,
            mp.nstr(worst, 5),
            "1e-25 (periodicity); stability kinds equal",
            bool(ok),
            "; ".join(parts),
        )

    return witness


def _flip(kind: str | None) -> str | None:
    return {"elliptic": "hyperbolic", "hyperbolic": "elliptic"}.get(kind or "", None)


def _undecided_portrait(fm: Formula) -> Check:
    return Check(
        None,
        cert.undecided(
            f"Fixed points of a Poincaré section and their type ({fm!r}) are properties of the "
            "flow over a period; the critical families and β² are exact "
            "(symtop.theory.bifurcation.stability), that they are fixed points of the section is "
            "shown only numerically."
        ),
    )


def _perturb_sign(fm: Formula) -> Formula:
    """The statement with the stability convention reversed (elliptic iff β² > 0): false."""
    return fm.replace(elliptic_sign=-int(fm["elliptic_sign"]))


_K2 = (
    r"\fig{ }[Phase portraits (sections by plane $g=\pi/2$) for"
    "\n"
    r"Kovalevskaya case at the zero value of area integral $c=0$ (three"
    "\n"
    r"qualitatively different types are shown)."
)
_K3 = (
    r"\fig { } [Phase portraits (sections by plane $g =\pi$) for"
    "\n"
    r"Kovalevskaya case for $c=1.15$ and for the fixed values of energy $h$,"
)
_GB = (
    r"Chaplygin case  for $h=1.3$ (section by plane $g =\pi/2 $). Letters"
    "\n"
    r"$A_2,\,B_2,\,C_2,\,D_2,\,F_2$ denote the periodic solutions situated on"
    "\n"
    r"the branches of the bifurcation diagram (Fig.~\ref{gb1}). By contrast with"
    "\n"
    r"the previous portrait the unstable solutions (and the separatrices to"
    "\n"
    r"them) $D_2$ and $F_2$ are added."
)

CLAIMS += [
    Claim(
        id="sec2.3.portraits.k2.fixed",
        label="k2",
        section="2.3",
        title="Portraits k2 (c = 0, g = π/2): the Appelrot periodic solutions are fixed points, "
        "elliptic/hyperbolic as β²",
        printed_latex=_K2,
        printed=Formula(
            h1=sp.Rational(-1, 2), h2=sp.Rational(1, 2), h3=sp.Rational(3, 2), c=0, elliptic_sign=-1
        ),
        decide=_undecided_portrait,
        statement="At each energy of the three k2 intervals (h = −1/2, 1/2, 3/2; the paper prints "
        "no values) every periodic solution of the classes II–IV crossing g = π/2 is a fixed point "
        "of the k-th return map, and it is elliptic on the section exactly when β² < 0.",
        conventions=(
            "x = 1",
            "|γ| = 1",
            "c = (M, γ)",
            "section g = π/2, g increasing",
            "β² from symtop.theory.bifurcation.stability (elliptic iff β² < 0)",
        ),
        method="witness: double-precision return map (heyoka/DOP853) + 30-digit period and "
        "monodromy",
        expected="witness-only",
        witness=witness_portraits("kovalevskaya", math.pi / 2),
        perturb=_perturb_sign,
        tags=("experiments", "portraits"),
    ),
    Claim(
        id="sec2.3.portraits.k3.fixed",
        label="k3",
        section="2.3",
        title="Portraits k3 (c = 1.15, g = π): the Appelrot periodic solutions are fixed points, "
        "elliptic/hyperbolic as β²",
        printed_latex=_K3,
        printed=Formula(
            h1=sp.Rational(1, 2),
            h2=sp.Rational(3, 2),
            h3=sp.Rational(1653, 1000),
            h4=sp.Rational(168, 100),
            h5=2,
            c=sp.Rational(115, 100),
            elliptic_sign=-1,
        ),
        decide=_undecided_portrait,
        statement="At one energy in each of the five intervals of c = 1.15 (separated by the "
        "special energies −271/800, 529/400, 3·10580^{1/3}/40, 1329/800, 359841/211600 of "
        "symtop.theory.bifurcation.ranges; the paper prints no values: h = 1/2, 3/2, 1.653, 1.68, "
        "2) every periodic solution of the classes II–IV crossing g = π is a fixed point of the "
        "k-th return map, elliptic exactly when β² < 0.",
        conventions=(
            "x = 1",
            "|γ| = 1",
            "c = (M, γ) = 23/20",
            "section g = π, g increasing",
            "β² from symtop.theory.bifurcation.stability (elliptic iff β² < 0)",
        ),
        method="witness: double-precision return map (heyoka/DOP853) + 30-digit period and "
        "monodromy",
        expected="witness-only",
        witness=witness_portraits("kovalevskaya", math.pi),
        perturb=_perturb_sign,
        tags=("experiments", "portraits"),
    ),
    Claim(
        id="sec3.2.portraits.gb2-gb3.fixed",
        label="gb3",
        section="3.2",
        title="Portraits gb2, gb3 (h = 0.3, 1.3): branch II hyperbolic, III elliptic fixed points",
        printed_latex=_GB,
        printed=Formula(h1=sp.Rational(3, 10), h2=sp.Rational(13, 10), c=0, elliptic_sign=-1),
        decide=_undecided_portrait,
        statement="On the Goryachev–Chaplygin portraits at h = 0.3 and 1.3 (section g = π/2) the "
        "periodic solutions of branches II and III are fixed points of the return map; II is "
        "hyperbolic (β² = 12), III elliptic (β² = −12).",
        conventions=("x = 1", "|γ| = 1", "(M, γ) = 0", "section g = π/2, g increasing"),
        method="witness: double-precision return map + 30-digit period and monodromy",
        expected="witness-only",
        witness=witness_portraits("goryachev-chaplygin", math.pi / 2),
        perturb=_perturb_sign,
        tags=("experiments", "portraits"),
    ),
]
