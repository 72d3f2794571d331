"""Jacobi elliptic functions for SymPy, and exact reduction of expressions in them.

SymPy has no ``sn``, ``cn``, ``dn``.  Here they are SymPy functions of
``(u, m)`` (``m = k0²`` the *parameter*, as in mpmath and Abramowitz–Stegun
16.1), with

* derivative rules in ``u``:  sn' = cn·dn,  cn' = −sn·dn,  dn' = −m·sn·cn;
* special values at u = 0 and the degenerations m = 0 (sin, cos, 1) and
  m = 1 (tanh, sech, sech);
* numerical evaluation through ``mpmath.ellipfun`` at any precision.

Exact work is *not* done on expression trees.  A solution written in
``S = sn(a t, m)``, ``C = cn(a t, m)``, ``D = dn(a t, m)`` (or ``ch = cosh``,
``sh = sinh``) becomes an element of a sparse fraction field; the time
derivative is the derivation ``Ṡ = a C D, Ċ = −a S D, Ḋ = −a m S C``; and a
rational expression is zero exactly when the numerator's normal form modulo the
algebraic relations

    C² = 1 − S²,   D² = 1 − m S²      (or ch² = 1 + sh²)

is the zero polynomial.  The relations form a *tower*: each has the shape
``v² = r`` with ``r`` free of ``v`` and the dependencies acyclic, so the leading
monomials ``v²`` are pairwise coprime, the relations are a Gröbner basis, and
the normal form (every tower variable to exponent ≤ 1) is unique.  Further
quadratic relations (``a² = x`` for a square-root scale) join the same tower.
The reduction records cofactors, so a zero comes with an ideal-membership
certificate.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

import mpmath as mp
import sympy as sp
from sympy.core.function import ArgumentIndexError
from sympy.polys.domains import QQ
from sympy.polys.fields import FracElement, FracField
from sympy.polys.rings import PolyElement, PolyRing

from symtop.algebra import certificates as cert
from symtop.algebra.rings import poly_str

# --------------------------------------------------------------------------- functions


class _Jacobi(sp.Function):
    """Common part of sn, cn, dn: two arguments (u, m), numerics by mpmath.ellipfun."""

    nargs = 2
    _kind = ""

    def _eval_evalf(self, prec):
        u, m = self.args
        if not (u.is_number and m.is_number):
            return None
        dps = mp.libmp.prec_to_dps(prec)
        with mp.workdps(dps + 5):
            uu = mp.mpmathify(sp.N(u, dps + 5))
            mm = mp.mpmathify(sp.N(m, dps + 5))
            val = mp.ellipfun(self._kind, uu, m=mm)
        return sp.Expr._from_mpmath(val, prec)

    def _eval_is_real(self):
        u, m = self.args
        if u.is_real and m.is_real and (m <= 1) is sp.true:
            return True
        return None


class sn(_Jacobi):
    """Jacobi sn(u | m)."""

    _kind = "sn"

    @classmethod
    def eval(cls, u, m):
        if u.is_zero:
            return sp.S.Zero
        if m.is_zero:
            return sp.sin(u)
        if m == 1:
            return sp.tanh(u)
        if u.could_extract_minus_sign():
            return -cls(-u, m)
        return None

    def fdiff(self, argindex=1):
        u, m = self.args
        if argindex == 1:
            return cn(u, m) * dn(u, m)
        raise ArgumentIndexError(self, argindex)  # d/dm is not needed and not provided


class cn(_Jacobi):
    """Jacobi cn(u | m)."""

    _kind = "cn"

    @classmethod
    def eval(cls, u, m):
        if u.is_zero:
            return sp.S.One
        if m.is_zero:
            return sp.cos(u)
        if m == 1:
            return 1 / sp.cosh(u)
        if u.could_extract_minus_sign():
            return cls(-u, m)
        return None

    def fdiff(self, argindex=1):
        u, m = self.args
        if argindex == 1:
            return -sn(u, m) * dn(u, m)
        raise ArgumentIndexError(self, argindex)


class dn(_Jacobi):
    """Jacobi dn(u | m)."""

    _kind = "dn"

    @classmethod
    def eval(cls, u, m):
        if u.is_zero:
            return sp.S.One
        if m.is_zero:
            return sp.S.One
        if m == 1:
            return 1 / sp.cosh(u)
        if u.could_extract_minus_sign():
            return cls(-u, m)
        return None

    def fdiff(self, argindex=1):
        u, m = self.args
        if argindex == 1:
            return -m * sn(u, m) * cn(u, m)
        raise ArgumentIndexError(self, argindex)


def jacobi_mp(kind: str, u, m, dps: int = 40):
    """mpmath value of sn/cn/dn(u | m) at ``dps`` digits (u, m: mpf or exact strings)."""
    with mp.workdps(dps):
        return mp.ellipfun(
            kind,
            mp.mpf(u) if not isinstance(u, mp.mpf) else u,
            m=mp.mpf(m) if not isinstance(m, mp.mpf) else m,
        )


# --------------------------------------------------------------------------- exact reduction


@dataclass(frozen=True)
class Tower:
    """Quadratic relations ``v² = r`` over a sparse polynomial ring (acyclic, see module doc).

    ``rules``: generator name → right-hand side (an element of ``ring``).
    """

    ring: PolyRing
    rules: tuple[tuple[str, PolyElement], ...]

    @classmethod
    def of(cls, ring: PolyRing, rules: Mapping[str, object]) -> Tower:
        rs = tuple(
            (str(k), ring(v) if not isinstance(v, PolyElement) else v) for k, v in rules.items()
        )
        names = [str(s) for s in ring.symbols]
        for k, r in rs:
            i = names.index(k)
            if r.degree(i) > 0:
                raise ValueError(f"rule {k}^2 = r: r must not contain {k}")
        return cls(ring, rs)

    def index(self, name: str) -> int:
        return [str(s) for s in self.ring.symbols].index(name)

    def relations(self) -> list[PolyElement]:
        """The generators ``v² − r`` of the ideal."""
        g = self.ring.gens
        return [g[self.index(k)] ** 2 - r for k, r in self.rules]

    def reduce(self, p: PolyElement) -> tuple[PolyElement, list[PolyElement]]:
        """Normal form of ``p`` and cofactors: ``p = nf + Σ cof_i (v_i² − r_i)``."""
        R = self.ring
        idx = [(self.index(k), r) for k, r in self.rules]
        cof = [R.zero for _ in idx]
        rels = self.relations()
        for _ in range(10_000):
            changed = False
            for j, (i, _r) in enumerate(idx):
                q = R.zero
                for mon, coeff in p.terms():
                    if mon[i] >= 2:
                        e = list(mon)
                        e[i] -= 2
                        q += R({tuple(e): coeff})
                if q:
                    p = p - q * rels[j]
                    cof[j] += q
                    changed = True
            if not changed:
                return p, cof
        raise RuntimeError("tower reduction did not terminate (cyclic rules?)")

    def is_zero(self, f) -> bool:
        num = f.numer if isinstance(f, FracElement) else f
        return self.reduce(self.ring(num.as_expr()) if num.ring != self.ring else num)[0] == 0

    def certificate(self, f, summary: str) -> tuple[bool, cert.Certificate]:
        """Decide ``f == 0`` modulo the tower (for a fraction: its numerator) with a certificate."""
        num = f.numer if isinstance(f, FracElement) else f
        if num.ring != self.ring:
            num = self.ring.from_expr(num.as_expr())
        nf, cof = self.reduce(num)
        if nf == 0:
            return True, cert.membership(num, self.relations(), cof, summary)
        c = cert.nonzero(nf, summary + " Normal form modulo the relations:")
        rels = tuple(poly_str(r) for r in self.relations())
        return False, replace(c, generators=rels, cofactors=tuple(poly_str(q) for q in cof))


@dataclass(frozen=True)
class Derivation:
    """A derivation d/dt of a fraction field given by the images of its generators."""

    field: FracField
    images: tuple[tuple[int, FracElement], ...]

    @classmethod
    def of(cls, K: FracField, images: Mapping[str, object]) -> Derivation:
        names = [str(s) for s in K.symbols]
        return cls(
            K,
            tuple(
                (names.index(k), K(v) if not isinstance(v, FracElement) else v)
                for k, v in images.items()
            ),
        )

    def __call__(self, f: FracElement) -> FracElement:
        gens = self.field.gens
        out = self.field.zero
        for i, w in self.images:
            d = f.diff(gens[i])
            if d:
                out += d * w
        return out


def elliptic_field(
    params: Sequence[str] = (), extra: Sequence[str] = ()
) -> tuple[FracField, PolyRing]:
    """Q(params, extra, S, C, D) and its polynomial ring (same generator order)."""
    names = tuple(params) + tuple(extra) + ("S", "C", "D")
    return FracField(names, QQ), PolyRing(names, QQ, "lex")


def jacobi_derivation(K: FracField, scale, m) -> Derivation:
    """d/dt with S = sn(a t|m), C = cn(a t|m), D = dn(a t|m), ``a = scale``."""
    S, C, D = (K.gens[[str(s) for s in K.symbols].index(n)] for n in ("S", "C", "D"))
    a = K(scale)
    mm = K(m)
    return Derivation.of(K, {"S": a * C * D, "C": -a * S * D, "D": -a * mm * S * C})


def jacobi_tower(R: PolyRing, m, extra: Mapping[str, object] | None = None) -> Tower:
    """C² = 1 − S², D² = 1 − m S² (m: a ring element, e.g. a generator or a number)."""
    S = R.gens[[str(s) for s in R.symbols].index("S")]
    rules = {"C": 1 - S**2, "D": 1 - R(m) * S**2}
    rules.update(extra or {})
    return Tower.of(R, rules)


def hyperbolic_field(
    params: Sequence[str] = (), extra: Sequence[str] = ()
) -> tuple[FracField, PolyRing]:
    """Q(params, extra, sh, ch) and its polynomial ring."""
    names = tuple(params) + tuple(extra) + ("sh", "ch")
    return FracField(names, QQ), PolyRing(names, QQ, "lex")


def hyperbolic_derivation(K: FracField, scale) -> Derivation:
    """d/dt with sh = sinh(a t), ch = cosh(a t)."""
    names = [str(s) for s in K.symbols]
    sh, ch = K.gens[names.index("sh")], K.gens[names.index("ch")]
    a = K(scale)
    return Derivation.of(K, {"sh": a * ch, "ch": a * sh})


def hyperbolic_tower(R: PolyRing, extra: Mapping[str, object] | None = None) -> Tower:
    """ch² = 1 + sh²."""
    sh = R.gens[[str(s) for s in R.symbols].index("sh")]
    rules = {"ch": 1 + sh**2}
    rules.update(extra or {})
    return Tower.of(R, rules)


def evaluate(expr, mapping: Mapping, K):
    """Evaluate a rational SymPy expression in a ring/field ``K`` (sympy PolyRing/FracField).

    ``mapping``: SymPy atoms (symbols, or function applications such as ``cn(a*t, m)``)
    → elements of ``K``.  Only +, ·, integer powers and rational numbers are
    allowed; anything else raises ``ValueError`` (the expression is never
    simplified or re-parsed).
    """
    e = sp.sympify(expr)
    if e in mapping:
        return (
            K(mapping[e])
            if not hasattr(mapping[e], "ring") and not hasattr(mapping[e], "field")
            else mapping[e]
        )
    if e.is_Rational:
        return K(QQ(int(e.p), int(e.q)))
    if e.is_Add:
        out = K(0)
        for a in e.args:
            out = out + evaluate(a, mapping, K)
        return out
    if e.is_Mul:
        out = K(1)
        for a in e.args:
            out = out * evaluate(a, mapping, K)
        return out
    if e.is_Pow and e.exp.is_Integer:
        b = evaluate(e.base, mapping, K)
        n = int(e.exp)
        return b**n if n >= 0 else (K(1) / b) ** (-n)
    if e.is_Pow and e.exp.is_Rational and e.exp.q == 2 and sp.sqrt(e.base) in mapping:
        r = evaluate(sp.sqrt(e.base), mapping, K)  # a mapped square root: base**(p/2) = r**p
        n = int(e.exp.p)
        return r**n if n >= 0 else (K(1) / r) ** (-n)
    raise ValueError(f"cannot evaluate {e!r}: not a rational expression in the given atoms")


def decide_stacked(
    parts: Sequence[tuple[str, object]],
    tower_or_reduce,
    summary: str,
    tag: str = "e",
    statement: tuple | None = None,
) -> tuple[bool, cert.Certificate]:
    """Decide several numerators at once, with one certificate (:func:`cert.stacked`).

    ``parts``: (name, polynomial) pairs in one ring; ``tower_or_reduce``: a
    :class:`Tower` or a pair ``(relations, reduce)`` with ``reduce(p) -> (nf, cofactors)``.
    With fresh tag variables e1, e2, … the target Σ e_i·p_i lies in the ideal
    iff every p_i does, so a single membership certificate covers all parts; if one
    fails, a ``nonzero`` certificate of the stacked normal forms Σ e_i·nf_i.  ``statement``:
    (inputs, one construction per part, structure) to bind the certificate to.
    """
    if isinstance(tower_or_reduce, Tower):
        rels, red = tower_or_reduce.relations(), tower_or_reduce.reduce
    else:
        rels, red = tower_or_reduce
    tags = [f"{tag}{i + 1}" for i in range(len(parts))]
    reduced = [(name, p, *red(p)) for name, p in parts]
    legend = tuple(
        (t, name + (": holds" if nf == 0 else ": FAILS"))
        for t, (name, _p, nf, _c) in zip(tags, reduced)
    )
    if all(nf == 0 for _n, _p, nf, _c in reduced):
        c = cert.stacked(
            [(p, c, 1) for _n, p, _nf, c in reduced],
            list(rels),
            summary,
            tag=tag,
            statement=statement,
        )
        return True, replace(c, extra=legend)
    R0 = parts[0][1].ring
    R = PolyRing(tuple(str(s) for s in R0.symbols) + tuple(tags), QQ, R0.order)
    nfs, cof = R.zero, [R.zero for _ in rels]
    for e, (_n, _p, nf, c) in zip(R.gens[len(R0.symbols) :], reduced):
        nfs += e * nf.set_ring(R)
        cof = [a + e * b.set_ring(R) for a, b in zip(cof, c)]
    c = cert.nonzero(
        nfs, summary + " Normal forms of the parts, stacked with free tags " + ", ".join(tags) + ":"
    )
    gens = tuple(poly_str(r) for r in rels)
    c = replace(c, extra=legend, generators=gens, cofactors=tuple(map(poly_str, cof)))
    if statement is not None:  # residue = Σ e_i·construction_i − Σ cofactor·relation
        inputs, cons, structure, *more = statement
        text = " + ".join(f"{t}*({k})" for t, k in zip(tags, cons))
        names = tuple(str(s) for s in R.symbols)
        extra = tuple(v for v in (more[0] if more else ()) if v not in names)
        c = cert.bound(c, inputs, text, structure, variables=names + extra)
    return False, c


__all__ = [
    "Derivation",
    "Tower",
    "cn",
    "decide_stacked",
    "dn",
    "elliptic_field",
    "evaluate",
    "hyperbolic_derivation",
    "hyperbolic_field",
    "hyperbolic_tower",
    "jacobi_derivation",
    "jacobi_mp",
    "jacobi_tower",
    "sn",
]
