"""The transcription of the paper: one module per section, named by its number; claims as data.

Each module defines ``CLAIMS``; :data:`MODULES` lists them in the order of the paper, and the
registry reads them in that order.
"""

from __future__ import annotations

from symtop.paper import (
    sec1_1_euler_poisson,
    sec2_0_integrals,
    sec2_1_kovalevskaya_variables,
    sec2_2_appelrot,
    sec2_2_bifurcation,
    sec2_2_dokshevich,
    sec2_2_special_solutions,
    sec2_3_absolute,
    sec2_3_andoyer,
    sec2_3_remarks,
    sec3_1_chaplygin_variables,
    sec3_2_gc_bifurcation,
    sec3_2_goryachev_solution,
    sec3_3_gc_absolute,
)

# the order of the first round's registry (claims keep their order in listings and reports)
MODULES = (
    sec1_1_euler_poisson,
    sec2_0_integrals,
    sec2_1_kovalevskaya_variables,
    sec2_2_appelrot,
    sec2_2_special_solutions,
    sec2_2_dokshevich,
    sec2_3_remarks,
    sec2_2_bifurcation,
    sec2_3_absolute,
    sec2_3_andoyer,
    sec3_1_chaplygin_variables,
    sec3_2_goryachev_solution,
    sec3_2_gc_bifurcation,
    sec3_3_gc_absolute,
)

__all__ = ["MODULES"]
