"""Canonical coordinates on the symplectic leaves of e(3) (Section 1 after Def5; Section 2.3).

The paper uses Andoyer–Deprit variables (L, G, H, l, g, h) for its phase portraits and the
canonical Euler variables (θ, φ, ψ, p_θ, p_φ, p_ψ); on the leaf H = (M, γ) = c (resp.
p_ψ = c), |γ| = 1 they are Darboux coordinates of two degrees of freedom.  The paper prints
no formulas for them; symtop uses the standard ones (Borisov–Mamaev, *Rigid body dynamics*):

Andoyer–Deprit, with R = √(G² − L²), Q = √(G² − c²):

    M = (R sin l, R cos l, L),
    γ = (c/G) n + (Q/G)(cos g e₁ + sin g e₂),
    n = M/G,  e₁ = ((L/G) sin l, (L/G) cos l, −R/G),  e₂ = (cos l, −sin l, 0),

so G = |M|, L = M3, c = (M, γ); the section coordinates of the paper are (l, L/G) (the
cylindrical projection of the sphere M/G).  Euler angles (φ the proper rotation, θ the nutation):

    γ = (sin θ sin φ, sin θ cos φ, cos θ),
    M1 = ((c − p_φ cos θ)/sin θ) sin φ + p_θ cos φ,
    M2 = ((c − p_φ cos θ)/sin θ) cos φ − p_θ sin φ,  M3 = p_φ.

**Proof that they are Darboux coordinates** (:func:`darboux`).  Work in the polynomial ring
whose variables are the coordinates, the sines and cosines (s_l, c_l, …), the square roots and
the inverses (R, 1/R, Q, 1/Q, 1/G, 1/sin θ) as algebraic variables, modulo the relations
s² + c² − 1, R² − (G² − L²), R·R⁻¹ − 1, ….  Partial derivatives are the derivations fixed by
the chain rule on the generators (∂_l s_l = c_l, ∂_G R = G R⁻¹, …), so a polynomial in the ideal
of the relations vanishes on the real chart.  The map φ is Poisson from the canonical bracket
{q_i, p_j} = δ_ij onto the e(3) bracket (symtop's convention {M_i, M_j} = −ε_ijk M_k, …) when,
for each of the 15 pairs of the six coordinate functions x_a = M_i, γ_j,

    {x_a∘φ, x_b∘φ}_can − {x_a, x_b}_{e(3)}∘φ  ∈  (relations),

and the image lies on the leaf: (M, γ)∘φ − c and |γ|²∘φ − 1 ∈ (relations).  A Poisson map
between symplectic manifolds of the same dimension (4) is a local symplectomorphism, so the
coordinates are canonical.  Each membership carries explicit cofactors (a certificate); a
wrong chart (a sign, an index, a factor) leaves a nonzero normal form modulo a Gröbner basis.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import sympy as sp
from sympy.polys.rings import PolyElement, PolyRing

from symtop.algebra.certificates import Certificate, bound
from symtop.algebra.ideals import Reducer
from symtop.algebra.rings import phase_ring, poly_str, ring_of
from symtop.bodies.brackets import LiePoisson

# --- the charts as data -------------------------------------------------------------------------


@dataclass(frozen=True)
class Chart:
    """A chart of the leaf: its ring, the relations, the derivations of the four canonical
    coordinates (for each, generator name → its derivative), the conjugate pairs (q, p), and how
    a SymPy formula is read into the ring: functions (sin l → s_l), radicals (√(G² − L²) → R,
    with inverse R⁻¹) and inverses (1/G → G⁻¹)."""

    name: str
    names: tuple[str, ...]
    relations: tuple[
        str, ...
    ]  # polynomials in ``names`` (fixed strings, parsed by symtop's parser)
    derivations: tuple[tuple[str, tuple[tuple[str, str], ...]], ...]  # coordinate → (gen, d gen)
    pairs: tuple[tuple[str, str], ...]  # (q, p): {q, p} = 1
    functions: tuple[tuple[sp.Expr, str], ...]  # sin(l) → "sl"
    radicals: tuple[tuple[sp.Expr, str, str], ...]  # radicand → (root, inverse root)
    inverses: tuple[tuple[sp.Expr, str], ...]  # G → "Gi", sin(theta) → "sti"


L, G, l, g, c = sp.symbols("L G l g c", real=True)
theta, phi, ptheta, pphi = sp.symbols("theta phi p_theta p_phi", real=True)

ANDOYER = Chart(
    "Andoyer–Deprit",
    ("L", "G", "c", "sl", "cl", "sg", "cg", "R", "Ri", "Q", "Qi", "Gi"),
    (
        "sl**2 + cl**2 - 1",
        "sg**2 + cg**2 - 1",
        "R**2 - G**2 + L**2",
        "R*Ri - 1",
        "Q**2 - G**2 + c**2",
        "Q*Qi - 1",
        "G*Gi - 1",
    ),
    (
        ("L", (("L", "1"), ("R", "-L*Ri"), ("Ri", "L*Ri**3"))),
        (
            "G",
            (
                ("G", "1"),
                ("Gi", "-Gi**2"),
                ("R", "G*Ri"),
                ("Ri", "-G*Ri**3"),
                ("Q", "G*Qi"),
                ("Qi", "-G*Qi**3"),
            ),
        ),
        ("l", (("sl", "cl"), ("cl", "-sl"))),
        ("g", (("sg", "cg"), ("cg", "-sg"))),
    ),
    (("l", "L"), ("g", "G")),
    ((sp.sin(l), "sl"), (sp.cos(l), "cl"), (sp.sin(g), "sg"), (sp.cos(g), "cg")),
    ((G**2 - L**2, "R", "Ri"), (G**2 - c**2, "Q", "Qi")),
    ((G, "Gi"),),
)

EULER = Chart(
    "Euler angles",
    ("theta", "phi", "p_theta", "p_phi", "c", "st", "ct", "sti", "sf", "cf"),
    ("st**2 + ct**2 - 1", "st*sti - 1", "sf**2 + cf**2 - 1"),
    (
        ("theta", (("st", "ct"), ("ct", "-st"), ("sti", "-ct*sti**2"))),
        ("phi", (("sf", "cf"), ("cf", "-sf"))),
        ("p_theta", (("p_theta", "1"),)),
        ("p_phi", (("p_phi", "1"),)),
    ),
    (("theta", "p_theta"), ("phi", "p_phi")),
    ((sp.sin(theta), "st"), (sp.cos(theta), "ct"), (sp.sin(phi), "sf"), (sp.cos(phi), "cf")),
    (),
    ((sp.sin(theta), "sti"),),
)


def andoyer_formulas() -> dict[str, sp.Expr]:
    """(M, γ) in Andoyer–Deprit variables on the leaf (M, γ) = c (the formulas above)."""
    R, Q = sp.sqrt(G**2 - L**2), sp.sqrt(G**2 - c**2)
    sl, cl, sg, cg = sp.sin(l), sp.cos(l), sp.sin(g), sp.cos(g)
    return {
        "M1": R * sl,
        "M2": R * cl,
        "M3": L,
        "g1": c * R * sl / G**2 + Q / G * (L / G * sl * cg + cl * sg),
        "g2": c * R * cl / G**2 + Q / G * (L / G * cl * cg - sl * sg),
        "g3": c * L / G**2 - Q * R * cg / G**2,
    }


def euler_formulas() -> dict[str, sp.Expr]:
    """(M, γ) in canonical Euler variables on the leaf p_ψ = c (the formulas above)."""
    st, ct, sf, cf = sp.sin(theta), sp.cos(theta), sp.sin(phi), sp.cos(phi)
    a = (c - pphi * ct) / st
    return {
        "M1": a * sf + ptheta * cf,
        "M2": a * cf - ptheta * sf,
        "M3": pphi,
        "g1": st * sf,
        "g2": st * cf,
        "g3": ct,
    }


CHARTS = {"andoyer": (ANDOYER, andoyer_formulas), "euler": (EULER, euler_formulas)}

# --- the proof ----------------------------------------------------------------------------------


def _ring(chart: Chart) -> PolyRing:
    return ring_of(chart.names)


def _parse(text: str, R: PolyRing) -> PolyElement:
    """Our own fixed polynomial strings (relations, derivation images) into R."""
    from symtop.algebra.parse import parse_in_ring

    return parse_in_ring(text, R)


def to_chart_poly(expr: sp.Expr, chart: Chart) -> PolyElement:
    """A formula in the chart's coordinates (polynomial in the coordinates, the chart's sines and
    cosines, its radicals and inverses) as an element of the chart ring; ValueError otherwise."""
    R = _ring(chart)
    names = set(chart.names)
    funcs = dict(chart.functions)
    rads = {sp.expand(r): (a, b) for r, a, b in chart.radicals}
    invs = dict(chart.inverses)

    def gen(n: str) -> PolyElement:
        return R.gens[chart.names.index(n)]

    def conv(e) -> PolyElement:
        if e.is_Rational:
            return R(e)
        if e.is_Symbol:
            if e.name not in names:
                raise ValueError(f"undeclared name {e.name!r} in a {chart.name} formula")
            return gen(e.name)
        if e in funcs:
            return gen(funcs[e])
        if e.is_Add:
            out = R.zero
            for a in e.args:
                out += conv(a)
            return out
        if e.is_Mul:
            out = R.one
            for a in e.args:
                out *= conv(a)
            return out
        if e.is_Pow:
            b, k = e.base, e.exp
            if k.is_Integer:
                if k >= 0:
                    return conv(b) ** int(k)
                if b in invs:
                    return gen(invs[b]) ** int(-k)
                raise ValueError(f"{chart.name}: no inverse declared for {b}")
            if k.is_Rational and k.q == 2:
                key = sp.expand(b)
                if key not in rads:
                    raise ValueError(f"{chart.name}: no radical declared for sqrt({b})")
                root, inv = rads[key]
                p = int(k.p)
                return gen(root) ** p if p > 0 else gen(inv) ** (-p)
        raise ValueError(f"{chart.name}: cannot read {e} into the chart ring")

    return conv(sp.expand(sp.sympify(expr)))


def _derive(p: PolyElement, table: Sequence[tuple[int, PolyElement]]) -> PolyElement:
    out = p.ring.zero
    for i, img in table:
        if p.degree(i) > 0:
            out += p.diff(p.ring.gens[i]) * img
    return out


def canonical_bracket(f: PolyElement, k: PolyElement, chart: Chart) -> PolyElement:
    """{f, k} = Σ_(q,p) ∂_q f ∂_p k − ∂_p f ∂_q k with the chart's derivations."""
    R = f.ring
    names = list(chart.names)
    der = {
        coord: [(names.index(gname), _parse(img, R)) for gname, img in table]
        for coord, table in chart.derivations
    }
    out = R.zero
    for q, p in chart.pairs:
        out += _derive(f, der[q]) * _derive(k, der[p]) - _derive(f, der[p]) * _derive(k, der[q])
    return out


def _compose(p: PolyElement, x: Sequence[PolyElement]) -> PolyElement:
    """p(M, γ) (a phase-ring element) at the images x."""
    out = x[0].ring.zero
    for mon, coeff in p.terms():
        t = x[0].ring(coeff)
        for xi, e in zip(x, mon[:6]):
            if e:
                t *= xi**e
        out += t
    return out


def _e3(a: int, b: int, x: Sequence[PolyElement]) -> PolyElement:
    """{x_a, x_b} of the e(3) bracket engine (brackets.LiePoisson, κ = 0), at the images x."""
    P = phase_ring()
    lp = LiePoisson(P)
    return _compose(lp.bracket(P.gens[a], P.gens[b]), x)


@dataclass(frozen=True)
class Darboux:
    """The decision that a chart is canonical: every membership, and one bundled certificate."""

    holds: bool
    certificate: Certificate
    failures: tuple[str, ...]


PHASE6 = ("M1", "M2", "M3", "g1", "g2", "g3")


def darboux(images: Mapping[str, sp.Expr], chart: Chart) -> Darboux:
    """Decide exactly that ``images`` (M1 … g3 as formulas in the chart's coordinates) define a
    Poisson map from the canonical bracket onto the leaf (M, γ) = c, |γ| = 1 of e(3)."""
    missing = [n for n in PHASE6 if n not in images]
    if missing:
        raise ValueError(f"the chart must give {missing}")
    R = _ring(chart)
    x = [to_chart_poly(images[n], chart) for n in PHASE6]
    rels = [_parse(r, R) for r in chart.relations]
    red = Reducer(rels, substitute=False)
    cval = R.gens[list(chart.names).index("c")]
    targets = [
        ("(M, γ) = c", x[0] * x[3] + x[1] * x[4] + x[2] * x[5] - cval),
        ("|γ|² = 1", x[3] ** 2 + x[4] ** 2 + x[5] ** 2 - 1),
    ]
    constructions = ["M1*g1 + M2*g2 + M3*g3 - c", "g1**2 + g2**2 + g3**2 - 1"]
    P6 = phase_ring()
    for a in range(6):
        for b in range(a + 1, 6):
            t = canonical_bracket(x[a], x[b], chart) - _e3(a, b, x)
            targets.append((f"{{{PHASE6[a]}, {PHASE6[b]}}}", t))
            e3 = poly_str(LiePoisson(P6).bracket(P6.gens[a], P6.gens[b]))
            constructions.append(f"bracket({PHASE6[a]}, {PHASE6[b]}) - ({e3})")
    # the statement: the images, the chart's derivations and pairs (re-checked from the JSON)
    statement = (
        [(n, poly_str(v)) for n, v in zip(PHASE6, x)]
        + [(f"der__{u}__{w}", img) for u, table in chart.derivations for w, img in table]
        + [(f"pair__{q}__{p}", "1") for q, p in chart.pairs]
    )
    parts, failures = [], []
    for (what, t), construction in zip(targets, constructions):
        m = red.decide(t)
        summary = (
            f"{chart.name}: {what} — the canonical bracket (pairs "
            + ", ".join(f"{{{q}, {p}}} = 1" for q, p in chart.pairs)
            + ") of the images minus the e(3) bracket, modulo the chart relations."
        )
        if not m.holds:
            failures.append(what)
            parts.append(m.certificate(summary))
        else:
            parts.append(bound(m.certificate(summary), statement, construction, "derivations"))
    if failures:
        bad = [p for p in parts if p.kind == "nonzero"]
        # a nonzero normal form refutes only modulo a Gröbner basis: confirm it is one
        ok = red.is_groebner()
        first = bad[0]
        summ = (
            f"{chart.name}: not canonical — {', '.join(failures)} not in the ideal of the relations"
            + ("" if ok else " (basis not confirmed Gröbner)")
        )
        c = Certificate(
            "nonzero" if ok else "none",
            summ,
            first.variables,
            residue=first.residue,
        ).with_parts(*bad[:3])
        return Darboux(False if ok else None, c, tuple(failures))
    # the first membership, with the other sixteen as parts (all re-checked together)
    return Darboux(True, parts[0].with_parts(*parts[1:]), ())


# --- numerics ------------------------------------------------------------------------------------


def andoyer_to_state(Lv: float, Gv: float, lv: float, gv: float, cv: float) -> list[float]:
    """(M, γ) from Andoyer–Deprit variables (floats; G ≥ |L|, G ≥ |c|)."""
    R = math.sqrt(max(Gv * Gv - Lv * Lv, 0.0))
    Q = math.sqrt(max(Gv * Gv - cv * cv, 0.0))
    sl, cl, sg, cg = math.sin(lv), math.cos(lv), math.sin(gv), math.cos(gv)
    a = cv * R / Gv**2
    return [
        R * sl,
        R * cl,
        Lv,
        a * sl + Q / Gv * (Lv / Gv * sl * cg + cl * sg),
        a * cl + Q / Gv * (Lv / Gv * cl * cg - sl * sg),
        cv * Lv / Gv**2 - Q * R * cg / Gv**2,
    ]


def state_to_andoyer(y: Sequence[float]) -> tuple[float, float, float, float, float]:
    """(L, G, l, g, c) of a state (M, γ) (floats), angles in [0, 2π)."""
    M1, M2, M3, g1, g2, g3 = y[:6]
    Gv = math.sqrt(M1 * M1 + M2 * M2 + M3 * M3)
    S = g1 * M2 - g2 * M1
    C = M3 * (g1 * M1 + g2 * M2) - (M1 * M1 + M2 * M2) * g3
    two_pi = 2 * math.pi
    return (
        M3,
        Gv,
        math.atan2(M1, M2) % two_pi,
        math.atan2(Gv * S, C) % two_pi,
        M1 * g1 + M2 * g2 + M3 * g3,
    )


def bracket_root(f: Callable[[float], float], a: float, b: float, fa=None, fb=None) -> float:
    """A root of f in [a, b] where f changes sign (Illinois regula falsi, then bisection
    safeguard), to the last bits of a double."""
    fa = f(a) if fa is None else fa
    fb = f(b) if fb is None else fb
    for _ in range(300):
        if fb == 0:
            return b
        if fa == 0:
            return a
        m = (a * fb - b * fa) / (fb - fa)
        if not (min(a, b) <= m <= max(a, b)):
            m = (a + b) / 2
        fm = f(m)
        if fm * fb < 0:
            a, fa = b, fb
        else:
            fa /= 2  # Illinois: halve the retained end's value
        b, fb = m, fm
        if abs(b - a) <= 4e-16 * max(1.0, abs(b)):
            return b
    return b


def lift_to_level(
    energy: Callable[[Sequence[float]], float],
    h: float,
    cv: float,
    lv: float,
    u: float,
    gv: float,
    g_max: float = 12.0,
    n_grid: int = 400,
) -> list[list[float]]:
    """All states with Andoyer coordinates (l, L/G = u, g) on the leaf c whose energy is h:
    the roots G ∈ (|c|, g_max] of energy(state(uG, G, l, g, c)) = h (grid scan, then Brent)."""
    if not -1.0 <= u <= 1.0:
        return []
    lo = abs(cv) * (1 + 1e-12) + 1e-12

    def f(Gv):
        return energy(andoyer_to_state(u * Gv, Gv, lv, gv, cv)) - h

    out = []
    grid = [lo + (g_max - lo) * (k / n_grid) ** 2 for k in range(n_grid + 1)]
    vals = [f(Gv) for Gv in grid]
    for a, b, fa, fb in zip(grid, grid[1:], vals, vals[1:]):
        if fa == 0:
            out.append(andoyer_to_state(u * a, a, lv, gv, cv))
        elif fa * fb < 0:
            r = bracket_root(f, a, b, fa, fb)
            out.append(andoyer_to_state(u * r, r, lv, gv, cv))
    return out


def mutate(images: Mapping[str, sp.Expr], key: str, new: sp.Expr) -> dict[str, sp.Expr]:
    """A copy of ``images`` with one entry changed (for refutation tests)."""
    d = dict(images)
    d[key] = new
    return d


__all__ = [
    "ANDOYER",
    "CHARTS",
    "EULER",
    "Chart",
    "Darboux",
    "andoyer_formulas",
    "andoyer_to_state",
    "canonical_bracket",
    "darboux",
    "euler_formulas",
    "lift_to_level",
    "state_to_andoyer",
    "to_chart_poly",
]
