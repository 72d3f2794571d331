"""Every claim of the registry: the expected status, a certificate that re-checks, a
perturbation that must fail, and a numeric witness that agrees.

These are the CI regression of formulas.  Claim-specific tests live beside the
modules (tests/test_<module>.py) and are keyed by the paper's labels.
"""

import pytest

from symtop import registry
from symtop.audit import equivalence_of
from symtop.claims import perturbed, run

CLAIMS = registry.all_claims()
IDS = [c.id for c in CLAIMS]


@pytest.fixture(scope="module")
def results():
    return {}


def _result(c, cache):
    if c.id not in cache:
        cache[c.id] = run(c, with_witness=c.expected == "witness-only")
    return cache[c.id]


@pytest.mark.parametrize("claim", CLAIMS, ids=IDS)
def test_expected_status(claim, results):
    r = _result(claim, results)
    assert r.error is None, r.error
    assert r.status == claim.expected


@pytest.mark.parametrize("claim", CLAIMS, ids=IDS)
def test_certificate_rechecks(claim, results):
    r = _result(claim, results)
    for chk in (r.check, r.corrected_check):
        if chk is not None and chk.certificate.kind in ("identity", "ideal", "nonzero", "sign"):
            assert chk.certificate.recheck(), chk.certificate.summary


@pytest.mark.parametrize("claim", CLAIMS, ids=IDS)
def test_perturbation_fails(claim):
    f, chk = perturbed(claim)
    if claim.expected == "witness-only":
        assert chk.holds is not True
        assert claim.witness is not None and not claim.witness(f).agrees
    else:
        assert chk.holds is False, f"perturbed formula {f} still decided {chk.holds}"


@pytest.mark.parametrize("claim", CLAIMS, ids=IDS)
def test_perturbation_is_not_itself_true(claim):
    """The perturbation the previous test feeds the decider is no disguised truth: not the same
    statement, not still an integral, not still an involution (exact checks of symtop.audit)."""
    base = claim.corrected if claim.corrected is not None else claim.printed
    f = claim.perturb(base)
    why = equivalence_of(claim, base, f)
    assert not why, f"the perturbation of {claim.id} is still true: {why}"


@pytest.mark.parametrize(
    "claim",
    [c for c in CLAIMS if c.witness is not None],
    ids=[c.id for c in CLAIMS if c.witness is not None],
)
def test_witness_agrees(claim):
    target = claim.corrected if claim.expected == "misprint" else claim.printed
    w = claim.witness(target)
    assert w.digits >= 30
    assert w.agrees, w


def test_ids_unique_and_labels_known():
    assert len(IDS) == len(set(IDS))
    for c in CLAIMS:
        assert c.printed_latex.strip(), c.id
        if c.expected == "misprint":
            assert c.corrected is not None and c.correction_note, c.id
