"""Hypotheses as data, and the kind of truth a proof establishes.

A statement such as "F is an integral of H on the level (M, γ) = 0 where x ≠ 0" has
hypotheses of four sorts, each a value of :class:`Hypotheses`:

* **equations** — levels of Casimirs or integrals for any names (``"M1*g1 + M2*g2 + M3*g3 = 0"``,
  ``"H = h"`` when ``H`` is a named quantity), and relations between parameters
  (``"r3**2*(a2 - a1) = r1**2*(a3 - a2)"``);
* **nonzero** conditions on any expression (``"r1"``, ``"a1 - a2"``), used by the
  Rabinowitsch trick: ``f`` vanishes wherever the equations hold and ``q ≠ 0`` exactly when
  ``f`` lies in the ideal of the equations and ``1 − t·q`` (``t`` a new variable);
* **real** conditions (``"x > 0"``, ``"a1 >= a2"``) for statements about real motions: the
  exact decision is made over C (so it holds at every real point as well); a strict
  inequality also implies a nonzero condition, which the decision may use; numeric
  witnesses sample only points that satisfy them;
* a **component**: further equations that select the component of the variety the
  statement is about.

:func:`decide` proves ``target = 0`` under hypotheses and returns a :class:`Decision`
whose :class:`Truth` says which kind of truth was proven — ``identically``; ``on the
variety`` of the equations (with the power when only the radical contains the target);
``where nonzero`` (the stated quantities); ``on a component`` — always the strongest one
found, with cofactors that :func:`symtop.algebra.certificates.membership` re-checks.

This module belongs to the statement layer: it imports only :mod:`symtop.algebra`.
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

import sympy as sp
from sympy.polys.rings import PolyElement

from symtop.algebra.ideals import GroebnerTooLarge, Reducer
from symtop.algebra.parse import FormulaError, parse_formula
from symtop.algebra.rings import expr_str, ring_of, to_poly

__all__ = [
    "TRUTHS",
    "Decision",
    "Hypotheses",
    "HypothesisError",
    "Truth",
    "decide",
    "read",
    "read_equation",
]

TRUTHS = ("identically", "on the variety", "where nonzero", "on a component")
MAX_POWER = 3  # radical membership is tried up to this power
MAX_TERMS = 200_000  # no power of a target with more terms than this is expanded

_EQ = re.compile(r"(?<![<>!=])==?(?!=)")
_REL = re.compile(r"(>=|<=|>|<|!=|≠|≥|≤)")


class HypothesisError(ValueError):
    """A hypothesis (or a formula) that cannot be read: names the text and what is wrong."""


def read(
    text: str,
    names: Sequence[str],
    quantities: Mapping[str, sp.Expr] | None = None,
    closest=None,
):
    """Parse ``text`` with only ``names`` (and the named ``quantities``) declared.

    An undeclared name is an error naming the declared ones and the closest match
    (``closest(name)``, e.g. :meth:`PhaseSpace.closest`, or else the nearest by spelling).
    ``quantities`` (e.g. ``{"H": H}``) are substituted after parsing.

    >>> read("M_1*g2", ["M1", "g2"])
    Traceback (most recent call last):
    ...
    symtop.hypotheses.HypothesisError: unknown symbol 'M_1' in 'M_1*g2'; declared: M1, g2; closest match: 'M1'
    """
    quantities = dict(quantities or {})
    declared = list(names) + [q for q in quantities if q not in names]
    try:
        e = parse_formula(text.strip(), symbols=declared)
    except FormulaError as exc:
        msg = str(exc)
        m = re.search(r"unknown symbol '([^']*)'", msg)
        frag = re.search(r"at position \d+: '([^']*)'", msg)
        bad = m.group(1) if m else (frag.group(1) if frag and not frag.group(1).isascii() else None)
        if bad is not None:
            c = closest(bad) if closest is not None else None
            close = [c] if c else difflib.get_close_matches(bad, declared, n=1, cutoff=0.3)
            head = f"unknown symbol {bad!r} in {text!r}" if m else msg
            msg = f"{head}; declared: {', '.join(declared)}" + (
                f"; closest match: {close[0]!r}" if close else ""
            )
        raise HypothesisError(msg) from None
    if quantities:
        e = sp.sympify(e).xreplace({sp.Symbol(k): v for k, v in quantities.items()})
    return e


def read_equation(text: str, names: Sequence[str], quantities=None, closest=None) -> sp.Expr:
    """``"lhs = rhs"`` (or a bare expression, meaning ``= 0``) → ``lhs − rhs``."""
    parts = _EQ.split(text)
    if len(parts) > 2:
        raise HypothesisError(f"more than one '=' in {text!r}")
    if _REL.search(text):
        raise HypothesisError(f"{text!r} is an inequality; write it under 'real' or 'nonzero'")
    if len(parts) == 2:
        return sp.expand(
            read(parts[0], names, quantities, closest) - read(parts[1], names, quantities, closest)
        )
    return sp.expand(read(text, names, quantities, closest))


def _read_nonzero(text: str, names, quantities, closest=None) -> sp.Expr:
    """``"q"``, ``"q != 0"`` or ``"a != b"`` → the expression that must not vanish."""
    parts = re.split(r"!=|≠", text)
    if len(parts) > 2:
        raise HypothesisError(f"more than one '!=' in {text!r}")
    if len(parts) == 2:
        return sp.expand(
            read(parts[0], names, quantities, closest) - read(parts[1], names, quantities, closest)
        )
    return sp.expand(read(text, names, quantities, closest))


_OPS = {">": ">", "<": "<", ">=": ">=", "<=": "<=", "≥": ">=", "≤": "<="}


def _read_real(text: str, names, quantities, closest=None) -> tuple[sp.Expr, str]:
    """``"a > b"`` → (a − b, ">"): the condition ``expr op 0``."""
    parts = re.split(r"(>=|<=|≥|≤|>|<)", text)
    if len(parts) != 3:
        raise HypothesisError(f"a real condition is one inequality a > b (or <, >=, <=): {text!r}")
    lhs, op, rhs = parts
    return sp.expand(
        read(lhs, names, quantities, closest) - read(rhs, names, quantities, closest)
    ), _OPS[op]


@dataclass(frozen=True)
class Hypotheses:
    """The hypotheses of a statement (see the module docstring).

    Every expression means ``expr = 0`` (equations, component), ``expr ≠ 0`` (nonzero) or
    ``expr op 0`` (real, with op one of ``> < >= <=``).

    Examples
    --------
    >>> h = Hypotheses.parse(on=["M1*g1 + M2*g2 + M3*g3 = 0"], nonzero=["x"],
    ...                      names=["M1", "M2", "M3", "g1", "g2", "g3", "x"])
    >>> h.describe()
    ['M1*g1 + M2*g2 + M3*g3 = 0', 'x ≠ 0']
    """

    equations: tuple[sp.Expr, ...] = ()
    nonzero: tuple[sp.Expr, ...] = ()
    real: tuple[tuple[sp.Expr, str], ...] = ()
    component: tuple[sp.Expr, ...] = ()
    texts: tuple[str, ...] = field(default=(), compare=False)

    @classmethod
    def parse(
        cls,
        on: Iterable[str] = (),
        nonzero: Iterable[str] = (),
        real: Iterable[str] = (),
        component: Iterable[str] = (),
        names: Sequence[str] = (),
        quantities: Mapping[str, sp.Expr] | None = None,
        closest=None,
    ) -> Hypotheses:
        """Read the hypotheses from text; every name must be in ``names`` or ``quantities``."""
        on, nonzero, real, component = (
            _strings(v, k)
            for v, k in ((on, "on"), (nonzero, "nonzero"), (real, "real"), (component, "component"))
        )
        eqs = tuple(read_equation(t, names, quantities, closest) for t in on)
        nz = tuple(_read_nonzero(t, names, quantities, closest) for t in nonzero)
        rl = tuple(_read_real(t, names, quantities, closest) for t in real)
        comp = tuple(read_equation(t, names, quantities, closest) for t in component)
        for e, t in zip(eqs + comp, on + component):
            if e == 0:
                raise HypothesisError(f"hypothesis {t!r} is 0 = 0 (states nothing)")
        for e, t in zip(nz, nonzero):
            if e == 0:
                raise HypothesisError(f"nonzero condition {t!r} is 0 ≠ 0 (contradictory)")
        texts = (
            tuple(on)
            + tuple(f"{t} ≠ 0" if not re.search(r"!=|≠", t) else t for t in nonzero)
            + tuple(real)
            + tuple(f"component: {t}" for t in component)
        )
        return cls(eqs, nz, rl, comp, texts)

    def __bool__(self) -> bool:
        return bool(self.equations or self.nonzero or self.real or self.component)

    def strict(self) -> tuple[sp.Expr, ...]:
        """Expressions known to be nonzero: the nonzero conditions and the strict inequalities."""
        return self.nonzero + tuple(e for e, op in self.real if op in (">", "<"))

    def describe(self) -> list[str]:
        """The hypotheses as text (as given, or rebuilt from the expressions)."""
        if self.texts:
            return list(self.texts)
        return (
            [f"{expr_str(e)} = 0" for e in self.equations]
            + [f"{expr_str(e)} ≠ 0" for e in self.nonzero]
            + [f"{expr_str(e)} {op} 0" for e, op in self.real]
            + [f"component: {expr_str(e)} = 0" for e in self.component]
        )

    def latex(self) -> str:
        """The hypotheses in LaTeX, joined by commas."""
        rel = {">": ">", "<": "<", ">=": r"\ge", "<=": r"\le"}
        parts = (
            [f"{sp.latex(e)} = 0" for e in self.equations]
            + [f"{sp.latex(e)} \\ne 0" for e in self.nonzero]
            + [f"{sp.latex(e)} {rel[op]} 0" for e, op in self.real]
            + [f"{sp.latex(e)} = 0\\ (\\text{{component}})" for e in self.component]
        )
        return r",\quad ".join(parts)

    def free_names(self) -> set[str]:
        out: set[str] = set()
        for e in self.equations + self.nonzero + self.component + tuple(e for e, _ in self.real):
            out |= {s.name for s in sp.sympify(e).free_symbols}
        return out

    def with_equations(self, *exprs: sp.Expr, texts: Sequence[str] = ()) -> Hypotheses:
        """These hypotheses with further equations first (e.g. the relations of an invariant set)."""
        return Hypotheses(
            tuple(exprs) + self.equations,
            self.nonzero,
            self.real,
            self.component,
            tuple(texts) + self.texts if self.texts else (),
        )


def _strings(v, key: str) -> tuple[str, ...]:
    if isinstance(v, str):
        v = [v]
    out = tuple(v)
    for t in out:
        if not isinstance(t, str):
            raise HypothesisError(f"{key}: expected strings, got {type(t).__name__} {t!r}")
    return out


@dataclass(frozen=True)
class Truth:
    """Which kind of truth a proof established (one of :data:`TRUTHS`).

    ``power`` > 1: only a power of the target lies in the ideal (radical membership).
    ``assumed_nonzero``: the quantities whose nonvanishing was used (Rabinowitsch).
    """

    kind: str
    power: int = 1
    assumed_nonzero: tuple[str, ...] = ()
    component: tuple[str, ...] = ()
    real_unused: bool = False

    def __post_init__(self):
        if self.kind not in TRUTHS:
            raise ValueError(f"unknown kind of truth {self.kind!r}; one of {TRUTHS}")

    def describe(self) -> str:
        if self.kind == "identically":
            s = "holds identically (no hypothesis used)"
        elif self.kind == "on the variety":
            s = "holds on the variety of the hypotheses"
        elif self.kind == "where nonzero":
            s = "holds on the variety of the hypotheses where " + ", ".join(
                f"{q} ≠ 0" for q in self.assumed_nonzero
            )
        else:
            s = "holds on the stated component " + ", ".join(f"{c} = 0" for c in self.component)
            if self.assumed_nonzero:
                s += " where " + ", ".join(f"{q} ≠ 0" for q in self.assumed_nonzero)
        if self.power > 1:
            s += f" (radical membership: the {self.power}-th power of the target is in the ideal)"
        if self.real_unused:
            s += "; decided over C, so it holds at every real point satisfying the real conditions"
        return s

    def to_dict(self) -> dict:
        return {
            "kind": self.kind,
            "power": self.power,
            "assumed_nonzero": list(self.assumed_nonzero),
            "component": list(self.component),
            "description": self.describe(),
        }


@dataclass(frozen=True)
class Decision:
    """The outcome of :func:`decide` for one target.

    ``holds`` True: ``target**power == Σ cofactors_i·generators_i`` in ``ring`` (which has
    the Rabinowitsch variable when nonzero conditions were used); ``truth`` says what that
    means.  ``holds`` False: ``remainder`` is the nonzero normal form of the target modulo
    the largest ideal tried (``target == Σ cofactors_i·generators_i + remainder``).
    ``holds`` None: undecided (a size bound was hit, see ``note``).  ``inconsistent``: the
    hypotheses have no common zero — ``1 == Σ cofactors_i·generators_i`` — so nothing is
    proven (``holds`` is False).
    """

    holds: bool | None
    target: PolyElement
    ring: object
    generators: tuple = ()
    cofactors: tuple = ()
    power: int = 1
    remainder: PolyElement | None = None
    truth: Truth | None = None
    inconsistent: bool = False
    note: str = ""


def _rab_name(names: Sequence[str]) -> str:
    t = "t"
    while t in names:
        t += "_"
    return t


def _try(red: Reducer, target, lo: int, hi: int):
    """Smallest p in lo..hi with target**p in the ideal (bounded expansion); else the
    cofactors and normal form of ``target`` itself (when lo == 1)."""
    first = (None, None)
    for p in range(lo, hi + 1):
        if p > 1 and len(target) ** p > MAX_TERMS:
            break
        cof, rem = red.reduce(target**p)
        if rem == 0:
            return True, p, tuple(cof), None
        if p == 1:
            first = (tuple(cof), rem)
    return False, 1, first[0], first[1]


def decide(
    target: PolyElement,
    hyps: Hypotheses,
    max_power: int = MAX_POWER,
    prefer: Sequence[str] = (),
    max_basis: int = 200,
) -> Decision:
    """Prove ``target = 0`` under ``hyps``: the strongest kind of truth that holds.

    Tried in order: the zero polynomial (identically); membership in the ideal of the
    equations (on the variety); with ``1 − t·Πq`` adjoined for the nonzero conditions and
    strict inequalities (where nonzero); with the component's equations added (on a
    component); then the same ideals again for a power 2..``max_power`` of the target
    (radical membership, the power recorded).  Before a hypothesis set is used, its
    consistency is checked (``1`` must not be in its ideal: nothing is proven on an empty
    set).
    """
    R = target.ring
    real_unused = bool(hyps.real)
    if target == 0:
        return Decision(True, target, R, truth=Truth("identically", real_unused=real_unused))
    prepared = []
    for stage in _stages(hyps):
        p = _prepare(stage, target, prefer, max_basis)
        if isinstance(p, Decision):
            return p
        prepared.append(p)
    # ideal membership (power 1) at every stage first, then the radical (powers 2..max)
    last = None
    for lo, hi in ((1, 1), (2, max_power)):
        for kind, nz, comp, S, gens, tgt, red in prepared:
            if lo > hi:
                continue
            try:
                ok, p, cof, rem = _try(red, tgt, lo, hi)
            except GroebnerTooLarge as exc:
                return Decision(None, tgt, S, tuple(gens), note=f"undecided: {exc}")
            if ok:
                truth = Truth(
                    kind,
                    p,
                    tuple(expr_str(e) for e in nz),
                    tuple(expr_str(e) for e in comp),
                    real_unused,
                )
                return Decision(True, tgt, S, tuple(gens), cof, p, None, truth)
            if lo == 1:
                last = Decision(False, tgt, S, tuple(gens), cof, 1, rem)
    if last is None:  # no hypothesis at all: the target itself is the residue
        return Decision(False, target, R, (), (), 1, target)
    return last


def _hyp_poly(e, ring) -> PolyElement:
    """A hypothesis as a polynomial of ``ring`` (HypothesisError when it is not one)."""
    try:
        return to_poly(sp.expand(e), ring)
    except ValueError as exc:
        raise HypothesisError(f"hypothesis {expr_str(e)!r}: {exc}") from None


def _stages(hyps: Hypotheses) -> list[tuple[str, list, tuple, tuple]]:
    """The hypothesis sets tried, weakest statement first: (kind, equations, nonzero, component)."""
    strict = hyps.strict()
    stages: list[tuple[str, list, tuple, tuple]] = []
    eqs = list(hyps.equations)
    if eqs:
        stages.append(("on the variety", eqs, (), ()))
    if strict:
        stages.append(("where nonzero", eqs, strict, ()))
    if hyps.component:
        stages.append(("on a component", eqs + list(hyps.component), strict, hyps.component))
    return stages


def _prepare(stage: tuple, target: PolyElement, prefer: Sequence[str], max_basis: int):
    """The ring, generators (with ``1 − t·Πq`` for the nonzero conditions), target and reducer
    of a stage — or the Decision that ends the search: undecided (the basis too large) or
    inconsistent (1 in the ideal)."""
    kind, equations, nz, comp = stage
    R = target.ring
    names = [str(s) for s in R.symbols]
    if nz:
        t = _rab_name(names)
        S = ring_of(names + [t])
        q = S.one
        for e in nz:
            q *= _hyp_poly(e, S)
        gens = [_hyp_poly(e, S) for e in equations] + [S.one - S.gens[-1] * q]
    else:
        S = R
        gens = [_hyp_poly(e, S) for e in equations]
    tgt = target.set_ring(S)
    try:
        red = Reducer(gens, prefer, True, max_basis)
        ok1, _p, cof1, _r = _try(red, S.one, 1, 1)
    except GroebnerTooLarge as exc:
        return Decision(None, tgt, S, tuple(gens), note=f"undecided: {exc}")
    if ok1:
        return Decision(
            False,
            tgt,
            S,
            tuple(gens),
            cof1,
            1,
            None,
            None,
            True,
            f"the hypotheses ({kind}) are inconsistent: 1 is in their ideal",
        )
    return (kind, nz, comp, S, gens, tgt, red)
