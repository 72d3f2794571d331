"""symtop.algebra.elliptic: Jacobi sn, cn, dn as SymPy functions; exact tower reduction."""

from __future__ import annotations

import mpmath as mp
import pytest
import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.fields import FracField
from sympy.polys.rings import PolyRing

from symtop.algebra.elliptic import (
    Tower,
    cn,
    decide_stacked,
    dn,
    elliptic_field,
    evaluate,
    hyperbolic_derivation,
    hyperbolic_field,
    hyperbolic_tower,
    jacobi_derivation,
    jacobi_mp,
    jacobi_tower,
    sn,
)

u, m, a = sp.symbols("u m a")


def test_derivative_rules():
    assert sp.diff(sn(u, m), u) == cn(u, m) * dn(u, m)
    assert sp.diff(cn(u, m), u) == -sn(u, m) * dn(u, m)
    assert sp.diff(dn(u, m), u) == -m * sn(u, m) * cn(u, m)
    assert sp.diff(cn(a * u, m), u) == -a * sn(a * u, m) * dn(a * u, m)  # chain rule


def test_special_values():
    assert sn(0, m) == 0 and cn(0, m) == 1 and dn(0, m) == 1
    assert sn(u, 0) == sp.sin(u) and cn(u, 0) == sp.cos(u) and dn(u, 0) == 1
    assert sn(u, 1) == sp.tanh(u) and cn(u, 1) == 1 / sp.cosh(u) and dn(u, 1) == 1 / sp.cosh(u)
    assert sn(-u, m) == -sn(u, m) and cn(-u, m) == cn(u, m) and dn(-u, m) == dn(u, m)


@pytest.mark.parametrize("uv,mv", [("3/10", "2/5"), ("17/10", "9/10"), ("1/7", "1/100")])
def test_numeric_values_and_relations_at_40_digits(uv, mv):
    U, Mv = sp.Rational(uv), sp.Rational(mv)
    s, c, d = (f(U, Mv).evalf(45) for f in (sn, cn, dn))
    with mp.workdps(40):
        ref = jacobi_mp("sn", mp.mpf(U.p) / U.q, mp.mpf(Mv.p) / Mv.q)
        assert abs(mp.mpf(sp.sstr(s)) - ref) < mp.mpf(10) ** -38
    assert abs(s**2 + c**2 - 1) < sp.Float(10) ** -38
    assert abs(d**2 + Mv * s**2 - 1) < sp.Float(10) ** -38


def test_numeric_derivative_matches_rule():
    with mp.workdps(40):
        U, Mv = mp.mpf("0.37"), mp.mpf("0.61")
        num = mp.diff(lambda v: mp.ellipfun("cn", v, m=Mv), U)
        rule = sp.N(sp.diff(cn(u, sp.Rational(61, 100)), u).subs(u, sp.Rational(37, 100)), 40)
        assert abs(num - mp.mpf(sp.sstr(rule))) < mp.mpf(10) ** -35


def test_tower_reduces_the_algebraic_relations_with_certificate():
    _K, R = elliptic_field(("m",))
    tw = jacobi_tower(R, R.gens[0])
    M_, S, C, D = R.gens
    ok, ce = tw.certificate(S**2 + C**2 - 1, "sn² + cn² = 1")
    assert ok and ce.kind == "ideal" and ce.recheck()
    ok, ce = tw.certificate(D**2 + M_ * S**2 - 1, "dn² + m sn² = 1")
    assert ok and ce.recheck()
    assert tw.reduce(C**3)[0] == C - C * S**2


def test_tower_rejects_false_relations():
    _K, R = elliptic_field(("m",))
    tw = jacobi_tower(R, R.gens[0])
    _M, S, C, D = R.gens
    for wrong in (S**2 + C**2 - 2, D**2 + S**2 - 1, C**2 - S**2):
        ok, ce = tw.certificate(wrong, "wrong")
        assert not ok and ce.kind == "nonzero" and ce.recheck()


def test_tower_rule_must_not_contain_its_variable():
    R = PolyRing(("v", "w"), QQ, "lex")
    with pytest.raises(ValueError):
        Tower.of(R, {"v": R.gens[0] + 1})


def test_cn_solves_its_ode_exactly_and_a_wrong_one_fails():
    """ζ = cn(a t | m): ζ̇² = a²(1 − ζ²)(1 − m + m ζ²)."""
    K, R = elliptic_field(("a", "m"))
    A, Mp, _S, C, _D = K.gens
    d = jacobi_derivation(K, A, Mp)
    tw = jacobi_tower(R, R.gens[1])
    z = C
    res = d(z) ** 2 - A**2 * (1 - z**2) * (1 - Mp + Mp * z**2)
    assert tw.certificate(res, "cn ODE")[0]
    bad = d(z) ** 2 - A**2 * (1 - z**2) * (1 + Mp * z**2)
    assert not tw.certificate(bad, "wrong ODE")[0]


def test_sech_ode():
    K, R = hyperbolic_field(("a",))
    A, _Sh, Ch = K.gens
    d = hyperbolic_derivation(K, A)
    z = 1 / Ch
    tw = hyperbolic_tower(R)
    assert tw.certificate(d(z) ** 2 - A**2 * z**2 * (1 - z**2), "sech")[0]
    assert not tw.certificate(d(z) ** 2 - A**2 * z**2 * (1 + z**2), "wrong")[0]


def test_evaluate_is_restricted_to_rational_expressions():
    K = FracField(("p", "q"), QQ)
    p, q = sp.symbols("p q")
    assert (
        evaluate((p + q / 2) ** 2 / q, {p: K.gens[0], q: K.gens[1]}, K)
        == (K.gens[0] + K.gens[1] / 2) ** 2 / K.gens[1]
    )
    with pytest.raises(ValueError):
        evaluate(sp.sin(p), {p: K.gens[0]}, K)
    r = sp.Symbol("r")
    Kr = FracField(("p", "r"), QQ)
    assert (
        evaluate(1 / sp.sqrt(p**2 + 1), {p: Kr.gens[0], sp.sqrt(p**2 + 1): Kr.gens[1]}, Kr)
        == 1 / Kr.gens[1]
    )
    del r


def test_stacked_certificate_needs_every_part():
    _K, R = elliptic_field(("m",))
    tw = jacobi_tower(R, R.gens[0])
    M_, S, C, D = R.gens
    ok, ce = decide_stacked([("a", S**2 + C**2 - 1), ("b", D**2 + M_ * S**2 - 1)], tw, "both")
    assert ok and ce.recheck()
    ok, ce = decide_stacked([("a", S**2 + C**2 - 1), ("b", D**2 + S**2 - 1)], tw, "one wrong")
    assert not ok and ce.kind == "nonzero" and dict(ce.extra)["e2"].endswith("FAILS")
