"""Section 1 of Borisov & Mamaev (2001): Euler–Poisson equations and integrable cases.

Run: `python proofs/section1.py [--no-witness] [--only 1.x] [--latex FILE]` — walks through the section's
claims in the order of the paper, printing each statement as LaTeX and its result.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _appendix import main

if __name__ == "__main__":
    sys.exit(main("1"))
