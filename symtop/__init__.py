"""symtop: the Euler–Poisson equations and their integrable cases, checked exactly.

Borisov & Mamaev, *Euler–Poisson equations and integrable cases*,
Regular and Chaotic Dynamics 6(3), 2001.  Every checkable formula of the paper
is a :class:`symtop.claims.Claim`; ``symtop verify`` decides them.
"""

__version__ = "0.1.0"
