"""The symbols of Kovalevskaya's separating variables (split out of
:mod:`symtop.theory.kovalevskaya_variables`; its normalization: Def8 with x = 1, z1 = M1 + iM2,
z2 = M1 − iM2, W = sqrt(R1 R2)), shared by it and :mod:`symtop.theory.kovalevskaya_routes`.
"""

from __future__ import annotations

import sympy as sp

from symtop.algebra.rings import PHASE

M1, M2, M3, g1, g2, g3 = sp.symbols(PHASE)
s, z1, z2, h, c, k2, x, f = sp.symbols("s z1 z2 h c k2 x f")
R_, R1_, R2_, W_ = sp.symbols("R R1 R2 W")  # W stands for sqrt(R1 R2)
S_ = sp.Symbol("S")
_Q = sp.Rational
