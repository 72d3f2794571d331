"""Section 3 of Borisov & Mamaev (2001): Goryachev–Chaplygin case (3.1 explicit integration, 3.2 bifurcation diagram, 3.3 visualization).

Run: `python proofs/section3.py [--no-witness] [--only 3.x] [--latex FILE]` — walks through the section's
claims in the order of the paper, printing each statement as LaTeX and its result.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _appendix import main

if __name__ == "__main__":
    sys.exit(main("3"))
