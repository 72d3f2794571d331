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

import mpmath as mp
import numpy as np
import sympy as sp

from symtop.bodies import canonical as cn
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
        if math.isfinite(fa) and math.isfinite(fb) and fa * fb < 0:
            out.append(cn.bracket_root(f, a, b, fa, fb))
    return out


def _pm_sqrt(v: float) -> list[float]:
    if v < 0:
        return []
    r = math.sqrt(v)
    return [r, -r] if r > 1e-12 else [0.0]


def kovalevskaya_family_points(h: float, c: float) -> list[tuple[str, list, dict]]:
    """Points of the Kovalevskaya critical families (x = 1) with H = h, (M, γ) = c:
    (family, state, parameter values for β²)."""
    out = []
    # II+III (S): M = cγ, γ = (a, 0, b):  (c²/2) a² + a + h − c² = 0
    if abs(c) < 1e-14:
        roots_a = [-h]
    else:
        disc = 1 - 4 * (c * c / 2) * (h - c * c)
        roots_a = [(-1 + s * math.sqrt(disc)) / c**2 for s in (1, -1)] if disc >= 0 else []
    for a in roots_a:
        if abs(a) <= 1:
            for b in _pm_sqrt(1 - a * a):
                out.append(("II+III (S)", [c * a, 0.0, c * b, a, 0.0, b], {"c": c, "a": a, "b": b}))
    # II+III (S''): M1 = ca − b²/c, M2 = cb + ab/c, M3 = 0, γ = (a, b, 0)  (c ≠ 0)
    if abs(c) > 1e-14:
        for sb in (1, -1):

            def H2(th, sb=sb):
                a, b = math.cos(th), sb * abs(math.sin(th))
                m1, m2 = c * a - b * b / c, c * b + a * b / c
                return (m1 * m1 + m2 * m2) / 2 - a - h

            for th in _scan_roots(H2, 1e-9, math.pi - 1e-9):
                a, b = math.cos(th), sb * abs(math.sin(th))
                st = [c * a - b * b / c, c * b + a * b / c, 0.0, a, b, 0.0]
                out.append(("II+III (S'')", st, {"c": c, "a": a, "b": b}))
    # IV (S''): M = (t, 0, 0), γ = (a, b, 0), a = c/t:  t³ − 2ht − 2c = 0
    for t in np.roots([1.0, 0.0, -2 * h, -2 * c]):
        if abs(t.imag) < 1e-12 and abs(t.real) > 1e-12:
            t = float(t.real)
            a = c / t
            if abs(a) <= 1:
                for b in _pm_sqrt(1 - a * a):
                    out.append(("IV (S'')", [t, 0.0, 0.0, a, b, 0.0], {"t": t, "a": a, "b": b}))
    # IV (S): M = (t, 0, −b/t), γ = (a, 0, b):  a² + t²a − (1 + ct) = 0, H = t²/2 + b²/t² − a
    for sa in (1, -1):

        def a_of(t, sa=sa):
            d = t**4 + 4 * (1 + c * t)
            return (-(t * t) + sa * math.sqrt(d)) / 2 if d >= 0 else float("nan")

        def H4(t, sa=sa):
            a = a_of(t)
            if not (abs(a) <= 1):
                return float("nan")
            return t * t / 2 + (1 - a * a) / (t * t) - a - h

        for lo, hi in ((-6.0, -1e-3), (1e-3, 6.0)):
            for t in _scan_roots(H4, lo, hi, 1200):
                a = a_of(t)
                for b in _pm_sqrt(1 - a * a):
                    st = [t, 0.0, -b / t, a, 0.0, b]
                    out.append(("IV (S)", st, {"t": t, "a": a, "b": b}))
    # I (Delone, k² = 0): M1 = m, M2 = 0, γ1 = −m²/2, γ2 = 0, γ3 = ±√(1 − m⁴/4), M3 = (c + m³/2)/γ3
    for s3 in (1, -1):

        def HD(m, s3=s3):
            g3v = s3 * math.sqrt(max(1 - m**4 / 4, 0.0))
            if abs(g3v) < 1e-9:
                return float("nan")
            m3 = (c + m**3 / 2) / g3v
            return m * m + m3 * m3 - h

        lim = 2**0.5 - 1e-9
        for m in _scan_roots(HD, -lim, lim, 1200):
            g3v = s3 * math.sqrt(1 - m**4 / 4)
            st = [m, 0.0, (c + m**3 / 2) / g3v, -(m**2) / 2, 0.0, g3v]
            out.append(("I (Delone)", st, {}))
    return out


def gc_family_points(h: float) -> list[tuple[str, list, dict]]:
    """Points of the Goryachev–Chaplygin critical families II, III (x = 1, c = 0) with H = h:
    M = ρ(−b, 0, a), γ = (a, 0, b), a = (1 + ρ²)/(3ρ² − 1) (II) or (1 − ρ²)/(1 + 3ρ²) (III)."""
    out = []
    fam = {
        "II": lambda r: (1 + r * r) / (3 * r * r - 1),
        "III": lambda r: (1 - r * r) / (1 + 3 * r * r),
    }
    for name, A in fam.items():

        def HG(r, A=A):
            a = A(r)
            if not abs(a) <= 1:
                return float("nan")
            return (r * r * (1 - a * a) + 4 * r * r * a * a) / 2 - a - h

        for lo, hi in ((-6.0, -1e-3), (1e-3, 6.0)):
            for r in _scan_roots(HG, lo, hi, 1200):
                a = A(r)
                for b in _pm_sqrt(1 - a * a):
                    out.append((name, [-r * b, 0.0, r * a, a, 0.0, b], {"rho": r, "a": a, "b": b}))
    return out


def _beta2(top_name: str, family: str, vals: dict) -> float | None:
    from symtop.theory.bifurcation import stability as st

    fams = st.kovalevskaya_families() if top_name == "kovalevskaya" else st.chaplygin_families()
    d = fams.get(family)
    if d is None or d.get("beta2") is None:
        return None
    e = d["beta2"]
    subs = {s: vals[s.name] for s in e.free_symbols if s.name in vals}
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
    from symtop.bodies import flows, tops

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
        pp.points = [flows.cylinder(s) for s in states]
        if pp.k is not None:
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
    from symtop.bodies import flows

    def T(y):
        s = integ.section(y, k, 4000.0)
        if len(s.points) < k:
            raise RuntimeError("no k-th return")
        return s.points[k - 1]

    p0 = flows.cylinder(y0)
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
