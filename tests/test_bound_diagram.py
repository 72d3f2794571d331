"""The bifurcation-diagram certificates carry their statement (inputs + construction), and the
re-checker rebuilds their targets from it: a tampered input is caught."""

from __future__ import annotations

from dataclasses import replace

import pytest
import sympy as sp

from symtop.algebra import certificates as cert
from symtop.theory.bifurcation import cad

c, t, h = sp.symbols("c t h")


def _tamper(cer: cert.Certificate, name: str, text: str) -> cert.Certificate:
    ins = tuple((k, text if k == name else v) for k, v in cer.inputs)
    assert ins != cer.inputs, f"no input {name!r}"
    return replace(cer, inputs=ins)


def _walk(cer: cert.Certificate):
    yield cer
    for p in cer.parts:
        yield from _walk(p)


def test_vanishing_bound_and_tamper():
    P = (h - c**2) ** 2
    cer = cert.vanishing(
        [P.subs(h, c**2 + t) - t**2],
        "x",
        statement=([("P", P), ("hh", "c**2 + t")], ["subs(P, h, hh) - t**2"]),
    )
    assert cer.kind == "identity" and cer.construction and cer.failures(True) == []
    assert "h" in cer.variables  # the inputs' names are declared
    assert not _tamper(cer, "P", "(h - c**2)**2 + 1").recheck()


def test_vanishing_wrong_construction_refused():
    with pytest.raises(ValueError):
        cert.vanishing([cert.minus(t, t)], "x", statement=([("P", t)], ["P - 1"]))


def test_vanishing_failure_bound():
    cer = cert.vanishing([t**2 - 1], "x", statement=([("P", t**2)], ["P - 1"]))
    assert cer.kind == "nonzero" and cer.construction == "P - 1" and cer.recheck()


def test_signed_swapped_part_bound():
    cer = cert.signed(
        [1 / (t**2 * (1 + c))], [t, c], "s", statement=([("q", c)], ["1/(t**2*(1+q))"])
    )
    assert cer.kind == "sign" and cer.construction.startswith("Tuple(numer(")
    assert cer.failures(True) == []
    assert not _tamper(cer, "q", "-c - 2").recheck()


def test_sturm_count_bound_to_its_polynomial():
    n, cer = cad.sturm_count(sp.Poly(27 * c**4 - 64, c), -3, 3)
    assert n == 2 and cer.kind == "identity" and cer.construction
    assert all(x.failures(True) == [] for x in _walk(cer))
    # another polynomial in the statement: its chain no longer fits
    assert not _tamper(cer, "sturm_p", "27*c**4 - 63").recheck()


FAST_DIAGRAM = (
    "diagram.stab1",
    "diagram.classII",
    "diagram.merge",
    "diagram.meet",
    "diagram.sqrt2",
)


@pytest.mark.parametrize("cid", FAST_DIAGRAM)
def test_diagram_claim_certificates_bound(cid):
    from symtop.registry import get

    cl = get(cid)
    fm = cl.corrected if cl.corrected is not None else cl.printed
    chk = cl.decide(fm)
    assert chk.holds
    subs = list(_walk(chk.certificate))
    for sub in subs:
        if sub.kind in ("identity", "ideal", "nonzero"):
            assert sub.construction, f"{cid}: unbound {sub.kind}: {sub.summary[:80]}"
        assert sub.failures(True) == [], f"{cid}: {sub.summary[:80]}"
    # tampering with a stated input (the first one of each bound identity) is caught
    for sub in subs:
        if sub.kind == "identity" and sub.inputs:
            name, text = sub.inputs[0]
            assert not _tamper(replace(sub, parts=()), name, f"2*({text}) + 1").recheck(), cid
