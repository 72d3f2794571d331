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
