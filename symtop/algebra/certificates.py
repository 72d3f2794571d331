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

Every polynomial is stored as a string in SymPy's syntax, so ``recheck``
re-parses it with symtop's restricted parser and redoes the arithmetic in a
fresh ring, independent of the code that produced it.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import sympy as sp

from symtop.algebra.parse import parse_formula, parse_in_ring
from symtop.algebra.rings import expr_str, field_of, poly_str, ring_of

_SHOW = 400  # characters of a long polynomial shown in human output


@dataclass(frozen=True)
class Certificate:
    kind: str  # "identity" | "ideal" | "nonzero" | "none"
    summary: str  # one sentence: what was shown, where (ring, level)
    variables: tuple[str, ...] = ()
    target: str = "0"
    generators: tuple[str, ...] = ()
    cofactors: tuple[str, ...] = ()
    power: int = 1
    residue: str = "0"
    point: tuple[tuple[str, str], ...] = ()
    extra: tuple[tuple[str, str], ...] = field(default_factory=tuple)
    parts: tuple["Certificate", ...] = ()  # further certificates the claim rests on, all re-checked

    def to_dict(self) -> dict:
        d = {k: v for k, v in asdict(self).items() if k != "parts"}
        d["point"] = dict(self.point)
        d["extra"] = dict(self.extra)
        d["parts"] = [p.to_dict() for p in self.parts]
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "Certificate":
        d = dict(d)
        d["point"] = tuple(dict(d.get("point", {})).items())
        d["extra"] = tuple(dict(d.get("extra", {})).items())
        for k in ("variables", "generators", "cofactors"):
            d[k] = tuple(d.get(k, ()))
        d["parts"] = tuple(cls.from_dict(p) for p in d.get("parts", ()))
        return cls(**d)

    def with_parts(self, *parts: "Certificate") -> "Certificate":
        """This certificate together with further ones that must all re-check."""
        from dataclasses import replace

        return replace(self, parts=self.parts + tuple(parts))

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
        """Redo the certified computation from the stored strings (and every part's)."""
        return self._recheck_self() and all(p.recheck() for p in self.parts)

    def _recheck_self(self) -> bool:
        """Redo the certified computation from the stored strings.

        The strings are parsed straight into a fresh ring Q[variables] (or its fraction
        field for an identity of rational functions) by the restricted parser — no code
        of the module that issued the certificate is used.  Returns True when the
        certificate holds as stated (for ``nonzero``: when the residue really is nonzero,
        and nonzero at ``point`` if given).
        """
        names = self.variables or ("_t",)
        if self.kind == "identity":
            K = field_of(names)
            val = parse_in_ring(self.target, K)
            parts = val if isinstance(val, tuple) else (val,)
            return all(p == 0 for p in parts)
        if self.kind == "sign":
            K = field_of(names)
            val = parse_in_ring(self.target, K)
            parts = val if isinstance(val, tuple) else (val,)
            return all(_one_signed(p, strict=self.power == 1) for p in parts)
        R = ring_of(names)
        if self.kind == "ideal":
            if len(self.generators) != len(self.cofactors):
                return False
            lhs = parse_in_ring(self.target, R) ** self.power
            rhs = R.zero
            for c, g in zip(self.cofactors, self.generators):
                rhs += parse_in_ring(c, R) * parse_in_ring(g, R)
            return lhs == rhs
        if self.kind == "nonzero":
            r = parse_in_ring(self.residue, field_of(names))
            if r == 0:
                return False
            if self.point:
                pt = {sp.Symbol(k): parse_formula(v) for k, v in self.point}
                return sp.sympify(r.as_expr()).subs(pt) != 0
            return True
        return False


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
    if strict and dict(num.terms()).get(zero, 0) == 0:
        return False
    return True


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
