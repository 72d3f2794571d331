"""Numeric witnesses of the generic statements (:mod:`symtop.theory.statements`) at *physical*
points: real, on the stated levels (reached by Gauss–Newton projection from random real
points), with the nonzero and real conditions holding, and |γ| = 1 unless a hypothesis fixes
that Casimir otherwise; and along the flow of H derived from the bracket.  Floating point here
only ever *witnesses*.
"""

from __future__ import annotations

import random
from collections.abc import Sequence

import mpmath as mp
from sympy.polys.rings import PolyElement

from symtop.bodies.spaces import PhaseSpace
from symtop.claims import Witness
from symtop.hypotheses import Hypotheses
from symtop.theory.statements import _poly

__all__ = ["DIGITS", "flow_witness", "physical_points", "witness"]

DIGITS = 36


def _mp_eval(p: PolyElement, point: dict) -> mp.mpf:
    names = [str(s) for s in p.ring.symbols]
    vals = [point.get(n, mp.mpf(0)) for n in names]
    acc = mp.mpf(0)
    for mon, c in p.terms():
        t = mp.mpf(int(c.numerator)) / int(c.denominator)
        for v, e in zip(vals, mon):
            if e:
                t *= v**e
        acc += t
    return acc


def physical_points(
    space: PhaseSpace,
    hyps: Hypotheses,
    n: int = 4,
    seed: int = 20010418,
    dps: int = DIGITS,
    extra_equations: Sequence = (),
    tries: int = 60,
) -> list[dict]:
    """Up to ``n`` real points (all declared names given mpf values) on the hypotheses'
    equations (and ``extra_equations``), where the nonzero and real conditions hold.

    Random real starts are projected on the equations by Gauss–Newton (minimum-norm
    steps); when no equation fixes |γ|² (or, for two fields, |α|² and |β|²), the field is
    put on the unit sphere (|γ| = 1: a physical level).
    """
    R = space.ring()
    names = [str(s) for s in R.symbols]
    system, nz, rl = _physical_system(space, hyps, extra_equations)
    rng = random.Random(seed)
    out = []
    with mp.workdps(dps + 10):
        jac = [[e.diff(g) for g in R.gens] for e in system]
        for _ in range(tries):
            if len(out) >= n:
                break
            pt = {nm: mp.mpf(rng.randint(-900, 900)) / 700 + mp.mpf(1) / 7 for nm in names}
            ok = _project(pt, names, system, jac, dps)
            if not ok or any(abs(_mp_eval(e, pt)) > mp.mpf(10) ** (-dps) for e in system):
                continue
            if any(abs(_mp_eval(q, pt)) < mp.mpf(10) ** -3 for q in nz):
                continue
            if not all(_real_holds(_mp_eval(e, pt), op) for e, op in rl):
                continue
            out.append(pt)
    return out


def _physical_system(space: PhaseSpace, hyps: Hypotheses, extra_equations: Sequence):
    """The equations a physical point satisfies (the hypotheses', ``extra_equations``, the
    components, and |γ|² = 1 for each field whose Casimir no equation fixes), the nonzero
    conditions and the real conditions (polynomial, operator)."""
    R = space.ring()
    names = [str(s) for s in R.symbols]
    eqs = [_poly(e, R, "hypothesis") for e in tuple(hyps.equations) + tuple(extra_equations)]
    eqs += [_poly(e, R, "component") for e in hyps.component]
    nz = [_poly(e, R, "nonzero") for e in hyps.nonzero]
    rl = [(_poly(e, R, "real"), op) for e, op in hyps.real]
    unit = []
    for fld in space.fields:  # |γ|² (or |α|², |β|²): 1 unless the hypotheses fix it
        sq = sum((R.gens[names.index(v)] ** 2 for v in fld), R.zero)
        if not any(_casimir_fixed(e, sq) for e in eqs):
            unit.append(sq - 1)
    return eqs + unit, nz, rl


def _project(pt: dict, names: list[str], system: list, jac: list, dps: int) -> bool:
    """Gauss–Newton (minimum-norm steps) from ``pt`` onto ``system = 0``, in place; False when
    a step is singular or 60 steps do not converge."""
    for _it in range(60):
        if not system:
            return True
        F = mp.matrix([_mp_eval(e, pt) for e in system])
        if mp.norm(F) < mp.mpf(10) ** (-dps - 5):
            return True
        J = mp.matrix([[_mp_eval(d, pt) for d in row] for row in jac])
        try:
            step = J.T * mp.lu_solve(J * J.T, F)
        except ZeroDivisionError:
            return False
        for k, nm in enumerate(names):
            pt[nm] -= step[k]
    return False


def _casimir_fixed(eq: PolyElement, c: PolyElement) -> bool:
    """Does the equation fix the Casimir c (is it λ·c + constant)?"""
    zero = (0,) * eq.ring.ngens
    e0 = eq - eq.ring(dict(eq.terms()).get(zero, 0))
    return bool(e0) and e0 == (e0.LC / c.LC) * c


def _real_holds(v, op) -> bool:
    return {">": v > 0, "<": v < 0, ">=": v >= 0, "<=": v <= 0}[op]


def witness(
    space: PhaseSpace,
    targets: Sequence[PolyElement],
    hyps: Hypotheses,
    what: str,
    extra_equations: Sequence = (),
    n: int = 4,
    dps: int = DIGITS,
) -> Witness:
    """max |target| over physical points on the hypotheses (mpmath, ``dps`` digits).

    ``targets`` are the statement's residual polynomials (``{F, H}``, ``lhs − rhs``, …)
    evaluated numerically — never reduced: the witness tests the hypotheses' part of the
    proof (the cofactors) independently of the exact algebra.
    """
    pts = physical_points(space, hyps, n, dps=dps, extra_equations=extra_equations)
    tol = mp.mpf(10) ** (-(dps - 10))
    if not pts:
        return Witness("physical points", dps, "nan", mp.nstr(tol, 3), False, "no point found")
    with mp.workdps(dps):
        worst = mp.mpf(0)
        for pt in pts:
            for t in targets:
                worst = max(worst, abs(_mp_eval(t, pt)))
        return Witness(
            "physical points",
            dps,
            mp.nstr(worst, 5),
            mp.nstr(tol, 3),
            bool(worst <= tol),
            f"{what} at {len(pts)} real points on the hypotheses (Newton-projected)",
        )


def flow_witness(
    space: PhaseSpace,
    H: PolyElement,
    quantities: Sequence[PolyElement],
    hyps: Hypotheses,
    what: str,
    conserved: bool = True,
    extra_equations: Sequence = (),
    n: int = 2,
    t_end="1/2",
    steps: int = 2,
    dps: int = DIGITS,
) -> Witness | None:
    """Along the flow of H derived from the bracket (``symtop.bodies.numeric.flow_rhs``),
    from physical starts on the hypotheses: max |q(y(t)) − q(y(0))| (``conserved``: an
    integral) or max |q(y(t))| (the relations of an invariant set).  None when the numeric
    module has no bracket-derived flow."""
    from symtop.bodies import numeric

    flow_rhs = getattr(numeric, "flow_rhs", None)
    if flow_rhs is None:
        return None
    pts = physical_points(space, hyps, n, dps=dps, extra_equations=extra_equations)
    tol = mp.mpf(10) ** (-(dps - 10))
    if not pts:
        return Witness("trajectory", dps, "nan", mp.nstr(tol, 3), False, "no physical start found")
    worst = mp.mpf(0)
    with mp.workdps(dps):
        for pt in pts:
            vals = {k: mp.nstr(pt[k], dps + 8) for k in space.parameters}
            rhs = flow_rhs(space, H, vals)
            y0 = [pt[v] for v in space.variables]
            times = [numeric.mpf(t_end, dps) * (i + 1) / steps for i in range(steps)]
            ys = numeric.trajectory(rhs, y0, times, dps)
            for q in quantities:
                q0 = _mp_eval(q, pt)
                scale = max(mp.mpf(1), abs(q0))
                for y in ys:
                    at = dict(pt)
                    at.update(zip(space.variables, y))
                    v = _mp_eval(q, at)
                    worst = max(worst, abs(v - q0 if conserved else v) / scale)
        return Witness(
            "trajectory",
            dps,
            mp.nstr(worst, 5),
            mp.nstr(tol, 3),
            bool(worst <= tol),
            f"{what} along the flow of H derived from the bracket of {space.name}, "
            f"t in [0, {t_end}], {steps} samples, from {len(pts)} physical starts on the "
            "hypotheses",
        )
