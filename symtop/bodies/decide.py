"""Deciders shared by the paper's claims: commuting integrals, polynomial identities,
membership in a principal ideal.  Each returns a :class:`~symtop.claims.Check`
whose certificate records exactly what was computed.
"""

from __future__ import annotations

from dataclasses import replace

import sympy as sp

from symtop.algebra import certificates as cert
from symtop.algebra.rings import expr_str, poly_str, ring_for, to_poly
from symtop.bodies.brackets import LiePoisson
from symtop.claims import Check


def identity(expr, summary: str, params: tuple[str, ...] = ()) -> Check:
    """``expr`` (a SymPy polynomial) is the zero polynomial over Q."""
    R = ring_for(expr, params=params)
    p = to_poly(sp.expand(expr), R)
    c = cert.identity_of(expr_str(expr), p, summary)
    return Check(p == 0, c)


def commutes(H, F, summary: str, kappa: bool = False) -> Check:
    """{F, H} = 0 identically on the Lie–Poisson algebra (e(3), or the κ-bundle)."""
    R = ring_for(H, F, params=("kappa",) if kappa else ())
    LP = LiePoisson(R, R.gens[[str(s) for s in R.symbols].index("kappa")] if kappa else 0)
    b = LP.bracket(to_poly(F, R), to_poly(H, R))
    c = cert.identity(b, summary + f" Computed {{F, H}} in Q[{', '.join(map(str, R.symbols))}].")
    statement = [("F", expr_str(F)), ("H", expr_str(H))]
    return Check(b == 0, cert.bound(c, statement, "bracket(F, H)", "kappa" if kappa else "e3"))


def commutes_modulo(H, F, g, summary: str) -> Check:
    """{F, H} = q·g for a polynomial cofactor q (exact division), i.e. F is an integral on g = 0."""
    R = ring_for(H, F, g)
    LP = LiePoisson(R)
    b = LP.bracket(to_poly(F, R), to_poly(H, R))
    gp = to_poly(g, R)
    q, r = b.div([gp])
    statement = ([("F", expr_str(F)), ("H", expr_str(H))], "bracket(F, H)", "e3")
    if r == 0:
        return Check(True, cert.bound(cert.membership(b, [gp], [q[0]], summary), *statement))
    c = cert.nonzero(r, summary + " Remainder of {F, H} on division by g:")
    return Check(
        False,
        cert.bound(replace(c, generators=(poly_str(gp),), cofactors=(poly_str(q[0]),)), *statement),
    )


def commutes_on(space, H, F, summary: str = "", level=None) -> Check:
    """{F, H} = 0 on any declared phase space (e(3), so(4), so(3,1), the κ-bundle, e(3) ⊕ R³).

    ``H``, ``F``: formula strings in the space's declared names (read by the restricted
    parser), SymPy expressions or ring elements.  ``level``: one polynomial g; then F is an
    integral on g = 0 when {F, H} = q·g (exact division).  The certificate carries F, H and
    the construction ``bracket(F, H)`` under the space's structure (recomputable)."""
    from symtop.bodies.spaces import PhaseSpace

    if not isinstance(space, PhaseSpace):
        raise TypeError("space: a symtop.bodies.spaces.PhaseSpace")
    R = space.ring()

    def poly(v):
        if isinstance(v, str):
            v = space.parse(v)
        return to_poly(v, R)

    Fp, Hp = poly(F), poly(H)
    b = space.bracket(Fp, Hp)
    names = ", ".join(map(str, R.symbols))
    statement = ([("F", Fp), ("H", Hp)], "bracket(F, H)", space.name)
    if level is None:
        c = cert.identity(b, (summary + " " if summary else "") + f"{{F, H}} in Q[{names}].")
        return Check(b == 0, cert.bound(c, *statement))
    gp = poly(level)
    q, r = b.div([gp])
    if r == 0:
        return Check(True, cert.bound(cert.membership(b, [gp], [q[0]], summary), *statement))
    c = cert.nonzero(r, summary + " Remainder of {F, H} on division by the level:")
    return Check(
        False,
        cert.bound(replace(c, generators=(poly_str(gp),), cofactors=(poly_str(q[0]),)), *statement),
    )
