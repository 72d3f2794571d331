"""Dokshevich's involution (g2p4f16) and the Kovalevskaya flow in its variables (g2p4f17).

    L1 = −M1/|M̃|²,  L2 = −M2/|M̃|²,  L3 = M3 + 2xγ3 M1/|M̃|²,
    s1 = −γ1 + 2xγ3²(M1² − M2²)/|M̃|⁴,  s2 = −γ2 + 4xγ3² M1M2/|M̃|⁴,  s3 = γ3/|M̃|²,

with |M̃|² = M1² + M2² (≠ 0).  Everything is done in the sparse fraction field
Q(M1, M2, M3, γ1, γ2, γ3, x) (x symbolic); the Kovalevskaya vector field is the
one of :func:`symtop.bodies.tops.kovalevskaya` (the bracket engine), lifted to that field.
"""

from __future__ import annotations

from functools import cache

import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.fields import FracElement, FracField

from symtop.algebra.elliptic import Derivation, Tower, evaluate
from symtop.algebra.rings import PHASE
from symtop.bodies.tops import kovalevskaya

NEW = ("L1", "L2", "L3", "s1", "s2", "s3")
L1, L2, L3, s1, s2, s3 = sp.symbols(NEW)
M1, M2, M3, g1, g2, g3 = sp.symbols(PHASE)
x, h, k2, c = sp.symbols("x h k2 c")


@cache
def phase_field() -> FracField:
    """Q(M1, M2, M3, g1, g2, g3, x)."""
    return FracField(PHASE + ("x",), QQ)


def printed_map() -> dict[str, sp.Expr]:
    """g2p4f16 transcribed (the new variables as SymPy expressions in M, γ, x)."""
    r2 = M1**2 + M2**2
    return {
        "L1": -M1 / r2,
        "L2": -M2 / r2,
        "L3": M3 + 2 * x * g3 * M1 / r2,
        "s1": -g1 + 2 * x * g3**2 * (M1**2 - M2**2) / r2**2,
        "s2": -g2 + 4 * x * g3**2 * M1 * M2 / r2**2,
        "s3": g3 / r2,
    }


def map_in_field(formula, K: FracField | None = None) -> tuple[FracElement, ...]:
    """The six components of a transcribed map (keys L1..s3) as elements of ``K``."""
    K = K or phase_field()
    atoms = {sp.Symbol(n): K.gens[i] for i, n in enumerate(PHASE + ("x",))}
    return tuple(evaluate(formula[n], atoms, K) for n in NEW)


def compose_with_itself(formula) -> tuple[FracElement, ...]:
    """The map applied twice: substitute its own image for (M, γ) in each component."""
    K = phase_field()
    first = map_in_field(formula, K)
    atoms = {sp.Symbol(n): v for n, v in zip(PHASE, first)}
    atoms[x] = K.gens[6]
    return tuple(evaluate(formula[n], atoms, K) for n in NEW)


@cache
def flow() -> Derivation:
    """d/dt along the Kovalevskaya flow (symbolic x), from the bracket engine."""
    top = kovalevskaya("x")
    K = phase_field()
    images = {n: K(v.as_expr()) for n, v in zip(PHASE, top.vector_field())}
    return Derivation.of(K, images)


def integrals_in_field() -> dict[str, FracElement]:
    """H, F3 (= k²), the area constant c = (M, γ) and |γ|² in Q(M, γ, x)."""
    K = phase_field()
    m1, m2, m3, G1, G2, G3, X = K.gens
    body = kovalevskaya("x").evaluate((m1, m2, m3, G1, G2, G3, X))  # Def8, bodies.tops
    return {
        "H": body["H"],
        "F3": body["F3"],
        "c": m1 * G1 + m2 * G2 + m3 * G3,
        "gamma2": G1**2 + G2**2 + G3**2,
    }


def in_new_variables(
    expr, image: tuple[FracElement, ...], extra: dict | None = None
) -> FracElement:
    """An expression in (L, s, k2, c, x, h, …) as an element of Q(M, γ, x), via the map's image.

    ``k2`` is F3 and ``c`` is (M, γ) (the integrals written in the old variables)."""
    K = phase_field()
    ints = integrals_in_field()
    atoms = {sp.Symbol(n): v for n, v in zip(NEW, image)}
    atoms.update({x: K.gens[6], k2: ints["F3"], c: ints["c"]})
    atoms.update(extra or {})
    return evaluate(expr, atoms, K)


@cache
def unit_sphere_tower():
    """The relation |γ|² = 1 as a tower rule g1² = 1 − g2² − g3² on Q[M, γ, x]."""
    from sympy.polys.rings import PolyRing

    R = PolyRing(PHASE + ("x",), QQ, "lex")
    G2, G3 = R.gens[4], R.gens[5]
    return Tower.of(R, {"g1": 1 - G2**2 - G3**2})


__all__ = [
    "NEW",
    "compose_with_itself",
    "flow",
    "in_new_variables",
    "integrals_in_field",
    "map_in_field",
    "phase_field",
    "printed_map",
    "unit_sphere_tower",
]
