"""Certificates re-check from their strings alone, and catch forgeries."""

import dataclasses

import pytest

from symtop.algebra import certificates as cert
from symtop.algebra.rings import phase_ring

R = phase_ring()
M1, M2, M3, g1, g2, g3 = R.gens


def test_membership_certificate_rechecks_and_detects_tampering():
    F1 = M1 * g1 + M2 * g2 + M3 * g3
    target = M2 * F1
    c = cert.membership(target, [F1], [M2], "test")
    assert c.recheck()
    forged = dataclasses.replace(c, cofactors=("M3",))
    assert not forged.recheck()


def test_membership_refuses_wrong_cofactors():
    with pytest.raises(ArithmeticError):
        cert.membership(M1 * g1, [g1], [M2], "wrong")


def test_radical_power():
    c = cert.membership(M1, [M1**2], [R.one], "radical", power=2)
    assert c.power == 2 and c.recheck()


def test_identity_and_nonzero():
    assert cert.identity(R.zero, "zero").kind == "identity"
    nz = cert.identity(M1 - M2, "diff")
    assert nz.kind == "nonzero" and nz.recheck()
    assert not dataclasses.replace(nz, residue="0").recheck()


def test_sign_certificate():
    import sympy as sp

    p, q = sp.symbols("p q")
    c = cert.nonnegative([2 * p / (3 * p + 2), (4 + 4 * p) / (3 * p + 2), p * q], [p, q], "ranges")
    assert c.kind == "sign" and c.recheck()
    assert cert.nonnegative([(4 + p) / (1 + q)], [p, q], "strict", strict=True).recheck()
    # not provable by coefficient signs: no certificate is issued
    assert cert.nonnegative([p - 1], [p], "false").kind == "none"
    assert cert.nonnegative([p * q], [p, q], "zero at 0", strict=True).kind == "none"
    assert cert.nonnegative([1 / p], [p], "pole at 0").kind == "none"
    forged = dataclasses.replace(c, target="Tuple(p - q)")
    assert not forged.recheck()
