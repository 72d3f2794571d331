"""The status is computed from the checks: a bare holds=True without a proving certificate is
not 'verified', a correction counts only when proven, floating point never decides."""

import sympy as sp

from symtop.algebra import certificates as cert
from symtop.claims import Check, Claim, Formula, Witness, run, status_of

OK = Check(True, cert.Certificate("identity", "zero", ("a",), target="0"))
BARE = Check(True, cert.undecided("trust me"))
NO = Check(False, cert.Certificate("nonzero", "residue", ("a",), residue="a"))
AGREE = Witness("random points", 36, "0", "1e-28", True)
DISAGREE = Witness("random points", 36, "1", "1e-28", False)


def test_status_table():
    assert status_of(OK, None, None) == "verified"
    assert status_of(BARE, None, None) == "fails"
    assert status_of(BARE, None, AGREE) == "witness-only"
    assert status_of(NO, OK, None) == "misprint"
    assert status_of(NO, BARE, AGREE) == "fails"
    assert status_of(NO, None, AGREE) == "fails"  # a witness never rescues a failed formula
    assert status_of(Check(None, cert.undecided("")), None, DISAGREE) == "fails"


def test_run_decides_printed_then_corrected():
    a = sp.Symbol("a")

    def decide(f):
        p = sp.expand(f["e"] - (a + 1) ** 2)
        return Check(
            p == 0,
            cert.Certificate("identity" if p == 0 else "nonzero", "expand", ("a",), residue=str(p)),
        )

    c = Claim(
        "t.x",
        None,
        "1",
        "test",
        r"(a+1)^2 = a^2 + 1",
        Formula(e=a**2 + 1),
        decide,
        corrected=Formula(e=a**2 + 2 * a + 1),
        correction_note="lost 2a",
        expected="misprint",
    )
    r = run(c)
    assert r.status == "misprint" and r.ok and r.check.holds is False and r.corrected_check.holds


def test_errors_are_results():
    def boom(f):
        raise ZeroDivisionError("no")

    r = run(Claim("t.err", None, "1", "t", "x", Formula(e=1), boom))
    assert r.status == "error" and "ZeroDivisionError" in r.error and not r.ok


def test_undecided_claim_runs_its_witness_even_when_witnesses_are_off():
    calls = []

    def wit(f):
        calls.append(f)
        return AGREE

    c = Claim(
        "t.w",
        None,
        "1",
        "t",
        "x",
        Formula(e=1),
        lambda f: Check(None, cert.undecided("")),
        witness=wit,
        expected="witness-only",
    )
    assert run(c, with_witness=False).status == "witness-only" and calls
    d = Claim("t.d", None, "1", "t", "x", Formula(e=1), lambda f: OK, witness=wit)
    calls.clear()
    assert run(d, with_witness=False).status == "verified" and not calls
