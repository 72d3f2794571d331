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

from .rings import PHASE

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
    "gamma1": "g1", "gamma2": "g2", "gamma3": "g3",
    "γ1": "g1", "γ2": "g2", "γ3": "g3",
    "mu": "mu", "μ": "mu", "κ": "kappa",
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
) -> sp.Expr:
    """Parse ``text`` into a SymPy object without evaluating it as code.

    ``symbols``: the names allowed (default: the phase variables and any
    identifier made of letters and digits that is not a Python keyword).  With an
    explicit list, any other name is an error.
    """
    if not isinstance(text, str):
        raise FormulaError(f"expected a string, got {type(text).__name__}")
    if len(text) > MAX_LENGTH:
        raise FormulaError(f"formula longer than {MAX_LENGTH} characters")
    allowed = None if symbols is None else {ALIASES.get(s, s) for s in symbols}
    funcs = dict(FUNCTIONS)
    if functions:
        funcs.update(functions)
    try:
        # '^' is power, as in LaTeX (Python's '^' has the wrong precedence)
        tree = ast.parse(text.strip().replace("^", "**"), mode="eval")
    except SyntaxError as exc:
        raise FormulaError(f"cannot parse {text!r}: {exc.msg}") from None
    return _Walker(allowed, funcs).visit(tree.body)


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
        a, b = self.visit(node.left), self.visit(node.right)
        if op is ast.Pow:
            if b.is_Number and abs(b) > MAX_EXPONENT:
                raise FormulaError(f"exponent {b} larger than {MAX_EXPONENT}")
            return a**b
        return _BINOPS[op](a, b)

    def v_Call(self, node):
        if not isinstance(node.func, ast.Name):
            raise FormulaError("only plain function names may be called")
        name = node.func.id
        if name == "Symbol":  # Symbol('gamma'): how symtop prints names SymPy also uses
            if (len(node.args) != 1 or node.keywords or not isinstance(node.args[0], ast.Constant)
                    or not isinstance(node.args[0].value, str)):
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


def parse_polynomial(text: str, ring):
    """Parse ``text`` into an element of the sympy ``PolyRing`` ``ring``.

    Errors name the unknown symbol, or the non-polynomial part.
    """
    from .rings import to_poly

    names = [str(s) for s in ring.symbols]
    expr = parse_formula(text, names)
    if isinstance(expr, sp.Equality):
        expr = expr.lhs - expr.rhs
    try:
        return to_poly(expr, ring)
    except ValueError as exc:
        raise FormulaError(str(exc)) from None


DEFAULT_SYMBOLS = PHASE
