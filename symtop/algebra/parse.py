"""A restricted formula parser: Python's ``ast`` walked against a whitelist.

User text is never evaluated (``sympify``/``parse_expr`` call ``eval``).  The
parser accepts numbers, whitelisted names and functions, ``+ - * / ** ^``,
unary signs and ``Eq(a, b)``; everything else is rejected with a message
naming what was refused.  Decimal literals become exact rationals.
"""

from __future__ import annotations

import ast
from collections.abc import Iterable, Mapping

import sympy as sp

from symtop.algebra.rings import PHASE

MAX_LENGTH = 20_000
MAX_EXPONENT = 200


class FormulaError(ValueError):
    """The text is not a formula symtop accepts."""


FUNCTIONS: Mapping[str, object] = {
    "sqrt": sp.sqrt,
    "Rational": sp.Rational,
    "sin": sp.sin,
    "cos": sp.cos,
    "tan": sp.tan,
    "sinh": sp.sinh,
    "cosh": sp.cosh,
    "tanh": sp.tanh,
    "exp": sp.exp,
    "log": sp.log,
    "Abs": sp.Abs,
    "Eq": sp.Eq,
    "Tuple": sp.Tuple,
}
CONSTANTS: Mapping[str, sp.Expr] = {"I": sp.I, "pi": sp.pi, "E": sp.E}
ALIASES = {
    "gamma1": "g1",
    "gamma2": "g2",
    "gamma3": "g3",
    "γ1": "g1",
    "γ2": "g2",
    "γ3": "g3",
    "mu": "mu",
    "μ": "mu",
    "κ": "kappa",
}

_BINOPS = {
    ast.Add: lambda a, b: a + b,
    ast.Sub: lambda a, b: a - b,
    ast.Mult: lambda a, b: a * b,
    ast.Div: lambda a, b: a / b,
    ast.Pow: None,
}


def parse_formula(
    text: str,
    symbols: Iterable[str] | None = None,
    functions: Mapping[str, object] | None = None,
    max_length: int = MAX_LENGTH,
) -> sp.Expr:
    """Parse ``text`` into a SymPy object without evaluating it as code.

    ``symbols``: the names allowed (default: the phase variables and any
    identifier made of letters and digits that is not a Python keyword).  With an
    explicit list, any other name is an error.
    """
    allowed = None if symbols is None else {ALIASES.get(s, s) for s in symbols}
    funcs = dict(FUNCTIONS)
    if functions:
        funcs.update(functions)
    return _Walker(allowed, funcs).visit(_tree(text, max_length))


def _tree(text, max_length):
    if not isinstance(text, str):
        raise FormulaError(f"expected a string, got {type(text).__name__}")
    if len(text) > max_length:
        raise FormulaError(f"formula longer than {max_length} characters")
    try:
        # '^' is power, as in LaTeX (Python's '^' has the wrong precedence)
        return ast.parse(text.strip().replace("^", "**"), mode="eval").body
    except (SyntaxError, RecursionError, MemoryError) as exc:
        raise FormulaError(
            f"cannot parse {text[:80]!r}: {getattr(exc, 'msg', type(exc).__name__)}"
        ) from None


def parse_in_ring(text: str, ring, max_length: int = 50_000_000):
    """Parse ``text`` straight into an element of a sympy ``PolyRing`` or ``FracField``.

    For certificates: no expression tree is built, so re-checking a polynomial of
    thousands of terms takes milliseconds.  Only numbers, the ring's generator names
    (also as ``Symbol('name')``), ``Rational(p, q)``, ``+ - * / **``, ``Eq`` and ``Tuple``
    are accepted; ``Eq(a, b)`` gives ``a - b`` and ``Tuple(…)`` a Python tuple.
    """
    return _RingWalker(ring).visit(_tree(text, max_length))


class _Walker:
    def __init__(self, allowed, funcs):
        self.allowed = allowed
        self.funcs = funcs
        self.cache: dict[str, sp.Symbol] = {}

    def visit(self, node):
        method = getattr(self, "v_" + type(node).__name__, None)
        if method is None:
            raise FormulaError(f"{type(node).__name__} is not allowed in a formula")
        return method(node)

    def v_Constant(self, node):
        v = node.value
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise FormulaError(f"constant {v!r} is not a number")
        if isinstance(v, float):
            return sp.Rational(repr(v))
        return sp.Integer(v)

    def v_Name(self, node):
        name = ALIASES.get(node.id, node.id)
        if name in CONSTANTS:
            return CONSTANTS[name]
        if name in self.funcs:
            raise FormulaError(f"function {name!r} used without arguments")
        if name.startswith("_"):
            raise FormulaError(f"name {node.id!r} is not allowed")
        if self.allowed is not None and name not in self.allowed:
            raise FormulaError(
                f"unknown symbol {node.id!r}; allowed: {', '.join(sorted(self.allowed))}"
            )
        return self.cache.setdefault(name, sp.Symbol(name))

    def v_UnaryOp(self, node):
        val = self.visit(node.operand)
        if isinstance(node.op, ast.USub):
            return -val
        if isinstance(node.op, ast.UAdd):
            return val
        raise FormulaError(f"operator {type(node.op).__name__} is not allowed")

    def v_BinOp(self, node):
        op = type(node.op)
        if op not in _BINOPS:
            raise FormulaError(f"operator {op.__name__} is not allowed")
        if op in (ast.Add, ast.Sub):
            # walk the left spine of a long sum iteratively (no recursion limit on big polynomials)
            terms = []
            while isinstance(node, ast.BinOp) and isinstance(node.op, (ast.Add, ast.Sub)):
                terms.append((isinstance(node.op, ast.Sub), node.right))
                node = node.left
            acc = self.visit(node)
            for neg, t in reversed(terms):
                v = self.visit(t)
                acc = acc - v if neg else acc + v
            return acc
        a, b = self.visit(node.left), self.visit(node.right)
        if op is ast.Pow:
            return self.power(a, b)
        return _BINOPS[op](a, b)

    def power(self, a, b):
        if b.is_Number and abs(b) > MAX_EXPONENT:
            raise FormulaError(f"exponent {b} larger than {MAX_EXPONENT}")
        return a**b

    def v_Call(self, node):
        if not isinstance(node.func, ast.Name):
            raise FormulaError("only plain function names may be called")
        name = node.func.id
        if name == "Symbol":  # Symbol('gamma'): how symtop prints names SymPy also uses
            if (
                len(node.args) != 1
                or node.keywords
                or not isinstance(node.args[0], ast.Constant)
                or not isinstance(node.args[0].value, str)
            ):
                raise FormulaError("Symbol takes one string argument")
            return self.v_Name(ast.Name(id=node.args[0].value))
        if name not in self.funcs:
            raise FormulaError(
                f"function {name!r} is not allowed; allowed: {', '.join(sorted(self.funcs))}"
            )
        if node.keywords:
            raise FormulaError("keyword arguments are not allowed")
        args = [self.visit(a) for a in node.args]
        return self.funcs[name](*args)


class _RingWalker(_Walker):
    def __init__(self, ring):
        super().__init__({str(g) for g in ring.symbols}, {})
        self.ring = ring
        self.gen = {str(g): x for g, x in zip(ring.symbols, ring.gens)}

    def v_Constant(self, node):
        return self.ring(super().v_Constant(node))

    def v_Name(self, node):
        name = ALIASES.get(node.id, node.id)
        if name not in self.gen:
            raise FormulaError(f"unknown symbol {node.id!r}; the ring has {', '.join(self.gen)}")
        return self.gen[name]

    def power(self, a, b):
        num = getattr(b, "numer", b)  # FracElement → its numerator (the exponent is a constant)
        if not num.is_ground or not getattr(b, "denom", num.ring.one).is_ground:
            raise FormulaError("exponent must be a number")
        e = num.LC / getattr(b, "denom", num.ring.one).LC
        if getattr(e, "denominator", 1) != 1 or abs(e) > 10_000:
            raise FormulaError(f"exponent {e} is not a small integer")
        e = int(e)
        if e < 0:
            return self.ring.one / a ** (-e)
        return a**e

    def v_Call(self, node):
        name = node.func.id if isinstance(node.func, ast.Name) else None
        if name == "Symbol":
            return super().v_Call(node)
        if node.keywords:
            raise FormulaError("keyword arguments are not allowed")
        args = [self.visit(a) for a in node.args]
        if name == "Rational" and len(args) == 2:
            return args[0] / args[1]
        if name == "Eq" and len(args) == 2:
            return args[0] - args[1]
        if name == "Tuple":
            return tuple(args)
        raise FormulaError(f"{name!r} is not allowed in a ring element")


def parse_polynomial(text: str, ring):
    """Parse ``text`` into an element of the sympy ``PolyRing`` ``ring``.

    Errors name the unknown symbol, or the non-polynomial part.
    """
    from symtop.algebra.rings import to_poly

    names = [str(s) for s in ring.symbols]
    expr = parse_formula(text, names)
    if isinstance(expr, sp.Equality):
        expr = expr.lhs - expr.rhs
    try:
        return to_poly(expr, ring)
    except ValueError as exc:
        raise FormulaError(str(exc)) from None


DEFAULT_SYMBOLS = PHASE
