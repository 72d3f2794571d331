"""Generic deciders (integral, invariant, identity, lax): certificates carry the statement."""

from dataclasses import replace

import mpmath as mp
import pytest

from symtop.algebra.parse import parse_formula as p
from symtop.algebra.parse import parse_in_ring
from symtop.bodies.spaces import space
from symtop.hypotheses import Hypotheses
from symtop.theory import statement_witnesses as sw
from symtop.theory import statements as st

E = space("e3", parameters=["x"])
GC_H = p("(M1**2 + M2**2 + 4*M3**2)/2 - x*g1")
GC_F = p("M3*(M1**2 + M2**2) + x*M1*g3")
LEVEL0 = Hypotheses.parse(on=["M1*g1 + M2*g2 + M3*g3 = 0"], names=E.names)


def test_goryachev_chaplygin_needs_its_level():
    c = st.integral(E, GC_H, GC_F)
    assert c.holds is False and c.certificate.kind == "nonzero" and c.certificate.recheck()
    c = st.integral(E, GC_H, GC_F, LEVEL0)
    assert c.holds is True and c.certificate.kind == "ideal"
    cf = c.certificate
    assert dict(cf.extra)["truth_kind"] == "on the variety"
    # the target is {F, H} as built, not reduced and never a literal zero
    assert cf.target != "0" and "*(" in cf.target
    R = E.ring()
    H, F = R.from_expr(GC_H), R.from_expr(GC_F)
    assert parse_in_ring(cf.target, R) == E.bracket(F, H)
    assert cf.recheck()
    # a tampered cofactor does not re-check
    assert not replace(cf, cofactors=("M2*x + 1",)).recheck()


def test_kovalevskaya_identically_with_a_built_target():
    H = p("(M1**2 + M2**2 + 2*M3**2)/2 - x*g1")
    F = p("((M1**2 - M2**2)/2 + x*g1)**2 + (M1*M2 + x*g2)**2")
    c = st.integral(E, H, F)
    assert c.holds and c.certificate.kind == "identity"
    assert c.certificate.target != "0" and c.certificate.recheck()
    # perturbations (a coefficient, a sign) are refuted
    for G in (
        "((M1**2 - M2**2)/2 + x*g1)**2 + (M1*M2 + 2*x*g2)**2",
        "((M1**2 + M2**2)/2 + x*g1)**2 + (M1*M2 + x*g2)**2",
    ):
        assert st.integral(E, H, p(G)).holds is False


def test_two_fields_nine_variables():
    T = space("e3xr3")
    H = p("(M1**2 + M2**2 + 2*M3**2)/2 - (al1 + be2)")
    K = p("((M1**2 - M2**2)/2 + al1 - be2)**2 + (M1*M2 + al2 + be1)**2")
    c = st.integral(T, H, K)
    assert c.holds and len(c.certificate.variables) == 9
    bad = p("((M1**2 - M2**2)/2 + al1 + be2)**2 + (M1*M2 + al2 + be1)**2")
    assert st.integral(T, H, bad).holds is False


HESS = space("e3", parameters=["a1", "a2", "a3", "r1", "r3", "mu"])
HESS_H = p("(a1*M1**2 + a2*M2**2 + a3*M3**2)/2 - mu*(r1*g1 + r3*g3)")
HESS_REL = p("r1*M1 + r3*M3")


def test_hess_invariant_where_r1_nonzero():
    h = Hypotheses.parse(on=["r3**2*(a2 - a1) = r1**2*(a3 - a2)"], nonzero=["r1"], names=HESS.names)
    c = st.invariant(HESS, HESS_H, [HESS_REL], h)
    assert c.holds and c.certificate.kind == "ideal"
    ex = dict(c.certificate.extra)
    assert ex["truth_kind"] == "where nonzero" and "r1 ≠ 0" in ex["truth"]
    assert "t" in c.certificate.variables  # the Rabinowitsch variable
    assert c.certificate.recheck()
    # without Hess's condition on the parameters the relation is not invariant
    h2 = Hypotheses.parse(nonzero=["r1", "r3", "a1 - a2", "a2 - a3"], names=HESS.names)
    assert st.invariant(HESS, HESS_H, [HESS_REL], h2).holds is False
    # nor with a wrong sign in the condition
    h3 = Hypotheses.parse(
        on=["r3**2*(a2 - a1) = -r1**2*(a3 - a2)"], nonzero=["r1"], names=HESS.names
    )
    assert st.invariant(HESS, HESS_H, [HESS_REL], h3).holds is False


def _hat(v):
    return [[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]]


def test_euler_lax_pair():
    S = space("e3", parameters=["a1", "a2", "a3"])
    H = p("(a1*M1**2 + a2*M2**2 + a3*M3**2)/2")
    M = [p("M1"), p("M2"), p("M3")]
    w = [p("a1*M1"), p("a2*M2"), p("a3*M3")]
    c = st.lax(S, H, _hat(M), _hat(w))
    assert c.holds and c.certificate.parts and c.certificate.recheck()
    assert st.lax(S, H, _hat(M), _hat([-u for u in w])).holds is False  # the sign of A


def test_identity_with_a_denominator():
    c = st.identity(E, p("(M1**2 - x**2)/(M1 - x)"), p("M1 + x"))
    assert c.holds and c.certificate.kind == "identity" and c.certificate.recheck()
    assert st.identity(E, p("(M1**2 - x**2)/(M1 - x)"), p("M1 - x")).holds is False
    # M1/x = M2 on M1 = x*M2: the denominator x is assumed nonzero (Rabinowitsch)
    h = Hypotheses.parse(on=["M1 = x*M2"], names=E.names)
    c = st.identity(E, p("M1/x"), p("M2"), h)
    assert c.holds and "denominator" in dict(c.certificate.extra)
    assert "numerator" in c.certificate.summary and c.certificate.recheck()
    assert st.identity(E, p("M1/x"), p("M2 + 1"), h).holds is False


def test_degenerate_statements_are_errors():
    with pytest.raises(st.StatementError, match="phase variables"):
        st.integral(E, GC_H, p("x**2"))
    with pytest.raises(st.StatementError, match="Casimir"):
        st.integral(E, p("g1**2 + g2**2 + g3**2"), GC_F)
    with pytest.raises(st.StatementError, match="not a polynomial"):
        st.integral(E, GC_H, p("sqrt(M1)"))


def test_physical_points_lie_on_the_hypotheses():
    pts = sw.physical_points(E, LEVEL0, n=3)
    assert len(pts) == 3
    with mp.workdps(40):
        for q in pts:
            c = q["M1"] * q["g1"] + q["M2"] * q["g2"] + q["M3"] * q["g3"]
            assert abs(c) < mp.mpf(10) ** -30
            assert abs(q["g1"] ** 2 + q["g2"] ** 2 + q["g3"] ** 2 - 1) < mp.mpf(10) ** -30
    R = E.ring()
    b = E.bracket(R.from_expr(GC_F), R.from_expr(GC_H))
    assert sw.witness(E, [b], LEVEL0, "{F, H}").agrees
    assert not sw.witness(E, [b], Hypotheses(), "{F, H}").agrees  # off the level it fails


def test_custom_variable_names_bind_an_explicit_structure():
    S = space("e3", variables=["L1", "L2", "L3", "n1", "n2", "n3"], parameters=["x"])
    H = p("(L1**2 + L2**2 + 4*L3**2)/2 - x*n1")
    F = p("L3*(L1**2 + L2**2) + x*L1*n3")
    h = Hypotheses.parse(on=["L1*n1 + L2*n2 + L3*n3 = 0"], names=S.names)
    c = st.integral(S, H, F, h)
    assert c.holds and c.certificate.recheck()
    if hasattr(c.certificate, "structure"):  # the statement is bound (symtop.recheck)
        assert c.certificate.structure == "table"
        assert ("pi_L1_L2", "-L3") in c.certificate.inputs
    assert st.integral(S, H, F).holds is False


def test_trivial_integrals_are_flagged():
    """F = H² + (M, γ) is conserved but says nothing: the certificate says so."""
    H = p("(M1**2 + M2**2 + 2*M3**2)/2 - x*g1")
    c = st.integral(E, H, p("((M1**2 + M2**2 + 2*M3**2)/2 - x*g1)**2 + M1*g1 + M2*g2 + M3*g3"))
    assert c.holds and dict(c.certificate.extra)["independent"].startswith("no")
    assert "trivial integral" in c.certificate.summary
    F3 = p("((M1**2 - M2**2)/2 + x*g1)**2 + (M1*M2 + x*g2)**2")
    c = st.integral(E, H, F3)
    assert c.holds and dict(c.certificate.extra)["independent"] == "yes"
