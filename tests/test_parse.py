"""The restricted parser: formulas in, code never run."""

import pytest
import sympy as sp

from symtop.algebra.parse import FormulaError, parse_formula, parse_polynomial
from symtop.algebra.rings import phase_ring

R = phase_ring("x")


@pytest.mark.parametrize(
    "text,expected",
    [
        ("M1*g2 - 1/2*x^2", sp.Symbol("M1") * sp.Symbol("g2") - sp.Symbol("x") ** 2 / 2),
        ("0.25*M3", sp.Rational(1, 4) * sp.Symbol("M3")),
        ("-(M1+M2)**2", -((sp.Symbol("M1") + sp.Symbol("M2")) ** 2)),
        ("sqrt(2)*gamma1", sp.sqrt(2) * sp.Symbol("g1")),
    ],
)
def test_parses(text, expected):
    assert sp.expand(parse_formula(text) - expected) == 0


@pytest.mark.parametrize(
    "text",
    [
        "__import__('os').system('id')",
        "M1.__class__",
        "(lambda: 1)()",
        "[M1 for M1 in range(3)]",
        "open('x')",
        "M1 if M2 else M3",
        "'a'",
        "M1; M2",
        "getattr(M1, 'x')",
        "M1 < M2",
        "__builtins__",
        "2**10000",
    ],
)
def test_rejects_code(text):
    with pytest.raises(FormulaError):
        parse_formula(text)


def test_unknown_symbol_and_non_polynomial():
    with pytest.raises(FormulaError, match="unknown symbol 'q'"):
        parse_polynomial("q*M1", R)
    with pytest.raises(FormulaError, match="not a polynomial"):
        parse_polynomial("sqrt(M1)", R)
    with pytest.raises(FormulaError, match="not a polynomial"):
        parse_polynomial("1/M1", R)
    assert parse_polynomial("M1^2 - x*g1", R) == R.gens[0] ** 2 - R.gens[6] * R.gens[3]


def test_parse_in_ring_roundtrip_of_a_large_polynomial():
    from symtop.algebra.parse import parse_in_ring
    from symtop.algebra.rings import poly_str
    from symtop.bodies.tops import kovalevskaya

    top = kovalevskaya()
    big = (top.H + top.integrals["F3"]) ** 3  # a few hundred terms, a long left-deep sum
    assert parse_in_ring(poly_str(big), top.ring) == big
    with pytest.raises(FormulaError):
        parse_in_ring("__import__('os')", top.ring)
    with pytest.raises(FormulaError):
        parse_in_ring("sqrt(M1)", top.ring)
    with pytest.raises(FormulaError):
        parse_in_ring("M1**M2", top.ring)
    with pytest.raises(FormulaError, match="unknown symbol"):
        parse_in_ring("q*M1", top.ring)
