"""Dokshevich's involution and the transformed system (symtop/dokshevich.py,
symtop/paper/s2e_dokshevich.py): g2p4f15–g2p4f19 and the elementary solution at h = x."""

from __future__ import annotations

from functools import cache

import sympy as sp

from symtop.claims import run
from symtop.paper import sec2_2_dokshevich as mod
from symtop.theory import dokshevich as dk

CLAIMS = {c.id: c for c in mod.CLAIMS}


@cache
def result(cid: str):
    return run(CLAIMS[cid])


# Status, certificate re-check, witness and perturbation of every claim: tests/test_claims.py.
def test_involution_needs_no_relation():
    ce = result("g2p4f16").certificate
    assert ce.kind == "identity" and "no use of |γ| = 1" in ce.summary


def test_map_squared_is_identity_componentwise():
    K = dk.phase_field()
    twice = dk.compose_with_itself(dk.printed_map())
    assert all(v == K.gens[i] for i, v in enumerate(twice))


def test_s1_line_needs_the_unit_sphere_and_s2_line_is_a_misprint():
    assert result("g2p4f17.s1").certificate.kind == "ideal"  # modulo |γ|² − 1
    assert result("g2p4f17.L1").certificate.kind == "identity"
    c = CLAIMS["g2p4f17.s2"]
    assert c.decide(c.printed).holds is False and c.decide(c.corrected).holds is True
    # the other natural guesses fail
    for alt in (-4, 2):
        f = c.printed.replace(
            rhs=-2 * mod.L3 * mod.s1 + alt * (mod.k2 - mod.x**2) * mod.s3 * mod.L1
        )
        assert c.decide(f).holds is False


def test_s3_equation_printed_is_the_case_h_equals_x():
    c = CLAIMS["g2p4f19.s3"]
    assert c.decide(c.printed).holds is False
    assert c.decide(c.corrected).holds is True


def test_elementary_solution_printed_fails_corrected_holds():
    c = CLAIMS["sec2.2.BS.elementary"]
    chk = c.decide(c.printed)
    assert chk.holds is False
    assert c.decide(c.corrected).holds is True
    # the sign of L3 matters (L̇3 = x s2 fixes it)
    assert c.decide(c.corrected.replace(L3=mod.w / mod.ch)).holds is False


def test_in_new_variables_reads_k2_as_F3():
    K = dk.phase_field()
    image = dk.map_in_field(dk.printed_map(), K)
    assert dk.in_new_variables(sp.Symbol("k2"), image) == dk.integrals_in_field()["F3"]


def test_s2_correction_found_by_ansatz_is_unique_and_proven():
    known = -2 * mod.L3 * mod.s1
    corr = mod.find_line_correction("s2", known)
    assert sp.expand(corr - 4 * (mod.k2 - mod.x**2) * mod.s3 * mod.L1) == 0
    c = CLAIMS["g2p4f17.s2"]
    assert c.decide(c.printed.replace(rhs=known + corr)).holds is True
    # the same ansatz on the s1 line returns the printed term
    corr1 = mod.find_line_correction("s1", 2 * mod.L3 * mod.s2)
    assert sp.expand(corr1 + 4 * (mod.k2 - mod.x**2) * mod.s3 * mod.L2) == 0
