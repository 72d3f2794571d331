"""Phase spaces as data: declared variables, parameters, LaTeX, Lie–Poisson structure, Casimirs.

A :class:`PhaseSpace` is the whole declaration a formula is read against.  Its
Lie–Poisson tensor is *linear*: every entry is ``{x_a, x_b} = Σ c · p · x_k`` with a
rational ``c``, an optional declared parameter ``p`` (κ) and a variable ``x_k``.  The
brackets of :mod:`symtop.bodies.brackets` are assembled from these structure constants.

The algebras (Def3 and the two-field extension):

* ``e3``     {M_i, M_j} = −ε_ijk M_k,  {M_i, γ_j} = −ε_ijk γ_k,  {γ_i, γ_j} = 0;
  Casimirs (M, γ), γ² (Def5).
* ``kappa``  the κ-bundle of Def3, {γ_i, γ_j} = −κ ε_ijk M_k with κ a declared parameter
  (default name ``kappa``) or a number; Casimirs (M, γ), γ² + κ M².
  ``so4`` is κ = 1, ``so31`` is κ = −1.
* ``e3xr3``  a top in two fields: M, α, β with {M_i, α_j} = −ε_ijk α_k,
  {M_i, β_j} = −ε_ijk β_k, {α, α} = {α, β} = {β, β} = 0; Casimirs α², β², (α, β).

>>> E = space("e3")
>>> E.variables
('M1', 'M2', 'M3', 'g1', 'g2', 'g3')
>>> R = E.ring()
>>> M1, M2, M3, g1, g2, g3 = R.gens
>>> E.bracket(M1, g2)
-g3
>>> T = space("e3xr3")
>>> T.latex["al1"], T.latex["be3"]
('\\\\alpha_1', '\\\\beta_3')
>>> R = T.ring()
>>> T.bracket(R.gens[0], R.gens[4])
-al3
"""

from __future__ import annotations

import keyword
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from fractions import Fraction
from functools import cache, cached_property, lru_cache

import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.rings import PolyRing

from symtop.bodies.brackets import LiePoisson, structure_constants

__all__ = [
    "ALGEBRAS",
    "E3",
    "E3XR3",
    "PhaseSpace",
    "default_latex",
    "space",
]

ALGEBRAS = ("e3", "so4", "so31", "kappa", "e3xr3")

_DEFAULT_VARIABLES = {
    "e3": ("M1", "M2", "M3", "g1", "g2", "g3"),
    "e3xr3": ("M1", "M2", "M3", "al1", "al2", "al3", "be1", "be2", "be3"),
}

_GREEK = {
    "g": r"\gamma",
    "gamma": r"\gamma",
    "al": r"\alpha",
    "alpha": r"\alpha",
    "be": r"\beta",
    "beta": r"\beta",
    "kappa": r"\varkappa",
    "lam": r"\lambda",
    "lambda": r"\lambda",
    "mu": r"\mu",
    "nu": r"\nu",
    "om": r"\omega",
    "omega": r"\omega",
    "th": r"\theta",
    "theta": r"\theta",
    "phi": r"\varphi",
    "psi": r"\psi",
    "eps": r"\varepsilon",
    "delta": r"\delta",
    "sigma": r"\sigma",
    "tau": r"\tau",
    "xi": r"\xi",
    "eta": r"\eta",
    "zeta": r"\zeta",
    "rho": r"\rho",
}
_SQUARES = {"k2": "k^2", "c2": "c^2", "h2": "h^2", "x2": "x^2"}


def default_latex(name: str) -> str:
    r"""The LaTeX of a declared name: ``g1`` → ``\gamma_1``, ``k2`` → ``k^2``, ``a1`` → ``a_1``.

    >>> default_latex("g1"), default_latex("k2"), default_latex("lam"), default_latex("x")
    ('\\gamma_1', 'k^2', '\\lambda', 'x')
    """
    if name in _SQUARES:
        return _SQUARES[name]
    m = re.fullmatch(r"([A-Za-z]+?)_?(\d+)", name)
    if m:
        stem, idx = m.groups()
        stem_tex = _GREEK.get(stem, stem if len(stem) == 1 else rf"\mathrm{{{stem}}}")
        return f"{stem_tex}_{{{idx}}}" if len(idx) > 1 else f"{stem_tex}_{idx}"
    if name in _GREEK and name not in ("g", "al", "be"):
        return _GREEK[name]
    return name if len(name) == 1 else rf"\mathrm{{{name}}}"


def _check_name(name: str, what: str) -> str:
    if not isinstance(name, str) or not name.isascii() or not name.isidentifier():
        raise ValueError(f"{what} {name!r} is not an ASCII identifier")
    if keyword.iskeyword(name) or name.startswith("_"):
        raise ValueError(f"{what} {name!r} is a Python keyword or private name")
    if name in ("I", "E", "pi", "S", "N", "O", "Q"):
        raise ValueError(f"{what} {name!r} clashes with a SymPy constant")
    return name


@cache
def _ring(names: tuple[str, ...], order: str, domain) -> PolyRing:
    return PolyRing(names, domain, order)


@dataclass(frozen=True)
class PhaseSpace:
    """A declared Lie–Poisson phase space (numpydoc-style summary below).

    Attributes
    ----------
    name : str
        What the space is called (``"e3"``, ``"so4"``, ``"so31"``, ``"kappa"``, ``"e3xr3"``).
    variables : tuple of str
        The phase variables, M first, then the field(s).
    parameters : tuple of str
        Declared parameters (inertia, κ, λ, …): constants of the flow.
    latex_pairs : tuple of (str, str)
        The LaTeX of every declared name (see :attr:`latex`).
    kappa : str or Fraction
        For the κ-bundle: a parameter name or a number (0 on e(3), e(3) ⊕ R³).
    """

    name: str
    variables: tuple[str, ...]
    parameters: tuple[str, ...] = ()
    latex_pairs: tuple[tuple[str, str], ...] = ()
    kappa: str | Fraction = Fraction(0)

    def __post_init__(self) -> None:
        for v in self.variables:
            _check_name(v, "variable")
        for p in self.parameters:
            _check_name(p, "parameter")
        names = self.variables + self.parameters
        if len(set(names)) != len(names):
            dup = sorted({n for n in names if names.count(n) > 1})
            raise ValueError(f"names declared twice: {dup}")
        if self.name not in ALGEBRAS:
            raise ValueError(f"unknown algebra {self.name!r}; known: {', '.join(ALGEBRAS)}")
        n = 9 if self.name == "e3xr3" else 6
        if len(self.variables) != n:
            raise ValueError(f"{self.name} has {n} variables, {len(self.variables)} given")
        if isinstance(self.kappa, str) and self.kappa not in self.parameters:
            raise ValueError(f"kappa {self.kappa!r} is not a declared parameter")

    # -- declarations ---------------------------------------------------------------------
    @property
    def names(self) -> tuple[str, ...]:
        """Every declared name: variables, then parameters."""
        return self.variables + self.parameters

    @property
    def latex(self) -> dict[str, str]:
        """LaTeX of every declared name (γ₁ is ``\\gamma_1``, k² is ``k^2``)."""
        out = {n: default_latex(n) for n in self.names}
        out.update(dict(self.latex_pairs))
        return out

    @cached_property
    def symbols(self) -> dict[str, sp.Symbol]:
        """SymPy symbols of the declared names."""
        return {n: sp.Symbol(n) for n in self.names}

    @property
    def M(self) -> tuple[str, str, str]:
        """Names of the angular momentum."""
        return self.variables[:3]

    @property
    def fields(self) -> tuple[tuple[str, str, str], ...]:
        """Names of the field vector(s): (γ,) or (α, β)."""
        v = self.variables
        return tuple(tuple(v[i : i + 3]) for i in range(3, len(v), 3))

    # -- structure ------------------------------------------------------------------------
    @cached_property
    def structure(self) -> tuple[tuple[int, int, Fraction, str | None, int], ...]:
        """Structure constants: entries ``(a, b, c, p, k)`` with a < b, meaning that
        ``{x_a, x_b}`` contains ``c · p · x_k`` (``p`` a parameter name, or None for 1).
        Indices are positions in :attr:`variables`."""
        kap = 0 if self.name == "e3xr3" else self.kappa
        return structure_constants(len(self.variables), kap)

    @cached_property
    def casimirs(self) -> tuple[sp.Expr, ...]:
        """The Casimir functions (SymPy expressions in the declared symbols)."""
        S = self.symbols
        M = [S[n] for n in self.M]
        F = [[S[n] for n in f] for f in self.fields]

        def dot(u, v):
            return sum((a * b for a, b in zip(u, v)), sp.Integer(0))

        if self.name == "e3xr3":
            a, b = F
            return (dot(a, a), dot(b, b), dot(a, b))
        g = F[0]
        k = S[self.kappa] if isinstance(self.kappa, str) else sp.Rational(self.kappa)
        return (dot(M, g), dot(g, g) + k * dot(M, M))

    # -- rings ----------------------------------------------------------------------------
    def ring(self, extra: Iterable[str] = (), order: str = "lex", domain=QQ) -> PolyRing:
        """The polynomial ring over ``domain`` with the variables first, then the
        parameters, then ``extra`` (cached: the same arguments give the same ring)."""
        extra = tuple(str(e) for e in extra)
        clash = set(extra) & set(self.names)
        if clash:
            raise ValueError(f"extra names already declared: {sorted(clash)}")
        return _ring(self.names + extra, str(order), domain)

    def poisson(self, R=None):
        """The :class:`~symtop.bodies.brackets.LiePoisson` bracket of this space on ``R``."""
        return _engine(self, self.ring() if R is None else R)

    def gens(self, R) -> tuple:
        """The generators of ``R`` that are this space's variables (in declared order)."""
        names = [str(s) for s in R.symbols]
        return tuple(R.gens[names.index(v)] for v in self.variables)

    def casimirs_in(self, R) -> tuple:
        """The Casimirs as elements of ``R``."""
        return tuple(R.from_expr(c) if not c.is_Number else R(c) for c in self.casimirs)

    # -- brackets on ring elements --------------------------------------------------------
    def bracket(self, f, g):
        """{f, g} for elements of one ring holding the declared names."""
        return self.poisson(f.ring if hasattr(f, "ring") else g.ring).bracket(f, g)

    def vector_field(self, H) -> tuple:
        """ẋ_a = {x_a, H} for every variable (Def2)."""
        return self.poisson(H.ring).vector_field(H)

    def derivative(self, F, H):
        """dF/dt = {F, H} along the flow of H."""
        return self.bracket(F, H)

    # -- reading formulas -----------------------------------------------------------------
    def parse(self, text: str) -> sp.Expr:
        """Read ``text`` with the restricted parser against the declared names only.

        An undeclared name (``M_1``, ``G2``, a Cyrillic ``М1``, a Python keyword, a letter
        that NFKC would fold into a declared one) raises ``FormulaError`` naming the declared
        names and the closest one.

        >>> space("e3").parse("M_1*g2")
        Traceback (most recent call last):
        ...
        symtop.algebra.parse.FormulaError: 'M_1' in 'M_1*g2' is undeclared; closest declared name: M1; declared names: M1, M2, M3, g1, g2, g3
        """
        from symtop.algebra.parse import FormulaError, parse_formula

        if isinstance(text, str) and self.undeclared(text):
            raise FormulaError(self.explain(text))
        try:
            return parse_formula(text, symbols=self.names)
        except FormulaError as exc:
            raise FormulaError(self.explain(text, str(exc))) from None

    def undeclared(self, text: str) -> list[str]:
        """The identifiers of ``text`` (as written, before any Unicode folding) that are not
        declared here, nor functions or constants the parser knows."""
        from symtop.algebra.parse import ALIASES, CONSTANTS, FUNCTIONS

        known = set(self.names) | set(FUNCTIONS) | set(CONSTANTS) | {"Symbol"}
        return [
            n for n in _IDENT.findall(text) if n not in known and ALIASES.get(n) not in self.names
        ]

    def explain(self, text: str, message: str = "") -> str:
        """An error message for ``text``: the first undeclared name, the closest declared one
        and the declared names (or ``message`` with the declared names)."""
        declared = ", ".join(self.names)
        bad = self.undeclared(text) if isinstance(text, str) else []
        if not bad:
            return f"{message} (declared names: {declared})"
        name = bad[0]
        near = self.closest(name)
        hint = f"; closest declared name: {near}" if near else ""
        what = "a Python keyword, not a declared name" if keyword.iskeyword(name) else "undeclared"
        return f"{name!r} in {text!r} is {what}{hint}; declared names: {declared}"

    def closest(self, name: str) -> str | None:
        """The declared name closest to ``name`` (for error messages)."""
        import difflib
        import unicodedata

        folded = unicodedata.normalize("NFKD", name)
        folded = "".join(_LOOKALIKE.get(ch, ch) for ch in folded)
        folded = folded.replace("_", "")
        if folded in self.names:
            return folded
        m = difflib.get_close_matches(folded, self.names, n=1, cutoff=0.4)
        if not m:
            m = difflib.get_close_matches(folded.lower(), [n.lower() for n in self.names], 1, 0.4)
            if m:
                return next(n for n in self.names if n.lower() == m[0])
        return m[0] if m else None

    def __str__(self) -> str:
        return f"{self.name}[{', '.join(self.variables)}; {', '.join(self.parameters)}]"


_IDENT = re.compile(r"(?<![\w.])[^\W\d]\w*")


@lru_cache(maxsize=256)
def _engine(S: PhaseSpace, R) -> LiePoisson:
    """One bracket engine per (space, ring): its grouped structure is built once."""
    return LiePoisson(R, space=S)


# Cyrillic and Greek letters that look like Latin ones (for "closest match" messages).
_LOOKALIKE = {
    "М": "M",
    "м": "m",
    "А": "A",
    "а": "a",
    "В": "B",
    "Е": "E",
    "е": "e",
    "К": "K",
    "к": "k",
    "Н": "H",
    "О": "O",
    "о": "o",
    "Р": "P",
    "р": "p",
    "С": "C",
    "с": "c",
    "Т": "T",
    "Х": "X",
    "х": "x",
    "у": "y",
    "γ": "g",
    "Γ": "g",
    "G": "g",
    "α": "al",
    "β": "be",
    "κ": "kappa",
    "λ": "lam",
    "μ": "mu",
}


def space(
    algebra: str = "e3",
    variables: Iterable[str] | None = None,
    parameters: Iterable[str] = (),
    latex: Mapping[str, str] | None = None,
    kappa: str | int | Fraction | None = None,
) -> PhaseSpace:
    """Declare a phase space.

    Parameters
    ----------
    algebra : {"e3", "so4", "so31", "kappa", "e3xr3"}
    variables : names of the phase variables (default: M1 M2 M3 g1 g2 g3, or for
        ``e3xr3`` M1 M2 M3 al1 al2 al3 be1 be2 be3); M first, then the field(s).
    parameters : declared parameter names.
    latex : LaTeX for any declared name (the rest get :func:`default_latex`).
    kappa : for ``kappa``: a parameter name (default ``"kappa"``, declared if missing) or a
        number; ``so4``/``so31`` fix κ = 1/−1.

    >>> space("kappa").parameters
    ('kappa',)
    >>> space("kappa", kappa=-1).kappa
    Fraction(-1, 1)
    """
    if algebra not in ALGEBRAS:
        raise ValueError(f"unknown algebra {algebra!r}; known: {', '.join(ALGEBRAS)}")
    base = "e3xr3" if algebra == "e3xr3" else "e3"
    variables = tuple(_DEFAULT_VARIABLES[base] if variables is None else variables)
    parameters = tuple(parameters)
    k: str | Fraction = Fraction(0)
    if algebra == "so4":
        k = Fraction(1)
    elif algebra == "so31":
        k = Fraction(-1)
    elif algebra == "kappa":
        kk = "kappa" if kappa is None else kappa
        if isinstance(kk, str):
            try:
                k = Fraction(kk)
            except ValueError:
                k = _check_name(kk, "kappa")
                if k not in parameters:
                    parameters = parameters + (k,)
        else:
            k = Fraction(kk)
    if kappa is not None and algebra != "kappa":
        raise ValueError(f"kappa is fixed by the algebra {algebra!r}; use algebra='kappa'")
    pairs = tuple(sorted((latex or {}).items()))
    unknown = [n for n, _ in pairs if n not in variables + parameters]
    if unknown:
        raise ValueError(f"LaTeX given for undeclared names {unknown}")
    return PhaseSpace(algebra, variables, parameters, pairs, k)


E3 = space("e3")
E3XR3 = space("e3xr3")
