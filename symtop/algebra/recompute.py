"""The re-check kernel: formula strings → exact arithmetic, and the relation of each certificate kind.

One implementation, used in the package (``Certificate.recheck``) and by the standalone
re-checker ``python -m symtop.recheck``.  It imports nothing of symtop: every formula string is
read by its own whitelisting reader (Python's ``ast``; no ``eval``, ``sympify`` or
``parse_expr``) into sympy's sparse polynomial rings and rational function fields over Q.

For a certificate (a dict, as in the JSON) :func:`check` redoes

1. **the statement**: when the certificate carries a ``construction``, the target is
   recomputed from the statement's ``inputs`` (formula strings, e.g. the printed F and H)
   by the construction (``bracket(F, H)``, ``subs(L, x, 1) - rhs``, ``dt(f1)``, …) and
   compared with the stored ``target`` (for ``nonzero``: with the stored ``residue``, modulo
   the stored generators with the stored cofactors, or up to a constant factor);
2. **the relation of its kind**: ``identity`` every part of the target is zero; ``ideal``
   ``target**power == Σ cofactor·generator``; ``sign`` each part has numerator and
   denominator of one coefficient sign on the nonnegative orthant; ``nonzero`` the
   residue is not zero (and not zero at the stated point).

A target that is a literal ``0`` or ``Tuple(0, …)`` states nothing and is refused
(``refuse_literal_zero``).

The construction language (every name is a declared variable or an input):

* numbers, ``+ - * / **`` (integer exponents), ``Rational(p, q)``, ``Eq(a, b)`` (a − b),
  ``Tuple(…)``, ``Symbol('name')``;
* ``bracket(f, g)``: the Lie–Poisson bracket of the certificate's ``structure``
  (``e3``, ``kappa`` with the parameter ``kappa``, ``so4``, ``so31``, ``e3xr3``, or
  ``table``: Π_ab taken from the inputs ``pi_a_b``, or ``derivations``: a canonical chart,
  pairs ``pair__q__p`` and derivations D_u = Σ_v der__u__v ∂/∂v from the inputs);
  ``so3``: the M-part of e(3); ``jacobi(f, g, h)``; inputs ``chain__u__v`` = ∂u/∂v declare
  a dependent variable u (a radical such as ρ = √(M1² + M2²)) the bracket differentiates through;
* ``dt(f)``: Σ_v ∂f/∂v · dot_v over the inputs ``dot_v`` (a stated vector field);
* ``diff(f, x)``, ``numer(f)``, ``denom(f)``, ``subs(f, x1, v1, x2, v2, …)`` (simultaneous),
  ``rem(f, x, x**d - q)`` (a tower rule x^d = q applied to a polynomial), ``coeff(f, x, k)``;
  each of these maps over a Tuple.
"""

from __future__ import annotations

import ast

from sympy.polys.domains import QQ
from sympy.polys.fields import FracElement, FracField
from sympy.polys.rings import PolyElement, PolyRing

MAX_TEXT = 50_000_000
MAX_EXPONENT = 10_000
LITERAL_ZERO = set("0 ,()Tuple")

__all__ = [
    "KINDS",
    "LITERAL_ZERO",
    "UNREADABLE",
    "FormulaRefused",
    "Reader",
    "RecheckError",
    "check",
    "literal_zero",
]

KINDS = ("identity", "ideal", "sign", "nonzero", "none")
UNREADABLE = "unreadable formula"


class RecheckError(ValueError):
    """A certificate that is malformed, or arithmetic the kernel refuses."""


class FormulaRefused(RecheckError):
    """A formula string the reader does not accept (bad input, not a failed proof)."""


# --- the Lie–Poisson structures, written out here (independent of symtop.bodies) -----------------

_EPS = ((0, 1, 2), (1, 2, 0), (2, 0, 1))  # (i, j, k) with ε_ijk = +1


def _structure(name: str, gen: dict, values: dict) -> dict:
    """Π_ab = {x_a, x_b} as ``{(a, b): element}`` (both orders) over the names in ``gen``."""
    pi: dict = {}

    def put(a, b, v):
        pi[(a, b)] = v
        pi[(b, a)] = -v

    if name == "table":
        for key, v in values.items():
            if key.startswith("pi_"):
                a, b = key[3:].split("_", 1)
                if a not in gen or b not in gen:
                    raise RecheckError(f"structure table entry {key!r}: unknown variable")
                put(a, b, v)
        return pi
    if name == "so3":  # the M-part of Def3: {M_i, M_j} = −ε_ijk M_k
        M = ("M1", "M2", "M3")
        if not set(M) <= set(gen):
            raise RecheckError("structure 'so3' needs the variables M1 M2 M3")
        for i, j, k in _EPS:
            put(M[i], M[j], -gen[M[k]])
        return pi
    if name not in ("e3", "kappa", "so4", "so31", "e3xr3"):
        raise RecheckError(f"unknown structure {name!r}")
    M = ("M1", "M2", "M3")
    fields = {"e3xr3": (("al1", "al2", "al3"), ("be1", "be2", "be3"))}.get(
        name, (("g1", "g2", "g3"),)
    )
    need = set(M).union(*fields)
    if not need <= set(gen):
        raise RecheckError(f"structure {name!r} needs the variables {sorted(need)}")
    kap = None
    if name == "kappa":
        if "kappa" not in gen:
            raise RecheckError("structure 'kappa' needs the parameter kappa")
        kap = gen["kappa"]
    elif name in ("so4", "so31"):
        kap = 1 if name == "so4" else -1
    for (
        i,
        j,
        k,
    ) in _EPS:  # {M_i, M_j} = −ε_ijk M_k, {M_i, v_j} = −ε_ijk v_k, {v_i, v_j} = −κ ε_ijk M_k
        put(M[i], M[j], -gen[M[k]])
        for v in fields:
            put(M[i], v[j], -gen[v[k]])
            put(v[i], M[j], -gen[v[k]])
            if kap is not None:
                put(v[i], v[j], -kap * gen[M[k]])
    return pi


# --- bounded work: the size of a product or power is estimated before it is formed -------------

MAX_TERMS = 200_000  # terms of any product or power (numerator or denominator)
MAX_BITS = 200_000  # bits of its coefficients


def _parts(v) -> tuple:
    return (v.numer, v.denom) if isinstance(v, FracElement) else (v,)


def _size(p) -> tuple[int, int, int]:
    """Terms, total degree and coefficient bits (numerator + denominator) of a polynomial."""
    if not p:
        return 1, 0, 1
    deg = max(sum(m) for m in p)
    bits = max(abs(c.numerator).bit_length() + c.denominator.bit_length() for c in p.values())
    return len(p), deg, bits


def _refuse(what: str, n: int, limit: int, unit: str) -> None:
    raise FormulaRefused(f"too large: {what} of about {n:.3g} {unit}, more than {limit}")


def _bound_product(a, b) -> None:
    """Refuse a product (or quotient) whose expanded size is past the limits."""
    if isinstance(a, tuple) or isinstance(b, tuple):
        return
    for pa in _parts(a):
        for pb in _parts(b):
            if not isinstance(pa, PolyElement) or not isinstance(pb, PolyElement):
                continue
            (ta, _, ba), (tb, _, bb) = _size(pa), _size(pb)
            if ta * tb > MAX_TERMS:
                _refuse("a product", ta * tb, MAX_TERMS, "terms")
            if ba + bb + min(ta, tb).bit_length() > MAX_BITS:
                _refuse("a product", ba + bb, MAX_BITS, "coefficient bits")


def _bound_power(a, e: int, nvars: int) -> None:
    """Refuse a power whose expanded size is past the limits (before it is computed)."""
    import math

    for p in _parts(a):
        if not isinstance(p, PolyElement):
            continue
        t, deg, bits = _size(p)
        if t > 1:
            terms = math.comb(t + e - 1, min(e, t - 1))
            if terms > MAX_TERMS:
                terms = min(terms, math.comb(nvars + deg * e, min(nvars, deg * e)))
            if terms > MAX_TERMS:
                _refuse("a power", terms, MAX_TERMS, "terms")
        if e * (bits + t.bit_length()) > MAX_BITS:
            _refuse("a power", e * bits, MAX_BITS, "coefficient bits")


# --- the reader ------------------------------------------------------------------------------------


class Reader:
    """Formula strings → elements of Q[variables] (or Q(variables) where there is division).

    ``inputs``: ``(name, text)`` pairs read in order (each may use the variables and earlier
    inputs); ``structure``: the name of the Lie–Poisson structure ``bracket`` uses.
    """

    def __init__(self, variables, inputs=(), structure: str = ""):
        names = tuple(str(v) for v in variables) or ("_t",)
        if len(set(names)) != len(names):
            raise RecheckError(f"repeated variable names in {names}")
        self.R = PolyRing(names, QQ, "lex")
        self.K = FracField(names, QQ, "lex")
        self.names = names
        self.gen = {n: g for n, g in zip(names, self.R.gens)}
        self.values: dict = {}
        self.structure_name = structure
        self._pi = None
        for name, text in inputs:
            if name in self.gen or not str(name).isidentifier():
                raise RecheckError(f"input name {name!r} is a variable or not a name")
            self.values[name] = self.read(text)

    # public
    def read(self, text: str):
        if not isinstance(text, str):
            raise FormulaRefused(f"expected a formula string, got {type(text).__name__}")
        if len(text) > MAX_TEXT:
            raise RecheckError("formula string too long")
        try:
            tree = ast.parse(text.strip(), mode="eval").body
        except (SyntaxError, RecursionError, MemoryError) as exc:
            raise FormulaRefused(f"cannot read {text[:80]!r}: {type(exc).__name__}") from None
        return self._visit(tree)

    def zero(self, v) -> bool:
        if isinstance(v, tuple):
            return all(self.zero(x) for x in v)
        return v == 0

    def equal(self, a, b) -> bool:
        if isinstance(a, tuple) or isinstance(b, tuple):
            return (
                isinstance(a, tuple)
                and isinstance(b, tuple)
                and len(a) == len(b)
                and all(self.equal(x, y) for x, y in zip(a, b))
            )
        return self._sub(a, b) == 0

    def poly(self, v) -> PolyElement:
        """``v`` as a polynomial (refused if it has a denominator)."""
        if isinstance(v, tuple):
            raise RecheckError("a Tuple where a polynomial is expected")
        if isinstance(v, FracElement):
            if not v.denom.is_ground:
                raise RecheckError("a rational function where a polynomial is expected")
            return v.numer * self.R.domain.quo(QQ.one, v.denom.LC)
        return v

    # the walk
    def _visit(self, node):
        method = getattr(self, "_v_" + type(node).__name__, None)
        if method is None:
            raise FormulaRefused(f"{type(node).__name__} is not allowed in a formula")
        return method(node)

    def _v_Constant(self, node):
        v = node.value
        if isinstance(v, bool) or not isinstance(v, int):
            raise FormulaRefused(f"constant {v!r} is not an integer")
        return self.R(v)

    def _name(self, name: str):
        if name in self.values:
            return self.values[name]
        if name in self.gen:
            return self.gen[name]
        raise FormulaRefused(
            f"unknown name {name!r}; declared: {', '.join(list(self.gen) + list(self.values))}"
        )

    def _v_Name(self, node):
        return self._name(node.id)

    def _v_UnaryOp(self, node):
        v = self._visit(node.operand)
        if isinstance(node.op, ast.USub):
            return self._map(lambda x: -x, v)
        if isinstance(node.op, ast.UAdd):
            return v
        raise FormulaRefused(f"operator {type(node.op).__name__} is not allowed")

    def _v_BinOp(self, node):
        if isinstance(node.op, (ast.Add, ast.Sub)):  # a long sum: walk its left spine iteratively
            terms = []
            while isinstance(node, ast.BinOp) and isinstance(node.op, (ast.Add, ast.Sub)):
                terms.append((isinstance(node.op, ast.Sub), node.right))
                node = node.left
            acc = self._visit(node)
            for neg, t in reversed(terms):
                v = self._visit(t)
                acc = self._sub(acc, v) if neg else self._add(acc, v)
            return acc
        a, b = self._visit(node.left), self._visit(node.right)
        if isinstance(a, tuple) or isinstance(b, tuple):
            raise RecheckError("arithmetic on a Tuple")
        if isinstance(node.op, ast.Mult):
            return self._mul(a, b)
        if isinstance(node.op, ast.Div):
            return self._div(a, b)
        if isinstance(node.op, ast.Pow):
            return self._pow(a, b)
        raise FormulaRefused(f"operator {type(node.op).__name__} is not allowed")

    def _add(self, a, b):
        if isinstance(a, tuple) or isinstance(b, tuple):
            raise RecheckError("arithmetic on a Tuple")
        if isinstance(b, FracElement) and not isinstance(a, FracElement):
            return b + a
        return a + b

    def _sub(self, a, b):
        if isinstance(a, tuple) or isinstance(b, tuple):
            raise RecheckError("arithmetic on a Tuple")
        if isinstance(b, FracElement) and not isinstance(a, FracElement):
            return -(b - a)
        return a - b

    def _mul(self, a, b):
        _bound_product(a, b)
        if isinstance(b, FracElement) and not isinstance(a, FracElement):
            return b * a
        return a * b

    def _field(self, a) -> FracElement:
        return a if isinstance(a, FracElement) else self.K.new(a, self.R.one)

    def _div(self, a, b):
        if b == 0:
            raise RecheckError("division by zero")
        if isinstance(b, PolyElement) and b.is_ground:
            return a * self.R.domain.quo(QQ.one, b.LC)
        _bound_product(a, b)
        return self._field(a) / self._field(b)

    def _pow(self, a, b):
        b = self.poly(b)
        if not b.is_ground or b.LC.denominator != 1:
            raise RecheckError("exponent must be an integer")
        e = int(b.LC)
        if abs(e) > MAX_EXPONENT:
            raise RecheckError(f"exponent {e} too large")
        _bound_power(a, abs(e), len(self.names))
        return a**e if e >= 0 else self._div(self.R.one, a ** (-e))

    def _map(self, fn, v):
        return tuple(self._map(fn, x) for x in v) if isinstance(v, tuple) else fn(v)

    def _var(self, node) -> str:
        name = node.id if isinstance(node, ast.Name) else None
        if name is None and isinstance(node, ast.Call) and getattr(node.func, "id", "") == "Symbol":
            name = (
                node.args[0].value if node.args and isinstance(node.args[0], ast.Constant) else None
            )
        if name not in self.gen:
            raise RecheckError(f"expected a variable, got {ast.dump(node)[:60]}")
        return name

    def _v_Call(self, node):
        if not isinstance(node.func, ast.Name) or node.keywords:
            raise FormulaRefused("only plain calls without keywords are allowed")
        fn, args = node.func.id, node.args
        if fn == "Symbol":
            if (
                len(args) != 1
                or not isinstance(args[0], ast.Constant)
                or not isinstance(args[0].value, str)
            ):
                raise FormulaRefused("Symbol takes one string")
            return self._name(args[0].value)
        if fn in ("rem", "coeff"):
            if len(args) != 3:
                raise FormulaRefused(f"{fn}(f, x, …) takes three arguments")
            f, x = self._visit(args[0]), self._var(args[1])
            if fn == "coeff":
                k = self.poly(self._visit(args[2]))
                if not k.is_ground or k.LC.denominator != 1 or k.LC < 0:
                    raise RecheckError("coeff(f, x, k): k must be a natural number")
                return self._map(lambda p: self._coeff(self.poly(p), x, int(k.LC)), f)
            g = self.poly(self._visit(args[2]))
            return self._map(lambda p: self._rem(self.poly(p), x, g), f)
        if fn in ("diff", "subs"):
            f = self._visit(args[0])
            if fn == "diff":
                if len(args) != 2:
                    raise RecheckError("diff(f, x)")
                x = self._var(args[1])
                return self._map(lambda p: self._d(p, x), f)
            if len(args) % 2 != 1:
                raise RecheckError("subs(f, x1, v1, …)")
            pairs = [(self._var(args[i]), self._visit(args[i + 1])) for i in range(1, len(args), 2)]
            return self._map(lambda p: self._subs(p, pairs), f)
        vals = [self._visit(a) for a in args]
        if fn == "Tuple":
            return tuple(vals)
        if fn == "Rational" and len(vals) == 2:
            return self._div(vals[0], vals[1])
        if fn == "Eq" and len(vals) == 2:
            return self._sub(vals[0], vals[1])
        if fn == "numer" and len(vals) == 1:
            return self._map(lambda p: p.numer if isinstance(p, FracElement) else p, vals[0])
        if fn == "denom" and len(vals) == 1:
            return self._map(
                lambda p: p.denom if isinstance(p, FracElement) else self.R.one, vals[0]
            )
        if fn == "bracket" and len(vals) == 2:
            return self._map(lambda p: self.bracket(p, vals[1]), vals[0])
        if fn == "jacobi" and len(vals) == 3:
            f, g, h = vals
            b = self.bracket
            return self._add(self._add(b(f, b(g, h)), b(g, b(h, f))), b(h, b(f, g)))
        if fn == "dt" and len(vals) == 1:
            return self._map(self.dt, vals[0])
        raise FormulaRefused(f"function {fn!r} with {len(vals)} arguments is not allowed")

    # the operations
    def _d(self, f, name: str):
        """∂f/∂name (f a polynomial or a rational function)."""
        i = self.names.index(name)
        return f.diff(self.K.gens[i] if isinstance(f, FracElement) else self.R.gens[i])

    def _grad(self, f) -> dict:
        """∂f/∂v for every variable, through the dependent variables the inputs declare:
        ``chain__u__v`` = ∂u/∂v (e.g. u = ρ = √(M1² + M2²), ∂ρ/∂M1 = M1/ρ)."""
        out = {n: self._d(f, n) for n in self.gen}
        for k, v in self.values.items():
            if k.startswith("chain__"):
                u, w = k.split("__")[1:]
                if u not in self.gen or w not in self.gen:
                    raise RecheckError(f"chain entry {k!r}: unknown variable")
                du = self._d(f, u)
                if du != 0:
                    out[w] = self._add(out[w], self._mul(du, v))
        return out

    def _derivations(self, f, g):
        """{f, g} = Σ_(q,p) D_q f·D_p g − D_p f·D_q g, with the pairs ``pair__q__p`` and the
        derivations D_u f = Σ_v ∂f/∂v·der__u__v stated in the inputs (a canonical chart)."""
        pairs = [k.split("__")[1:] for k in self.values if k.startswith("pair__")]
        der: dict = {}
        for k, v in self.values.items():
            if k.startswith("der__"):
                u, w = k.split("__")[1:]
                if w not in self.gen:
                    raise RecheckError(f"derivation entry {k!r}: unknown variable")
                der.setdefault(u, []).append((w, v))

        def D(u, h):
            out = self.R.zero
            for w, v in der.get(u, ()):
                d = self._d(h, w)
                if d != 0:
                    out = self._add(out, self._mul(d, v))
            return out

        out = self.R.zero
        for q, p in pairs:
            t = self._sub(self._mul(D(q, f), D(p, g)), self._mul(D(p, f), D(q, g)))
            out = self._add(out, t)
        return out

    def bracket(self, f, g):
        if not self.structure_name:
            raise RecheckError("bracket used but the certificate names no structure")
        if self.structure_name == "derivations":
            if isinstance(f, tuple) or isinstance(g, tuple):
                raise RecheckError("bracket of a Tuple")
            return self._derivations(f, g)
        if self._pi is None:
            self._pi = _structure(self.structure_name, self.gen, self.values)
        if isinstance(f, tuple) or isinstance(g, tuple):
            raise RecheckError("bracket of a Tuple")
        df, dg = self._grad(f), self._grad(g)
        out = self.R.zero
        for (a, b), p in self._pi.items():
            if df[a] != 0 and dg[b] != 0:
                out = self._add(out, p * df[a] * dg[b])
        return out

    def dt(self, f):
        out = self.R.zero
        for n in self.gen:
            v = self.values.get("dot_" + n)
            if v is None:
                continue
            d = self._d(f, n)
            if d != 0:
                out = self._add(out, self._mul(d, v))
        return out

    def _coeff(self, f, x: str, k: int):
        """The coefficient of x^k in the polynomial f (a polynomial free of x)."""
        i = self.names.index(x)
        out = {}
        for mon, c in f.terms():
            if mon[i] == k:
                out[tuple(0 if j == i else e for j, e in enumerate(mon))] = c
        return self.R(out) if out else self.R.zero

    def _rem(self, f, x: str, g):
        """f modulo g = x^d − q (q free of x): every x^(ad + b) becomes x^b·q^a."""
        i = self.names.index(x)
        d = max((mm[i] for mm, _ in g.terms()), default=0)
        lead = self._coeff(g, x, d)
        if d == 0 or lead != self.R.one or any(m[i] not in (0, d) for m, _ in g.terms()):
            raise RecheckError("rem(f, x, g): g must be x^d − q with q free of x")
        q = -self._coeff(g, x, 0)
        xg = self.gen[x]
        out, powers = self.R.zero, {0: self.R.one}
        for mon, c in f.terms():
            a, b = divmod(mon[i], d)
            if a not in powers:
                powers[a] = q**a
            base = self.R({tuple(0 if j == i else e for j, e in enumerate(mon)): c})
            out += base * xg**b * powers[a]
        return out

    def _subs(self, f, pairs):
        if isinstance(f, FracElement):
            return self._div(self._subs(f.numer, pairs), self._subs(f.denom, pairs))
        idx = {n: i for i, n in enumerate(self.gen)}
        rep = {idx[n]: v for n, v in pairs}
        out = self.R.zero
        powers: dict = {}
        for mon, c in f.terms():
            t = self.R({tuple(0 if i in rep else e for i, e in enumerate(mon)): c})
            for i, e in enumerate(mon):
                if i in rep and e:
                    key = (i, e)
                    if key not in powers:
                        powers[key] = rep[i] ** e
                    t = t * powers[key]
            out = self._add(out, t)
        return out


# --- checking one certificate ----------------------------------------------------------------------


def literal_zero(text: str) -> bool:
    """The text is a bare ``0`` or a Tuple of zeros: it states nothing."""
    t = text.replace(" ", "")
    return set(t) <= LITERAL_ZERO and "0" in t


def _proportional(rd: Reader, c, r) -> bool:
    """r = λ·c or r = λ·numer(c) for a nonzero rational λ (Tuples: part by part)."""
    if isinstance(c, tuple) or isinstance(r, tuple):
        return (
            isinstance(c, tuple)
            and isinstance(r, tuple)
            and len(c) == len(r)
            and all(_proportional(rd, a, b) for a, b in zip(c, r))
        )
    rn = r.numer if isinstance(r, FracElement) else r
    for cand in (c, c.numer if isinstance(c, FracElement) else c):
        num = cand.numer if isinstance(cand, FracElement) else cand
        if num == 0 or rn == 0 or isinstance(cand, FracElement) != isinstance(r, FracElement):
            continue
        lam = rd.R.domain.quo(rn.LC, num.LC)
        if rd._sub(r, rd._mul(rd.R(lam), cand)) == 0:
            return True
    return False


def _signed(reader: Reader, f, strict: bool) -> bool:
    """f = num/den ≥ 0 (> 0 if strict) on the nonnegative orthant, read off the coefficients."""
    num, den = (f.numer, f.denom) if isinstance(f, FracElement) else (f, reader.R.one)
    if num == 0:
        return not strict

    def sign(p) -> int:
        cs = [c for _m, c in p.terms()]
        if all(c >= 0 for c in cs):
            return 1
        if all(c <= 0 for c in cs):
            return -1
        return 0

    sn, sd = sign(num), sign(den)
    if sn == 0 or sd == 0 or sn != sd:
        return False
    zero = (0,) * len(reader.R.gens)
    if dict(den.terms()).get(zero, 0) == 0:
        return False
    return not (strict and dict(num.terms()).get(zero, 0) == 0)


def check(
    d: dict, require_construction: bool = False, refuse_literal_zero: bool = True
) -> list[str]:
    """The failures of one certificate (a dict of the JSON) and its parts; [] if it re-checks.

    ``require_construction``: a proving certificate without a construction is a failure
    (otherwise it is re-checked as stored and counted as unbound by :func:`check_file`).
    """
    kind = d.get("kind")
    out: list[str] = []
    where = f"{kind}: {str(d.get('summary', ''))[:70]}"
    try:
        out += _check_self(d, require_construction, refuse_literal_zero)
    except FormulaRefused as exc:
        out.append(f"{where}: {UNREADABLE}: {exc}")
    except RecheckError as exc:
        out.append(f"{where}: {exc}")
    except Exception as exc:  # noqa: BLE001 - any failure of the arithmetic is a failed re-check
        out.append(f"{where}: {type(exc).__name__}: {exc}")
    for p in d.get("parts", ()):
        out += check(p, require_construction, refuse_literal_zero)
    return [o if o.startswith(str(kind)) else f"{where}: {o}" for o in out]


def _check_self(d: dict, require_construction: bool, refuse_literal_zero: bool) -> list[str]:
    kind = d.get("kind")
    if kind == "none":
        return []
    if kind not in ("identity", "ideal", "sign", "nonzero"):
        raise RecheckError(f"unknown kind {kind!r}")
    inputs = d.get("inputs") or []
    if isinstance(inputs, dict):
        inputs = list(inputs.items())
    rd = Reader(d.get("variables") or (), [tuple(p) for p in inputs], d.get("structure") or "")
    construction = d.get("construction") or ""
    if require_construction and not construction and kind in ("identity", "ideal", "nonzero"):
        return ["no construction: the target is not bound to a statement"]
    target_text = d.get("target", "0")
    if refuse_literal_zero and kind in ("identity", "ideal", "sign") and literal_zero(target_text):
        return [f"the stored target is the literal {target_text!r}"]
    if kind == "nonzero":
        r = rd.read(d.get("residue", "0"))
        if rd.zero(r):
            return ["the residue is zero"]
        errs = []
        if construction:
            c = rd.read(construction)
            gens, cofs = d.get("generators") or (), d.get("cofactors") or ()
            if len(gens) != len(cofs):
                return ["generators and cofactors differ in number"]
            if gens:  # residue = construction − Σ cofactor·generator
                diff = rd._sub(c, r)
                for g, q in zip(gens, cofs):
                    diff = rd._sub(diff, rd._mul(rd.read(q), rd.read(g)))
                if diff != 0:
                    errs.append("the residue is not the construction modulo the stated cofactors")
            elif rd.zero(c):
                errs.append("the construction from the statement is zero: nothing fails")
            elif not _proportional(rd, c, r):
                errs.append("the residue is not (a multiple of the numerator of) the construction")
        pt = d.get("point") or {}
        if pt:
            vals = [(n, rd.read(v)) for n, v in dict(pt).items()]
            at = (
                rd._subs(r, vals)
                if not isinstance(r, tuple)
                else tuple(rd._subs(x, vals) for x in r)
            )
            if rd.zero(at):
                errs.append("the residue vanishes at the stated point")
        return errs
    t = rd.read(target_text)
    if construction:
        c = rd.read(construction)
        if not rd.equal(c, t):
            return ["the target is not what the construction gives from the statement"]
    if kind == "identity":
        return [] if rd.zero(t) else ["the target is not zero"]
    if kind == "sign":
        parts = t if isinstance(t, tuple) else (t,)
        strict = d.get("power", 1) == 1
        return [] if all(_signed(rd, p, strict) for p in parts) else ["a part is not one-signed"]
    gens, cofs = d.get("generators") or (), d.get("cofactors") or ()
    if len(gens) != len(cofs):
        return ["generators and cofactors differ in number"]
    power = int(d.get("power", 1))
    if power < 1 or power > 64:
        return [f"power {power} out of range"]
    lhs = rd.poly(t) ** power
    for g, q in zip(gens, cofs):
        lhs = lhs - rd.poly(rd.read(q)) * rd.poly(rd.read(g))
    return [] if lhs == 0 else ["target**power != Σ cofactor·generator"]
