"""Phase spaces as data (issue 9 item 1): declarations, structure constants, Casimirs, rings."""

import doctest
import itertools
from fractions import Fraction

import pytest
import sympy as sp
from sympy.polys.domains import QQ

from symtop.bodies import spaces
from symtop.bodies.brackets import LiePoisson, tensor_jacobiator
from symtop.bodies.spaces import space

ALL = [
    space("e3"),
    space("so4"),
    space("so31"),
    space("kappa"),
    space("kappa", kappa="k", parameters=("k",)),
    space("e3xr3"),
]


def test_doctests():
    assert doctest.testmod(spaces).failed == 0


def test_defaults_and_latex():
    E = space("e3")
    assert E.variables == ("M1", "M2", "M3", "g1", "g2", "g3") and E.parameters == ()
    assert E.latex["g1"] == r"\gamma_1" and E.latex["M3"] == "M_3"
    T = space("e3xr3", parameters=("lam", "k2"), latex={"lam": r"\Lambda"})
    assert T.variables == ("M1", "M2", "M3", "al1", "al2", "al3", "be1", "be2", "be3")
    assert T.latex["al2"] == r"\alpha_2" and T.latex["be1"] == r"\beta_1"
    assert T.latex["lam"] == r"\Lambda" and T.latex["k2"] == "k^2"
    assert T.names == T.variables + ("lam", "k2")
    assert space("kappa").latex["kappa"] == r"\varkappa"


@pytest.mark.parametrize(
    "kw",
    [
        {"algebra": "e3", "variables": ("M1", "M2", "M3", "g1", "g2")},
        {"algebra": "e3", "parameters": ("M1",)},
        {"algebra": "e3", "parameters": ("lambda",)},
        {"algebra": "e3", "parameters": ("М1",)},  # Cyrillic М
        {"algebra": "e3", "kappa": 2},
        {"algebra": "su2"},
        {"algebra": "e3", "latex": {"zz": "z"}},
    ],
)
def test_bad_declarations(kw):
    with pytest.raises(ValueError):
        space(**kw)


def test_ring_order_and_cache():
    T = space("e3xr3", parameters=("x",))
    R = T.ring(extra=("h",))
    assert [str(s) for s in R.symbols] == list(T.names) + ["h"]
    assert T.ring(extra=("h",)) is R
    G = T.ring(order="grevlex")
    assert str(G.order) == "grevlex" and G is not T.ring()
    assert space("e3").ring(domain=QQ.algebraic_field(sp.sqrt(2))).domain != QQ
    with pytest.raises(ValueError):
        T.ring(extra=("M1",))


@pytest.mark.parametrize("S", ALL, ids=lambda s: f"{s.name}-{s.kappa}")
def test_jacobi_and_casimirs(S):
    R = S.ring()
    LP = S.poisson(R)
    x = S.gens(R)
    assert tensor_jacobiator(LP.tensor(), x) == {}
    for C, v in itertools.product(S.casimirs_in(R), x):
        assert S.bracket(C, v) == 0
    # the structure is not degenerate: some bracket of generators is nonzero for each M_i
    for i in range(3):
        assert any(S.bracket(x[i], v) != 0 for v in x)


def test_two_field_structure():
    S = space("e3xr3")
    R = S.ring()
    M1, M2, M3, a1, a2, a3, b1, b2, b3 = R.gens
    b = S.bracket
    assert b(M1, M2) == -M3 and b(M1, a2) == -a3 and b(M2, a1) == a3
    assert b(M1, b2) == -b3 and b(M3, b1) == -b2
    for u, v in itertools.combinations((a1, a2, a3, b1, b2, b3), 2):
        assert b(u, v) == 0
    assert len(S.casimirs) == 3
    # a bracket where one sign is wrong fails Jacobi (the test above can fail)
    Pi = S.poisson(R).tensor()
    bad = dict(Pi)
    bad[(0, 4)] = -bad[(0, 4)]
    assert tensor_jacobiator(bad, R.gens) != {}


def test_kappa_bundle_numbers_and_parameter():
    R = space("kappa").ring()
    g1, g2 = R.gens[3], R.gens[4]
    kap = R.gens[6]
    assert space("kappa").bracket(g1, g2) == -kap * R.gens[2]
    assert space("so4").bracket(*space("so4").ring().gens[3:5]) == -space("so4").ring().gens[2]
    R31 = space("so31").ring()
    assert space("so31").bracket(R31.gens[3], R31.gens[4]) == R31.gens[2]
    assert space("kappa", kappa="1/2").kappa == Fraction(1, 2)


def test_vector_field_and_derivative_agree():
    S = space("e3xr3", parameters=("r1", "s2"))
    R = S.ring()
    M1, M2, M3, a1, _a2, _a3, _b1, b2, b3, r1, s2 = R.gens
    H = (M1**2 + M2**2 + 2 * M3**2) / 2 - r1 * a1 - s2 * b2
    vf = S.vector_field(H)
    assert len(vf) == 9
    for v, f in zip(S.gens(R), vf):
        assert S.bracket(v, H) == f
    F = M1 * a1 + M2 * b3
    assert S.derivative(F, H) == S.poisson(R).derivative_along(F, vf)


def test_variables_found_by_name_anywhere_in_ring():
    S = space("e3")
    R = S.ring()
    P = spaces._ring(("h",) + S.variables, "lex", QQ)
    p = P.gens[1] * P.gens[5]
    q = P.gens[3]
    assert (
        LiePoisson(P, space=S).bracket(p, q).as_expr()
        == S.bracket(R.gens[0] * R.gens[4], R.gens[2]).as_expr()
    )


def test_closest_name():
    S = space("e3")
    assert S.closest("M_1") == "M1"
    assert S.closest("G2") == "g2"
    assert S.closest("М1") == "M1"  # Cyrillic
