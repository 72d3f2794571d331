"""symtop: the Euler–Poisson equations and their integrable cases, checked exactly.

Borisov & Mamaev, *Euler–Poisson equations and integrable cases*,
Regular and Chaotic Dynamics 6(3), 2001.  Every checkable formula of the paper
is a :class:`symtop.claims.Claim`; ``symtop verify`` decides them.  Claims from any other
source are TOML files (:func:`load_claims`) or one call of :func:`claim`.

The public API (what a notebook needs), imported lazily:

>>> import symtop
>>> symtop.bracket("M1*g2", "M3")
-M1*g1 + M2*g2
>>> c = symtop.claim(H="(M1**2 + M2**2 + 4*M3**2)/2 - x*g1", F="M3*(M1**2 + M2**2) + x*M1*g3",
...                  on=["M1*g1 + M2*g2 + M3*g3 = 0"], parameters=["x"])
>>> r = symtop.run(c, with_witness=False)
>>> r.status, r.certificate.kind
('verified', 'ideal')
>>> symtop.run(symtop.claim(H="(M1**2 + M2**2 + 4*M3**2)/2 - x*g1",
...                         F="M3*(M1**2 + M2**2) + x*M1*g3", parameters=["x"]),
...            with_witness=False).status
'fails'
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence

__version__ = "0.1.0"

__all__ = [
    "Claim",
    "Formula",
    "Hypotheses",
    "Result",
    "bobylev_steklov",
    "bracket",
    "claim",
    "euler",
    "general_top",
    "goryachev_chaplygin",
    "kovalevskaya",
    "lagrange",
    "latex",
    "load_claims",
    "read_formula",
    "run",
    "space",
]

# name → (module, attribute): resolved on first use (PEP 562), so importing symtop is cheap
_LAZY = {
    "Claim": ("symtop.claims", "Claim"),
    "Formula": ("symtop.claims", "Formula"),
    "Result": ("symtop.claims", "Result"),
    "run": ("symtop.claims", "run"),
    "Hypotheses": ("symtop.hypotheses", "Hypotheses"),
    "load_claims": ("symtop.sources", "load_claims"),
    "space": ("symtop.bodies.spaces", "space"),
    "bobylev_steklov": ("symtop.bodies.tops", "bobylev_steklov"),
    "euler": ("symtop.bodies.tops", "euler"),
    "general_top": ("symtop.bodies.tops", "general_top"),
    "goryachev_chaplygin": ("symtop.bodies.tops", "goryachev_chaplygin"),
    "kovalevskaya": ("symtop.bodies.tops", "kovalevskaya"),
    "lagrange": ("symtop.bodies.tops", "lagrange"),
}


def __getattr__(name: str):
    if name == "read_formula":
        from symtop.algebra import parse

        fn = getattr(parse, "read_formula", None) or parse.parse_formula
        globals()[name] = fn
        return fn
    if name in _LAZY:
        import importlib

        mod, attr = _LAZY[name]
        val = getattr(importlib.import_module(mod), attr)
        globals()[name] = val
        return val
    raise AttributeError(f"module 'symtop' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(__all__))


def bracket(f, g, algebra: str = "e3", parameters: Iterable[str] = (), variables=None):
    """{f, g} on a declared phase space (default e(3), no parameters), as a SymPy expression.

    ``f``, ``g``: formula strings (read against the declared names only: an undeclared name
    raises :class:`symtop.algebra.parse.FormulaError`) or SymPy expressions.

    >>> bracket("M1", "M2")
    -M3
    >>> bracket("M1*al2", "M3", algebra="e3xr3")
    -M1*al1 + M2*al2
    """
    from symtop.algebra.rings import to_poly
    from symtop.bodies.spaces import space as _space

    S = _space(algebra, variables, tuple(parameters))
    R = S.ring()
    fs, gs = (S.parse(x) if isinstance(x, str) else x for x in (f, g))
    return S.bracket(to_poly(fs, R), to_poly(gs, R)).as_expr()


def claim(
    H: str | None = None,
    F: str | None = None,
    *,
    kind: str = "integral",
    on: Sequence[str] = (),
    nonzero: Sequence[str] = (),
    real: Sequence[str] = (),
    algebra: str = "e3",
    parameters: Iterable[str] = (),
    variables: Sequence[str] | None = None,
    latex: Mapping[str, str] | None = None,
    id: str = "claim",
    expected: str = "verified",
    source: str = "symtop.claim",
    **fields,
):
    """A claim from keyword arguments, exactly as a ``[[claim]]`` table of a claim file
    (:mod:`symtop.sources`): ``kind`` integral (``H``, ``F``), invariant (``H``,
    ``relations=[...]``), identity (``lhs=``, ``rhs=``) or lax (``H``, ``L=``, ``A=``)."""
    from symtop.sources import claim_from_table, make_space

    table = {"algebra": algebra, "parameters": list(parameters), "latex": dict(latex or {})}
    if variables is not None:
        table["variables"] = list(variables)
    S = make_space(table, "space")
    t = {"id": id, "kind": kind, "expected": expected, "on": list(on), "nonzero": list(nonzero)}
    t["real"] = list(real)
    if H is not None:
        t["H"] = H
    if F is not None:
        t["F"] = F
    t.update(fields)
    return claim_from_table(t, S, source=source, where="claim")


def latex(obj) -> str:
    """LaTeX of a claim (its printed formula), a result (status and formula), a
    :class:`~symtop.claims.Formula`, or a SymPy expression.

    >>> latex(bracket("M1", "M2"))
    '- M_{3}'
    """
    import sympy as sp

    if isinstance(obj, sp.Basic):
        return sp.latex(obj)
    if hasattr(obj, "_repr_latex_"):
        return obj._repr_latex_().strip("$")
    if hasattr(obj, "latex") and callable(obj.latex):
        return obj.latex()
    return sp.latex(sp.sympify(obj))
