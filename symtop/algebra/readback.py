"""The read-back grammar of :func:`symtop.algebra.parse.read_formula` (split out of
:mod:`symtop.algebra.parse`): matrices, conditions (ranges), intervals and their bounds, and a
certificate's unevaluated constructions (``bracket``, ``subs``, …).

:class:`_ReadBack` is a mixin of the parser's walker (``symtop.algebra.parse._Walker``), which
supplies ``fail``, ``finish``, ``expr``, ``_is_call``, ``value`` and ``atoms``; the walker
reaches these methods only when reading back (``read=True``).  Sets, labels and keys are
dispatched by the walker itself.  Nothing here evaluates text.
"""

from __future__ import annotations

import ast

import sympy as sp

from symtop.algebra.limits import Poly, Size

__all__ = ["MAX_ENTRIES"]

MAX_ENTRIES = 10_000  # entries of a Matrix (read_formula)
_COMPARE = {ast.Lt: sp.Lt, ast.LtE: sp.Le, ast.Gt: sp.Gt, ast.GtE: sp.Ge}


class _ReadBack:
    """The read-back constructs of the walker (used by ``value``, ``v_Call`` when reading)."""

    def matrix(self, node):
        """``Matrix([[a, b], [c, d]])`` (rows of expressions, as SymPy prints a matrix) or
        ``Matrix([a, b])`` (a column): an immutable matrix of at most MAX_ENTRIES entries."""
        if len(node.args) != 1 or node.keywords or not isinstance(node.args[0], ast.List):
            self.fail(node, "Matrix takes one list of rows")
        rows = node.args[0].elts
        if not rows:
            self.fail(node, "an empty Matrix")
        table = [r.elts if isinstance(r, ast.List) else [r] for r in rows]
        if len({len(r) for r in table}) != 1 or not table[0]:
            self.fail(node, "the rows of a Matrix must have one length")
        if len(table) * len(table[0]) > MAX_ENTRIES:
            self.fail(node, f"a Matrix of more than {MAX_ENTRIES} entries")
        return sp.ImmutableMatrix([[self.finish(e, self.expr(e)[0]) for e in r] for r in table])

    def _is_condition(self, node) -> bool:
        return (
            isinstance(node, ast.Compare)
            or (isinstance(node, ast.BinOp) and isinstance(node.op, (ast.BitAnd, ast.BitOr)))
            or (isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.Invert))
            or any(self._is_call(node, f) for f in ("And", "Or", "Not", "Ne"))
            or (isinstance(node, ast.Constant) and isinstance(node.value, bool))
        )

    def condition(self, node):
        """A condition (a range): comparisons of expressions joined by ``&``, ``|``, ``~``,
        ``And``, ``Or``, ``Not``; ``Ne(a, b)``, ``Eq(a, b)``, ``True``, ``False``."""
        if isinstance(node, ast.Constant) and isinstance(node.value, bool):
            return sp.true if node.value else sp.false
        if isinstance(node, ast.Compare):
            if len(node.ops) != 1 or type(node.ops[0]) not in _COMPARE:
                self.fail(node, "only one comparison <, <=, >, >= at a time (join with &)")
            a = self.finish(node.left, self.expr(node.left)[0])
            b = self.finish(node.comparators[0], self.expr(node.comparators[0])[0])
            return _COMPARE[type(node.ops[0])](a, b, evaluate=False)
        if isinstance(node, ast.BinOp):
            join = sp.And if isinstance(node.op, ast.BitAnd) else sp.Or
            return join(self.condition(node.left), self.condition(node.right), evaluate=False)
        if isinstance(node, ast.UnaryOp):
            return sp.Not(self.condition(node.operand))
        if self._is_call(node, "Eq") or self._is_call(node, "Ne"):
            a, b = (self.finish(x, self.expr(x)[0]) for x in self._eq_args(node))
            return (sp.Eq if node.func.id == "Eq" else sp.Ne)(a, b, evaluate=False)
        if self._is_call(node, "Not"):
            if len(node.args) != 1 or node.keywords:
                self.fail(node, "Not takes one condition")
            return sp.Not(self.condition(node.args[0]))
        if self._is_call(node, "And") or self._is_call(node, "Or"):
            if not node.args or node.keywords:
                self.fail(node, f"{node.func.id} takes conditions")
            parts = [self.condition(a) for a in node.args]
            return (sp.And if node.func.id == "And" else sp.Or)(*parts, evaluate=False)
        self.fail(node, "not a condition (a comparison, Eq, Ne, And, Or, Not)")

    def interval(self, node):
        kind = node.func.attr if isinstance(node.func, ast.Attribute) else None
        nargs = 4 if kind is None else 2
        if node.keywords or not 2 <= len(node.args) <= nargs:
            self.fail(node, "Interval takes two bounds")
        a, b = (self.bound(x) for x in node.args[:2])
        flags = []
        for x in node.args[2:]:
            if not (isinstance(x, ast.Constant) and isinstance(x.value, bool)):
                self.fail(x, "Interval's flags are True or False")
            flags.append(x.value)
        try:
            if kind is None:
                return sp.Interval(a, b, *flags)
            return getattr(sp.Interval, kind)(a, b)
        except (TypeError, ValueError) as exc:
            self.fail(node, f"not an interval: {exc}")

    def bound(self, node):
        if isinstance(node, ast.Name) and node.id == "oo":
            return sp.oo
        if (
            isinstance(node, ast.UnaryOp)
            and isinstance(node.op, ast.USub)
            and isinstance(node.operand, ast.Name)
            and node.operand.id == "oo"
        ):
            return -sp.oo
        return self.finish(node, self.expr(node)[0])

    @staticmethod
    def _is_interval(node):
        if not isinstance(node, ast.Call):
            return False
        f = node.func
        if isinstance(f, ast.Name):
            return f.id == "Interval"
        return (
            isinstance(f, ast.Attribute)
            and isinstance(f.value, ast.Name)
            and f.value.id == "Interval"
            and f.attr in ("open", "Lopen", "Ropen")
        )

    def construction(self, node, name):
        """``bracket(f, g)``, ``subs(f, x, v)``, …: how a certificate states its computation
        (:mod:`symtop.algebra.recompute`), read as an unevaluated function application."""
        if not 1 <= len(node.args) <= 64:
            self.fail(node, f"{name} takes 1 to 64 arguments")
        args = [self.finish(a, self.expr(a)[0]) for a in node.args]
        self.atoms += 1
        size = Size(num=Poly(1, 1), names=frozenset({f"#{self.atoms}"}))
        return sp.Function(name)(*args), size
