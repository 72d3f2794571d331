"""Witness points are physical (real, |γ| = 1, on the stated level), and the flow of any H is
derived from the bracket (issue 9 item 2).

Every claim's witness runs under :func:`symtop.bodies.numeric.recording`, which collects each
state that went through the numeric module (random states, points witnesses, trajectories of
a phase-space flow, conserved-quantity witnesses).  Points a paper module builds by its own
arithmetic without going through those functions are not seen (the report lists how many
claims recorded points).
"""

from __future__ import annotations

import random

import mpmath as mp
import pytest

from symtop import registry
from symtop.bodies import numeric, tops
from symtop.bodies.spaces import space
from symtop.claims import proven

TOL = mp.mpf(10) ** (-(numeric.DIGITS - 8))


def _is_physical(state) -> bool:
    try:
        numeric.check_physical(state)
    except numeric.UnphysicalPoint:
        return False
    return True


# -- the check itself can fail ----------------------------------------------------------------


def test_check_physical_refuses_bad_points():
    rng = random.Random(3)
    y = numeric.random_state(rng)
    assert _is_physical(y)
    with mp.workdps(numeric.DIGITS):
        off = y[:3] + [v * (1 + mp.mpf(10) ** -20) for v in y[3:]]
        cplx = y[:5] + [mp.mpc(y[5], mp.mpf(10) ** -10)]
    assert not _is_physical(off)
    assert not _is_physical(cplx)
    area = ("(M, γ) = 0", lambda *s: s[0] * s[3] + s[1] * s[4] + s[2] * s[5], 0)
    with pytest.raises(numeric.UnphysicalPoint, match="level"):
        numeric.check_physical(y, level=[area])


def test_points_witness_refuses_few_or_unphysical_points():
    with pytest.raises(ValueError):
        numeric.points_witness(lambda *y: 0, n=numeric.MIN_POINTS - 1)
    with pytest.raises(numeric.UnphysicalPoint):
        numeric.points_witness(lambda *y: 0, unit_gamma=False)
    with numeric.recording() as pts:
        numeric.points_witness(lambda *y: 0)
    assert len(pts) >= numeric.MIN_POINTS and all(_is_physical(y) for _, y in pts)


def test_trajectory_start_off_the_sphere_raises():
    rhs = numeric.euler_poisson_rhs([1, 1, 2], [1, 0, 0])
    with pytest.raises(numeric.UnphysicalPoint):
        numeric.trajectory(rhs, [0.1, 0.2, 0.3, 1, 1, 0], [mp.mpf(1) / 10])


# -- the flow derived from the bracket -----------------------------------------------------


def test_flow_rhs_agrees_with_the_independent_def1_coding():
    top = tops.general_top()
    vals = {"a1": "1/2", "a2": "2/3", "a3": "5/4", "r1": "1/3", "r2": "-2/7", "r3": 1, "mu": 2}
    derived = numeric.flow_rhs(top.space, top.H, vals)
    def1 = numeric.euler_poisson_rhs(["1/2", "2/3", "5/4"], ["1/3", "-2/7", 1], 2)
    rng = random.Random(5)
    with mp.workdps(numeric.DIGITS):
        for _ in range(numeric.MIN_POINTS):
            y = numeric.random_state(rng)
            assert max(abs(a - b) for a, b in zip(derived(0, y), def1(0, y))) < TOL
    # a wrong value changes the field (the comparison can fail)
    wrong = numeric.flow_rhs(top.space, top.H, {**vals, "a3": "5/3"})
    with mp.workdps(numeric.DIGITS):
        y = numeric.random_state(rng)
        assert max(abs(a - b) for a, b in zip(wrong(0, y), def1(0, y))) > TOL


def test_flow_rhs_needs_every_parameter():
    top = tops.general_top()
    with pytest.raises(ValueError, match="no value"):
        numeric.flow_rhs(top.space, top.H, {"a1": 1})


@pytest.mark.parametrize(
    "top, values, integral",
    [
        (tops.kovalevskaya_gyrostat(), {"x": "3/2", "l": "2/5"}, "F"),
        (tops.clebsch(), {"a1": 1, "a2": "3/2", "a3": "7/4", "eps": "1/3"}, "F"),
        (tops.kovalevskaya_two_fields(), {"x": 1, "y": "1/2"}, "K"),
    ],
    ids=["gyrostat", "clebsch", "two-fields"],
)
def test_user_hamiltonians_get_a_witness(top, values, integral):
    w = numeric.integral_witness(top.space, top.H, top.integrals[integral], values, t_end="1/2")
    assert w.agrees, w
    # a perturbed integral is not conserved along the same flow
    x0 = top.phase[0]
    bad = numeric.integral_witness(
        top.space, top.H, top.integrals[integral] + x0, values, t_end="1/2"
    )
    assert not bad.agrees


def test_user_hamiltonian_as_a_formula_string():
    E = space("e3", parameters=("x",))
    w = numeric.integral_witness(
        E,
        "(M1**2 + M2**2 + 4*M3**2)/2 - x*g1",
        "M3*(M1**2 + M2**2) + x*M1*g3",
        {"x": 1},
        y0=None,
    )
    # GC's F is an integral only on (M, γ) = 0; a random start is off that level
    assert not w.agrees


# -- every claim's witness: its recorded points are physical --------------------------------


def _witness_target(claim):
    check = claim.decide(claim.printed)
    if (
        check.holds is False
        and claim.corrected is not None
        and proven(claim.decide(claim.corrected))
    ):
        return claim.corrected
    return claim.printed


WITNESSED = [c for c in registry.all_claims() if c.witness is not None]
#: cheap witnesses run by default; the rest (the whole registry) are marked slow (CI runs them)
FAST = {"Def1", "Def3.kappa", "Def5", "Def6", "Def8", "sec2.euler", "g2p4f16", "sec2.3.squares"}
_RECORDED: dict[str, list] = {}


def _recorded(claim) -> list:
    if claim.id not in _RECORDED:
        with numeric.recording() as pts:
            claim.witness(_witness_target(claim))
        _RECORDED[claim.id] = pts
    return _RECORDED[claim.id]


@pytest.mark.parametrize(
    "claim",
    [c if c.id in FAST else pytest.param(c, marks=pytest.mark.slow) for c in WITNESSED],
    ids=[c.id for c in WITNESSED],
)
def test_registry_witness_points_are_physical(claim):
    pts = _recorded(claim)
    bad = [(what, y) for what, y in pts if len(y) == 6 and not _is_physical(y)]
    assert not bad, f"{claim.id}: unphysical witness points: {bad[:2]}"


def test_fast_witnesses_record_points():
    """The default subset routes its points through numeric (the test above means something)."""
    silent = [c.id for c in WITNESSED if c.id in FAST and not _recorded(c)]
    assert not silent, silent
    assert len([c for c in WITNESSED if c.id in FAST]) == len(FAST)


@pytest.mark.slow
def test_most_witnesses_are_visible_to_the_check():
    """Enough claims route their points through numeric for the registry test to mean something."""
    seen = sum(bool(_recorded(c)) for c in WITNESSED)
    assert seen >= 20, seen


@pytest.mark.parametrize(
    "top, values",
    [
        (tops.kovalevskaya("x"), {"x": "3/2"}),
        (tops.goryachev_chaplygin(1), {}),
        (tops.bobylev_steklov(), {"a": "5/3"}),
        (tops.lagrange(), {"a1": "1/2", "a3": 3, "mu": 1, "r3": "2/3"}),
    ],
    ids=["kovalevskaya", "gc", "bs", "lagrange"],
)
def test_def1_data_of_a_body_match_its_bracket_flow(top, values):
    """top.def1() feeds the independent Def1 coding with the body's own data; it agrees with
    the bracket-derived field of the same body."""
    def1 = numeric.euler_poisson_rhs(*top.def1(values))
    derived = numeric.flow_rhs(top.space, top.H, values)
    rng = random.Random(9)
    with mp.workdps(numeric.DIGITS):
        for _ in range(numeric.MIN_POINTS):
            y = numeric.random_state(rng)
            assert max(abs(a - b) for a, b in zip(derived(0, y), def1(0, y))) < TOL


def test_def1_refuses_a_gyrostat():
    with pytest.raises(ValueError, match="gyrostatic"):
        tops.gyrostat().def1()
