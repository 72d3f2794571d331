"""``python -m symtop.cli``: the same as the ``symtop`` command."""

import sys

from symtop.cli import main

sys.exit(main())
