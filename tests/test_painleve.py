"""Kovalevskaya exponents (issue 14): resonances, compatibility, the classical cases."""

from __future__ import annotations

import pytest
import sympy as sp

from symtop.theory import painleve as PV

a = sp.Symbol("a")
rho = PV.rho


def test_kovalevskaya_family_candidates_are_1_and_2():
    fa = PV.kovalevskaya_family_analysis(check_values=())
    assert fa.candidates == [1, 2]
    polys = {sp.factor(b.poly) for b in fa.balances}
    assert any(p.has(2 * a - rho**2 + rho - 2) or sp.expand(p).has(a) for p in polys)
    assert any("k*(k - 1)/2" in s for s in fa.argument)


def test_kovalevskaya_a2_balance_conditions_hold():
    S = PV.euler_poisson((1, 1, 2), (1, 0, 0))
    bs = [b for b in PV.balances(S) if not any(v.free_symbols for v in b.c0.values())]
    assert bs
    for b in bs:
        lr = PV.laurent_check(S, b)
        assert all(r.is_integer for r in lr.resonances)
        assert lr.all_hold and lr.conditions


def test_goryachev_chaplygin_half_integer_resonances_and_puiseux():
    """a = 4: balance II has resonances −1/2, 3/2 (algebraic branching: not meromorphic);
    the Puiseux series in t^(1/2) passes every compatibility condition (weak Painlevé,
    formally, checked here rather than assumed)."""
    S = PV.euler_poisson((1, 1, 4), (1, 0, 0))
    bII = [b for b in PV.balances(S) if b.c0[PV.Y[0]] == 0 and b.c0[PV.Y[1]] == 0]
    assert bII
    b = bII[0]
    assert sorted(b.resonances) == [-1, sp.Rational(-1, 2), sp.Rational(3, 2), 2, 3, 4]
    lr = PV.laurent_check(S, b, q=2)
    assert lr.all_hold and sp.Rational(3, 2) in lr.conditions


def test_euler_every_A():
    e = PV.euler_analysis()
    assert e.balance_residual == (0, 0, 0)
    assert sp.expand(e.resonances_poly + (rho - 2) ** 2 * (rho + 1)) == 0
    assert e.omega_squared == -1 and sorted(e.gamma_exponents) == [-1, 0, 1]


def test_lagrange_every_a():
    bs = PV.lagrange_family_resonances()
    assert bs
    for b in bs:
        assert not b.poly.has(a)  # the resonances do not depend on a
        assert sorted(b.resonances) == [-1, 0, 1, 2, 3, 4]


def test_other_values_fail_the_necessary_condition():
    """a = 3: the resonances (1 ± √17)/2 are irrational; a = 7: balance I is all-integer
    (ρ = 4, −3) but balance II has 2/7 − 1 — either way not meromorphic."""
    S3 = PV.euler_poisson((1, 1, 3), (1, 0, 0))
    assert any(not sp.nsimplify(r).is_rational for b in PV.balances(S3) for r in b.resonances)
    S7 = PV.euler_poisson((1, 1, 7), (1, 0, 0))
    res = [sp.nsimplify(r) for b in PV.balances(S7) for r in b.resonances]
    assert sp.Rational(-5, 7) in res and 4 in res and -3 in res


@pytest.mark.slow
def test_full_family_checks():
    fa = PV.kovalevskaya_family_analysis(check_values=(1, 2, 4))
    for v in (1, 2):
        assert all(lr.all_hold for _b, lr in fa.checks[v])
