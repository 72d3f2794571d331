"""The :class:`Top` data type (split out of :mod:`symtop.bodies.tops`, which writes every top).

A :class:`Top` is a phase space (:mod:`symtop.bodies.spaces`), a Hamiltonian H, its
additional integrals (with the Casimir levels on which each holds) and named quantities,
all elements of one sparse polynomial ring ``top.ring()`` (variables first, then the
parameters).  The conventions and the builders of the tops are in :mod:`symtop.bodies.tops`.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction

import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.rings import PolyElement, PolyRing

from symtop.bodies.brackets import LiePoisson
from symtop.bodies.spaces import PhaseSpace, space

__all__ = ["Top"]


class _RingAccess:
    """``top.ring``: call it for a ring, or use it as the top's own ring (the original API).

    ``top.ring()`` is the top's ring (a sympy ``PolyRing``); ``top.ring(extra=("h",),
    order="grevlex")`` the ring with the variables, the parameters, then ``extra``.  Used
    without a call (``top.ring.gens``, ``parse_in_ring(s, top.ring)``) it stands for
    ``top.ring()``; with one positional argument it converts it into that ring.
    """

    __slots__ = ("_top",)

    def __init__(self, top: Top):
        self._top = top

    def __call__(self, *element, extra: Iterable[str] = (), order: str = "lex", domain=None):
        R = self._top.space.ring(extra, order, QQ if domain is None else domain)
        if element:
            return R(*element)
        return R

    def __getattr__(self, name):
        return getattr(self._top.space.ring(), name)

    def __eq__(self, other):
        return self._top.space.ring() == other

    def __hash__(self):
        return hash(self._top.space.ring())

    def __repr__(self):
        return repr(self._top.space.ring())


@dataclass(frozen=True, eq=False)
class Top:
    """A top: a phase space, H, additional integrals and named quantities.

    Attributes
    ----------
    name : str
    space : PhaseSpace
        Declares the variables, the parameters (and their LaTeX) and the bracket.
    H : PolyElement
        The Hamiltonian, in ``top.ring()``.
    integrals : dict of str to PolyElement
        Additional integrals.
    levels : dict of str to tuple of PolyElement
        For an integral that holds only on Casimir levels: the polynomials that vanish there.
    quantities : dict of str to PolyElement
        Named building blocks (Kovalevskaya's k1, k2 with F3 = k1² + k2²).
    conventions : tuple of str

    >>> from symtop.bodies.tops import kovalevskaya
    >>> top = kovalevskaya(1)
    >>> top.dot(top.integrals["F3"])
    0
    >>> R = top.ring(extra=("h",), order="grevlex")
    >>> str(R.order), R.symbols[-1]
    ('grevlex', h)
    >>> top.poly("H", R).ring == R
    True
    """

    name: str
    space: PhaseSpace
    H: PolyElement
    integrals: dict[str, PolyElement] = field(default_factory=dict)
    conventions: tuple[str, ...] = ()
    levels: dict[str, tuple[PolyElement, ...]] = field(default_factory=dict)
    quantities: dict[str, PolyElement] = field(default_factory=dict)
    builder: Callable[[Mapping[str, object]], dict[str, object]] | None = None
    #: a rigid body's data (A, r, μ, λ) as numbers or parameter names (None for other tops)
    body: tuple | None = None

    def def1(self, values: Mapping[str, object] | None = None) -> tuple[list, list, object]:
        """(A, r, μ) with the parameters given ``values``, for the independent Def1 coding
        :func:`symtop.bodies.numeric.euler_poisson_rhs` (the equations stay independent of
        the bracket; the body's data are not retyped).

        >>> from symtop.bodies.tops import kovalevskaya
        >>> kovalevskaya(1).def1()
        ([1, 1, 2], [1, 0, 0], 1)
        """
        if self.body is None:
            raise ValueError(f"{self.name} is not a rigid body with (A, r, μ)")
        a, r, mu, lam = self.body
        if any(v != 0 for v in lam):
            raise ValueError("Def1 has no gyrostatic moment: use numeric.flow_rhs")
        values = dict(values or {})
        missing = sorted({v for v in (*a, *r, mu) if isinstance(v, str)} - set(values))
        if missing:
            raise ValueError(f"no value for {missing}")

        def val(v):
            return values[v] if isinstance(v, str) else v

        return [val(v) for v in a], [val(v) for v in r], val(mu)

    # -- the formulas at any point: ring elements, field elements, SymPy symbols, numbers --
    def evaluate(self, point: Mapping[str, object] | Sequence) -> dict[str, object]:
        """H, the integrals and the quantities computed *by the top's own formulas* at
        ``point`` (declared name → element, or a sequence in the order of ``space.names``).

        The elements may be anything with + − × and / by an integer: generators of another
        ring or field (a parametrisation of a level), SymPy symbols, mpmath numbers.

        >>> import sympy as sp
        >>> m1, m2, m3 = sp.symbols("m1 m2 m3")
        >>> from symtop.bodies.tops import kovalevskaya
        >>> kovalevskaya(1).evaluate(dict(M1=m1, M2=m2, M3=m3, g1=0, g2=0, g3=1))["H"]
        m1**2/2 + m2**2/2 + m3**2
        """
        if self.builder is None:
            raise ValueError(f"{self.name} was built without formulas")
        if not isinstance(point, Mapping):
            point = dict(zip(self.space.names, point))
        missing = [n for n in self.space.names if n not in point]
        if missing:
            raise ValueError(f"no value for {missing}")
        # plain ints become Fractions so that "/ 2" stays exact
        point = {k: Fraction(v) if type(v) is int else v for k, v in point.items()}
        return self.builder(point)

    def expr_of(self, name: str, **values) -> sp.Expr:
        """A formula of the top as a SymPy expression *as written* (not expanded), with
        parameters (or variables) replaced by ``values`` (numbers or SymPy expressions).

        >>> from symtop.bodies.tops import kovalevskaya
        >>> kovalevskaya().expr_of("F3", x=1)
        (M1*M2 + g2)**2 + (M1**2/2 - M2**2/2 + g1)**2
        """
        pt = {n: sp.sympify(values[n]) if n in values else sp.Symbol(n) for n in self.space.names}
        bad = [k for k in values if k not in self.space.names]
        if bad:
            raise ValueError(f"{self.name} does not declare {bad}")
        out = self.evaluate(pt)
        if name not in out:
            raise KeyError(f"{self.name} has no {name!r}; it has {sorted(out)}")
        return sp.sympify(out[name])

    # -- rings ----------------------------------------------------------------------------
    @property
    def ring(self) -> _RingAccess:
        """``top.ring(extra=(), order="lex", domain=QQ)``; see :class:`_RingAccess`."""
        return _RingAccess(self)

    def poly(self, name: str, R: PolyRing | None = None) -> PolyElement:
        """H (``"H"``), an integral or a quantity, in ring ``R`` (default: the top's ring).

        ``R`` must hold every declared name of the top (extra names and another order or
        domain are fine): the conversion is ``set_ring``, not a round trip through SymPy.
        """
        if name == "H":
            p = self.H
        elif name in self.integrals:
            p = self.integrals[name]
        elif name in self.quantities:
            p = self.quantities[name]
        else:
            known = ["H", *self.integrals, *self.quantities]
            raise KeyError(f"{self.name} has no {name!r}; it has {known}")
        return p if R is None else _set_ring(p, R)

    def over(self, extra: Iterable[str] = (), order: str = "lex", domain=None, values=None) -> Top:
        """The same top with everything in ``top.ring(extra, order, domain)``.

        ``values``: parameters set to numbers (``{"x": 1}``): they leave the space."""
        if values:
            return self.at(values).over(extra, order, domain)
        R = self.ring(extra=extra, order=order, domain=domain)
        return Top(
            self.name,
            self.space,
            _set_ring(self.H, R),
            {k: _set_ring(v, R) for k, v in self.integrals.items()},
            self.conventions,
            {k: tuple(_set_ring(v, R) for v in vs) for k, vs in self.levels.items()},
            {k: _set_ring(v, R) for k, v in self.quantities.items()},
            self.builder,
            self.body,
        )

    def at(self, values: Mapping[str, object]) -> Top:
        """The top with some parameters given exact values (they are no longer declared)."""
        bad = [k for k in values if k not in self.space.parameters]
        if bad:
            raise ValueError(f"not parameters of {self.name}: {bad}")
        keep = tuple(p for p in self.space.parameters if p not in values)
        S = space(
            self.space.name if self.space.name != "kappa" or "kappa" not in values else "e3",
            self.space.variables,
            keep,
            {k: v for k, v in self.space.latex_pairs if k not in values},
            **(
                {"kappa": self.space.kappa}
                if self.space.name == "kappa" and "kappa" not in values
                else {}
            ),
        )
        R = S.ring()
        old = self.space.ring()
        idx = [old.symbols.index(sp.Symbol(k)) for k in values]
        subs = [
            (old.gens[i], sp.Rational(str(Fraction(str(values[k]))))) for i, k in zip(idx, values)
        ]

        def ev(p):
            return _set_ring(p.subs(subs), R) if subs else _set_ring(p, R)

        return Top(
            self.name,
            S,
            ev(self.H),
            {k: ev(v) for k, v in self.integrals.items()},
            self.conventions + tuple(f"{k} = {v}" for k, v in values.items()),
            {k: tuple(ev(v) for v in vs) for k, vs in self.levels.items()},
            {k: ev(v) for k, v in self.quantities.items()},
            None if self.builder is None else _fixed(self.builder, dict(values)),
            None if self.body is None else _fixed_body(self.body, dict(values)),
        )

    # -- the original API -----------------------------------------------------------------
    @property
    def parameters(self) -> tuple[str, ...]:
        return self.space.parameters

    @property
    def kappa(self):
        """κ of the bracket as an element of the ring (0 off the κ-bundle)."""
        k = self.space.kappa
        if isinstance(k, str):
            return self.param(k)
        return self.H.ring(sp.Rational(k.numerator, k.denominator)) if k else 0

    @property
    def poisson(self) -> LiePoisson:
        return LiePoisson(self.H.ring, space=self.space)

    @property
    def phase(self) -> tuple[PolyElement, ...]:
        return self.space.gens(self.H.ring)

    def param(self, name: str) -> PolyElement:
        R = self.H.ring
        return R.gens[[str(s) for s in R.symbols].index(name)]

    @property
    def casimirs(self) -> tuple[PolyElement, ...]:
        return self.poisson.casimirs()

    def vector_field(self) -> tuple[PolyElement, ...]:
        """ẋ = {x, H} for every phase variable (Def2), derived from the bracket."""
        return self.poisson.vector_field(self.H)

    def dot(self, F) -> PolyElement:
        """dF/dt along the flow of H."""
        return self.poisson.bracket(F, self.H)

    def expr(self, p) -> sp.Expr:
        return p.as_expr()


def _set_ring(p: PolyElement, R: PolyRing) -> PolyElement:
    if p.ring == R:
        return p
    return p.set_ring(R)  # reorders the generators and converts the coefficients' domain


def _fixed(builder, values: dict):
    """``builder`` with some parameters fixed to numbers."""

    def b(v):
        like = next(iter(v.values()))
        return builder({**v, **{k: _num(x, like) for k, x in values.items()}})

    return b


def _fixed_body(body: tuple, values: dict) -> tuple:
    a, r, mu, lam = body

    def f(v):
        return values.get(v, v) if isinstance(v, str) else v

    return tuple(map(f, a)), tuple(map(f, r)), f(mu), tuple(map(f, lam))


def _num(value, like):
    """The number ``value`` (int, 'p/q', Fraction, SymPy Rational) as an element like ``like``."""
    q = Fraction(str(value))
    if isinstance(like, sp.Basic) or hasattr(like, "ring"):  # SymPy, ring and field elements
        return like**0 * sp.Rational(q.numerator, q.denominator)
    if isinstance(like, (int, Fraction)):
        return q
    return like**0 * q.numerator / q.denominator  # mpmath, python-flint numbers
