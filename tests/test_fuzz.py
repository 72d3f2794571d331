"""Fuzz of the restricted parser: whatever the text, only FormulaError comes out, in bounded time.

Inputs are random expression strings from a grammar that mixes the accepted formulas with
hostile pieces (code, huge numbers and powers, look-alike letters, misplaced Tuple/Eq, wrong
arities), and random text and bytes.  Each input is parsed as a typed formula, read back as
JSON would be, parsed into a ring and expanded into a polynomial (``parse_polynomial``): any
exception other than FormulaError fails, and so does an input that runs past ``BOUND`` seconds
(enforced by ``signal.setitimer``, a generous bound on runaway work, not a speed assertion).
The default run tries a few thousand inputs; ``-m slow`` tries many more.
"""

import signal

import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from symtop.algebra.parse import (
    FormulaError,
    parse_formula,
    parse_in_ring,
    parse_polynomial,
    read_formula,
)
from symtop.algebra.rings import phase_ring

BOUND = 20.0  # seconds per input: generous; a runaway expansion takes minutes
R = phase_ring("x", "c")


class Runaway(Exception):
    pass


def _alarm(signum, frame):
    raise Runaway(f"an input ran past {BOUND} s")


def check(text: str) -> None:
    """Every reader of formulas either answers or raises FormulaError, within BOUND seconds."""
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, BOUND)
    try:
        for reader in (
            parse_formula,
            read_formula,
            lambda t: parse_in_ring(t, R),
            lambda t: parse_polynomial(t, R),
        ):
            try:
                out = reader(text)
            except FormulaError as exc:
                assert str(exc)  # a message, never empty
                continue
            if isinstance(out, sp.Basic):
                assert not out.has(sp.nan, sp.zoo)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


NAMES = st.sampled_from(
    [
        "M1", "M2", "M3", "g1", "g2", "g3", "x", "c", "k2", "gamma1", "γ2", "κ", "М1", "Ｍ1",
        "I", "pi", "E", "oo", "nan", "zoo", "EmptySet", "sqrt", "Tuple", "Eq", "Symbol",
        "__import__", "os", "_x", "lambda", "None", "True", "print",
    ]
)  # fmt: skip
NUMBERS = st.one_of(
    st.integers(-(10**6), 10**6).map(str),
    st.sampled_from(
        ["0", "1", "2", "10**200", "200**200", "1e309", "1e-400", "0.1", "3.", ".5", "1_000",
         "9" * 400, "0x1F", "1j", "2**0.5", "'a'", "''", "'os.system'"]
    ),
    st.floats(allow_nan=False, allow_infinity=False).map(repr),
)  # fmt: skip
FUNCS = st.sampled_from(
    ["sqrt", "sin", "cos", "exp", "cosh", "tanh", "Rational", "Symbol", "Tuple", "Eq", "log",
     "Abs", "cn", "sn", "dn", "FiniteSet", "Interval", "Interval.open", "Union", "getattr",
     "__import__", "eval", "M1", "Matrix"]
)  # fmt: skip
OPS = st.sampled_from(["+", "-", "*", "/", "**", "^", "%", "//", "@", "<", "==", " and ", ","])


def _combine(children):
    return st.one_of(
        st.tuples(children, OPS, children).map(lambda t: f"{t[0]}{t[1]}{t[2]}"),
        children.map(lambda s: f"({s})"),
        children.map(lambda s: f"-{s}"),
        st.tuples(FUNCS, st.lists(children, max_size=4)).map(
            lambda t: f"{t[0]}({', '.join(t[1])})"
        ),
        st.tuples(children, st.integers(0, 400)).map(lambda t: f"({t[0]})**{t[1]}"),
        st.lists(children, min_size=1, max_size=3).map(lambda xs: "{" + ", ".join(xs) + "}"),
        st.tuples(NAMES).map(lambda t: f"Symbol('{t[0]}')"),
    )


EXPRESSIONS = st.recursive(st.one_of(NAMES, NUMBERS), _combine, max_leaves=25)
RANDOM_TEXT = st.one_of(
    st.text(max_size=80),
    st.text(alphabet="M123g()+-*/^.,eE0 'Sybol", max_size=60),
    st.binary(max_size=80).map(lambda b: b.decode("utf-8", "replace")),
    st.binary(max_size=80).map(lambda b: b.decode("latin-1")),
)
FAST = settings(
    max_examples=2000, deadline=None, suppress_health_check=[HealthCheck.too_slow], database=None
)
SLOW = settings(
    max_examples=30_000, deadline=None, suppress_health_check=[HealthCheck.too_slow], database=None
)


@FAST
@given(EXPRESSIONS)
def test_grammar_fuzz(text):
    check(text)


@FAST
@given(RANDOM_TEXT)
def test_random_text_fuzz(text):
    check(text)


@pytest.mark.slow
@SLOW
@given(st.one_of(EXPRESSIONS, RANDOM_TEXT))
def test_fuzz_many(text):
    check(text)


@pytest.mark.parametrize(
    "text",
    [
        "Tuple(2,0)*(89*40534)",
        "(M1+M2+M3+g1+g2+g3)**30",
        "Tuple(M1)*10**8",
        "(((200**200)**200)**200)**200*M1",
        "(10**200)**200*M1",
        "1e309*M1",
        "0**0",
        "0/0",
        "129/M1",
        "Rational(1,24,M3)",
        "(M1+M2+M3+g1+g2+g3)**20*(M1+M2+M3+g1+g2+g3)**20",
        "sqrt(M1+M2+M3+g1+g2+g3)**61",
        "(1/(M1+1)+1/(M1+2)+1/(M1+3)+1/(M1+4)+1/(M1+5))**40",
        "*".join(["(M1+M2+M3+g1+g2+g3)"] * 40),
        "2**1000**1000",
        "-" * 20_000 + "M1",
        "(" * 5000 + ")" * 5000,
    ],
)
def test_known_runaways_are_refused(text):
    check(text)
    with pytest.raises(FormulaError):
        parse_polynomial(text, R)
