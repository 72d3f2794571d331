"""Flows extended beyond (M, γ) (issue 12): the attitude in absolute space (the fixed
horizontal axis α, apexes of the body axes) and the tangent flow (finite-time Lyapunov
exponents), built on the compiled vector field of :mod:`symtop.bodies.flows`.  Floating point
here only ever *witnesses*.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from symtop.bodies.flows import (
    PHASE_NAMES,
    Monomials,
    System,
    _compile_numpy,
    _frac,
    _hy_poly,
    default_method,
    monomials,
    simd_batch,
    system,
)
from symtop.bodies.top import Top

__all__ = [
    "Attitude",
    "apexes",
    "attitude",
    "attitude_trajectory",
    "ftle",
    "horizontal_axis",
    "jacobian_monomials",
]


@dataclass(frozen=True)
class Attitude:
    """The flow of (M, γ) extended by the fixed horizontal axis α in body coordinates:
    α̇ = α × ω with ω = ∂H/∂M (Def1 in the Poisson form; β = γ × α).  The apex of body axis
    e_i in the fixed frame is (α_i, β_i, γ_i)."""

    system: System
    omega: tuple[Monomials, ...]
    _omega: Callable = field(repr=False, compare=False, default=None)


def attitude(top: Top, values: Mapping[str, object] | None = None) -> Attitude:
    """The attitude flow of ``top`` (ω = ∂H/∂M from the ring, parameters set to ``values``)."""
    sys_ = system(top, values)
    vals = {k: _frac(v) for k, v in (values or {}).items()}
    R = top.ring
    om = tuple(monomials(top.H.diff(R.gens[i]), vals) for i in range(3))
    return Attitude(sys_, om, _compile_numpy(om, "omega"))


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def horizontal_axis(g: Sequence[float]) -> list[float]:
    """A unit vector α ⊥ γ (the fixed X axis in body coordinates at t = 0)."""
    e = [1.0, 0.0, 0.0] if abs(g[0]) < 0.9 else [0.0, 1.0, 0.0]
    d = sum(u * v for u, v in zip(e, g))
    v = [u - d * w for u, w in zip(e, g)]
    n = math.sqrt(sum(u * u for u in v))
    return [u / n for u in v]


def attitude_trajectory(
    att: Attitude, y0: Sequence[float], times: Sequence[float], method: str | None = None
) -> np.ndarray:
    """States (M, γ, α) at ``times`` (increasing, from 0); α(0) ⊥ γ(0) is added when y0 has six
    components.  heyoka (tol 1e-15) when installed, else DOP853 (rtol 2.3e-14, atol 1e-13)."""
    y0 = list(map(float, y0))
    if len(y0) == 6:
        y0 = y0 + horizontal_axis(y0[3:6])
    grid = np.asarray(times, dtype=float)
    method = method or default_method()
    if method == "heyoka":
        import heyoka as hy

        hy.set_logger_level_error()
        xs = hy.make_vars(*PHASE_NAMES, "a1", "a2", "a3")
        w = [_hy_poly(m, xs[:6]) for m in att.omega]
        eqs = [(x, _hy_poly(m, xs[:6])) for x, m in zip(xs[:6], att.system.vector_field)]
        eqs += [(x, e) for x, e in zip(xs[6:], _cross(xs[6:], w))]
        ta = hy.taylor_adaptive(eqs, y0, tol=1e-15)
        res = ta.propagate_grid(grid)
        return np.array(res[-1]) if isinstance(res, tuple) else np.array(res)
    from scipy.integrate import solve_ivp

    rhs, om = att.system._rhs, att._omega

    def f(t, y):
        return rhs(y[:6]) + _cross(y[6:9], om(y[:6]))

    sol = solve_ivp(
        f, (0.0, float(grid[-1])), y0, method="DOP853", t_eval=grid, rtol=2.3e-14, atol=1e-13
    )
    if not sol.success:
        raise RuntimeError(f"DOP853 failed: {sol.message}")
    return sol.y.T


def apexes(states: np.ndarray) -> np.ndarray:
    """(n, 3, 3): for each state, the apexes of the body axes e1, e2, e3 in the fixed frame
    (rows i: (α_i, β_i, γ_i), β = γ × α)."""
    g, a = states[:, 3:6], states[:, 6:9]
    b = np.cross(g, a)
    return np.stack([a, b, g], axis=2)  # [n, i, (X, Y, Z)]


# --- tangent dynamics: finite-time Lyapunov exponents -----------------------------------------


def _diff_mons(mons: Monomials, j: int) -> Monomials:
    out = []
    for exps, c in mons:
        if exps[j]:
            e = list(exps)
            e[j] -= 1
            out.append((tuple(e), c * exps[j]))
    return tuple(out)


def jacobian_monomials(sys: System) -> tuple[tuple[Monomials, ...], ...]:
    """∂f_i/∂x_j of the vector field, exactly, as monomial tables."""
    return tuple(tuple(_diff_mons(f, j) for j in range(6)) for f in sys.vector_field)


def ftle(sys: System, y0s, T: float, method: str | None = None, seed_vector=None) -> list[float]:
    """For each start, (1/T) log(|δ(T)|/|δ(0)|) of the tangent flow δ̇ = Df(y) δ (δ(0) a fixed
    unit vector): positive and ≫ log(T)/T on a chaotic orbit, ~ log(T)/T on a regular one."""
    d0 = np.asarray(seed_vector if seed_vector is not None else [1, 1, 1, 1, 1, 1], dtype=float)
    d0 = d0 / np.linalg.norm(d0)
    J = jacobian_monomials(sys)
    method = method or default_method()
    out = []
    if method == "heyoka":
        import heyoka as hy

        hy.set_logger_level_error()
        xs = hy.make_vars(*PHASE_NAMES, "d1", "d2", "d3", "d4", "d5", "d6")
        eqs = [(x, _hy_poly(m, xs[:6])) for x, m in zip(xs[:6], sys.vector_field)]
        for i in range(6):
            terms = [_hy_poly(J[i][j], xs[:6]) * xs[6 + j] for j in range(6) if J[i][j]]
            eqs.append((xs[6 + i], hy.sum(terms) if len(terms) > 1 else terms[0]))
        B = simd_batch()
        ta = hy.taylor_adaptive_batch(eqs, np.zeros((12, B)), tol=1e-13)
        for k in range(0, len(y0s), B):
            group = [np.concatenate([np.asarray(y[:6], float), d0]) for y in y0s[k : k + B]]
            n = len(group)
            group += [group[-1]] * (B - n)
            ta.set_time(0.0)
            ta.state[:] = np.array(group).T
            ta.propagate_until(float(T))
            st = np.array(ta.state)
            for i in range(n):
                out.append(float(np.log(np.linalg.norm(st[6:, i])) / T))
        return out
    from scipy.integrate import solve_ivp

    rhs = sys._rhs
    jac = _compile_numpy([m for row in J for m in row], "jac")

    def f(t, y):
        Jm = np.array(jac(y[:6])).reshape(6, 6)
        return list(rhs(y[:6])) + list(Jm @ y[6:])

    for y in y0s:
        sol = solve_ivp(f, (0, T), list(y[:6]) + list(d0), method="DOP853", rtol=1e-11, atol=1e-11)
        out.append(float(np.log(np.linalg.norm(sol.y[6:, -1])) / T))
    return out
