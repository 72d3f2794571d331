"""Bifurcation diagrams (Section 2.2, 2.3, 3.2; Figures k1, gb1): two independent routes, stability,
and the real (semi-algebraic) statements about them.

Conventions (stated once, here): x = 1, μ = 1, |γ| = 1, c = (M, γ) = F1, F2 = γ² = 1,
h = H, k² = F3 (Def8), Goryachev–Chaplygin on the level (M, γ) = 0 with f = F.

* **Route 1, discriminant** (:func:`kovalevskaya_route1`, :func:`chaplygin_route1`): the
  multiple-root locus of the *proven* separating polynomials imported from
  :mod:`symtop.theory.kovalevskaya_variables` (never retyped): discriminants of the factors of P(s)
  and their resultant, factored over Q, each factor named by its Appelrot class.
* **Route 2, rank drop** (:func:`kovalevskaya_route2`, :func:`chaplygin_route2`): the points where
  dH, dF3 (dF), dF1, dF2 are linearly dependent (Lagrange: λ0 dH + λ dF3 + μ dF1 + ν dF2 = 0),
  computed on the fixed sets of the reversing involutions of the flow (every symmetric periodic
  solution crosses them).  On such a slice two rows of the 6×4 Jacobian vanish identically
  (checked), so the rank drops iff one 4×4 determinant Φ vanishes; Φ is factored into components,
  each component's image in (h, c, k²) is eliminated by resultants, identified with one irreducible
  factor by exact sample points, and shown to be 2-dimensional (exact Jacobian rank), so its
  Zariski closure *is* that factor's surface.

  Kovalevskaya slices: S = {M2 = γ2 = 0} (fixed by (M1, −M2, M3, γ1, −γ2, γ3; −t)) and
  S'' = {M3 = γ3 = 0} (fixed by (M1, M2, −M3, γ1, γ2, −γ3; −t)); Goryachev–Chaplygin: S.
  What is proven is stated precisely in the claims: the critical points *on these slices*.
* **Stability** (:mod:`.stability`): at a rank-one critical point with K = λ0 H + λ F3 and
  X_K = 0, the linearisation J = DX_K has eigenvalues 0, 0, 0, 0, ±β (J maps into the tangent
  space of the leaf and kills X_H), so β² = tr(J²)/2: β² < 0 elliptic (stable, solid),
  β² > 0 hyperbolic (unstable, dashed).
* **Real statements** (:mod:`.ranges`, :mod:`.cad`): ranges of parameters and "for c > …"
  statements decided for every value of c by a cylindrical decomposition of the (c, t)-plane
  with Sturm-sequence certificates at rational sample points.

Modules: :mod:`.common` (symbols, normalised factors, the slice circle), :mod:`.routes`,
:mod:`.stability`, :mod:`.ranges`, :mod:`.cad`.
"""

from __future__ import annotations

from symtop.theory.bifurcation.common import *
from symtop.theory.bifurcation.common import __all__ as _c
from symtop.theory.bifurcation.ranges import *
from symtop.theory.bifurcation.ranges import __all__ as _r
from symtop.theory.bifurcation.routes import *
from symtop.theory.bifurcation.routes import __all__ as _o
from symtop.theory.bifurcation.stability import *
from symtop.theory.bifurcation.stability import __all__ as _s

__all__ = list(_c) + list(_o) + list(_s) + list(_r)
