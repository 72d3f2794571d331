"""The examples in the docstrings of the public types and functions run, and say what they do."""

import doctest
import importlib

import pytest

MODULES = [
    "symtop",
    "symtop.claims",
    "symtop.hypotheses",
    "symtop.sources",
    "symtop.theory.statements",
    "symtop.bodies.spaces",
    "symtop.algebra.certificates",
]


@pytest.mark.parametrize("name", MODULES)
def test_doctests(name):
    mod = importlib.import_module(name)
    res = doctest.testmod(mod, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert res.failed == 0


@pytest.mark.parametrize(
    "obj",
    [
        "symtop.claims.Claim",
        "symtop.claims.Result",
        "symtop.bodies.spaces.PhaseSpace",
        "symtop.algebra.certificates.Certificate",
    ],
)
def test_public_types_have_examples(obj):
    """Each public type has a doctested example (in its docstring or its module's)."""
    mod_name, attr = obj.rsplit(".", 1)
    mod = importlib.import_module(mod_name)
    tests = doctest.DocTestFinder().find(mod)
    own = [t for t in tests if t.examples and (t.name == obj or t.name.startswith(obj + "."))]
    here = own or [t for t in tests if t.name == mod_name and attr in t.docstring]
    assert any(t.examples for t in here), f"{obj} has no doctested example"


def test_public_api():
    import symtop

    for name in symtop.__all__:
        assert getattr(symtop, name) is not None
    assert {"bracket", "claim", "run", "load_claims", "latex", "read_formula"} <= set(
        symtop.__all__
    )
    assert {"kovalevskaya", "goryachev_chaplygin", "euler", "lagrange"} <= set(symtop.__all__)
    with pytest.raises(AttributeError):
        symtop.no_such_name  # noqa: B018


def test_jupyter_display():
    import symtop

    c = symtop.claim(
        H="(M1**2 + M2**2 + 2*M3**2)/2 - x*g1",
        F="((M1**2 - M2**2)/2 + x*g1)**2 + (M1*M2 + x*g2)**2",
        parameters=["x"],
        id="kov.F3",
        source="a test",
    )
    assert c._repr_latex_().startswith("$") and "\\gamma_1" in c._repr_latex_()
    assert c._repr_markdown_().startswith("**`kov.F3`**")
    r = symtop.run(c, with_witness=False)
    assert "**verified**" in r._repr_markdown_() and "identity" in r._repr_markdown_()
    assert r._repr_latex_().startswith("$")
    assert symtop.latex(c) == c.printed_latex
