"""Certificates: what exactly was shown, in a form anyone can re-check.

* ``identity``: ``target`` is a polynomial (or a polynomial identity
  ``lhs - rhs``) that expands to the zero polynomial over Q.
* ``ideal``: ``target**power == sum(cofactor_i * generator_i)`` as polynomials
  (``power == 1``: ideal membership; ``power > 1``: radical membership).
* ``sign``: each rational function in ``target`` (a Tuple) is ≥ 0 (``power == 0``) or
  > 0 (``power == 1``) wherever the ``variables`` are ≥ 0, because its numerator and
  denominator, expanded, have coefficients of one sign (and, for > 0, a nonzero constant
  term).  Range statements ("h ≤ c² + 1/(2c²) on the branch") are certified this way
  after the substitution that makes the variables nonnegative (stated in ``summary``).
* ``nonzero``: the decisive polynomial does *not* vanish: ``residue`` is its
  (nonzero) normal form, optionally with an exact rational ``point`` where it
  is nonzero.  This certifies that a statement *fails*.

* ``none``: nothing was shown (an undecided claim); it never re-checks.

A certificate may rest on further certificates, its ``parts``
(:meth:`Certificate.with_parts`, the one way to combine certificates); ``recheck``
re-checks every part.  Several statements of one kind can also be *stacked* into a
single certificate: identities as a ``Tuple`` target (:func:`vanishing`), memberships
over the same generators with free tag variables (:func:`stacked`).

Every polynomial is stored as a string in SymPy's syntax, so ``recheck``
re-parses it with symtop's restricted parser and redoes the arithmetic in a
fresh ring, independent of the code that produced it.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field, replace

import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.rings import PolyRing

from symtop.algebra import recompute
from symtop.algebra.rings import expr_str, poly_str, ring_of

_SHOW = 400  # characters of a long polynomial shown in human output

PROVING = ("identity", "ideal", "sign")
"""The kinds that prove a statement holds (the one place this list is written)."""
REFUTING = ("nonzero",)
"""The kind that proves a statement fails."""
RECHECKABLE = PROVING + REFUTING
"""The kinds whose computation ``recheck`` redoes."""
KINDS = RECHECKABLE + ("none",)
"""Every kind of certificate."""


@dataclass(frozen=True)
class Certificate:
    """What was shown, stored as strings that :meth:`recheck` recomputes (kinds: module doc).

    Examples
    --------
    >>> from dataclasses import replace
    >>> from symtop.algebra.rings import ring_of
    >>> M1, g1, c = ring_of(["M1", "g1", "c"]).gens
    >>> cert = membership(M1**2 * g1 - c * M1, [M1 * g1 - c], [M1], "vanishes on M1 g1 = c")
    >>> cert.kind, cert.target, cert.generators, cert.cofactors
    ('ideal', 'M1**2*g1 - M1*c', ('M1*g1 - c',), ('M1',))
    >>> cert.recheck()
    True
    >>> replace(cert, cofactors=("M1 + 1",)).recheck()  # a wrong cofactor does not re-check
    False
    """

    kind: str  # one of KINDS: "identity" | "ideal" | "sign" | "nonzero" | "none"
    summary: str  # one sentence: what was shown, where (ring, level)
    variables: tuple[str, ...] = ()
    target: str = "0"
    generators: tuple[str, ...] = ()
    cofactors: tuple[str, ...] = ()
    power: int = 1
    residue: str = "0"
    point: tuple[tuple[str, str], ...] = ()
    extra: tuple[tuple[str, str], ...] = field(default_factory=tuple)
    parts: tuple[Certificate, ...] = ()  # further certificates the claim rests on, all re-checked
    # the statement: named formula strings (read in order, each may use the earlier ones), the
    # construction that builds the target from them, and the Lie–Poisson structure its
    # ``bracket`` means (see :mod:`symtop.recheck` for the language)
    inputs: tuple[tuple[str, str], ...] = ()
    construction: str = ""
    structure: str = ""

    def to_dict(self) -> dict:
        d = {k: v for k, v in asdict(self).items() if k != "parts"}
        d["point"] = dict(self.point)
        d["extra"] = dict(self.extra)
        d["parts"] = [p.to_dict() for p in self.parts]
        d["inputs"] = [list(p) for p in self.inputs]
        return d

    @classmethod
    def from_dict(cls, d: dict) -> Certificate:
        d = dict(d)
        d["point"] = tuple(dict(d.get("point", {})).items())
        d["extra"] = tuple(dict(d.get("extra", {})).items())
        for k in ("variables", "generators", "cofactors"):
            d[k] = tuple(d.get(k, ()))
        d["parts"] = tuple(cls.from_dict(p) for p in d.get("parts", ()))
        d["inputs"] = tuple(tuple(p) for p in d.get("inputs", ()))
        return cls(**d)

    def with_parts(self, *parts: Certificate, note: str = "") -> Certificate:
        """This certificate together with further ones it rests on, which must all re-check.

        The one way to make a certificate of several: ``note`` is appended to the summary,
        and the summary names each part's kind and summary."""
        text = self.summary + note
        for i, sc in enumerate(parts, start=len(self.parts) + 1):
            text += f" [part {i}, {sc.kind}: {sc.summary}]"
        return replace(self, summary=text, parts=self.parts + tuple(parts))

    def proves(self) -> bool:
        """Of a proving kind, every part too, and the whole re-checks."""
        return (
            self.kind in PROVING and all(p.kind in PROVING for p in self.parts) and self.recheck()
        )

    def all_kinds(self) -> set[str]:
        out = {self.kind}
        for p in self.parts:
            out |= p.all_kinds()
        return out

    def short(self) -> str:
        text = self.summary
        if self.kind == "nonzero" and self.residue != "0":
            r = self.residue
            text += f" Residue: {r[:_SHOW]}{'…' if len(r) > _SHOW else ''}"
        return text

    def recheck(self) -> bool:
        """Redo the certified computation from the stored strings (and every part's).

        The strings are read by the kernel :mod:`symtop.algebra.recompute` (no code of the
        module that issued the certificate is used): the target is recomputed from the stated
        inputs by the construction when there is one, then the relation of the kind is checked
        (for ``nonzero``: that the residue really is nonzero, and nonzero at ``point`` if given).
        A literal-zero target is not refused here (``failures`` and ``symtop.recheck`` do)."""
        return not recompute.check(self.to_dict(), refuse_literal_zero=False)

    def failures(self, require_construction: bool = False) -> list[str]:
        """What does not re-check (literal-zero targets included); [] when all is well."""
        return recompute.check(self.to_dict(), require_construction)


def _coeff_sign(poly) -> int:
    """+1 if every coefficient is ≥ 0, −1 if every one is ≤ 0, 0 if mixed (or zero)."""
    cs = [c for _m, c in poly.terms()]
    if not cs:
        return 0
    if all(c >= 0 for c in cs):
        return 1
    if all(c <= 0 for c in cs):
        return -1
    return 0


def _one_signed(f, strict: bool) -> bool:
    """f = num/den ≥ 0 (> 0 if strict) on the nonnegative orthant, read off the coefficients."""
    num, den = f.numer, f.denom
    if num == 0:
        return not strict
    sn, sd = _coeff_sign(num), _coeff_sign(den)
    if sn == 0 or sd == 0 or sn != sd:
        return False
    zero = (0,) * len(num.ring.gens)
    if dict(den.terms()).get(zero, 0) == 0:
        return False  # the denominator must not vanish at the origin either
    return not (strict and dict(num.terms()).get(zero, 0) == 0)


def nonnegative(parts, variables, summary: str, strict: bool = False) -> Certificate:
    """Certificate that each of ``parts`` (SymPy rational functions of ``variables``) is ≥ 0
    (> 0 if ``strict``) for all nonnegative values of the variables, by the signs of the
    coefficients of its numerator and denominator.  Checked before it is issued; a part
    that is not one-signed this way gives a ``none`` certificate (nothing shown)."""
    names = tuple(str(v) for v in variables) or ("_t",)
    text = "Tuple(" + ", ".join(expr_str(sp.sympify(e)) for e in parts) + ")"
    c = Certificate(
        "sign",
        summary + f" Each part is {'>' if strict else '≥'} 0 for "
        f"{', '.join(names)} ≥ 0: numerator and denominator have coefficients of one sign.",
        names,
        target=text,
        power=1 if strict else 0,
    )
    if not c.recheck():
        return Certificate(
            "none", summary + " (a part is not one-signed by its coefficients)", names, target=text
        )
    return c


def identity(p, summary: str) -> Certificate:
    """Certificate that ``p`` (a ring element) is the zero polynomial, or that it is not."""
    names = tuple(str(s) for s in p.ring.symbols)
    if p == 0:
        return Certificate("identity", summary, names, target="0")
    return Certificate("nonzero", summary, names, residue=poly_str(p))


def identity_of(expr_text_target: str, p, summary: str) -> Certificate:
    """Like :func:`identity` but records the unexpanded expression that expands to ``p``."""
    names = tuple(str(s) for s in p.ring.symbols)
    if p == 0:
        return Certificate("identity", summary, names, target=expr_text_target)
    return Certificate("nonzero", summary, names, residue=poly_str(p))


def membership(target, generators, cofactors, summary: str, power: int = 1) -> Certificate:
    """Certificate ``target**power == Σ cofactor_i·generator_i`` (checked here before it is issued)."""
    R = target.ring
    lhs = target**power
    rhs = R.zero
    for c, g in zip(cofactors, generators):
        rhs += c * g
    if lhs != rhs:
        raise ArithmeticError(
            "cofactors do not certify membership; refusing to issue a certificate"
        )
    return Certificate(
        "ideal",
        summary,
        tuple(str(s) for s in R.symbols),
        target=poly_str(target),
        generators=tuple(poly_str(g) for g in generators),
        cofactors=tuple(poly_str(c) for c in cofactors),
        power=power,
    )


def nonzero(residue, summary: str, point: dict | None = None) -> Certificate:
    R = residue.ring
    pt = tuple((str(k), expr_str(v)) for k, v in (point or {}).items())
    return Certificate(
        "nonzero", summary, tuple(str(s) for s in R.symbols), residue=poly_str(residue), point=pt
    )


def undecided(summary: str) -> Certificate:
    return Certificate("none", summary)


def literal_zero(text: str) -> bool:
    """The text is a bare ``0`` or a Tuple of zeros: it states nothing."""
    t = text.replace(" ", "")
    return "0" in t and set(t) <= set("0,()Tuple")


def bound(
    c: Certificate, inputs=(), construction: str = "", structure: str = "", variables=None
) -> Certificate:
    """``c`` with its statement: the ``inputs`` (``(name, formula)`` pairs; SymPy objects or
    ring elements are printed), the ``construction`` that builds the target (the residue, for
    ``nonzero``) from them, and the ``structure`` of ``bracket`` (``variables``: all the names
    the statement uses, when the certificate's own are fewer).  An ``identity`` whose stored
    target is a literal zero gets the construction itself as its target (unreduced)."""
    ins = tuple((str(k), v if isinstance(v, str) else poly_str(v)) for k, v in inputs)
    c = replace(c, inputs=c.inputs + ins, construction=construction, structure=structure)
    if variables is not None:
        c = replace(c, variables=tuple(str(v) for v in variables))
    if c.kind in ("identity", "ideal") and literal_zero(c.target) and construction:
        # zero before any relation is used: an identity, its target the unreduced construction
        note = "" if c.kind == "identity" else " (Zero before any relation is used: an identity.)"
        c = replace(
            c,
            kind="identity",
            target=construction,
            generators=(),
            cofactors=(),
            power=1,
            summary=c.summary + note,
        )
    return c


def proves(*certs: Certificate) -> bool:
    """Every certificate is a real proof (a proving kind, parts included) and re-checks."""
    return all(c.proves() for c in certs)


def stacked(
    memberships: Sequence,
    generators: Sequence,
    summary: str,
    tag: str = "e",
    statement: tuple | None = None,
) -> Certificate:
    """One ``ideal`` certificate for several memberships over the same ``generators``.

    ``memberships``: ``(target, cofactors, power)`` triples in one ring, or objects with
    those attributes (:class:`symtop.algebra.ideals.Membership`).  With fresh tag
    variables e1, e2, … the single identity ``Σ_i e_i·t_i**p_i == Σ_j (Σ_i e_i·q_ij)·g_j``
    holds iff every ``t_i**p_i == Σ_j q_ij·g_j`` does (compare the coefficients of e_i), so
    :meth:`Certificate.recheck` re-verifies all of them at once.

    ``statement``: ``(inputs, constructions, structure)`` with one construction per membership
    (how its target is built from the inputs); the stacked certificate is then bound to it, its
    construction ``Σ_i e_i·(construction_i)**p_i``.
    """
    memberships = [
        m if isinstance(m, tuple) else (m.target, m.cofactors, m.power) for m in memberships
    ]
    R = (memberships[0][0] if memberships else generators[0]).ring
    names = [str(s) for s in R.symbols]
    tags = [f"{tag}{i + 1}" for i in range(len(memberships))]
    while set(tags) & set(names):
        tags = [t + "_" for t in tags]
    S = PolyRing(tuple(names) + tuple(tags), QQ, R.order)
    E = S.gens[len(names) :]
    gens = [g.set_ring(S) for g in generators]
    target = S.zero
    cof = [S.zero] * len(gens)
    for e, (t, cs, pw) in zip(E, memberships):
        if len(cs) != len(gens):
            raise ValueError("stacked: the memberships must share their generators")
        target += e * (t.set_ring(S) ** pw)
        for j, q in enumerate(cs):
            cof[j] += e * q.set_ring(S)
    powers = ", ".join(f"{t}: {m[2]}" for t, m in zip(tags, memberships))
    c = membership(
        target, gens, cof, summary + f" (Stacked with tags {', '.join(tags)}; powers {powers}.)"
    )
    if statement is None:
        return c
    inputs, constructions, structure, *more = statement  # more: extra variables the inputs use
    if len(constructions) != len(memberships):
        raise ValueError("stacked: one construction per membership")
    text = " + ".join(f"{t}*({k})**{m[2]}" for t, k, m in zip(tags, constructions, memberships))
    extra = tuple(v for v in (more[0] if more else ()) if v not in names)
    return bound(c, inputs, text, structure, variables=tuple(names) + extra + tuple(tags))


# --- builders over SymPy expressions (rational functions, points, signs) ------------------------


def _plain(e) -> sp.Expr:
    """The same expression with assumption-free symbols (certificates store names only)."""
    e = sp.sympify(e)
    rep = {x_: sp.Symbol(x_.name) for x_ in e.free_symbols if x_ != sp.Symbol(x_.name)}
    return e.xreplace(rep) if rep else e


def minus(x_, y_) -> sp.Expr:
    """x − y kept unevaluated (so a certificate stores both sides and re-checking cancels them)."""
    return sp.Add(x_, sp.Mul(-1, y_, evaluate=False), evaluate=False)


def _names(parts, names=None) -> tuple[str, ...]:
    if names:
        return tuple(str(n) for n in names)
    out = sorted({x_.name for p in parts for x_ in sp.sympify(p).free_symbols})
    return tuple(out) or ("_t",)


def _tuple_text(parts) -> str:
    return "Tuple(" + ", ".join(expr_str(p) for p in parts) + ")"


def _statement_inputs(inputs) -> tuple[tuple[str, str], ...]:
    """``(name, formula)`` pairs as strings (SymPy objects printed with their plain names)."""
    out = []
    for k, v in inputs:
        if isinstance(v, str):
            out.append((str(k), v))
        elif hasattr(v, "ring"):
            out.append((str(k), poly_str(v)))
        else:
            out.append((str(k), expr_str(_plain(v))))
    return tuple(out)


def _statement_names(names, inputs, construction: str = "") -> tuple[str, ...]:
    """``names`` and every other free name of the inputs' formulas (and of the construction)
    that is not an input."""
    own = {k for k, _ in inputs}
    more = set()
    for v in [v for _k, v in inputs] + [construction]:
        more |= set(re.findall(r"\b[A-Za-z_][A-Za-z_0-9]*\b", v))
    funcs = {"Rational", "Tuple", "Symbol", "Eq", "numer", "denom", "subs", "diff", "rem", "coeff"}
    funcs |= {"bracket", "jacobi", "dt"}
    extra = sorted(more - own - funcs - set(names) - {"_t"})
    return tuple(n for n in names if n != "_t" or not extra) + tuple(extra)


def _bind_checked(c: Certificate, inputs, construction: str, structure: str = "") -> Certificate:
    """``c`` bound to its statement; the construction must give exactly the stored target."""
    ins = _statement_inputs(inputs)
    names = _statement_names(c.variables, ins, construction)
    c = bound(c, ins, construction, structure, variables=names)
    rd = recompute.Reader(c.variables, c.inputs, c.structure)
    if not rd.equal(rd.read(construction), rd.read(c.target)):
        raise ValueError(f"the construction does not give the stored target: {construction[:200]}")
    return c


def vanishing(parts, summary: str, names=None, statement=None) -> Certificate:
    """``identity`` certificate that every rational function in ``parts`` is 0 (stored as a
    Tuple and re-checked before it is issued); if one is not, a ``nonzero`` certificate of it.

    ``statement``: ``(inputs, constructions[, structure])``, the ``(name, formula)`` pairs the
    parts are built from (the printed formulas, proven polynomials, quotients), one construction
    per part in the language of :mod:`symtop.algebra.recompute` and the Lie–Poisson structure
    its ``bracket`` means; the certificate is bound to it
    (construction ``Tuple(…)``; the re-checker rebuilds every part from the inputs).  A
    construction that does not give its part is refused (``ValueError``)."""
    parts = [_plain(p) for p in parts]
    nm = _names(parts, names)
    ins, cons, *more = statement if statement is not None else ((), ())
    structure = more[0] if more else ""
    if statement is not None and len(cons) != len(parts):
        raise ValueError("vanishing: one construction per part")
    cer = Certificate("identity", summary, nm, target=_tuple_text(parts))
    if statement is not None:
        cer = _bind_checked(cer, ins, "Tuple(" + ", ".join(cons) + ")", structure)
    if cer.recheck():
        return cer
    for i, p in enumerate(parts):
        r = sp.cancel(sp.together(p))
        if r != 0:
            out = Certificate(
                "nonzero",
                summary + f" FAILS: part {i + 1} of {len(parts)} is not zero (residue shown).",
                nm,
                residue=expr_str(r),
            )
            if statement is not None:
                tied = bound(out, cer.inputs, cons[i], structure, variables=cer.variables)
                out = tied if tied.recheck() else out
            return out
    return Certificate(
        "none", summary + " (could not be re-checked)", nm, target=_tuple_text(parts)
    )


def signed(parts, variables, summary: str, strict: bool = False, statement=None) -> Certificate:
    """``sign`` certificate that each of ``parts`` is ≥ 0 (> 0) for ``variables`` ≥ 0.  A part
    whose denominator vanishes at the origin is replaced by numerator·denominator (the same sign
    wherever the denominator is nonzero; said in the summary).  ``none`` if not one-signed.

    ``statement``: ``(inputs, constructions)`` as for :func:`vanishing`, one construction per
    part; a swapped part's construction becomes ``numer(k)*denom(k)`` and its stored text the
    re-checker's own value of that, so the target is what the construction gives."""
    vs = [sp.Symbol(str(x_)) for x_ in variables]
    zero = {x_: 0 for x_ in vs}
    out, swapped, which = [], False, []
    for p in parts:
        n_, d_ = sp.fraction(sp.cancel(sp.together(_plain(p))))
        if sp.expand(d_).subs(zero) == 0:
            out.append(sp.expand(n_ * d_))
            swapped = True
            which.append(True)
        else:
            out.append(n_ / d_)
            which.append(False)
    if swapped:
        summary += (
            " (A part whose denominator vanishes at the origin is stored as numerator·denominator:"
            " the same sign wherever the denominator is nonzero.)"
        )
    c = nonnegative(out, vs, summary, strict=strict)
    if statement is None or c.kind != "sign":
        return c
    ins, cons = statement
    if len(cons) != len(parts):
        raise ValueError("signed: one construction per part")
    cons = [f"numer({k})*denom({k})" if w else k for k, w in zip(cons, which)]
    if swapped:  # the stored swapped parts: the re-checker's numer·denom (a positive multiple)
        sins = _statement_inputs(ins)
        rd = recompute.Reader(_statement_names(c.variables, sins), sins)
        texts = [str(rd.read(k)) if w else expr_str(e) for k, w, e in zip(cons, which, out)]
        c = replace(c, target="Tuple(" + ", ".join(texts) + ")")
        if not c.recheck():
            raise ValueError("signed: the re-checker's numer·denom is not one-signed")
    return _bind_checked(c, ins, "Tuple(" + ", ".join(cons) + ")")


def _written_in(exprs, point: dict) -> list[str]:
    """Each expression's text with the point's coordinates written in, parenthesised."""
    vals = {str(k_): f"({expr_str(sp.sympify(v_))})" for k_, v_ in point.items()}
    pat = re.compile(r"\b(" + "|".join(map(re.escape, vals)) + r")\b")
    return [pat.sub(lambda m: vals[m.group(1)], expr_str(e)) for e in exprs]


def _at_point(exprs, point: dict) -> tuple[tuple[str, ...], list, str, list[str]]:
    """(variables, inputs p1…pn, construction Tuple(subs(p_i, x, v, …)), written-in texts)."""
    exprs = [_plain(e) for e in exprs]
    names = sorted({str(k) for k in point} | set(_names(exprs)) - {"_t"}) or ["_t"]
    ins = [(f"p{i + 1}", expr_str(e)) for i, e in enumerate(exprs)]
    at = ", ".join(f"{k}, {expr_str(sp.sympify(v))}" for k, v in point.items())
    construction = "Tuple(" + ", ".join(f"subs({n}, {at})" if at else n for n, _ in ins) + ")"
    return tuple(names), ins, construction, _written_in(exprs, point)


def vanishing_at(polys, point: dict, summary: str, names) -> Certificate:
    """``identity`` certificate that every polynomial in ``polys`` vanishes at the exact rational
    ``point``: the statement is the polynomials and the point, the target each polynomial with the
    coordinates written in (so re-checking redoes the evaluation); else a ``nonzero`` certificate
    of the first one that does not, with the point."""
    polys = [_plain(q) for q in polys]
    variables, ins, construction, texts = _at_point(polys, point)
    target = "Tuple(" + ", ".join(texts) + ")"
    cer = bound(Certificate("identity", summary, variables, target=target), ins, construction)
    if cer.recheck():
        return cer
    R = ring_of(tuple(sorted(set(map(str, names)) | set(_names(polys)) - {"_t"})))
    pt = {sp.Symbol(str(k_)): v_ for k_, v_ in point.items()}
    for q in polys:
        if sp.expand(q.subs(pt)) != 0:
            return nonzero(
                R.from_expr(sp.expand(q)), summary + f" FAILS: {q} ≠ 0 at the point.", pt
            )
    return Certificate("none", summary + " (could not be re-checked)")


def positive_at(exprs, point: dict, summary: str) -> Certificate:
    """``sign`` certificate that each expression is > 0 at the exact rational ``point`` (stored
    with the coordinates written in, so re-checking redoes the arithmetic, and bound to the
    expressions and the point); ``none`` if not."""
    variables, ins, construction, texts = _at_point(exprs, point)
    cer = Certificate(
        "sign",
        summary + " Each part is > 0 (exact rational arithmetic).",
        variables,
        target="Tuple(" + ", ".join(texts) + ")",
        power=1,
    )
    cer = bound(cer, ins, construction)
    return cer if cer.recheck() else Certificate("none", summary + " (not > 0)", target=cer.target)


def positive_open(parts, variables, summary: str) -> tuple[Certificate, Certificate]:
    """Each part > 0 for all ``variables`` > 0: part = m·r with m a monomial in the variables
    (positive on the open orthant) and r > 0 on the closed orthant (strict ``sign`` certificate of
    the r); the splitting is an ``identity`` certificate.  Returns (identity, sign)."""
    vs = [sp.Symbol(str(x_)) for x_ in variables]
    rests, ids, mons, ins, cons = [], [], [], [], []
    for i, p in enumerate(parts, start=1):
        pp = _plain(p)
        n_, d_ = sp.fraction(sp.cancel(sp.together(pp)))
        P = sp.Poly(sp.expand(n_), *vs)
        mins = [min(m_[i_] for m_ in P.monoms()) for i_ in range(len(vs))]
        mon = sp.Mul(*[x_**e_ for x_, e_ in zip(vs, mins)])
        rests.append(sp.cancel(sp.expand(n_) / mon) / d_)
        mons.append(mon)
        ids.append(minus(pp, sp.Mul(mon, rests[-1], evaluate=False)))  # stored unreduced
        ins += [(f"part{i}", pp), (f"mon{i}", mon), (f"rest{i}", rests[-1])]
        cons.append(f"part{i} - mon{i}*rest{i}")
    idc = vanishing(
        ids,
        summary + f" Split: part = monomial·r with monomials {[str(m_) for m_ in mons]}.",
        names=[str(x_) for x_ in vs],
        statement=(ins, cons),
    )
    sg = signed(
        rests,
        vs,
        summary + " The r are > 0 on the closed orthant.",
        strict=True,
        statement=(ins, [f"part{i}/mon{i}" for i in range(1, len(rests) + 1)]),
    )
    return idc, sg


def equal_products(r1, r2, names, summary: str) -> Certificate:
    """``identity`` certificate that the products of two lists of normalised factors are equal,
    stored as the unexpanded text ∏r1 − ∏r2 (re-checking expands it); ``nonzero`` with the
    expanded difference otherwise."""
    R = ring_of(tuple(names))
    f1 = [R.from_expr(q.as_expr()) for q in r1] or [R.one]
    f2 = [R.from_expr(q.as_expr()) for q in r2] or [R.one]
    p1, p2 = R.one, R.one
    for q in f1:
        p1 *= q
    for q in f2:
        p2 *= q
    text = (
        "("
        + ")*(".join(poly_str(q) for q in f1)
        + ") - ("
        + ")*(".join(poly_str(q) for q in f2)
        + ")"
    )
    return identity_of(text, p1 - p2, summary)


__all__ = [
    "KINDS",
    "PROVING",
    "RECHECKABLE",
    "REFUTING",
    "Certificate",
    "bound",
    "equal_products",
    "identity",
    "identity_of",
    "literal_zero",
    "membership",
    "minus",
    "nonnegative",
    "nonzero",
    "positive_at",
    "positive_open",
    "proves",
    "signed",
    "stacked",
    "undecided",
    "vanishing",
    "vanishing_at",
]
