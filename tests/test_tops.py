"""Bodies defined once (issue 9 item 2): every top's integrals, rings on request, perturbations."""

import doctest

import pytest
import sympy as sp

from symtop.algebra.rings import phase_ring
from symtop.bodies import top, tops
from symtop.bodies.spaces import space
from symtop.bodies.top import Top


def test_doctests():
    assert doctest.testmod(tops).failed == 0
    result = doctest.testmod(top)
    assert result.attempted > 0 and result.failed == 0


def _commutes(top, name):
    F = top.integrals[name]
    b = top.dot(F)
    if name in top.levels:
        _q, r = b.div(list(top.levels[name]))
        return r == 0
    return b == 0


@pytest.mark.parametrize("name", sorted(tops.TOPS))
def test_every_integral_commutes_and_a_perturbation_does_not(name):
    top = tops.TOPS[name]()
    for k in top.integrals:
        assert _commutes(top, k), (name, k)
        # the perturbed integral must fail: add a phase variable that is not an integral
        x = top.phase[0]
        assert top.dot(x) != 0
        bad = Top(top.name, top.space, top.H, {k: top.integrals[k] + x}, levels=dict(top.levels))
        assert not _commutes(bad, k), (name, k)


def test_gc_integral_needs_its_level():
    top = tops.goryachev_chaplygin()
    assert top.dot(top.integrals["F"]) != 0
    assert _commutes(top, "F")


def test_original_constructors_and_rings_unchanged():
    k = tops.kovalevskaya()
    assert k.ring() == phase_ring("x") and k.H.ring == phase_ring("x")
    assert k.ring == phase_ring("x") and list(k.ring.gens) == list(phase_ring("x").gens)
    assert tops.kovalevskaya(1).ring() == phase_ring()
    assert tops.kovalevskaya(kappa=True).ring() == phase_ring("x", "kappa")
    assert tops.general_top().ring() == phase_ring("a1", "a2", "a3", "r1", "r2", "r3", "mu")
    assert tops.lagrange().ring() == phase_ring("a1", "a3", "mu", "r3")
    assert tops.bobylev_steklov().ring() == phase_ring("a")
    M1, M2, M3, g1, _g2, _g3, x = phase_ring("x").gens
    assert k.H == (M1**2 + M2**2 + 2 * M3**2) / 2 - x * g1
    assert k.integrals["F3"] == k.quantities["k1"] ** 2 + k.quantities["k2"] ** 2
    assert k.param("x") == x and k.kappa == 0
    assert tops.kovalevskaya(kappa=True).kappa == phase_ring("x", "kappa").gens[7]


def test_ring_extra_order_and_over():
    k = tops.kovalevskaya("x")
    R = k.ring(extra=("h", "c", "k2"), order="grevlex")
    assert [str(s) for s in R.symbols][-3:] == ["h", "c", "k2"] and str(R.order) == "grevlex"
    K = k.over(extra=("h",), order="grevlex")
    assert K.H.ring == K.ring(extra=("h",), order="grevlex")
    assert K.dot(K.integrals["F3"]) == 0
    assert k.poly("F3", R).as_expr() == k.integrals["F3"].as_expr()
    with pytest.raises(KeyError):
        k.poly("F4")
    assert k.at({"x": 1}).H == tops.kovalevskaya(1).H
    with pytest.raises(ValueError):
        k.at({"y": 1})


def test_vector_field_is_def1_for_the_general_top():
    """The bracket's field equals Def1 typed independently: Ṁ = M × AM + μ r × γ, γ̇ = γ × AM."""
    top = tops.general_top()
    M1, M2, M3, g1, g2, g3, a1, a2, a3, r1, r2, r3, mu = top.ring.gens
    w = (a1 * M1, a2 * M2, a3 * M3)
    M, g, r = (M1, M2, M3), (g1, g2, g3), (r1, r2, r3)

    def cross(u, v):
        return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])

    dM = [p + mu * q for p, q in zip(cross(M, w), cross(r, g))]
    dg = list(cross(g, w))
    assert list(top.vector_field()) == dM + dg


def test_gyrostat_convention():
    top = tops.gyrostat(r=(0, 0, 0))
    _M1, M2, M3, _g1, _g2, _g3, _a1, a2, a3, _l1, l2, l3 = top.ring.gens
    # ω = A(M + λ): Ṁ1 = (M × ω)_1 = M2 a3 (M3 + l3) − M3 a2 (M2 + l2)
    assert top.vector_field()[0] == M2 * a3 * (M3 + l3) - M3 * a2 * (M2 + l2)
    assert top.dot(top.integrals["M^2"]) == 0


def test_kovalevskaya_gyrostat_integral_rederived():
    """The coefficients of the gyrostat's F are forced: an ansatz with unknowns has one solution."""
    S = space("e3", parameters=("x", "l", "u1", "u2", "u3"))
    R = S.ring()
    M1, M2, M3, _g1, _g2, g3, x, l, u1, u2, u3 = R.gens
    base = tops.kovalevskaya_gyrostat()
    H = base.poly("H", R)
    F3 = tops.kovalevskaya("x").poly("F3", R)
    F = F3 + u1 * l * M3 * (M1**2 + M2**2) + u2 * l * x * M1 * g3 + u3 * l**2 * (M1**2 + M2**2)
    b = S.bracket(F, H)
    eqs = sp.Poly(b.as_expr(), *sp.symbols("M1 M2 M3 g1 g2 g3 x l")).coeffs()
    sol = sp.solve(eqs, sp.symbols("u1 u2 u3"), dict=True)
    assert sol == [{sp.Symbol("u1"): -2, sp.Symbol("u2"): -4, sp.Symbol("u3"): -4}]
    assert sp.expand(base.poly("F", R).as_expr() - F.as_expr().subs(sol[0])) == 0


def test_two_field_top_lives_on_nine_variables():
    top = tops.kovalevskaya_two_fields()
    assert top.space.name == "e3xr3" and len(top.phase) == 9
    assert top.dot(top.integrals["K"]) == 0
    assert len(top.casimirs) == 3 and all(top.dot(C) == 0 for C in top.casimirs)
    gen = tops.two_field_top()
    assert len(gen.vector_field()) == 9


def test_clebsch_needs_its_condition():
    top = tops.clebsch()
    eps = top.param("eps")
    g1 = top.phase[3]
    bad = Top("x", top.space, top.H + eps * g1**2, dict(top.integrals))
    assert bad.dot(bad.integrals["F"]) != 0


def test_evaluate_in_another_field_and_as_written():
    from sympy.polys.fields import FracField

    top = tops.kovalevskaya("x")
    K = FracField(("s", "t", "x"), sp.QQ, "lex")
    s, t, x = K.gens
    pt = {"M1": s, "M2": t, "M3": s / t, "g1": 1 - s, "g2": t, "g3": s * t, "x": x}
    out = top.evaluate(pt)
    R = top.ring()
    sub = {sp.Symbol(k): v.as_expr() for k, v in pt.items()}
    for name in ("H", "F3", "k1", "k2"):
        expect = sp.sympify(top.poly(name).as_expr()).xreplace(sub)
        assert sp.simplify(out[name].as_expr() - expect) == 0
    assert len(R.gens) == 7
    # as written: the factored form a transcription would type, not the expanded polynomial
    M1, M2, g1, g2, x_ = sp.symbols("M1 M2 g1 g2 x")
    assert top.expr_of("F3") == ((M1**2 - M2**2) / 2 + x_ * g1) ** 2 + (M1 * M2 + x_ * g2) ** 2
    assert tops.kovalevskaya(1).at({}).builder is not None
    assert tops.kovalevskaya("x").at({"x": 1}).expr_of("F3") == tops.kovalevskaya(1).expr_of("F3")
    with pytest.raises(ValueError):
        top.evaluate({"M1": 1})


def test_commutes_on_any_space_with_a_recomputable_certificate():
    from symtop.bodies.decide import commutes_on

    top = tops.kovalevskaya_two_fields()
    ok = commutes_on(top.space, top.H, top.integrals["K"], "two fields")
    assert ok.holds is True and ok.certificate.recheck()
    bad = commutes_on(top.space, top.H, top.integrals["K"] + top.phase[4], "perturbed")
    assert bad.holds is False
    gc = tops.goryachev_chaplygin()
    E = gc.space
    H = "(M1**2 + M2**2 + 4*M3**2)/2 - x*g1"
    F = "M3*(M1**2 + M2**2) + x*M1*g3"
    assert commutes_on(E, H, F).holds is False
    on = commutes_on(E, H, F, level="M1*g1 + M2*g2 + M3*g3")
    assert on.holds is True and on.certificate.recheck()
    assert commutes_on(E, H, F + " + M1", level="M1*g1 + M2*g2 + M3*g3").holds is False
