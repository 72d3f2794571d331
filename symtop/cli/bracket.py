"""``symtop bracket F G [--kappa K]``: the Lie–Poisson bracket of two typed polynomials."""

from __future__ import annotations

from symtop.cli.io import UsageError


def register(sub) -> None:
    """Add ``bracket`` to the ``symtop`` sub-commands."""
    b = sub.add_parser("bracket", help="the e(3) (or κ-bundle) bracket of two polynomials")
    b.add_argument("f")
    b.add_argument("g")
    b.add_argument("--kappa", default=None)
    b.set_defaults(fn=cmd_bracket)


def cmd_bracket(args) -> int:
    from symtop.algebra.parse import FormulaError, parse_formula
    from symtop.algebra.rings import PHASE, ring_for, to_poly
    from symtop.bodies.brackets import LiePoisson

    try:
        f = parse_formula(args.f)
        g = parse_formula(args.g)
        kap = parse_formula(args.kappa) if args.kappa else 0
        R = ring_for(f, g, kap)
        LP = LiePoisson(R, to_poly(kap, R))
        b = LP.bracket(to_poly(f, R), to_poly(g, R))
    except (FormulaError, ValueError) as exc:
        raise UsageError(str(exc)) from None
    del PHASE
    print(b.as_expr())
    return 0
