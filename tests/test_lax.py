"""Lax pairs (issue 14): the Lax equation and spectral curves, and wrong entries refuted."""

from __future__ import annotations

import pytest
import sympy as sp

from symtop.claims import perturbed, run
from symtop.theory import lax as LX
from symtop.theory.lax_claims import CLAIMS, F3

M1, M2, M3, g1, g2, g3 = LX.PHASE
x, a, lam = LX.x, LX.a, LX.lam
C1 = M1 * g1 + M2 * g2 + M3 * g3
C2 = g1**2 + g2**2 + g3**2
W = {"M1": 1, "M2": 1, "M3": 1, "g1": 1, "g2": 1, "g3": 1, "x": 1}


@pytest.mark.parametrize("claim", CLAIMS, ids=lambda c: c.id)
def test_claims_verified_and_perturbation_refuted(claim):
    r = run(claim, with_witness=False)
    assert r.status == "verified", r.error
    c = r.check.certificate
    assert c.kind == "identity" and c.target not in ("0", "Tuple(0)") and c.recheck()
    _f, chk = perturbed(claim)
    assert chk.holds is False


def test_wrong_signs_refuted():
    assert LX.prove_lax(LX.lagrange_pair(+1))[0] is False  # χ = +r
    assert LX.prove_lax(LX.kovalevskaya_pair_so32(-1))[0] is False
    P = LX.kovalevskaya_pair_so32()
    # the Lax pair of Kovalevskaya does not describe the Goryachev–Chaplygin flow
    H_gc = (M1**2 + M2**2 + 4 * M3**2) / 2 - x * g1
    assert LX.prove_lax(LX.LaxPair("gc", P.L, P.A, H_gc))[0] is False


def test_one_wrong_entry_refuted():
    P = LX.kovalevskaya_pair_sp4()
    L = sp.Matrix(P.L)
    L[1, 2] = L[1, 2] + lam * x / 7
    ok, cert = LX.prove_lax(LX.LaxPair("bad", L, P.A, P.H))
    assert ok is False and cert.kind == "nonzero" and cert.recheck()


def test_spin_map_is_a_homomorphism():
    eta = LX._ETA
    basis = []
    for i in range(5):
        for j in range(i + 1, 5):
            Y = sp.zeros(5, 5)
            Y[i, j] = 1
            Y[j, i] = -eta[i] * eta[j]
            basis.append(Y)
    r = LX.spin_map
    for X in basis:
        for Y in basis:
            assert r(X) * r(Y) - r(Y) * r(X) == r(X * Y - Y * X)


def test_curve_coefficients_in_the_integrals():
    P = LX.kovalevskaya_pair_sp4()
    ok, ex, cert = LX.curve_certificates(
        P, [("H", P.H), ("C1", C1), ("C2", C2), ("F", F3), ("x", x)], W
    )
    assert ok and cert.recheck()
    assert ex[(0, 4)] == sp.Symbol("F") / 4  # the extra integral itself is on the curve
    # without F3 among the integrals the curve is not expressible
    ok2, _ex, _c = LX.curve_certificates(P, [("H", P.H), ("C1", C1), ("C2", C2), ("x", x)], W)
    assert not ok2
