"""The restricted formula parser: Python's ``ast`` walked against a whitelist, with bounded work.

User text is never evaluated (``sympify``/``parse_expr`` call ``eval``).  Every formula string
symtop writes (claims, certificates, ``symtop verify --json``) is read back by
:func:`read_formula`, and every formula typed on the command line by :func:`parse_formula`;
both accept exactly the grammar below and raise :class:`FormulaError` — the one error type,
carrying the offending fragment and its position — for anything else.

Grammar (``^`` is a synonym of ``**``; spaces, tabs and newlines are blanks)::

    formula  := item | "Tuple(" item {"," item} ")"            (only at the top level)
    item     := value | "Eq(" value "," value ")" | label         (only at the top level)
              | "Eq(" key "," "Eq(" value "," value "))"          (a named equation)
    key      := name | "Symbol('" text "')"   (read_formula: any short printable ASCII text,
                                               as symtop names items, Symbol('M1,M2'))
    label    := a quoted ASCII string, a name tag in a Tuple (read_formula only)
    value    := expr | set | cond | matrix            (set, cond, matrix: read_formula only)
    matrix   := "Matrix([" row {"," row} "])"   row := "[" expr {"," expr} "]" | expr
    cond     := expr ("<" | "<=" | ">" | ">=") expr | "Eq(" expr "," expr ")" | "Ne(" … ")"
              | cond "&" cond | cond "|" cond | "~" cond | "And(" … ")" | "Or(" … ")"
              | "Not(" cond ")" | True | False                (a range or a condition)
    set      := "{" expr {"," expr} "}" | "FiniteSet(" … ")" | "EmptySet"
              | "Interval" ["." ("open" | "Lopen" | "Ropen")] "(" bound "," bound ")"
              | "Union(" set {"," set} ")"                    (bound: expr, oo or -oo)
    expr     := number | name | "Symbol('" ascii-name "')" | constant
              | expr ("+" | "-" | "*" | "/") expr | ("+" | "-") expr | expr "**" exponent
              | function "(" expr {"," expr} ")" | "Rational(" rational ["," rational] ")"
    exponent := an expr without names (a number, possibly irrational), |value| ≤ max_exponent
    function := sqrt sin cos tan sinh cosh tanh exp; in read_formula also sn cn dn (elliptic)
                and, unevaluated, a certificate's construction: bracket jacobi dt diff numer
                denom subs
    constant := I pi E
    name     := an ASCII identifier [A-Za-z][A-Za-z0-9_]* that is not a function or constant
                (γ1 γ2 γ3 μ κ and gamma1… are accepted as aliases of g1 g2 g3 mu kappa)

Decimal literals are exact rationals (``0.1`` is 1/10).  Any other character outside ASCII is
refused (a Cyrillic ``М1`` is not ``M1``), and so are ``Symbol('os.system')``, keyword
arguments, attributes, subscripts, comparisons, and every other Python construct.

**Bounded work.**  Before a sum, product, quotient or power is formed, the size of its expanded
form is estimated from its operands' estimates (:class:`Size`: terms of numerator and
denominator, total degree, variables, and a bound on the bit length of every coefficient);
past the :class:`Limits` the parser refuses with a FormulaError instead of computing.  The
estimates are upper bounds: a formula accepted here expands (``to_poly``) within the limits.
(:class:`Limits` and :class:`Size` live in :mod:`symtop.algebra.limits`.)
"""

from __future__ import annotations

import ast
import difflib
import math
import re
import unicodedata
from collections.abc import Callable, Iterable, Mapping
from dataclasses import replace
from fractions import Fraction

import sympy as sp

from symtop.algebra.limits import (
    LIMITS,
    ONE,
    RING_LIMITS,
    Limits,
    Poly,
    Size,
    _bits,
    _const,
    _p_add,
    _p_mul,
)
from symtop.algebra.readback import _ReadBack
from symtop.algebra.rings import PHASE

__all__ = [
    "LIMITS",
    "RING_LIMITS",
    "FormulaError",
    "Limits",
    "Size",
    "parse_formula",
    "parse_in_ring",
    "parse_polynomial",
    "read_formula",
]


class FormulaError(ValueError):
    """The text is not a formula symtop accepts.

    ``fragment`` is the offending part of the text and ``position`` its 1-based column in the
    text as given (both None when the whole text is at fault).
    """

    def __init__(self, message: str, fragment: str | None = None, position: int | None = None):
        self.reason = message
        self.fragment = fragment
        self.position = position
        if position is not None:
            frag = fragment if fragment is None or len(fragment) <= 60 else fragment[:57] + "..."
            message = f"{message} (at position {position}: {frag!r})"
        super().__init__(message)


# --- the whitelist -----------------------------------------------------------------------------

FUNCTIONS: Mapping[str, Callable] = {
    "sqrt": sp.sqrt,
    "sin": sp.sin,
    "cos": sp.cos,
    "tan": sp.tan,
    "sinh": sp.sinh,
    "cosh": sp.cosh,
    "tanh": sp.tanh,
    "exp": sp.exp,
}
ARITY = {name: (1, 1) for name in FUNCTIONS} | {"sn": (2, 2), "cn": (2, 2), "dn": (2, 2)}
CONSTANTS: Mapping[str, sp.Expr] = {"I": sp.I, "pi": sp.pi, "E": sp.E}
_MAGNITUDE = {"I": 1.0, "pi": math.pi, "E": math.e}
STRUCTURE = (
    "Tuple", "Eq", "Ne", "And", "Or", "Not", "FiniteSet", "Interval", "Union", "Rational", "Symbol",
    "Matrix",
)  # fmt: skip
RESERVED = ("oo", "zoo", "nan", "EmptySet")
CONSTRUCTIONS = ("bracket", "jacobi", "dt", "diff", "numer", "denom", "subs", "rem", "coeff")
"""The operations of a certificate's construction, read (not evaluated) by read_formula."""
ALIASES = {
    "gamma1": "g1",
    "gamma2": "g2",
    "gamma3": "g3",
    "γ1": "g1",
    "γ2": "g2",
    "γ3": "g3",
    "μ": "mu",
    "κ": "kappa",
}
_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")
_RING_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
_LOOKALIKE = {"−": "-", "–": "-", "·": "*", "×": "*", "⋅": "*", "²": "**2", "³": "**3", "÷": "/"}


def _elliptic() -> dict[str, Callable]:
    from symtop.algebra.elliptic import cn, dn, sn  # lazy: elliptic imports certificates

    return {"sn": sn, "cn": cn, "dn": dn}


# --- text → tree ---------------------------------------------------------------------------------


def _normalize(text: str) -> tuple[str, list[int]]:
    """The ASCII text the ``ast`` parser sees, and for each of its characters the 0-based
    index in ``text``.  Refuses control and non-ASCII characters (except the aliases)."""
    out: list[str] = []
    where: list[int] = []
    i, n = 0, len(text)
    while i < n:
        ch = text[i]
        if ch in "\t\n\r":
            out.append(" ")
            where.append(i)
        elif ch == "^":
            out += "**"
            where += [i, i]
        elif ch.isascii():
            if not ch.isprintable():
                raise FormulaError(f"control character {ch!r} in a formula", ch, i + 1)
            out.append(ch)
            where.append(i)
        else:
            j, k = i, i
            while j > 0 and (text[j - 1].isalnum() or text[j - 1] == "_"):
                j -= 1
            while k < n and (text[k].isalnum() or text[k] == "_"):
                k += 1
            word = text[j:k] if ch.isalnum() else ch
            if word in ALIASES:
                # replace the whole word (its ASCII prefix, if any, is already in out)
                del out[len(out) - (i - j) :]
                del where[len(where) - (i - j) :]
                rep = ALIASES[word]
                out += rep
                where += [j] * len(rep)
                i = k
                continue
            name = unicodedata.name(ch, f"U+{ord(ch):04X}")
            hint = (
                _LOOKALIKE.get(ch)
                or unicodedata.normalize("NFKD", ch).encode("ascii", "ignore").decode()
            )
            if not hint and ("CYRILLIC" in name or "GREEK" in name):
                hint = _confusable(name)
            msg = f"non-ASCII character {ch!r} ({name})" + (
                f" — looks like {hint!r}, which is not the same" if hint else ""
            )
            raise FormulaError(msg, word or ch, i + 1)
        i += 1
    return "".join(out), where


def _confusable(uname: str) -> str:
    """The Latin letter a Cyrillic or Greek capital/small letter resembles, if any."""
    letter = uname.split()[-1]
    table = {
        "A": "A", "ALPHA": "A", "BE": "", "VE": "B", "BETA": "B", "ES": "C", "IE": "E",
        "EPSILON": "E", "EN": "H", "ETA": "H", "I": "I", "IOTA": "I", "KA": "K", "KAPPA": "K",
        "EM": "M", "MU": "M", "O": "O", "OMICRON": "O", "ER": "P", "RHO": "P", "TE": "T",
        "TAU": "T", "HA": "X", "CHI": "X", "U": "y", "NU": "N", "ZETA": "Z", "DZE": "S",
        "JE": "J", "UPSILON": "Y",
    }  # fmt: skip
    hint = table.get(letter, "")
    return hint.lower() if hint and "SMALL" in uname else hint


def _tree(text: str, max_length: int) -> tuple[ast.AST, str, str, list[int]]:
    if not isinstance(text, str):
        raise FormulaError(f"expected a string, got {type(text).__name__}")
    if len(text) > max_length:
        raise FormulaError(f"formula longer than {max_length} characters ({len(text)})")
    norm, where = _normalize(text)
    if not norm.strip():
        raise FormulaError("empty formula")
    try:
        tree = ast.parse(norm, mode="eval").body
    except SyntaxError as exc:
        pos = None
        if exc.offset is not None and exc.offset > 0:
            pos = where[exc.offset - 1] + 1 if exc.offset <= len(where) else len(text)
        frag = text[pos - 1 : pos + 19] if pos else text[:40]
        msg = (exc.msg or "invalid syntax").split(" (")[0]
        raise FormulaError(f"cannot parse: {msg}", frag, pos) from None
    except (RecursionError, MemoryError, ValueError, OverflowError) as exc:
        raise FormulaError(f"cannot parse: {type(exc).__name__} (nested too deeply?)") from None
    return tree, text, norm, where


# --- the walkers -----------------------------------------------------------------------------------


class _Walker(_ReadBack):
    """Evaluate the tree into SymPy, refusing what is not in the grammar or is too large."""

    def __init__(self, text, norm, where, allowed, funcs, limits: Limits, read: bool = False):
        self.text, self.norm, self.where = text, norm, where
        self.allowed = allowed
        self.funcs = funcs
        self.limits = limits
        self.cache: dict[str, sp.Symbol] = {}
        self.atoms = 0
        self.read = read  # read_formula: the read-back grammar (labels, keys, sets, conditions)

    # -- errors with position
    def fail(self, node: ast.AST, msg: str):
        start = getattr(node, "col_offset", None)
        end = getattr(node, "end_col_offset", None)
        if start is None or start >= len(self.where):
            raise FormulaError(msg)
        a = self.where[start]
        b = self.where[end - 1] + 1 if end and end - 1 < len(self.where) else a + 1
        raise FormulaError(msg, self.text[a:b], a + 1)

    # -- the structural layer
    def top(self, node):
        if self._is_call(node, "Tuple"):
            if node.keywords:
                self.fail(node, "keyword arguments are not allowed")
            return self.make_tuple([self.item(a) for a in node.args])
        return self.item(node)

    def item(self, node):
        if isinstance(node, ast.Constant) and isinstance(node.value, str):
            return self.label(node)
        if self._is_call(node, "Eq"):
            a, b = self._eq_args(node)
            if self._is_call(b, "Eq"):  # Eq(key, Eq(lhs, rhs)): a named equation
                return self.make_eq(self.key(a), self.make_eq(*map(self.value, self._eq_args(b))))
            lhs = self.key(a) if self._is_call(a, "Symbol") else self.value(a)
            return self.make_eq(lhs, self.value(b))
        return self.value(node)

    def _eq_args(self, node):
        if len(node.args) != 2 or node.keywords:
            self.fail(node, "Eq takes two arguments")
        return node.args

    def key(self, node):
        """The name of an item: a name, or ``Symbol('…')`` — in read_formula any short
        printable ASCII text (symtop names items ``Symbol('M1,M2')``)."""
        if self.read and self._is_call(node, "Symbol") and len(node.args) == 1:
            arg = node.args[0]
            if isinstance(arg, ast.Constant) and isinstance(arg.value, str) and not node.keywords:
                s = arg.value
                if 0 < len(s) <= 200 and all(c.isprintable() and c.isascii() for c in s):
                    return self.make_key(s)
                self.fail(node, "a key must be short printable ASCII")
        if isinstance(node, ast.Name) or self._is_call(node, "Symbol"):
            return self.expr(node)[0]
        self.fail(node, "the key of a named equation must be a name")

    def make_key(self, s):
        return sp.Symbol(s)

    def label(self, node):
        s = node.value
        if not self.read:
            self.fail(node, "a string is not a formula")
        if len(s) > 200 or not all(c.isprintable() and c.isascii() for c in s):
            self.fail(node, "a label must be short printable ASCII")
        return sp.core.symbol.Str(s)

    def value(self, node):
        if not self.read:
            return self.finish(node, self.expr(node)[0])
        if isinstance(node, ast.Set) or self._is_call(node, "FiniteSet"):
            elts = node.elts if isinstance(node, ast.Set) else node.args
            return sp.FiniteSet(*[self.finish(e, self.expr(e)[0]) for e in elts])
        if isinstance(node, ast.Name) and node.id == "EmptySet":
            return sp.EmptySet
        if self._is_interval(node):
            return self.interval(node)
        if self._is_call(node, "Union"):
            if not node.args or node.keywords:
                self.fail(node, "Union takes sets")
            sets = [self.value(a) for a in node.args]
            if not all(isinstance(s, sp.Set) for s in sets):
                self.fail(node, "Union takes sets")
            return sp.Union(*sets, evaluate=False)
        if self._is_condition(node):
            return self.condition(node)
        if self._is_call(node, "Matrix"):
            return self.matrix(node)
        return self.finish(node, self.expr(node)[0])

    def finish(self, node, val):
        if isinstance(val, sp.Basic) and val.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
            self.fail(node, "the formula is undefined here (a division by zero or an infinity)")
        return val

    @staticmethod
    def _is_call(node, name):
        return (
            isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == name
        )

    def make_tuple(self, items):
        return sp.Tuple(*items)

    def make_eq(self, a, b):
        return sp.Eq(a, b, evaluate=False)

    # -- the arithmetic layer: every method returns (value, Size)
    def expr(self, node):
        method = getattr(self, "v_" + type(node).__name__, None)
        if method is None:
            what = {
                "Compare": "comparison",
                "Attribute": "attribute access",
                "Subscript": "subscript",
                "Lambda": "lambda",
                "Tuple": "tuple",
                "List": "list",
                "Dict": "dict",
                "Set": "set",
                "IfExp": "conditional",
                "BoolOp": "boolean operator",
                "Starred": "starred argument",
                "JoinedStr": "string",
            }.get(type(node).__name__, type(node).__name__)
            self.fail(node, f"{what} is not allowed in a formula")
        return method(node)

    def v_Constant(self, node):
        v = node.value
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            self.fail(node, f"constant {v!r} is not a number")
        if isinstance(v, int):
            q = Fraction(v)
        else:
            src = self.norm[node.col_offset : node.end_col_offset].replace("_", "")
            try:
                q = Fraction(src)
            except (ValueError, ZeroDivisionError):
                self.fail(node, "not a decimal number")
            if not math.isfinite(v) or _bits(q.numerator) + _bits(q.denominator) > 2 * (
                self.limits.max_bits
            ):
                self.fail(node, "number out of range")
        size = _const(q)
        self.check(node, size)
        return self.number(q), size

    def number(self, q: Fraction):
        return sp.Rational(q.numerator, q.denominator)

    def v_Name(self, node):
        name = node.id
        if name in ("oo", "zoo", "nan"):
            self.fail(node, "infinity and nan are not allowed in a formula")
        if name in CONSTANTS:
            return self.constant(node, name)
        if name in self.funcs or name in STRUCTURE or name in RESERVED:
            self.fail(node, f"{name!r} used without arguments (or not at the top level)")
        return self.symbol(node, ALIASES.get(name, name))

    def constant(self, node, name):
        self.atoms += 1
        return CONSTANTS[name], Size(
            num=Poly(1, 1), names=frozenset({"#" + name}), magnitude=_MAGNITUDE[name], dkey=""
        )

    def symbol(self, node, name):
        if not _NAME.match(name):
            self.fail(node, f"name {name!r} is not allowed (ASCII letters, digits, _)")
        if self.allowed is not None and name not in self.allowed:
            self.fail(node, self.undeclared(name))
        return self.cache.setdefault(name, sp.Symbol(name)), Size(
            num=Poly(1, 1), names=frozenset({name})
        )

    def undeclared(self, name):
        names = sorted(self.allowed)
        close = difflib.get_close_matches(name, names, n=1, cutoff=0.5)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        shown = ", ".join(names) if len(names) <= 40 else ", ".join(names[:40]) + ", …"
        return f"unknown symbol {name!r}{hint} (declared: {shown})"

    def v_UnaryOp(self, node):
        if isinstance(node.op, (ast.USub, ast.UAdd)):
            # a chain of signs, iteratively
            neg, inner = False, node
            while isinstance(inner, ast.UnaryOp) and isinstance(inner.op, (ast.USub, ast.UAdd)):
                neg ^= isinstance(inner.op, ast.USub)
                inner = inner.operand
            val, size = self.expr(inner)
            if not neg:
                return val, size
            if size.value is not None:
                return self.number(-size.value), _const(-size.value)
            return self.neg(val), size
        self.fail(node, f"operator {type(node.op).__name__} is not allowed")

    def neg(self, a):
        return -a

    def v_BinOp(self, node):
        op = type(node.op)
        if op in (ast.Add, ast.Sub, ast.Mult, ast.Div):
            group = (ast.Add, ast.Sub) if op in (ast.Add, ast.Sub) else (ast.Mult, ast.Div)
            # walk the left spine of a long sum or product iteratively (no recursion limit)
            chain = []
            top = node
            while isinstance(node, ast.BinOp) and isinstance(node.op, group):
                chain.append(node)
                node = node.left
            first, size = self.expr(node)
            steps = []
            for whole in reversed(chain):
                b, sb = self.expr(whole.right)
                size = self.combine(whole, type(whole.op), size, sb)
                steps.append((whole, type(whole.op), b))
            if size.value is not None:
                return self.number(size.value), size
            try:
                return self.fold(first, steps), size
            except FormulaError:
                raise
            except (ArithmeticError, TypeError, ValueError, AttributeError) as exc:
                self.fail(top, f"cannot compute this: {_short(exc)}")
        if op is ast.Pow:
            a, sa = self.expr(node.left)
            b, sb = self.expr(node.right)
            return self.power(node, a, sa, b, sb)
        self.fail(node, f"operator {op.__name__} is not allowed")

    def combine(self, node, op, sa: Size, sb: Size) -> Size:
        """The size of ``a op b``, checked against the limits before anything is computed."""
        if op is ast.Sub:
            sb = sb if sb.value is None else _const(-sb.value)
        if op in (ast.Add, ast.Sub):
            size = self._add(sa, sb)
        elif op is ast.Mult:
            size = self._mul(sa, sb)
        else:
            if sb.value == 0:
                self.fail(node, "division by zero")
            size = self._div(sa, sb, node.right)
        self.check(node, size)
        return size

    def fold(self, first, steps):
        """The value of a chain ``first op1 v1 op2 v2 …`` of one precedence (sums or products)."""
        if steps[0][1] in (ast.Add, ast.Sub):
            return sp.Add(first, *[b if op is ast.Add else -b for _, op, b in steps])
        return sp.Mul(first, *[b if op is ast.Mult else sp.Pow(b, -1) for _, op, b in steps])

    # size arithmetic
    def _add(self, a: Size, b: Size) -> Size:
        if a.value is not None and b.value is not None:
            return _const(a.value + b.value)
        mag = None if a.magnitude is None or b.magnitude is None else a.magnitude + b.magnitude
        if a.dkey == b.dkey:
            return Size(_p_add(a.num, b.num), a.den, a.names | b.names, None, mag, a.dkey)
        num = _p_add(_p_mul(a.num, b.den), _p_mul(b.num, a.den))
        return Size(num, _p_mul(a.den, b.den), a.names | b.names, None, mag, object())

    def _mul(self, a: Size, b: Size) -> Size:
        if a.value is not None and b.value is not None:
            return _const(a.value * b.value)
        mag = None if a.magnitude is None or b.magnitude is None else a.magnitude * b.magnitude
        if b.den is ONE or b.dkey == "":
            dkey = a.dkey
        elif a.den is ONE or a.dkey == "":
            dkey = b.dkey
        else:
            dkey = object()
        return Size(_p_mul(a.num, b.num), _p_mul(a.den, b.den), a.names | b.names, None, mag, dkey)

    def _div(self, a: Size, b: Size, bnode) -> Size:
        if b.value is not None:
            return self._mul(a, _const(1 / b.value))
        inv = Size(
            b.den,
            b.num,
            b.names,
            None,
            None if not b.magnitude else math.inf,
            ast.dump(bnode) if b.dkey == "" else object(),
        )
        return self._mul(a, inv)

    def _pow(self, node, a: Size, e: Fraction | float) -> Size:
        """The size of a**e; a non-integer exponent is bounded by the next integer."""
        k = math.ceil(abs(e))
        if a.value is not None and isinstance(e, Fraction) and e.denominator == 1:
            if a.value == 0 and e <= 0:
                self.fail(node, "0 to a power ≤ 0 is undefined")
            bits = (_bits(a.value.numerator) + _bits(a.value.denominator)) * k
            if bits > self.limits.max_bits:
                self.fail(node, self._toobig("an integer of about", bits, "bits", "max_bits"))
            return _const(a.value**e)

        def pw(p: Poly) -> Poly:
            if p.terms <= 1:
                t = p.terms
            else:
                t = math.comb(p.terms + k - 1, min(k, p.terms - 1))
            bits = p.bits() * k
            if bits > self.limits.max_bits:
                self.fail(node, self._toobig("coefficients of about", bits, "bits", "max_bits"))
            return Poly(t, p.deg * k, p.height * k, p.den**k)

        num, den = pw(a.num), pw(a.den)
        if e < 0:
            num, den = den, num
        mag = None
        if a.magnitude is not None:
            try:
                mag = a.magnitude ** float(e) if a.magnitude else 0.0
            except (OverflowError, ZeroDivisionError):
                mag = math.inf
        dkey = a.dkey if e >= 0 else object()
        if e < 0 and a.den is ONE and a.num.terms == 1:
            dkey = object()
        return Size(num, den, a.names, None, mag, dkey)

    def check(self, node, size: Size) -> None:
        lim = self.limits
        for p in (size.num, size.den):
            t = p.terms
            nv = len(size.names)
            if t > lim.max_terms and nv <= 64:
                t = min(t, math.comb(nv + p.deg, min(nv, p.deg)))
            if t > lim.max_terms:
                self.fail(node, self._toobig("about", t, "terms when expanded", "max_terms"))
            if p.bits() > lim.max_bits:
                self.fail(node, self._toobig("coefficients of", p.bits(), "bits", "max_bits"))
            if p.deg > lim.max_degree:
                self.fail(node, self._toobig("degree", p.deg, "", "max_degree"))

    def _toobig(self, what, n, unit, limit):
        lim = getattr(self.limits, limit)
        return f"too large: {what} {n:.3g} {unit}, more than the limit {lim} ({limit})".replace(
            "  ", " "
        )

    def power(self, node, a, sa: Size, b, sb: Size):
        if sb.names - {"#I", "#pi", "#E"} or sb.magnitude is None:
            self.fail(node.right, "an exponent must be a number (no variables)")
        if sb.value is not None:
            e: Fraction | float = sb.value
            if e.denominator > self.limits.max_exponent:
                self.fail(node.right, f"exponent {e} has a denominator above the limit")
        else:
            e = sb.magnitude  # an irrational constant: bounded by its magnitude
        if not math.isfinite(float(e)) or abs(e) > self.limits.max_exponent:
            self.fail(node.right, f"exponent larger than {self.limits.max_exponent}")
        if sa.value == 0 and float(e) <= 0:
            self.fail(node, "0 to a power ≤ 0 is undefined")
        size = self._pow(node, sa, e)
        self.check(node, size)
        try:
            if size.value is not None:
                return self.number(size.value), size
            return self.pow_value(node, a, b, sb), size
        except FormulaError:
            raise
        except (ArithmeticError, TypeError, ValueError, AttributeError) as exc:
            self.fail(node, f"cannot compute this power: {_short(exc)}")

    def pow_value(self, node, a, b, sb):
        return a**b

    def v_Call(self, node):
        if not isinstance(node.func, ast.Name):
            self.fail(node, "only plain function names may be called")
        name = node.func.id
        if node.keywords:
            self.fail(node, "keyword arguments are not allowed")
        if any(isinstance(a, ast.Starred) for a in node.args):
            self.fail(node, "starred arguments are not allowed")
        if name == "Symbol":  # Symbol('gamma'): how symtop prints names SymPy also uses
            if (
                len(node.args) != 1
                or not isinstance(node.args[0], ast.Constant)
                or not isinstance(node.args[0].value, str)
            ):
                self.fail(node, "Symbol takes one string argument")
            return self.symbol(node, ALIASES.get(node.args[0].value, node.args[0].value))
        if name == "Rational":
            return self.rational(node)
        if name in STRUCTURE:
            self.fail(node, f"{name} is allowed only at the top level of a formula")
        if self.read and name in CONSTRUCTIONS:
            return self.construction(node, name)
        if name not in self.funcs:
            self.fail(
                node,
                f"function {name!r} is not allowed; allowed: {', '.join(sorted(self.funcs))}",
            )
        lo, hi = ARITY.get(name, (1, 8))
        if not lo <= len(node.args) <= hi:
            self.fail(node, f"{name} takes {lo if lo == hi else f'{lo} to {hi}'} argument(s)")
        args = [self.expr(a) for a in node.args]
        return self.call(node, name, args)

    def rational(self, node):
        if not 1 <= len(node.args) <= 2:
            self.fail(node, "Rational takes one or two numbers")
        vals = []
        for a in node.args:
            _, s = self.expr(a)
            if s.value is None:
                self.fail(a, "Rational takes rational numbers only")
            vals.append(s.value)
        if len(vals) == 2 and vals[1] == 0:
            self.fail(node, "division by zero")
        q = vals[0] / vals[1] if len(vals) == 2 else vals[0]
        size = _const(q)
        self.check(node, size)
        return self.number(q), size

    def call(self, node, name, args):
        mags = [s.magnitude for _, s in args]
        mag = None
        if all(m is not None for m in mags):
            if name == "sqrt":
                mag = math.sqrt(mags[0])
            elif name in ("sin", "cos", "exp", "sinh", "cosh"):
                mag = math.exp(min(mags[0], 700.0)) if mags[0] <= 700 else math.inf
            else:
                mag = math.inf
        if name == "sqrt":
            size = self._pow(node, args[0][1], Fraction(1, 2))
            size = Size(size.num, size.den, size.names, None, mag, size.dkey)
        else:
            self.atoms += 1
            size = Size(num=Poly(1, 1), names=frozenset({f"#{self.atoms}"}), magnitude=mag)
        try:
            val = self.funcs[name](*[v for v, _ in args])
        except (ArithmeticError, TypeError, ValueError, AttributeError) as exc:
            self.fail(node, f"cannot compute {name}: {_short(exc)}")
        return val, size


def _short(exc: BaseException) -> str:
    s = str(exc).splitlines()[0] if str(exc) else ""
    return f"{type(exc).__name__}: {s[:120]}" if s else type(exc).__name__


class _RingWalker(_Walker):
    """Evaluate straight into a sympy ``PolyRing`` or ``FracField`` (no expression tree)."""

    def __init__(self, text, norm, where, ring, limits):
        limits = replace(limits, max_terms=max(limits.max_terms, len(text)))
        super().__init__(text, norm, where, {str(g) for g in ring.symbols}, {}, limits)
        self.ring = ring
        self.gen = {str(g): x for g, x in zip(ring.symbols, ring.gens)}

    def make_tuple(self, items):
        return tuple(items)

    def make_eq(self, a, b):
        try:
            return a - b
        except (TypeError, ValueError, ArithmeticError):
            raise FormulaError("Eq of non-ring values") from None

    def label(self, node):
        self.fail(node, "a label is not a ring element")

    def key(self, node):
        return self.value(node)

    def value(self, node):
        return self.expr(node)[0]

    def number(self, q):
        return self.ring(sp.Rational(q.numerator, q.denominator))

    def neg(self, a):
        return -a

    def constant(self, node, name):
        self.fail(node, f"{name!r} is not in the ring")

    def symbol(self, node, name):
        if not _RING_NAME.match(name):
            self.fail(node, f"name {name!r} is not allowed (ASCII letters, digits, _)")
        if name not in self.gen:
            self.fail(node, self.undeclared(name))
        return self.gen[name], Size(num=Poly(1, 1), names=frozenset({name}))

    def undeclared(self, name):
        close = difflib.get_close_matches(name, list(self.gen), n=1, cutoff=0.5)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        return f"unknown symbol {name!r}{hint}; the ring has {', '.join(self.gen)}"

    def fold(self, first, steps):
        acc = first
        for node, op, b in steps:
            try:
                if op is ast.Add:
                    acc = acc + b
                elif op is ast.Sub:
                    acc = acc - b
                elif op is ast.Mult:
                    acc = acc * b
                else:
                    acc = acc / b
            except ZeroDivisionError:
                self.fail(node, "division by zero")
            except Exception as exc:  # noqa: BLE001 — ExactQuotientFailed, CoercionFailed, …
                self.fail(node, f"not an element of the ring: {_short(exc)}")
        return acc

    def pow_value(self, node, a, b, sb):
        e = sb.value
        if e is None or e.denominator != 1:
            self.fail(node.right, "the exponent of a ring element must be an integer")
        e = int(e)
        try:
            if e < 0:
                return self.ring.one / a ** (-e)
            return a**e
        except ZeroDivisionError:
            self.fail(node, "division by zero")
        except Exception as exc:  # noqa: BLE001 — sympy's rings raise several types
            self.fail(node, f"not an element of the ring: {_short(exc)}")

    def v_Call(self, node):
        name = node.func.id if isinstance(node.func, ast.Name) else None
        if name in ("Symbol", "Rational"):
            return super().v_Call(node)
        self.fail(node, f"{name or 'this call'!r} is not allowed in a ring element")


# --- the entry points ---------------------------------------------------------------------------


def _run(walker: _Walker, tree):
    try:
        return walker.top(tree)
    except FormulaError:
        raise
    except RecursionError:
        raise FormulaError("formula nested too deeply") from None
    except MemoryError:
        raise FormulaError("formula too large (out of memory)") from None
    except (ArithmeticError, TypeError, ValueError, AttributeError) as exc:
        raise FormulaError(f"cannot read this formula: {_short(exc)}") from None


def parse_formula(
    text: str,
    symbols: Iterable[str] | None = None,
    functions: Mapping[str, Callable] | None = None,
    max_length: int | None = None,
    limits: Limits = LIMITS,
    read: bool = False,
) -> sp.Basic:
    """Parse a typed formula (the grammar of the module docstring) into SymPy, never as code.

    ``symbols``: the declared names; any other name is a FormulaError naming the declared names
    and the closest match.  Without a list, any ASCII identifier that is not a function or
    constant becomes a symbol.  ``functions``: extra functions by name (1 to 8 arguments; the
    application is an atom, its arguments bounded like any part).
    """
    allowed = None if symbols is None else {ALIASES.get(s, s) for s in symbols}
    funcs = dict(FUNCTIONS)
    if functions:
        funcs.update(functions)
    tree, text, norm, where = _tree(text, max_length or limits.max_length)
    return _run(_Walker(text, norm, where, allowed, funcs, limits, read), tree)


def read_formula(text: str, symbols: Iterable[str] | None = None) -> sp.Basic:
    """Read back any formula string symtop writes (the JSON of ``symtop verify --json`` and of
    the report: printed and corrected formulas, certificate targets, generators, cofactors,
    residues, points) — safely: the restricted grammar of this module, plus the elliptic
    functions ``sn(u, m)``, ``cn(u, m)``, ``dn(u, m)``; never ``eval``.

        >>> read_formula("Tuple(Eq(Symbol('zeta'), M1^2 - 1/2))")
        (Eq(zeta, M1**2 - 1/2),)

    ``symbols``: the declared names (optional), as in :func:`parse_formula`.
    """
    return parse_formula(text, symbols, functions=_elliptic(), read=True)


def parse_in_ring(text: str, ring, max_length: int | None = None, limits: Limits = RING_LIMITS):
    """Parse ``text`` straight into an element of a sympy ``PolyRing`` or ``FracField``.

    For certificates: no expression tree is built, so re-checking a polynomial of
    thousands of terms takes milliseconds.  Only numbers, the ring's generator names
    (also as ``Symbol('name')``), ``Rational(p, q)``, ``+ - * / **``, ``Eq`` and ``Tuple``
    (at the top level) are accepted; ``Eq(a, b)`` gives ``a - b`` and ``Tuple(…)`` a Python
    tuple.  Sizes are bounded by :data:`RING_LIMITS`.
    """
    tree, text, norm, where = _tree(text, max_length or limits.max_length)
    return _run(_RingWalker(text, norm, where, ring, limits), tree)


def parse_polynomial(text: str, ring):
    """Parse ``text`` into an element of the sympy ``PolyRing`` ``ring``.

    Errors name the unknown symbol, or the non-polynomial part.
    """
    from symtop.algebra.rings import to_poly

    names = [str(s) for s in ring.symbols]
    expr = parse_formula(text, names)
    if isinstance(expr, sp.Equality):
        expr = expr.lhs - expr.rhs
    if not isinstance(expr, sp.Expr):
        raise FormulaError(f"not a polynomial: {type(expr).__name__}")
    try:
        return to_poly(expr, ring)
    except ValueError as exc:
        raise FormulaError(str(exc)) from None


DEFAULT_SYMBOLS = PHASE
