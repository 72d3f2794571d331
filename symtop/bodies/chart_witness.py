"""Numerical check of a Darboux chart of the leaf (M, γ) = c, γ² = 1 (Section 1 after Def5;
Section 2.3): the pushforward J Ω Jᵀ of the canonical tensor (J = ∂(M, γ)/∂(q, p) by
``mp.diff``) against the e(3) tensor {M_i, M_j} = −ε_ijk M_k, {M_i, γ_j} = −ε_ijk γ_k at the
image, and the Casimir residuals.  Used by the witnesses of :mod:`symtop.paper.sec2_3_andoyer`;
floating point here only ever *witnesses*.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence

import mpmath as mp

__all__ = ["chart_point", "pushforward_residual"]


def chart_point(chart_key: str, rng: random.Random) -> dict[str, mp.mpf]:
    """A random point of the chart ``"andoyer"`` (l, g, L, G, c with G > |L|, |c|) or of the
    Euler chart (θ, φ, p_θ, p_φ, c with 0.3 ≤ θ ≤ 2.8), drawn from ``rng``."""
    if chart_key == "andoyer":
        Gv = mp.mpf(rng.randint(1500, 2500)) / 1000
        return {
            "l": mp.mpf(rng.randint(1, 6000)) / 1000,
            "g": mp.mpf(rng.randint(1, 6000)) / 1000,
            "L": Gv * rng.randint(-900, 900) / 1000,
            "G": Gv,
            "c": Gv * rng.randint(-900, 900) / 1000,
        }
    return {
        "theta": mp.mpf(rng.randint(300, 2800)) / 1000,
        "phi": mp.mpf(rng.randint(1, 6000)) / 1000,
        "p_theta": mp.mpf(rng.randint(-900, 900)) / 1000,
        "p_phi": mp.mpf(rng.randint(-900, 900)) / 1000,
        "c": mp.mpf(rng.randint(-900, 900)) / 1000,
    }


def _jacobian(fs: Sequence[Callable], vals: list) -> list[list[mp.mpf]]:
    """∂f/∂(q1, q2, p1, p2) of each image coordinate f, by ``mp.diff``."""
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
    return J


def pushforward_residual(fs: Sequence[Callable], vals: list, c) -> mp.mpf:
    """max |J Ω Jᵀ − Π_e(3)| at the image of ``vals`` (q1, q2, p1, p2, c; {q_i, p_i} = 1) and
    the residuals of (M, γ) = c and γ² = 1."""
    x = [f(*vals) for f in fs]
    J = _jacobian(fs, vals)
    worst = mp.mpf(0)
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
    return max(
        worst,
        abs(sum(m * q for m, q in zip(M, gm)) - c),
        abs(sum(q * q for q in gm) - 1),
    )
