"""Andoyer–Deprit and Euler charts (symtop.bodies.canonical; claims sec2.3.andoyer.darboux,
sec1.euler.darboux): the exact Darboux proof, its certificates, and refutation of wrong charts."""

import math
import random
from dataclasses import replace

import pytest
import sympy as sp

from symtop.bodies import canonical as cn


@pytest.mark.parametrize("key", ["andoyer", "euler"])
def test_chart_is_darboux_and_rechecks(key):
    chart, formulas = cn.CHARTS[key]
    d = cn.darboux(formulas(), chart)
    assert d.holds is True and not d.failures
    assert d.certificate.kind == "ideal"
    assert len(d.certificate.parts) == 16  # 15 brackets + 2 Casimirs, one of them on top
    assert d.certificate.recheck()


def test_swapped_conjugate_pairs_refuted():
    # {L, l} = 1 instead of {l, L} = 1: the bracket sign convention matters
    d = cn.darboux(cn.andoyer_formulas(), replace(cn.ANDOYER, pairs=(("L", "l"), ("G", "g"))))
    assert d.holds is False and "{M1, M2}" in d.failures
    assert d.certificate.kind == "nonzero" and d.certificate.recheck()


@pytest.mark.parametrize(
    "key,new",
    [
        ("g1", lambda f: f["g1"].subs(sp.sin(cn.g), -sp.sin(cn.g))),  # a sign
        ("g3", lambda f: f["g3"] + cn.c * cn.L / cn.G**2),  # a factor 2 on c L/G²
        ("M2", lambda f: f["M1"]),  # an index
        ("g2", lambda f: f["g2"] + cn.c * sp.sqrt(cn.G**2 - cn.L**2) * sp.cos(cn.l) / cn.G**2),
    ],
)
def test_wrong_andoyer_chart_refuted(key, new):
    f = cn.andoyer_formulas()
    d = cn.darboux(cn.mutate(f, key, new(f)), cn.ANDOYER)
    assert d.holds is False and d.failures


def test_wrong_euler_chart_refuted():
    f = cn.euler_formulas()
    d = cn.darboux(cn.mutate(f, "M2", f["M2"] + 2 * cn.ptheta * sp.sin(cn.phi)), cn.EULER)
    assert d.holds is False


def test_undeclared_name_is_an_error():
    f = cn.andoyer_formulas()
    with pytest.raises(ValueError, match="undeclared"):
        cn.darboux(cn.mutate(f, "M3", sp.Symbol("zz")), cn.ANDOYER)
    with pytest.raises(ValueError, match="radical"):
        cn.darboux(cn.mutate(f, "M3", sp.sqrt(cn.G**2 + cn.L**2)), cn.ANDOYER)


def test_numeric_round_trip():
    rng = random.Random(3)
    for _ in range(50):
        G = rng.uniform(0.5, 3)
        L, c = G * rng.uniform(-0.95, 0.95), G * rng.uniform(-0.95, 0.95)
        l, g = rng.uniform(0, 2 * math.pi), rng.uniform(0, 2 * math.pi)
        y = cn.andoyer_to_state(L, G, l, g, c)
        assert abs(sum(v * v for v in y[3:]) - 1) < 1e-13
        L2, G2, l2, g2, c2 = cn.state_to_andoyer(y)
        assert max(abs(L2 - L), abs(G2 - G), abs(c2 - c)) < 1e-12
        assert abs(math.remainder(l2 - l, 2 * math.pi)) < 1e-10
        assert abs(math.remainder(g2 - g, 2 * math.pi)) < 1e-10


def test_lift_finds_the_energy_level():
    def H(y):  # Kovalevskaya, x = 1
        return (y[0] ** 2 + y[1] ** 2 + 2 * y[2] ** 2) / 2 - y[3]

    ys = cn.lift_to_level(H, 0.5, 0.0, 1.0, 0.2, math.pi / 2)
    assert ys
    for y in ys:
        assert abs(H(y) - 0.5) < 1e-12
        L, G, _l, g, c = cn.state_to_andoyer(y)
        assert abs(L / G - 0.2) < 1e-12 and abs(g - math.pi / 2) < 1e-12 and abs(c) < 1e-12
