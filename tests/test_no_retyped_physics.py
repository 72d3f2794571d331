"""No retyped physics (issue 13 item 2): Kovalevskaya's and Goryachev–Chaplygin's H and
integrals are written once, in :mod:`symtop.bodies.tops`; every other module asks the body.

The scan is over the source of every module of the package.  Each arithmetic expression
(an ``ast.BinOp`` subtree, and every string constant that parses as one, docstrings
excepted) is read as a polynomial with its names as indeterminates (calls and subscripts
become opaque indeterminates), expanded, and compared with the bodies' polynomials by a
fingerprint that does not depend on the names: the multiset of (coefficient, sorted
exponents) of its terms.  So ``(m1**2 + m2**2 + 2*m3**2)/2 - X*G1`` is found whatever the
letters.  The paper's *printed* formulas are exempt: arguments of ``Formula(...)`` and of
``<formula>.replace(...)`` are transcriptions of the paper, which is what is being checked.
"""

from __future__ import annotations

import ast
import pathlib
import warnings
from collections import Counter

import pytest
import sympy as sp

from symtop.bodies import tops

ROOT = pathlib.Path(__file__).resolve().parents[1] / "symtop"
HOME = ROOT / "bodies" / "tops.py"
MAX_NODES = 80

#: Sites not yet moved to the bodies, per module (a ratchet: a count may only go down;
#: a module not listed must have none).  Empty: every module asks the bodies.
KNOWN: dict[str, int] = {}


def _targets() -> dict[tuple, str]:
    out = {}
    for x in ("x", 1):
        k = tops.kovalevskaya(x)
        g = tops.goryachev_chaplygin(x)
        for name, p in (
            (f"Kovalevskaya H (x = {x})", k.H),
            (f"Kovalevskaya F3 (x = {x})", k.integrals["F3"]),
            (f"Goryachev–Chaplygin H (x = {x})", g.H),
            (f"Goryachev–Chaplygin F (x = {x})", g.integrals["F"]),
        ):
            out[_fingerprint_poly(p.as_expr())] = name
    return out


def _fingerprint_poly(e: sp.Expr) -> tuple | None:
    e = sp.expand(e)
    syms = sorted(e.free_symbols, key=str)
    if not syms:
        return None
    try:
        P = sp.Poly(e, *syms)
    except sp.PolynomialError:
        return None
    return tuple(sorted((str(c), tuple(sorted(m for m in mon if m))) for mon, c in P.terms()))


class _ToSympy(ast.NodeVisitor):
    def __init__(self):
        self.opaque: dict[str, sp.Symbol] = {}

    def generic_visit(self, node):
        key = ast.dump(node)
        return self.opaque.setdefault(key, sp.Symbol(f"_o{len(self.opaque)}"))

    def visit_Name(self, node):
        return sp.Symbol("n_" + node.id)

    def visit_Attribute(self, node):
        return sp.Symbol("a_" + ast.unparse(node).replace(".", "_"))

    def visit_Constant(self, node):
        v = node.value
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            return self.generic_visit(node)
        return sp.Rational(repr(v)) if isinstance(v, float) else sp.Integer(v)

    def visit_UnaryOp(self, node):
        v = self.visit(node.operand)
        return -v if isinstance(node.op, ast.USub) else v

    def visit_BinOp(self, node):
        a, b = self.visit(node.left), self.visit(node.right)
        if isinstance(node.op, ast.Add):
            return a + b
        if isinstance(node.op, ast.Sub):
            return a - b
        if isinstance(node.op, ast.Mult):
            return a * b
        if isinstance(node.op, ast.Div) and b.is_Number and b != 0:
            return a / b
        if isinstance(node.op, ast.Pow) and b.is_Integer and 0 <= b <= 6:
            return a**b
        return self.generic_visit(node)


def _size(node) -> int:
    return sum(1 for _ in ast.walk(node))


def _exempt_nodes(tree) -> set[int]:
    """ids of nodes inside Formula(...) or <x>.replace(...) arguments, and docstrings."""
    out: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            f = node.func
            name = (
                f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else ""
            )
            if name in ("Formula", "replace"):
                for arg in [*node.args, *(k.value for k in node.keywords)]:
                    out |= {id(n) for n in ast.walk(arg)}
        if isinstance(node, (ast.Module, ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
                out.add(id(body[0].value))
    return out


def _candidates(tree):
    exempt = _exempt_nodes(tree)
    for node in ast.walk(tree):
        if id(node) in exempt:
            continue
        if isinstance(node, ast.BinOp) and _size(node) <= MAX_NODES:
            if any(isinstance(n, ast.Pow) for n in ast.walk(node)):
                yield node.lineno, node
        elif isinstance(node, ast.Constant) and isinstance(node.value, str):
            text = node.value
            if "**" in text and len(text) < 400:
                try:
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore")
                        sub = ast.parse(text.replace("^", "**"), mode="eval").body
                except SyntaxError:
                    continue
                if isinstance(sub, ast.BinOp) and _size(sub) <= MAX_NODES:
                    yield node.lineno, sub


def scan_source(source: str, targets: dict | None = None) -> list[tuple[int, str]]:
    """(line, which body polynomial) for every retyped H or integral in ``source``."""
    targets = targets if targets is not None else _targets()
    tree = ast.parse(source)
    found = []
    for line, node in _candidates(tree):
        try:
            e = _ToSympy().visit(node)
        except (RecursionError, ValueError, TypeError):
            continue
        if not isinstance(e, sp.Expr) or len(e.free_symbols) < 3:
            continue
        fp = _fingerprint_poly(e)
        if fp in targets:
            found.append((line, targets[fp]))
    return sorted(set(found))


def _modules():
    return sorted(p for p in ROOT.rglob("*.py") if p != HOME)


@pytest.fixture(scope="module")
def targets():
    return _targets()


def test_the_scan_finds_a_retyped_body_whatever_the_letters(targets):
    """The check can fail: retyped H and F3 in other letters, and a level H − h, are found."""
    src = (
        "def f(m1, m2, m3, G1, G2, X, h):\n"
        "    H = (m1**2 + m2**2 + 2 * m3**2) / 2 - X * G1\n"
        "    F3 = ((m1**2 - m2**2) / 2 + X * G1) ** 2 + (m1 * m2 + X * G2) ** 2\n"
        "    lev = (m1**2 + m2**2 + 4 * m3**2) / 2 - G1 - h\n"
        "    s = '((M1**2 - M2**2)/2 + x*g1)**2 + (M1*M2 + x*g2)**2'\n"
        "    return H, F3, lev, s\n"
    )
    hits = scan_source(src, targets)
    assert {line for line, _ in hits} == {2, 3, 4, 5}, hits
    # the printed formula of a claim is exempt, and so is asking the body
    ok = (
        "P = Formula(H=(M1**2 + M2**2 + 2 * M3**2) / 2 - x * g1)\n"
        "Q = P.replace(H=(M1**2 + M2**2 + 4 * M3**2) / 2 - x * g1)\n"
        "H = kovalevskaya(1).evaluate(y)['H']\n"
        "G = (M1**2 + M2**2 + 3 * M3**2) / 2 - x * g1\n"  # another body: not Kovalevskaya's
    )
    assert scan_source(ok, targets) == []


def test_no_module_retypes_a_body(targets):
    counts: Counter = Counter()
    report = []
    for path in _modules():
        rel = str(path.relative_to(ROOT.parent))
        for line, what in scan_source(path.read_text(encoding="utf-8"), targets):
            counts[rel] += 1
            report.append(f"{rel}:{line}: {what}")
    over = {m: n for m, n in counts.items() if n > KNOWN.get(m, 0)}
    assert not over, "retyped physics (ask symtop.bodies.tops instead):\n" + "\n".join(report)
