"""Separating variables: g2p4f1, g2p4f2 (Kovalevskaya) and g2p5f1, g2p5f2 (Goryachev–Chaplygin).

Keyed by the paper's labels.  Each proof has perturbations that must fail: one coefficient of R
or of P, the sign of the radical, the sign under it, the time scale.
"""

import mpmath as mp
import pytest
import sympy as sp

from symtop.claims import run
from symtop.paper import sec2_1_kovalevskaya_variables as kv
from symtop.paper import sec3_1_chaplygin_variables as gc
from symtop.theory import chaplygin_variables as cv
from symtop.theory import kovalevskaya_ansatz as ka
from symtop.theory import kovalevskaya_routes as tkr
from symtop.theory import kovalevskaya_symbols as tks
from symtop.theory import kovalevskaya_variables as tkv

s, z1, z2, h, c, k2 = kv.s, kv.z1, kv.z2, kv.h, kv.c, kv.k2
CORR, PRINTED = tkv.KOVALEVSKAYA, kv.KOVALEVSKAYA_PRINTED


def _claim(mod, cid):
    return next(cl for cl in mod.CLAIMS if cl.id == cid)


@pytest.mark.parametrize(
    "cid,expected",
    [
        ("g2p4f1", "verified"),
        ("g2p4f1.level", "verified"),
        ("g2p4f2", "misprint"),
        ("g2p4f2.ansatz", "misprint"),
    ],
)
def test_g2p4_statuses(cid, expected):
    r = run(_claim(kv, cid), with_witness=False)
    assert r.error is None, r.error
    assert r.status == expected
    assert r.certificate.kind in ("identity", "ideal", "nonzero", "none")
    if r.certificate.kind in ("identity", "ideal", "nonzero") and cid != "g2p4f2":
        assert r.certificate.recheck()


@pytest.mark.parametrize(
    "cid,expected", [("g2p5f1", "verified"), ("g2p5f2", "misprint"), ("g2p5f2.time", "misprint")]
)
def test_g2p5_statuses(cid, expected):
    r = run(_claim(gc, cid), with_witness=False)
    assert r.error is None, r.error
    assert r.status == expected
    if r.certificate.kind in ("identity", "ideal", "nonzero"):
        assert r.certificate.recheck()


# --- g2p4f2: the printed statement fails, the corrected one is proven -------------------------


def test_g2p4f2_printed_fails_with_counterexample():
    chk = tkv.decide_kovalevskaya(PRINTED)
    assert chk.holds is False
    assert chk.certificate.kind == "nonzero" and chk.certificate.recheck()


def test_g2p4f2_corrected_certificate_rechecks():
    chk = tkv.decide_kovalevskaya(CORR)
    assert chk.holds is True and chk.certificate.kind == "ideal"
    assert chk.certificate.recheck()  # re-expands the unexpanded E and the cofactors in sympy


def test_g2p4f2_state_route_agrees():
    """The independent route in state variables (h, c, k² → H, F1, F3, modulo |γ|² = 1)."""
    assert tkr.decide_kovalevskaya_state(CORR).holds is True
    assert tkr.decide_kovalevskaya_state(PRINTED).holds is False


def test_g2p4f2_direct_route_agrees():
    """The direct route in Q(state)[W]/(W² − D), no symmetric functions."""
    assert tkr.decide_kovalevskaya_direct(CORR).holds is True


@pytest.mark.parametrize(
    "name,form",
    [
        ("P: s^4 coefficient + 1", CORR.replace(P=sp.expand(CORR["P"]) + s**4)),
        (
            "P: c²/16 -> c²/8",
            CORR.replace(
                P=((2 * s + h / 2) ** 2 - k2 / 4)
                * (4 * s**3 + 2 * h * s**2 + (h**2 / 4 - k2 / 4 + sp.Rational(1, 4)) * s + c**2 / 8)
            ),
        ),
        ("R: h/2 -> h/3", CORR.replace(R=tkv.R_proven(z1, z2).subs(h, sp.Rational(2, 3) * h))),
        ("R: k² -> k²/4 only", CORR.replace(R=kv.R_printed(z1, z2).subs(c, -c))),
        ("R: -c -> +c only", CORR.replace(R=tkv.R_proven(z1, z2).subs(c, -c))),
        ("radicand sign", CORR.replace(radicand=-kv.R1_ * kv.R2_)),
        ("time scale 2", CORR.replace(tau=2)),
    ],
)
def test_g2p4f2_perturbations_fail(name, form):
    assert tkv.decide_kovalevskaya(form).holds is False, name


def test_g2p4f2_radical_sign_fails():
    """s2 with −√(R1R2): then s1 = s2, the symmetric route does not apply, the direct one refutes."""
    f = CORR.replace(s2=(kv.R_ - kv.W_) / (2 * (z1 - z2) ** 2))
    chk = tkv.decide_kovalevskaya(f)
    assert chk.holds is False and chk.certificate.recheck()


def test_g2p4f2_swapping_s1_s2_is_not_a_change():
    """The squared relations are symmetric under s1 <-> s2 (the sign of the radical in both)."""
    assert tkv.decide_kovalevskaya(CORR.replace(s1=CORR["s2"], s2=CORR["s1"])).holds is True


def test_g2p4f2_asymmetric_R_is_undecided():
    assert tkv.decide_kovalevskaya(CORR.replace(R=tkv.R_proven(z1, z2) + z1)).holds is None


def test_printed_text_holds_under_kovalevskaya_normalization():
    """The printed R and P are exactly the corrected ones read with k² := 4F3 and c := −(M, γ)."""
    sub = {k2: 4 * k2, c: -c}
    assert sp.expand(kv.R_printed(z1, z2).subs(sub, simultaneous=True) - tkv.R_proven(z1, z2)) == 0
    assert sp.expand(kv.KOVALEVSKAYA_P_PRINTED.subs(sub, simultaneous=True) - CORR["P"]) == 0


def test_printed_P_differs_only_in_k2_over_16():
    assert sp.expand(kv.KOVALEVSKAYA_P_PRINTED.subs(k2, 4 * k2) - CORR["P"]) == 0
    assert sp.expand(kv.KOVALEVSKAYA_P_PRINTED - CORR["P"]) != 0


# --- the ansatz ---------------------------------------------------------------------------


def test_ansatz_printed_R_has_no_quintic():
    a = ka.solve_P_ansatz(kv.R_printed(z1, z2))
    assert a.P is None and a.verdict == "inconsistent"  # the right-hand side column is a pivot


def test_ansatz_corrected_R_has_exactly_the_corrected_quintic():
    a = ka.solve_P_ansatz(tkv.R_proven(z1, z2))
    assert a.verdict == "unique" and a.rank == a.unknowns and sp.expand(a.P - CORR["P"]) == 0


def test_ansatz_claim_perturbation_fails():
    f = CORR.replace(P=sp.expand(CORR["P"]) + s**4)
    assert kv.decide_ansatz(f).holds is False


# --- the steps in between (g2p4f1) --------------------------------------------------------


@pytest.mark.parametrize("R", [kv.R_printed(z1, z2), tkv.R_proven(z1, z2)])
def test_R2_minus_R1R2_divisible_by_z1_minus_z2_squared(R):
    num = sp.expand(R**2 - R.subs(z2, z1) * R.subs(z1, z2))
    q, r = sp.div(sp.Poly(num, z1, z2, h, c, k2), sp.Poly((z1 - z2) ** 2, z1, z2, h, c, k2))
    assert r.is_zero and not q.is_zero


def test_quadratic_claim_perturbations():
    f = kv.QUADRATIC
    assert kv.decide_quadratic(f).holds is True
    assert kv.decide_quadratic(f.replace(R=tkv.R_proven(z1, z2))).holds is True
    assert kv.decide_quadratic(kv._perturb_quadratic(f)).holds is False
    bad = f.replace(
        quadratic=4 * (z1 - z2) ** 2 * s**2
        - 3 * kv.R_ * s
        + (kv.R_**2 - kv.R1_ * kv.R2_) / (z1 - z2) ** 2
    )
    assert kv.decide_quadratic(bad).holds is False


def test_level_relations_and_perturbation():
    assert tkv.decide_level_relations().holds is True
    L = tkv.LEVEL_RELATIONS
    assert tkv.decide_level_relations(L.replace(dz1_sq=L["dz1_sq"] + c * z1)).holds is False
    assert tkv.decide_level_relations(L.replace(Phi=L["Phi"] + 1)).holds is False


def test_vieta_in_z():
    vz = tkv.kovalevskaya_vieta_z(CORR)
    assert vz.symmetric and vz.real
    R = tkv.R_proven(z1, z2)
    assert sp.cancel(vz.A / vz.delta - R / (z1 - z2) ** 2) == 0


# --- witnesses ----------------------------------------------------------------------------


def test_g2p4f2_witness_corrected_agrees_printed_does_not():
    w = kv.abel_jacobi_witness(CORR)
    assert w.digits >= 30 and w.agrees, w
    assert not kv.abel_jacobi_witness(PRINTED).agrees


def test_g2p5f2_witness_corrected_agrees_printed_does_not():
    w = gc.chaplygin_witness(cv.CHAPLYGIN)
    assert w.digits >= 30 and w.agrees, w
    assert not gc.chaplygin_witness(gc.CHAPLYGIN_PRINTED).agrees


# --- Goryachev–Chaplygin ------------------------------------------------------------------


def test_g2p5f2_time_factor_is_four():
    T = sp.Symbol("T")
    g = gc.time_factor_ansatz(gc.CHAPLYGIN_PRINTED)
    assert sp.Poly(g.monic().as_expr() - (T**2 - 16), T).is_zero


@pytest.mark.parametrize(
    "name,form",
    [
        (
            "P1: u^6 coefficient",
            cv.CHAPLYGIN.replace(P1=sp.expand(gc.P1_PRINTED) + cv.u**6),
        ),
        ("P2: sign of f", cv.CHAPLYGIN.replace(P2=gc.P2_PRINTED.subs(tks.f, -tks.f))),
        ("first equation sign", cv.CHAPLYGIN.replace(b1=1)),
        ("time factor 2", cv.CHAPLYGIN.replace(c2=2)),
    ],
)
def test_g2p5f2_perturbations_fail(name, form):
    assert cv.decide_chaplygin(form).holds is False, name


def test_g2p5f2_P2_is_P1_at_minus_v():
    """Why the squared system is symmetric: P2(v) = P1(−v)."""
    assert sp.expand(gc.P2_PRINTED - gc.P1_PRINTED.subs(cv.u, -cv.v)) == 0


# --- the public API -----------------------------------------------------------------------


def test_kovalevskaya_P_is_the_proven_one():
    assert sp.expand(tkv.kovalevskaya_P(h, c, k2) - CORR["P"]) == 0
    P = tkv.kovalevskaya_P(1, sp.Rational(1, 2), 3)
    assert P.free_symbols == {sp.Symbol("s")}
    assert sp.expand(kv.KOVALEVSKAYA_P_PRINTED - PRINTED["P"]) == 0


def test_kovalevskaya_s_are_the_roots_and_real():
    with mp.workdps(40):
        y = [mp.mpf("0.7"), mp.mpf("0.4"), mp.mpf("-0.3"), mp.mpf(3) / 5, mp.mpf(0), mp.mpf(4) / 5]
        s1, s2 = tkv.kovalevskaya_s(y)
        assert isinstance(s1, mp.mpf) and isinstance(s2, mp.mpf)
        hv, cv, kv_ = tkv.kovalevskaya_integrals(y)
        z = (y[0] + 1j * y[1], y[0] - 1j * y[1])
        R = sp.lambdify((z1, z2, h, c, k2), CORR["R"], "mpmath")
        d2 = (z[0] - z[1]) ** 2
        assert abs((s1 + s2) - R(*z, hv, cv, kv_) / d2) < mp.mpf(10) ** -30
        assert s1 != s2
        assert tkv.kovalevskaya_s(y, h=hv, c=cv, k2=kv_) == (s1, s2)


def test_chaplygin_api():
    with mp.workdps(40):
        y = [mp.mpf(2) / 5, mp.mpf(1) / 2, mp.mpf(-3) / 10, mp.mpf(3) / 5, 0, mp.mpf(4) / 5]
        uu, vv = cv.chaplygin_uv(y)
        assert abs(4 * uu * vv - (y[0] ** 2 + y[1] ** 2)) < mp.mpf(10) ** -35
        assert abs(uu - vv - y[2]) < mp.mpf(10) ** -35
    u, v, f = cv.u, cv.v, tks.f
    assert sp.expand(cv.chaplygin_P1(u, h, f) - gc.P1_PRINTED.subs(tks.x, 1)) == 0
    assert sp.expand(cv.chaplygin_P2(v, h, f, 2) - gc.P2_PRINTED.subs(tks.x, 2)) == 0
    assert cv.chaplygin_time_factor() == 4


def test_R_ansatz_finds_kovalevskaya_quartic():
    rho, lam, rank, n = ka.solve_R_ansatz()
    zz = sp.Symbol("z")
    assert rank == n and lam == sp.Rational(1, 2)
    assert sp.expand(rho - tkv.R_proven(zz, zz)) == 0
    assert sp.expand(rho - kv.R_printed(zz, zz)) != 0


def test_g2p4f1_R_claim():
    cl = _claim(kv, "g2p4f1.R")
    r = run(cl, with_witness=False)
    assert r.status == "misprint" and r.certificate.recheck()
    assert cl.decide(cl.perturb(cl.corrected)).holds is False


@pytest.mark.parametrize(
    "name,R",
    [
        ("only k²/4 -> k²", tkv.R_proven(z1, z2).subs(c, -c)),
        ("only +c -> -c", kv.R_printed(z1, z2).subs(c, -c)),
    ],
)
def test_both_changes_of_R_are_needed(name, R):
    """Neither change of R alone admits any quintic P of the ansatz class."""
    assert ka.solve_P_ansatz(R).verdict == "inconsistent", name
