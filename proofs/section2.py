"""Section 2 of Borisov & Mamaev (2001): Kovalevskaya case (2.1 Kovalevskaya variables, 2.2 bifurcation diagram and Appelrot classes, 2.3 phase portrait, 2.4 historical comments).

Run: `python proofs/section2.py [--no-witness] [--only 2.x] [--latex FILE]` — walks through the section's
claims in the order of the paper, printing each statement as LaTeX and its result.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _appendix import main

if __name__ == "__main__":
    sys.exit(main("2"))
