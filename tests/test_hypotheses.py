"""Hypotheses as objects: parsing, and the kind of truth each decision proves."""

import pytest

from symtop.algebra import certificates as cert
from symtop.algebra.rings import ring_of
from symtop.hypotheses import Hypotheses, HypothesisError, Truth, decide, read, read_equation

NAMES = ["M1", "M2", "M3", "g1", "g2", "g3", "x", "h"]
R = ring_of(NAMES)
M1, M2, M3, g1, g2, g3, x, h = R.gens


def hyp(**kw):
    return Hypotheses.parse(names=NAMES, **kw)


def certified(d):
    """The decision's cofactors really certify target**power ∈ (generators)."""
    c = cert.membership(d.target, list(d.generators), list(d.cofactors), "t", power=d.power)
    return c.recheck()


def test_parse_levels_relations_nonzero_real():
    H = hyp(
        on=["M1*g1 + M2*g2 + M3*g3 = 0", "g1**2 + g2**2 + g3**2 = 1"],
        nonzero=["x - 1"],
        real=["h > 0"],
    )
    assert len(H.equations) == 2 and len(H.nonzero) == 1 and H.real[0][1] == ">"
    assert H.describe()[2] == "x - 1 ≠ 0"
    assert "\\ne 0" in H.latex()
    assert len(H.strict()) == 2  # x − 1 ≠ 0 and h > 0


def test_named_quantities_in_levels():
    import sympy as sp

    Hs = sp.Symbol("M1") ** 2 / 2
    e = read_equation("H = h", NAMES, {"H": Hs})
    assert sp.expand(e - (Hs - sp.Symbol("h"))) == 0


@pytest.mark.parametrize(
    "text,closest",
    [("M_1*g2", "M1"), ("G2 + M1", None), ("\u041c1 + M2", None)],  # underscore, capital, Cyrillic
)
def test_undeclared_names_are_errors_naming_the_declared_ones(text, closest):
    with pytest.raises(HypothesisError) as e:
        read(text, NAMES)
    msg = str(e.value)
    assert "M1, M2, M3" in msg
    if closest:
        assert f"closest match: {closest!r}" in msg


def test_bad_hypotheses_rejected():
    with pytest.raises(HypothesisError, match="0 = 0"):
        hyp(on=["x = x"])
    with pytest.raises(HypothesisError, match="inequality"):
        hyp(on=["x > 0"])
    with pytest.raises(HypothesisError, match="more than one"):
        hyp(on=["x = 1 = 2"])
    with pytest.raises(HypothesisError, match="contradictory"):
        hyp(nonzero=["x - x"])


def test_identically():
    d = decide(R.zero, hyp(on=["x = 1"]))
    assert d.holds and d.truth.kind == "identically"


def test_on_the_variety_with_cofactors():
    C = M1 * g1 + M2 * g2 + M3 * g3
    d = decide(x * M2 * C, hyp(on=["M1*g1 + M2*g2 + M3*g3 = 0"]))
    assert d.holds and d.truth.kind == "on the variety" and d.power == 1
    assert certified(d)
    # the same target without the level fails, and the residue is the target itself
    d0 = decide(x * M2 * C, Hypotheses())
    assert d0.holds is False and d0.remainder == x * M2 * C


def test_radical_power_recorded():
    d = decide(M1, hyp(on=["M1**2 = 0"]))
    assert d.holds and d.truth.kind == "on the variety" and d.power == 2
    assert "radical" in d.truth.describe()
    assert certified(d)


def test_rabinowitsch_where_nonzero():
    d = decide(M1, hyp(on=["x*M1 = 0"], nonzero=["x"]))
    assert d.holds and d.truth.kind == "where nonzero" and d.truth.assumed_nonzero == ("x",)
    assert any(str(g).startswith("-t*x + 1") or "t" in str(g) for g in d.generators)
    assert certified(d)
    # without x ≠ 0 it is false (M1 need not vanish where x = 0)
    d0 = decide(M1, hyp(on=["x*M1 = 0"]))
    assert d0.holds is False


def test_strict_real_condition_implies_nonzero():
    d = decide(M1, hyp(on=["x*M1 = 0"], real=["x > 0"]))
    assert d.holds and d.truth.kind == "where nonzero"
    assert d.truth.real_unused and "real point" in d.truth.describe()
    d2 = decide(M1, hyp(on=["x*M1 = 0"], real=["x >= 0"]))  # ≥ 0 does not exclude x = 0
    assert d2.holds is False


def test_component():
    d = decide(M1, hyp(on=["M1*M2 = 0"], component=["M1 = 0"]))
    assert d.holds and d.truth.kind == "on a component"
    assert decide(M1, hyp(on=["M1*M2 = 0"])).holds is False


def test_inconsistent_hypotheses_prove_nothing():
    d = decide(M1, hyp(on=["x = 0"], nonzero=["x"]))
    assert d.holds is False and d.inconsistent
    # 1 = Σ cofactor·generator: the certificate of the inconsistency re-checks
    c = cert.membership(R.one.set_ring(d.ring), list(d.generators), list(d.cofactors), "1")
    assert c.recheck()
    d2 = decide(M1, hyp(on=["x = 1", "x = 2"]))
    assert d2.holds is False and d2.inconsistent


def test_truth_kinds_checked():
    with pytest.raises(ValueError):
        Truth("somewhere")
