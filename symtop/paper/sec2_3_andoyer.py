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

import random

import mpmath as mp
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

                        def fj(t, f=f, j=j):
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
