"""Kovalevskaya exponents: the Laurent (Kovalevskaya–Lyapunov) analysis of Euler–Poisson.

The equations (symtop's conventions, Def1 with Def3's signs): Ṁ = M × AM + r × γ,
γ̇ = γ × AM, A = diag(a1, a2, a3).  They are weighted homogeneous for the weights M: 1,
γ: 2, so a Laurent solution starts as

    M = m t⁻¹ + …,   γ = g t⁻² + …       (t measured from a pole),

with (m, g) a *balance*: −m = m × Am + r × g, −2g = g × Am.  Writing y = t^{−w}u(t),
u = Σ_k c_k t^k, the equations become Σ_k (k − w_i) c_{i,k} t^k = f_i(u(t)) order by order:

    (K − k·I) c_k = −R_k(c_0, …, c_{k−1}),     K = Df(c_0) + diag(w)   (Kovalevskaya matrix).

Its eigenvalues are the *resonances* (Kovalevskaya exponents; −1 always, from the time
shift).  At a positive integer resonance k the system is solvable only if −R_k lies in the
image of K − kI (the *compatibility condition*, checked here exactly: every left null vector
ℓ of K − kI must satisfy ℓ·R_k = 0 identically in the free parameters introduced earlier);
otherwise the solution needs log t terms.

What this proves.  If the general solution is meromorphic (the Kovalevskaya property), then
for every balance all resonances are integers and every compatibility condition holds.  So
"a resonance is not an integer" or "a condition fails" proves the property fails
(necessary conditions).  Integer resonances with every condition satisfied do *not* prove
the property (nor integrability): the series are formal, convergence and the other balances
are not shown.  The balances are those found by SymPy's ``solve`` over Q(i)(parameters) for
generic parameter values; at special values the code recomputes them.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import sympy as sp

__all__ = [
    "Balance",
    "System",
    "balances",
    "euler_poisson",
    "kovalevskaya_family_analysis",
    "laurent_check",
    "resonance_polynomial",
]

Y = sp.symbols("M1 M2 M3 g1 g2 g3")
WEIGHTS = (1, 1, 1, 2, 2, 2)
rho = sp.Symbol("rho")


@dataclass(frozen=True)
class System:
    """ẏ = f(y), weighted homogeneous (f_i of weight w_i + 1)."""

    f: tuple[sp.Expr, ...]
    weights: tuple[int, ...] = WEIGHTS
    params: tuple[sp.Symbol, ...] = ()
    label: str = ""

    def jacobian(self) -> sp.Matrix:
        return sp.Matrix(self.f).jacobian(Y)

    def subs(self, values: dict) -> System:
        return System(
            tuple(sp.expand(e.subs(values)) for e in self.f),
            self.weights,
            tuple(p for p in self.params if p not in values),
            self.label + f" at {values}",
        )


def euler_poisson(A: Sequence, r: Sequence, label: str = "") -> System:
    """Ṁ = M × AM + r × γ, γ̇ = γ × AM (A a diagonal given by its three entries)."""
    M = sp.Matrix(Y[:3])
    g = sp.Matrix(Y[3:])
    Am = sp.diag(*A) * M
    rv = sp.Matrix(r)
    f = list(M.cross(Am) + rv.cross(g)) + list(g.cross(Am))
    params = tuple(
        sorted({s for e in list(A) + list(r) for s in sp.sympify(e).free_symbols}, key=str)
    )
    return System(tuple(sp.expand(e) for e in f), WEIGHTS, params, label or f"A={A}, r={r}")


@dataclass
class Balance:
    c0: dict  # variable → leading coefficient
    K: sp.Matrix = None
    poly: sp.Expr = None  # det(K − ρ) factored
    resonances: list = field(default_factory=list)

    def __post_init__(self):
        pass


def balances(S: System) -> list[Balance]:
    """The nonzero solutions of −w_i c_i = f_i(c) (SymPy ``solve``; generic parameters)."""
    c = sp.symbols("c1:7")
    eqs = [sp.expand(S.f[i].subs(dict(zip(Y, c))) + S.weights[i] * c[i]) for i in range(6)]
    sols = sp.solve(eqs, list(c), dict=True)
    out = []
    for s in sols:
        vals = {Y[i]: sp.simplify(s.get(c[i], c[i])) for i in range(6)}
        if all(v == 0 for v in vals.values()):
            continue
        free = {q for v in vals.values() for q in sp.sympify(v).free_symbols} & set(c)
        vals = {k: v.subs({q: sp.Symbol(f"p_{q}") for q in free}) for k, v in vals.items()}
        b = Balance(vals)
        b.K = (S.jacobian().subs(vals) + sp.diag(*S.weights)).applyfunc(sp.simplify)
        b.poly = sp.factor(sp.expand((b.K - rho * sp.eye(6)).det()))
        b.resonances = sp.roots(sp.Poly(b.poly, rho), multiple=True) or sp.solve(b.poly, rho)
        out.append(b)
    return out


def resonance_polynomial(S: System, b: Balance) -> sp.Expr:
    return b.poly


@dataclass
class LaurentResult:
    """The series to order ``order``: for each resonance k, the free parameters introduced and
    whether the compatibility condition holds (with the offending expression if not)."""

    balance: dict
    resonances: list
    conditions: dict  # k → (holds: bool, residue: str)
    free: dict  # k → number of free parameters
    coefficients: list  # c_k (dicts)

    @property
    def all_hold(self) -> bool:
        return all(h for h, _r in self.conditions.values())


def laurent_check(S: System, b: Balance, order: int | None = None, q: int = 1) -> LaurentResult:
    """Compute the series in τ = t^(1/q) to τ^order exactly: y = t^(−w)Σ_k c_k τ^k, so
    (K − (k/q)I)c_k = −R_k; at each resonance k/q > 0 test compatibility.  q = 1: Laurent
    series; q = 2: Puiseux series in t^(1/2) (the "weak Painlevé" expansions)."""
    res = [sp.nsimplify(r) for r in b.resonances]
    pos = [r for r in res if r.is_rational and r > 0 and (r * q).is_integer]
    order = order if order is not None else (int(max(pos) * q) if pos else q)
    t = sp.Symbol("t")
    cs: list[dict] = [dict(b.c0)]
    conditions = {}
    free = {}
    K = b.K
    for k in range(1, order + 1):
        unknown = sp.symbols(f"u{k}_1:7")
        u = [
            sum((cs[j][Y[i]] * t**j for j in range(k)), sp.Integer(0)) + unknown[i] * t**k
            for i in range(6)
        ]
        sub = dict(zip(Y, u))
        lhs_rhs = []
        for i in range(6):
            fi = sp.expand(S.f[i].subs(sub))
            coeff = fi.coeff(t, k)
            lhs_rhs.append(sp.expand((sp.Rational(k, q) - S.weights[i]) * unknown[i] - coeff))
        # linear in the unknowns: (K − k I) u = −R
        Mx, rhs = sp.linear_eq_to_matrix(lhs_rhs, unknown)
        Mx = -Mx  # lhs_rhs = (k − w)u − J u − R  →  −(K − kI)u − R = 0
        rhs = -rhs
        # now: (K − (k/q) I)·u = rhs; the matrix is the Kovalevskaya matrix, shifted
        if k == 1 and q == 1:
            diff = (Mx - (K - sp.eye(6))).applyfunc(_tidy)
            if any(e != 0 for e in diff):
                raise ArithmeticError("the series' linear part is not K − kI")
        N = (Mx.T).nullspace()
        cond_ok = True
        residue = "0"
        for ell in N:
            val = _zero_test((ell.T * rhs)[0])
            if val != 0:
                cond_ok = False
                residue = str(val)
        if N:
            conditions[sp.Rational(k, q)] = (cond_ok, residue)
        if not cond_ok:
            cs.append({Y[i]: sp.nan for i in range(6)})
            break
        sol, params = Mx.gauss_jordan_solve(rhs)
        names = {p: sp.Symbol(f"p{k}_{j}") for j, p in enumerate(params)}
        if params:
            free[sp.Rational(k, q)] = len(params)
        cs.append({Y[i]: _tidy(sol[i].subs(names)) for i in range(6)})
    return LaurentResult(dict(b.c0), res, conditions, free, cs)


@dataclass
class FamilyAnalysis:
    """Resonances for A = diag(1, 1, a), r = (1, 0, 0) with a symbolic, the exact set of a
    where every balance has only integer resonances, and Laurent checks at given values."""

    balances: list
    parametrisations: list  # per balance: a as a function of an integer resonance k
    candidates: list
    checks: dict  # a value → list of LaurentResult
    argument: list  # the steps of the exact argument, as computed


def _tidy(e: sp.Expr) -> sp.Expr:
    """Expanded, over a common denominator, radicals rationalised (exact; no simplify)."""
    return sp.radsimp(sp.cancel(sp.expand(e)))


def _zero_test(e: sp.Expr) -> sp.Expr:
    """The expression in a canonical form: 0 exactly when it is zero (radicals of the free
    parameters are rationalised; a last ``simplify`` only when the fast forms disagree)."""
    t = _tidy(e)
    if t == 0:
        return sp.Integer(0)
    return sp.expand(sp.simplify(t))


def _integer_points(cond, k: sp.Symbol, bound: int = 10_000) -> list[int]:
    """The integers in the real solution set of ``cond`` (must be bounded)."""
    from sympy.solvers.inequalities import solve_univariate_inequality

    kr = sp.Symbol("kr", real=True)
    sol = solve_univariate_inequality(cond.subs(k, kr), kr, relational=False)
    if sol.sup is sp.oo or sol.inf is -sp.oo or sol.sup > bound or sol.inf < -bound:
        raise ArithmeticError(f"unbounded integer search: {sol}")
    return [
        n for n in range(int(sp.floor(sol.inf)), int(sp.ceiling(sol.sup)) + 1) if sol.contains(n)
    ]


def kovalevskaya_family_analysis(check_values: Sequence = (1, 2, 4)) -> FamilyAnalysis:
    """The family A = diag(1, 1, a), r = (x, 0, 0) (x = 1 by γ → xγ), a symbolic.

    For each generic balance the resonance polynomial is factored over Q[a, ρ]; each factor
    that involves both a and ρ is solved for a at an integer root ρ = k, giving a = φ(k).
    A balance with a quadratic factor gives a lower bound L = min over integers of φ (its
    vertex); a balance with linear factors φ(k) = c/(d − k) then has only finitely many
    integers k with φ(k) ≥ L, found by solving the inequality exactly.  Every candidate is
    kept only if it lies in every balance's set.  (Computed, not assumed: the code derives
    the factors and the bounds; the docstring of the result lists the steps.)"""
    a = sp.Symbol("a")
    k = sp.Symbol("k")
    S = euler_poisson((1, 1, a), (1, 0, 0), "A = diag(1, 1, a), r = (1, 0, 0)")
    bs = balances(S)
    params = []
    steps = []
    for b in bs:
        per = _balance_parameters(b, a, k)
        params.append(per)
        steps.append(
            f"balance m = {[b.c0[v] for v in Y[:3]]}, g = {[b.c0[v] for v in Y[3:]]}: "
            f"det(K − ρ) = {b.poly}; a = "
            + ", ".join(f"{p} (from {f} = 0 at ρ = k)" for _d, p, f in per)
        )
    cand = _common_values(params, k, steps)
    checks = {}
    for v in check_values:
        Sv = S.subs({a: sp.Rational(v)})
        checks[v] = [(b, laurent_check(Sv, b)) for b in balances(Sv)]
    return FamilyAnalysis(bs, params, cand, checks, steps)


def _balance_parameters(b, a: sp.Symbol, k: sp.Symbol) -> list:
    """(degree in ρ, a = φ(k), factor) for each factor of the balance's resonance polynomial
    that involves both a and ρ, solved for a at the integer root ρ = k."""
    _c, fl = sp.factor_list(sp.numer(sp.together(sp.expand(b.poly))), rho, a)
    per = []
    for f, _e in fl:
        if f.has(a) and f.has(rho):
            d = sp.degree(f, rho)
            sol = sp.solve(f.subs(rho, k), a)
            if len(sol) != 1:
                raise ArithmeticError(f"factor {f} not solvable for a uniquely")
            per.append((d, sp.simplify(sol[0]), f))
    return per


def _common_values(params: list, k: sp.Symbol, steps: list) -> list:
    """The values of a in every balance's set: the quadratic factors bound a below, the linear
    ones then allow finitely many integers k (the steps are appended to ``steps``)."""
    quad = [p for per in params for d, p, _f in per if d == 2]
    lin = [p for per in params for d, p, _f in per if d == 1]
    cand: list = []
    if not (quad and lin):
        return cand
    L = None
    for q in quad:
        vertex = sp.solve(sp.diff(q, k), k)[0]
        low = min(q.subs(k, sp.floor(vertex)), q.subs(k, sp.ceiling(vertex)))
        L = low if L is None else max(L, low)
        steps.append(f"{q} − {low} = {sp.factor(q - low)} ≥ 0 at every integer k: a ≥ {low}")
    vals = set()
    for p in lin:
        ks = _integer_points(p >= L, k)
        steps.append(f"{p} ≥ {L} only for the integers k ∈ {ks}")
        vals |= {p.subs(k, n) for n in ks if sp.denom(sp.together(p)).subs(k, n) != 0}
    for v in sorted(vals):
        in_all = True
        for per in params:
            for _d, p, _f in per:
                sol = [r for r in sp.solve(sp.Eq(p, v), k) if r.is_integer]
                in_all = in_all and bool(sol)
        if in_all:
            cand.append(v)
    steps.append(f"values in every balance's set: a ∈ {cand}")
    return cand


@dataclass
class EulerAnalysis:
    """r = 0, A = diag(a1, a2, a3) symbolic (distinct): the M-balance, its resonances, and
    the Frobenius exponents of the linear γ-equation γ̇ = γ × AM at the pole."""

    m_squared: tuple  # m_i² of the balance
    balance_residual: tuple  # the balance equations at it (all zero)
    resonances_poly: sp.Expr
    omega_squared: sp.Expr  # |A m|² at the balance
    gamma_exponents: list


def euler_analysis() -> EulerAnalysis:
    """Euler's case.  For M = m/t: −m = m × Am.  With P = m1m2m3 the equations give
    m1² = (a2 − a3)P, m2² = (a3 − a1)P, m3² = (a1 − a2)P and P = 1/((a2 − a3)(a3 − a1)(a1 − a2))
    (derived by hand, checked here: the residuals vanish identically after squaring signs are
    chosen by m1 = (a2 − a3)·m2·m3).  The resonances of the M-system and the exponents of the
    γ-system (eigenvalues of −ω̂0, ω0 = Am) are computed."""
    a1, a2, a3 = sp.symbols("a1 a2 a3")
    D = (a2 - a3) * (a3 - a1) * (a1 - a2)
    m3sq = (a1 - a2) / D
    # choose m2, m3 with m2² = (a3 − a1)/D, m3² = (a1 − a2)/D; then m1 = (a2 − a3) m2 m3 forces
    # m1² = (a2 − a3)²(a3 − a1)(a1 − a2)/D² = (a2 − a3)/D ✓
    m2, m3 = sp.symbols("m2 m3")
    rel = {m2**2: (a3 - a1) / D, m3**2: m3sq}
    m = sp.Matrix([(a2 - a3) * m2 * m3, m2, m3])
    A = sp.diag(a1, a2, a3)
    eq = m.cross(A * m) + m

    def red(e):
        e = sp.expand(e)
        e = e.subs({m2**3: m2 * rel[m2**2], m3**3: m3 * rel[m3**2]})
        e = sp.expand(e).subs({m2**2: rel[m2**2], m3**2: rel[m3**2]})
        return sp.factor(sp.cancel(sp.expand(e)))

    resid = tuple(red(e) for e in eq)
    Mv = sp.Matrix(sp.symbols("X1 X2 X3"))
    f = Mv.cross(A * Mv)
    J = f.jacobian(Mv).subs(dict(zip(Mv, m)))
    K = J + sp.eye(3)
    poly = sp.factor(red(sp.expand((K - rho * sp.eye(3)).det())))
    om = A * m
    w2 = red(sum(c**2 for c in om))
    exps = [0, sp.sqrt(-w2), -sp.sqrt(-w2)]
    return EulerAnalysis((red(m[0] ** 2), rel[m2**2], rel[m3**2]), resid, poly, w2, exps)


def lagrange_family_resonances() -> list[Balance]:
    """A = diag(1, 1, a), r = (0, 0, 1) (x = 1), a symbolic: the generic balances."""
    a = sp.Symbol("a")
    return balances(euler_poisson((1, 1, a), (0, 0, 1), "A = diag(1, 1, a), r = (0, 0, 1)"))
