"""Section 2.3 remarks (symtop/paper/s2f_remarks.py): sum of squares, polar form, the map K."""

from __future__ import annotations

from functools import cache

import sympy as sp

from symtop.claims import run
from symtop.paper import sec2_3_remarks as mod

CLAIMS = {c.id: c for c in mod.CLAIMS}


@cache
def result(cid: str):
    return run(CLAIMS[cid])


# Status, certificate re-check, witness and perturbation of every claim: tests/test_claims.py.
def test_squares_printed_fails_because_S2_is_undefined():
    chk = mod.decide_squares(mod.SQ_PRINTED)
    assert chk.holds is False and "S2 used but not defined" in chk.certificate.summary


def test_squares_sign_variant_fails():
    f = mod.SQ_CORRECTED.replace(F=mod.SQ_CORRECTED["F"].subs(mod.S2, -mod.S2))
    assert mod.decide_squares(f).holds is False


def test_polar_with_full_M_squared_fails_and_planar_holds():
    assert mod.decide_polar(mod.POLAR_PRINTED).holds is False
    assert mod.decide_polar(mod.POLAR_CORRECTED).holds is True


def test_K_with_a_factor_fails():
    f = mod.KMAP.replace(K3=mod.M3 / 3)
    assert mod.decide_K(f).holds is False
    f = mod.KMAP.replace(K1=(mod.M1**2 - mod.M2**2) / sp.sqrt(mod.M1**2 + mod.M2**2))
    assert mod.decide_K(f).holds is False
